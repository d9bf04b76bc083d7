// RateDecimator: thins a scan stream to a fixed rate, keeping the newest.
//
// A scan is taken when it is the first one at or after the next due time;
// the due time then advances by exactly one output period, so over any long
// window the output rate equals the requested rate whenever the input is
// faster (37.5 or 75 scans/s from the LMS against 1, 5 or 30 asked), and the
// scan handed out is always the newest complete one. If the input stalls for
// more than a period, the schedule restarts at the next scan instead of
// bursting to catch up. A tolerance absorbs read-stamp jitter.
//
// Memory: three doubles. O(1) per scan.
#pragma once

namespace nbvscout::sensor_server {

class RateDecimator {
 public:
  // rate_hz > 0; tolerance_s is how early a scan may be and still count.
  void configure(double rate_hz, double tolerance_s) noexcept {
    period_ = 1.0 / rate_hz;
    tolerance_ = tolerance_s;
    started_ = false;
  }
  void reset() noexcept { started_ = false; }

  // True if the scan stamped `t` (seconds) is to be handed out.
  [[nodiscard]] bool take(double t) noexcept {
    if (!started_ || t + tolerance_ >= due_) {
      due_ = started_ ? due_ + period_ : t + period_;
      if (due_ < t) due_ = t + period_;
      started_ = true;
      return true;
    }
    return false;
  }
  [[nodiscard]] double period() const noexcept { return period_; }

 private:
  double period_ = 1.0;
  double tolerance_ = 0.0;
  double due_ = 0.0;
  bool started_ = false;
};

}  // namespace nbvscout::sensor_server
