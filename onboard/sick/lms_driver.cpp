#include "onboard/sick/lms_driver.hpp"

#include <numbers>
#include <span>

#include "onboard/sick/measured_values.hpp"

namespace nbvscout::sick {

using hal::serial::SerialStatus;

LmsDriver::LmsDriver(hal::serial::SerialPort& port, const DriverConfig& config, ScanSink& sink) noexcept
    : port_(port), config_(config), sink_(sink), session_(config.session) {}

void LmsDriver::start() noexcept { session_.start(seconds(hal::serial::SerialPort::now_ns())); }

void LmsDriver::port_lost(double now) noexcept {
  ++counters_.port_losses;
  framer_.reset();
  session_.on_port_lost(now);
}

void LmsDriver::run_actions(double now) noexcept {
  Action a;
  while (session_.next_action(a)) {
    switch (a.kind) {
      case Action::Kind::kOpenPort:
        framer_.reset();
        if (port_.open(config_.device, a.baud) == SerialStatus::kOk) {
          session_.on_port_opened(now);
        } else {
          ++counters_.open_failures;
          session_.on_port_open_failed(now);
        }
        break;
      case Action::Kind::kSetBaud:
        framer_.reset();
        if (port_.set_baud(a.baud) != SerialStatus::kOk || port_.flush_input() != SerialStatus::kOk) {
          port_lost(now);
          return;
        }
        break;
      case Action::Kind::kSend: {
        const SerialStatus s = port_.write(a.bytes.span());
        if (s == SerialStatus::kHangup || s == SerialStatus::kIoError || s == SerialStatus::kNotOpen) {
          port_lost(now);
          return;
        }
        if (s != SerialStatus::kOk) ++counters_.write_errors;  // the request times out and is resent
        break;
      }
    }
  }
}

void LmsDriver::handle(TelegramFramer::Event event, const TelegramView& view) noexcept {
  const double now = seconds(read_stamp_ns_);
  if (!session_.on_event(event, view, now)) return;
  core::Scan& s = scan_.scan;
  const MeasuredValuesHeader& h = scan_.header;
  const SessionConfig& c = config_.session;
  const std::size_t full = session_.beams();
  if (decode_measured_values(view, scan_.header, std::span<float>(s.range)) != DecodeStatus::kOk) {
    ++counters_.decode_errors;
    return;
  }
  // A full scan has every beam of the variant; a subrange the beams it names.
  const bool sub = h.first_beam != 0;
  const bool sub_ok = !sub || (h.first_beam <= h.last_beam && h.last_beam <= full);
  const std::size_t expected = sub ? static_cast<std::size_t>(h.last_beam) + 1U - h.first_beam : full;
  if (!sub_ok || h.count < 1 || h.partial || h.count != expected) {
    ++counters_.decode_errors;
    return;
  }
  const double fov = static_cast<double>(c.angle_deg) * std::numbers::pi / 180.0;
  const double increment = static_cast<double>(c.resolution_cdeg) * std::numbers::pi / 18000.0;
  const double first = sub ? static_cast<double>(h.first_beam - 1U) : 0.0;
  s.count = h.count;
  s.angle_min = static_cast<float>(-0.5 * fov + first * increment);
  s.angle_increment = static_cast<float>(increment);
  s.stamp_s = now;
  scan_.stamp_ns = read_stamp_ns_;
  ++scan_.sequence;
  ++scans_this_update_;
  sink_.on_scan(scan_);
}

int LmsDriver::update() noexcept {
  scans_this_update_ = 0;
  auto on_event = [this](TelegramFramer::Event e, const TelegramView& v) { handle(e, v); };
  double now = seconds(hal::serial::SerialPort::now_ns());
  run_actions(now);
  for (int i = 0; i < config_.max_reads_per_update && port_.is_open(); ++i) {
    const hal::serial::ReadResult r = port_.read(buffer_);
    if (r.status == SerialStatus::kNoData) break;
    if (r.status != SerialStatus::kOk) {
      port_lost(seconds(r.stamp_ns));
      break;
    }
    ++counters_.reads;
    counters_.bytes += r.bytes;
    read_stamp_ns_ = r.stamp_ns;
    last_rx_ = seconds(r.stamp_ns);
    framer_.feed(std::span<const std::uint8_t>(buffer_.data(), r.bytes), on_event);
    run_actions(seconds(r.stamp_ns));
  }
  now = seconds(hal::serial::SerialPort::now_ns());
  if (framer_.mid_frame() && now - last_rx_ > config_.frame_gap_s) {
    read_stamp_ns_ = hal::serial::SerialPort::now_ns();
    framer_.flush(on_event);
  }
  session_.tick(now);
  run_actions(now);
  if (config_.wake_threshold && port_.is_open()) {
    const std::size_t missing = framer_.bytes_to_complete();
    const auto wake = static_cast<std::uint8_t>(missing == 0 ? 1 : (missing < 255 ? missing : 255));
    if (port_.set_wake_threshold(wake) != SerialStatus::kOk) port_lost(now);
  }
  return scans_this_update_;
}

}  // namespace nbvscout::sick
