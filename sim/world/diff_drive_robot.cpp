#include "sim/world/diff_drive_robot.hpp"

#include <algorithm>
#include <cmath>

namespace nbvscout::world {

namespace {

constexpr double kMaxSagitta = 1e-4;  // metres
constexpr int kMaxChords = 64;
constexpr int kBisections = 12;

// Pose after driving (v, omega) for time t from p.
core::Pose2 advance(const core::Pose2& p, double v, double omega, double t) noexcept {
  const double dth = omega * t;
  if (std::abs(dth) < 1e-9) {
    const double c = std::cos(p.theta + 0.5 * dth);
    const double s = std::sin(p.theta + 0.5 * dth);
    return {p.x + v * t * c, p.y + v * t * s, p.theta + dth};
  }
  const double r = v / omega;
  return {p.x + r * (std::sin(p.theta + dth) - std::sin(p.theta)), p.y - r * (std::cos(p.theta + dth) - std::cos(p.theta)),
          p.theta + dth};
}

}  // namespace

PlaceStatus DiffDriveRobot::place(const core::Pose2& pose) noexcept {
  if (!std::isfinite(pose.x) || !std::isfinite(pose.y) || !std::isfinite(pose.theta)) return PlaceStatus::kBadPose;
  const core::Vec2 c{pose.x, pose.y};
  if (!plan_.is_free(c)) return PlaceStatus::kNotFree;
  if (plan_.index().touches(c, c, radius_)) return PlaceStatus::kTouchesWall;
  pose_ = pose;
  placed_ = true;
  in_contact_ = false;
  return PlaceStatus::kOk;
}

MoveStatus DiffDriveRobot::step(double v, double omega, double dt) noexcept {
  if (!placed_ || !std::isfinite(v) || !std::isfinite(omega) || !(dt > 0.0 && dt <= 10.0)) {
    ++bad_commands_;
    return MoveStatus::kBadCommand;
  }
  const double turn = std::abs(omega * dt);
  const double arc_radius = std::abs(omega) > 0.0 ? std::abs(v / omega) : 0.0;
  int chords = 1;
  if (turn > 0.0 && arc_radius > kMaxSagitta) {
    // sagitta = R (1 - cos(phi / 2)) <= kMaxSagitta for a chord of angle phi.
    const double phi = 2.0 * std::acos(std::max(-1.0, 1.0 - kMaxSagitta / arc_radius));
    chords = std::clamp(static_cast<int>(std::ceil(turn / phi)), 1, kMaxChords);
  }
  const WallIndex& walls = plan_.index();
  const double piece = dt / chords;
  core::Pose2 from = pose_;
  for (int k = 0; k < chords; ++k) {
    const core::Pose2 to = advance(from, v, omega, piece);
    if (walls.touches({from.x, from.y}, {to.x, to.y}, radius_)) {
      double free_t = 0.0;
      double hit_t = piece;
      for (int i = 0; i < kBisections; ++i) {
        const double mid = 0.5 * (free_t + hit_t);
        const core::Pose2 m = advance(from, v, omega, mid);
        if (walls.touches({from.x, from.y}, {m.x, m.y}, radius_)) {
          hit_t = mid;
        } else {
          free_t = mid;
        }
      }
      pose_ = advance(from, v, omega, free_t);
      odometer_m_ += std::abs(v) * (k * piece + free_t);
      ++collisions_;
      if (!in_contact_) ++contacts_;
      in_contact_ = true;
      if (!first_collision_) first_collision_ = pose_;
      return MoveStatus::kCollision;
    }
    from = to;
  }
  pose_ = from;
  odometer_m_ += std::abs(v) * dt;
  if (in_contact_) {
    const core::Vec2 c{pose_.x, pose_.y};
    in_contact_ = walls.touches(c, c, radius_ + kContactReleaseM);
  }
  return MoveStatus::kMoved;
}

}  // namespace nbvscout::world
