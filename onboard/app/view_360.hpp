// View360: the 360-degree view of the paper's robot (Gonzalez-Banos et al.
// 1999, section 5: "a 360-dg view is obtained by taking 4 scans"): four
// stops 90 degrees apart, a scan at each, taken at rest, then a 90-degree
// rotation in place, so the robot ends at the heading it started from.
//
//   start -> Settling: the base has stood still for settle_s
//         -> Scanning: one scan asked for (a batch of one), until it is sent
//         -> Turning: a 90-degree rotation asked for, until the base is at
//            rest again -> the next stop, or done after the fourth.
// The sequencer only decides; the loop carries out its requests (the base
// controller rotates, SensorModes serves the scan) and tells it what the
// base and the sensor did. A stop whose scan does not come within
// scan_timeout_s, or a rotation the base refuses, aborts the view (counted).
//
// Memory: a few integers. on_cycle() is O(1); nothing allocates or throws.
#pragma once

#include <cstdint>

namespace nbvscout::app {

class View360 {
 public:
  static constexpr int kStops = 4;
  static constexpr double kStepRad = 1.5707963267948966;  // 90 deg

  enum class Phase : std::uint8_t { kIdle, kSettling, kScanning, kTurning };

  struct Request {
    bool take_scan = false;  // ask SensorModes for one scan now
    bool rotate = false;     // ask the base to rotate by kStepRad now
    bool finished = false;   // the fourth rotation ended
  };

  struct Counters {
    std::uint64_t started = 0;
    std::uint64_t completed = 0;
    std::uint64_t aborted = 0;
    std::uint64_t scans = 0;
  };

  void configure(double settle_s, double scan_timeout_s) noexcept {
    settle_ns_ = static_cast<std::int64_t>(settle_s * 1e9);
    scan_timeout_ns_ = static_cast<std::int64_t>(scan_timeout_s * 1e9);
  }

  void start(std::int64_t now_ns) noexcept;
  void cancel() noexcept;
  // Once per control cycle, with whether the base stands still and is not
  // following a motion.
  [[nodiscard]] Request on_cycle(std::int64_t now_ns, bool at_rest) noexcept;
  // The stop's scan went to the base.
  void scan_sent() noexcept;
  // The base refused the rotation.
  void rotation_refused() noexcept;

  [[nodiscard]] bool active() const noexcept { return phase_ != Phase::kIdle; }
  [[nodiscard]] Phase phase() const noexcept { return phase_; }
  [[nodiscard]] int stop() const noexcept { return stop_; }
  // 1..4 while the scan of that stop is awaited (LocalModel::view_stop), else 0.
  [[nodiscard]] std::uint8_t scanning_stop() const noexcept {
    return phase_ == Phase::kScanning ? static_cast<std::uint8_t>(stop_ + 1) : std::uint8_t{0};
  }
  [[nodiscard]] const Counters& counters() const noexcept { return counters_; }

 private:
  std::int64_t settle_ns_ = 200'000'000;
  std::int64_t scan_timeout_ns_ = 2'000'000'000;
  std::int64_t since_ns_ = -1;  // at rest since (Settling), scan asked at (Scanning)
  Phase phase_ = Phase::kIdle;
  int stop_ = 0;
  bool scan_done_ = false;
  bool turn_seen_moving_ = false;
  int turn_cycles_ = 0;
  Counters counters_{};
};

}  // namespace nbvscout::app
