#include "offboard/layout/small_object_map.hpp"

#include <algorithm>

namespace nbvscout::layout {

void SmallObjectMap::add(const SmallObject& sighting) {
  SmallObject* nearest = nullptr;
  double best = merge_radius_;
  for (SmallObject& o : objects_) {
    const double d = norm(o.centre - sighting.centre);
    if (d <= best) {
      best = d;
      nearest = &o;
    }
  }
  if (nearest == nullptr) {
    objects_.push_back(SmallObject{sighting.centre, sighting.radius_m, std::max<std::uint32_t>(sighting.sightings, 1)});
    return;
  }
  const double n = static_cast<double>(nearest->sightings);
  nearest->centre = (1.0 / (n + 1.0)) * (n * nearest->centre + sighting.centre);
  nearest->radius_m = std::max(nearest->radius_m, sighting.radius_m);
  ++nearest->sightings;
}

}  // namespace nbvscout::layout
