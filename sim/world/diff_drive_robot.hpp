// DiffDriveRobot: the simulated base, a disc of fixed radius driven as a
// unicycle (differential drive: forward speed v, turn rate omega), with every
// motion step checked against the walls.
//
// step() integrates (v, omega) over dt exactly (a circular arc, or a straight
// line when omega = 0) and sweeps the disc along it: the arc is cut into
// chords whose sagitta is at most 0.1 mm and each chord's capsule is tested
// against the WallIndex, so a wall is found wherever the disc would pass
// closer than its radius (to within 0.1 mm). On contact the robot stops at
// the last free pose along the step (bisection to 1/4096 of the chord) and
// the collision is counted and its pose kept; a collision fails a run. A
// turn in place never collides (the disc is round).
//
// A contact is one event however long the robot keeps pushing: it begins
// with a colliding step and ends only once the disc stands more than
// kContactReleaseM clear of every wall. The bisection leaves the disc a
// fraction of a micrometre from the wall, so a creeping step (a drive
// ramping up again, a short integration step) can be free without the robot
// having left the wall; such a step does not end the contact.
//
// Memory: a few poses and counters; no heap. step() allocates nothing,
// throws nothing, and costs O(chords * capsule query), chords <= 64.
#pragma once

#include <cstdint>
#include <optional>

#include "core/pose2.hpp"
#include "sim/world/floor_plan.hpp"
#include "sim/world/geometry.hpp"

namespace nbvscout::world {

enum class [[nodiscard]] MoveStatus : std::uint8_t {
  kMoved,       // the whole step was free
  kCollision,   // stopped at the wall; counted
  kBadCommand,  // non-finite v or omega, dt not in (0, 10] s, or robot not placed; counted, nothing moved
};

enum class [[nodiscard]] PlaceStatus : std::uint8_t {
  kOk,
  kNotFree,     // the centre is not in the free space
  kTouchesWall, // the disc overlaps a wall
  kBadPose,
};

class DiffDriveRobot {
 public:
  // `plan` must outlive the robot; radius_m > 0.
  DiffDriveRobot(const FloorPlan& plan, double radius_m) noexcept : plan_(plan), radius_(radius_m) {}

  // Puts the robot at `pose` (no collision is recorded). Until this
  // succeeds, step() refuses to move.
  PlaceStatus place(const core::Pose2& pose) noexcept;

  // v: m/s (forward, x of the robot), omega: rad/s (counter-clockwise), dt: s.
  MoveStatus step(double v, double omega, double dt) noexcept;

  // Clearance (m) beyond the radius that ends a contact.
  static constexpr double kContactReleaseM = 0.005;

  [[nodiscard]] const core::Pose2& pose() const noexcept { return pose_; }
  [[nodiscard]] double radius() const noexcept { return radius_; }
  [[nodiscard]] double odometer_m() const noexcept { return odometer_m_; }  // path length driven
  [[nodiscard]] std::uint32_t collisions() const noexcept { return collisions_; }  // colliding steps
  [[nodiscard]] std::uint32_t contacts() const noexcept { return contacts_; }      // contact events
  [[nodiscard]] bool in_contact() const noexcept { return in_contact_; }
  [[nodiscard]] const std::optional<core::Pose2>& first_collision() const noexcept { return first_collision_; }
  [[nodiscard]] std::uint32_t bad_commands() const noexcept { return bad_commands_; }

 private:
  const FloorPlan& plan_;
  double radius_;
  core::Pose2 pose_;
  bool placed_ = false;
  double odometer_m_ = 0.0;
  std::uint32_t collisions_ = 0;
  std::uint32_t contacts_ = 0;
  bool in_contact_ = false;
  std::uint32_t bad_commands_ = 0;
  std::optional<core::Pose2> first_collision_;
};

}  // namespace nbvscout::world
