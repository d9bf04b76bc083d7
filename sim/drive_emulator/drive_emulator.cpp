#include "sim/drive_emulator/drive_emulator.hpp"

#include <algorithm>
#include <cmath>

namespace nbvscout::drive_emulator {

DriveEmulator::DriveEmulator(const DriveEmulatorOptions& options)
    : options_(options),
      left_({options.base.left.node_id, options.encoder_noise_counts, options.seed}),
      right_({options.base.right.node_id, options.encoder_noise_counts, options.seed + 1}) {
  kinematics_.configure(options.base);
}

void DriveEmulator::power_on(std::int64_t now_ns, Frames& out) {
  now_ns_ = now_ns;
  started_ = true;
  left_.power_on(now_ns, out);
  right_.power_on(now_ns, out);
}

void DriveEmulator::advance(std::int64_t now_ns, Frames& out) {
  if (!started_) return;
  constexpr std::int64_t kStepNs = 1'000'000;
  while (now_ns_ < now_ns) {
    const std::int64_t step = std::min(kStepNs, now_ns - now_ns_);
    const double dt = static_cast<double>(step) * 1e-9 * options_.time_scale;
    const double left_before = left_.position_counts();
    const double right_before = right_.position_counts();
    left_.advance(dt);
    right_.advance(dt);
    const double dl = kinematics_.to_wheel(left_.position_counts() - left_before, options_.base.left.inverted) *
                      (1.0 - options_.slip_left);
    const double dr = kinematics_.to_wheel(right_.position_counts() - right_before, options_.base.right.inverted) *
                      (1.0 - options_.slip_right);
    if (sink_ != nullptr) sink_->on_wheel_travel(dl, dr, dt);
    const double ds = 0.5 * (dl + dr);
    const double dtheta = (dr - dl) / kinematics_.track();
    const double mid = truth_.theta + 0.5 * dtheta;
    truth_.x += ds * std::cos(mid);
    truth_.y += ds * std::sin(mid);
    truth_.theta += dtheta;
    twist_ = {ds / dt, dtheta / dt};
    now_ns_ += step;
  }
  left_.poll(now_ns, out);
  right_.poll(now_ns, out);
}

void DriveEmulator::on_frame(const core::CanFrame& f, std::int64_t now_ns, Frames& out) {
  advance(now_ns, out);
  left_.on_frame(f, now_ns, out);
  right_.on_frame(f, now_ns, out);
}

}  // namespace nbvscout::drive_emulator
