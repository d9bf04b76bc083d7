#include "offboard/explorer/explorer_params.hpp"

#include <cmath>

namespace nbvscout::explorer {

std::string_view validate(const ExplorerParams& p) noexcept {
  const auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  if (!positive(p.resend_period_s)) return "explorer.resend_period_s must be > 0";
  if (!positive(p.arrival_tolerance_m)) return "explorer.arrival_tolerance_m must be > 0";
  if (!positive(p.waypoint_pass_m)) return "explorer.waypoint_pass_m must be > 0";
  if (!positive(p.goal_timeout_s)) return "explorer.goal_timeout_s must be > 0";
  if (!positive(p.stop_grace_s)) return "explorer.stop_grace_s must be > 0";
  if (!positive(p.view_timeout_s)) return "explorer.view_timeout_s must be > 0";
  if (!positive(p.view_rate_rad_s)) return "explorer.view_rate_rad_s must be > 0";
  if (!positive(p.cruise_speed_m_s)) return "explorer.cruise_speed_m_s must be > 0";
  if (p.max_views == 0) return "explorer.max_views must be >= 1";
  if (p.max_failed_in_row == 0) return "explorer.max_failed_in_row must be >= 1";
  if (!positive(p.relocalise_window_m) || p.relocalise_window_m > 10.0) {
    return "explorer.relocalise_window_m must be in (0, 10]";
  }
  if (!positive(p.view_turn_translation_sigma_m)) return "explorer.view_turn_translation_sigma_m must be > 0";
  if (!positive(p.relocalise_min_quality) || p.relocalise_min_quality > 1.0) {
    return "explorer.relocalise_min_quality must be in (0, 1]";
  }
  if (p.relocalise_attempts == 0) return "explorer.relocalise_attempts must be >= 1";
  if (!positive(p.track_min_quality) || p.track_min_quality > 1.0) {
    return "explorer.track_min_quality must be in (0, 1]";
  }
  const auto non_negative = [](double v) { return std::isfinite(v) && v >= 0.0; };
  if (!positive(p.track_sigma_m)) return "explorer.track_sigma_m must be > 0";
  if (!positive(p.track_sigma_rad)) return "explorer.track_sigma_rad must be > 0";
  if (!non_negative(p.track_sigma_per_m)) return "explorer.track_sigma_per_m must be >= 0";
  if (!non_negative(p.track_sigma_rad_per_m)) return "explorer.track_sigma_rad_per_m must be >= 0";
  if (!non_negative(p.track_sigma_rad_per_rad)) return "explorer.track_sigma_rad_per_rad must be >= 0";
  if (!positive(p.track_gate_chi2)) return "explorer.track_gate_chi2 must be > 0";
  if (!positive(p.path_record_m)) return "explorer.path_record_m must be > 0";
  if (!positive(p.beam_increment_rad) || p.beam_increment_rad > 0.1) {
    return "explorer.beam_increment_rad must be in (0, 0.1]";
  }
  if (!std::isfinite(p.sensor_mount.x) || !std::isfinite(p.sensor_mount.y) || !std::isfinite(p.sensor_mount.theta)) {
    return "explorer.sensor_mount must be finite";
  }
  return {};
}

std::string validate_with_path_clearance(const ExplorerParams& p, double clearance_m) {
  if (p.waypoint_pass_m <= 0.5 * clearance_m) return {};
  return "explorer.waypoint_pass_m (" + std::to_string(p.waypoint_pass_m) +
         " m) must be at most half of planner path.clearance_m (" + std::to_string(0.5 * clearance_m) +
         " m): a waypoint is a corner of the path, and passing it that early cuts the corner into the wall";
}

}  // namespace nbvscout::explorer
