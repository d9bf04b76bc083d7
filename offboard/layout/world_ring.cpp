#include "offboard/layout/world_ring.hpp"

#include "offboard/layout/millimetres.hpp"

namespace nbvscout::layout {

LabelledRing to_world_ring(const LocalModel& local, const core::Pose2& pose) {
  LabelledRing r;
  const std::size_t n = local.region.size();
  if (n < 3 || local.labels.size() != n) return r;
  r.path.reserve(n);
  r.labels.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const ClipperLib::IntPoint p = to_mm(pose.apply(local.region[i]));
    if (!r.path.empty() && r.path.back() == p) {
      r.labels.back() = local.labels[i];  // the zero-length edge vanishes
      continue;
    }
    r.path.push_back(p);
    r.labels.push_back(local.labels[i]);
  }
  while (r.path.size() > 1 && r.path.back() == r.path.front()) {
    r.path.pop_back();
    r.labels.pop_back();
  }
  if (r.path.size() < 3) {
    r.path.clear();
    r.labels.clear();
  }
  return r;
}

}  // namespace nbvscout::layout
