// RaycastScanSource: an LMS scan ray cast from the sensor's pose into a
// floor plan (any RayCaster). Beam i goes along world angle theta + bearing
// of beam i; where nothing lies within max_range_m the beam reads +inf (no
// object within range, sent as the LMS's own code). The pose can be
// moved between scans (the world simulator will drive it). O(beams) casts
// per scan, no memory of its own.
#pragma once

#include <cmath>

#include "core/pose2.hpp"
#include "core/scan.hpp"
#include "sim/lms_emulator/ray_caster.hpp"
#include "sim/lms_emulator/scan_source.hpp"

namespace nbvscout::lms_emulator {

class RaycastScanSource final : public ScanSource {
 public:
  RaycastScanSource(const RayCaster& world, core::Pose2 pose, double max_range_m) noexcept
      : world_(world), pose_(pose), max_range_(max_range_m) {}

  void set_pose(core::Pose2 pose) noexcept { pose_ = pose; }
  [[nodiscard]] core::Pose2 pose() const noexcept { return pose_; }

  bool scan_at(double, const BeamGeometry& g, std::span<float> ranges_m) override {
    for (std::size_t i = 0; i < g.beams && i < ranges_m.size(); ++i) {
      const double bearing = g.angle_min + static_cast<double>(i) * g.increment;
      const double r = world_.cast(pose_.x, pose_.y, pose_.theta + bearing, max_range_);
      ranges_m[i] = core::sanitize_range(r, 0.0, max_range_);
    }
    return true;
  }

 private:
  const RayCaster& world_;
  core::Pose2 pose_;
  double max_range_;
};

}  // namespace nbvscout::lms_emulator
