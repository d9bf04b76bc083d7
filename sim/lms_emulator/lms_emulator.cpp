#include "sim/lms_emulator/lms_emulator.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "hal/serial/serial_port.hpp"
#include "onboard/sick/wire_timing.hpp"

namespace nbvscout::lms_emulator {

LmsEmulator::LmsEmulator(hal::serial::PtyDevice& pty, LmsDevice& device, ScanSource& source,
                         const FaultOptions& faults)
    : pty_(pty), device_(device), source_(source), faults_(faults), rng_(faults.seed) {
  start_ns_ = hal::serial::SerialPort::now_ns();
  next_unplug_s_ = faults_.unplug_at_s;
  in_.resize(4096);
}

double LmsEmulator::now_s() const noexcept {
  return static_cast<double>(hal::serial::SerialPort::now_ns() - start_ns_) * 1e-9;
}

std::uint8_t LmsEmulator::corrupt(std::uint8_t byte, bool& damaged) {
  if (faults_.bit_error_rate > 0.0) {
    for (int bit = 0; bit < 8; ++bit) {
      if (uniform_(rng_) < faults_.bit_error_rate) {
        byte = static_cast<std::uint8_t>(byte ^ (1U << bit));
        ++counters_.bit_errors;
        damaged = true;
      }
    }
  }
  return byte;
}

void LmsEmulator::unplug(double now_s) {
  pty_.unplug();
  device_.drop_queue();
  segment_offset_ = 0;
  segment_started_ = false;
  ++counters_.unplugs;
  replug_at_s_ = now_s + faults_.replug_after_s;
}

void LmsEmulator::receive(double now_s) {
  while (pty_.is_open()) {
    const long n = pty_.read(in_);
    if (n <= 0) return;
    counters_.bytes_received += static_cast<std::uint64_t>(n);
    const bool mismatch = pty_.slave_baud() != device_.baud();
    for (long i = 0; i < n; ++i) {
      bool damaged = false;
      std::uint8_t b = in_[static_cast<std::size_t>(i)];
      if (mismatch) {
        b = static_cast<std::uint8_t>(rng_());
        ++counters_.garbled_bytes;
      }
      in_[static_cast<std::size_t>(i)] = corrupt(b, damaged);
    }
    device_.receive(std::span<const std::uint8_t>(in_.data(), static_cast<std::size_t>(n)), now_s);
  }
}

void LmsEmulator::transmit(double now_s) {
  out_.clear();
  completed_scans_ = 0;
  auto& queue = device_.queue();
  const std::uint32_t slave_baud = pty_.slave_baud();
  while (!queue.empty()) {
    WireSegment& seg = queue.front();
    if (!segment_started_) {
      if (seg.not_before_s > now_s) break;
      wire_free_s_ = std::max(wire_free_s_, seg.not_before_s);
      if (seg.scan && faults_.stall_probability > 0.0 && uniform_(rng_) < faults_.stall_probability) {
        wire_free_s_ += faults_.stall_s;
        ++counters_.stalls;
      }
      if (faults_.garbage_per_s > 0.0) {
        const double dt = std::max(0.0, now_s - last_garbage_check_s_);
        last_garbage_check_s_ = now_s;
        if (uniform_(rng_) < 1.0 - std::exp(-faults_.garbage_per_s * dt)) {
          ++counters_.garbage_bursts;
          WireSegment burst;
          burst.baud = seg.baud;
          burst.not_before_s = now_s;
          for (std::size_t i = 0; i < faults_.garbage_bytes; ++i) burst.bytes.push_back(static_cast<std::uint8_t>(rng_()));
          queue.push_front(std::move(burst));
          continue;
        }
      }
      segment_started_ = true;
      segment_offset_ = 0;
      segment_damaged_ = false;
    }
    const double byte_s = sick::wire_seconds(1, seg.baud);
    while (segment_offset_ < seg.bytes.size() && wire_free_s_ + byte_s <= now_s) {
      wire_free_s_ += byte_s;
      std::uint8_t b = seg.bytes[segment_offset_++];
      if (slave_baud != seg.baud) {
        b = static_cast<std::uint8_t>(rng_());
        ++counters_.garbled_bytes;
        segment_damaged_ = true;
      }
      b = corrupt(b, segment_damaged_);
      if (faults_.drop_rate > 0.0 && uniform_(rng_) < faults_.drop_rate) {
        ++counters_.dropped_bytes;
        segment_damaged_ = true;
        continue;
      }
      out_.push_back(b);
    }
    if (segment_offset_ < seg.bytes.size()) break;
    if (seg.scan) {
      ++completed_scans_;
      ++counters_.scan_telegrams_sent;
      if (segment_damaged_) ++counters_.scan_telegrams_damaged;
    }
    segment_started_ = false;
    queue.pop_front();
    if (queue.empty()) device_.on_wire_idle(wire_free_s_);
  }
  if (queue.empty() && !segment_started_) wire_free_s_ = std::max(wire_free_s_, now_s);
  if (out_.empty()) return;
  const long written = pty_.write(out_);
  const std::size_t w = written > 0 ? static_cast<std::size_t>(written) : 0;
  counters_.bytes_sent += w;
  counters_.lost_bytes += out_.size() - w;
  if (trace_on_) {
    const std::int64_t t = hal::serial::SerialPort::now_ns();
    for (std::size_t i = 0; i < completed_scans_; ++i) {
      trace_.push_back(TraceEntry{counters_.scan_telegrams_sent - completed_scans_ + i + 1, t});
    }
  }
}

double LmsEmulator::step(double now_s) {
  if (!pty_.is_open()) {
    if (replug_at_s_ >= 0.0 && now_s >= replug_at_s_) {
      replug_at_s_ = -1.0;
      if (!pty_.open(pty_.link_path(), error_)) return now_s + 0.1;
      wire_free_s_ = now_s;
    } else {
      return replug_at_s_ >= 0.0 ? replug_at_s_ : now_s + 0.01;
    }
  }
  if (next_unplug_s_ >= 0.0 && now_s >= next_unplug_s_) {
    next_unplug_s_ = faults_.unplug_every_s > 0.0 ? now_s + faults_.unplug_every_s : -1.0;
    unplug(now_s);
    return replug_at_s_;
  }
  receive(now_s);
  if (now_s >= next_scan_s_) {
    const std::size_t beams = device_.beams();
    const double fov = static_cast<double>(device_.angle_deg()) * std::numbers::pi / 180.0;
    const BeamGeometry g{-0.5 * fov, fov / static_cast<double>(beams - 1), beams};
    ranges_.resize(beams);
    if (source_.scan_at(now_s, g, ranges_)) device_.on_scan(ranges_, now_s);
    next_scan_s_ += device_.scan_period_s();
    if (next_scan_s_ < now_s) next_scan_s_ = now_s + device_.scan_period_s();
  }
  transmit(now_s);
  double next = next_scan_s_;
  if (!device_.queue().empty()) next = std::min(next, now_s + 0.0005);
  if (next_unplug_s_ >= 0.0) next = std::min(next, next_unplug_s_);
  return next;
}

void LmsEmulator::run_once() {
  double now = now_s();
  const double next = step(now);
  now = now_s();
  const double wait = std::clamp(next - now, 0.0, 0.01);
  if (pty_.is_open()) {
    (void)pty_.wait_readable(static_cast<std::int64_t>(wait * 1e9) + 1);
  } else {
    const timespec ts{0, static_cast<long>(wait * 1e9) + 1000};
    ::nanosleep(&ts, nullptr);
  }
}

}  // namespace nbvscout::lms_emulator
