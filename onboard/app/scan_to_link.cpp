#include "onboard/app/scan_to_link.hpp"

#include <algorithm>

#include "onboard/fit_link/fit_to_link.hpp"

namespace nbvscout::app {

bool to_local_model(const sensor_server::ServedScan& scan, const core::Pose2& pose, const SensingModel& sensing,
                    std::uint8_t view_stop, link::LocalModel& out) noexcept {
  return fit_link::to_local_model(scan.raw.scan, scan.fit, static_cast<double>(scan.raw.stamp_ns) * 1e-9, pose,
                                  fit_link::SensingLimits{sensing.min_range_m, sensing.max_range_m,
                                                          sensing.max_incidence_rad},
                                  view_stop, out);
}

void to_raw_scan(const sensor_server::ServedScan& scan, const core::Pose2& pose, link::RawScan& out) noexcept {
  const core::Scan& s = scan.raw.scan;
  out.stamp_s = static_cast<double>(scan.raw.stamp_ns) * 1e-9;
  out.odometry = core::Pose2{pose.x, pose.y, pose.theta};
  out.angle_min = s.angle_min;
  out.angle_increment = s.angle_increment;
  out.count = static_cast<std::uint16_t>(std::min<std::size_t>(s.count, link::kMaxRawBeams));
  for (std::size_t i = 0; i < out.count; ++i) out.range[i] = s.range[i];
}

}  // namespace nbvscout::app
