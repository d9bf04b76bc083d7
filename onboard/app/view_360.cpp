#include "onboard/app/view_360.hpp"

namespace nbvscout::app {

void View360::start(std::int64_t now_ns) noexcept {
  if (active()) ++counters_.aborted;  // a new view replaces the one under way
  ++counters_.started;
  phase_ = Phase::kSettling;
  stop_ = 0;
  since_ns_ = -1;
  scan_done_ = false;
  (void)now_ns;
}

void View360::cancel() noexcept {
  if (active()) ++counters_.aborted;
  phase_ = Phase::kIdle;
}

void View360::scan_sent() noexcept {
  if (phase_ == Phase::kScanning) scan_done_ = true;
}

void View360::rotation_refused() noexcept { cancel(); }

View360::Request View360::on_cycle(std::int64_t now_ns, bool at_rest) noexcept {
  Request r;
  switch (phase_) {
    case Phase::kIdle:
      break;
    case Phase::kSettling:
      if (!at_rest) {
        since_ns_ = -1;
        break;
      }
      if (since_ns_ < 0) since_ns_ = now_ns;
      if (now_ns - since_ns_ >= settle_ns_) {
        phase_ = Phase::kScanning;
        scan_done_ = false;
        since_ns_ = now_ns;
        r.take_scan = true;
      }
      break;
    case Phase::kScanning:
      if (scan_done_) {
        ++counters_.scans;
        phase_ = Phase::kTurning;
        turn_seen_moving_ = false;
        turn_cycles_ = 0;
        r.rotate = true;
      } else if (now_ns - since_ns_ > scan_timeout_ns_) {
        cancel();
      }
      break;
    case Phase::kTurning:
      // The rotation was asked for in the previous cycle; it is over once
      // the base has moved and stands still again (or never had to move).
      ++turn_cycles_;
      if (!at_rest) turn_seen_moving_ = true;
      if (at_rest && (turn_seen_moving_ || turn_cycles_ > 50)) {
        if (++stop_ == kStops) {
          phase_ = Phase::kIdle;
          ++counters_.completed;
          r.finished = true;
        } else {
          phase_ = Phase::kSettling;
          since_ns_ = -1;
        }
      }
      break;
  }
  return r;
}

}  // namespace nbvscout::app
