#include "offboard_link/driver/link_client_driver.hpp"

namespace nbvscout::link {

pollfd LinkClientDriver::poll_request() const noexcept {
  pollfd p{-1, 0, 0};
  if (!socket_.is_open()) return p;
  p.fd = socket_.fd();
  p.events = POLLIN;
  if (phase_ == Phase::kConnecting || !client_.pending_tx().empty()) p.events |= POLLOUT;
  return p;
}

void LinkClientDriver::lost(TimePoint now) noexcept {
  socket_.close();
  phase_ = Phase::kNone;
  client_.on_connection_lost(now);
}

void LinkClientDriver::service(TimePoint now) noexcept {
  if (client_.close_pending()) {
    socket_.close();
    phase_ = Phase::kNone;
    client_.on_closed();
  }
  if (phase_ == Phase::kNone && client_.wants_connect(now)) {
    ++counters_.connect_attempts;
    client_.on_connect_started(now);
    switch (socket_.connect(server_)) {
      case hal::net::NetStatus::kOk:
        phase_ = Phase::kConnected;
        client_.on_connected(now);
        break;
      case hal::net::NetStatus::kInProgress:
        phase_ = Phase::kConnecting;
        break;
      default:
        ++counters_.connect_failures;
        lost(now);
        break;
    }
  }
  if (phase_ == Phase::kConnecting) {
    const hal::net::NetStatus s = socket_.finish_connect();
    if (s == hal::net::NetStatus::kOk) {
      phase_ = Phase::kConnected;
      client_.on_connected(now);
    } else if (s != hal::net::NetStatus::kInProgress) {
      ++counters_.connect_failures;
      lost(now);
    }
  }
  if (phase_ == Phase::kConnected) {
    for (std::size_t i = 0; i < kMaxReadsPerService; ++i) {
      const hal::net::IoResult r = socket_.read(rx_);
      if (r.status == hal::net::NetStatus::kWouldBlock) break;
      if (r.status != hal::net::NetStatus::kOk) {
        ++counters_.read_errors;
        lost(now);
        break;
      }
      counters_.bytes_in += r.bytes;
      client_.on_bytes(std::span<const std::uint8_t>(rx_.data(), r.bytes), now);
      if (client_.close_pending()) break;
    }
  }
  client_.tick(now);
  if (client_.close_pending()) {
    socket_.close();
    phase_ = Phase::kNone;
    client_.on_closed();
    return;
  }
  if (phase_ == Phase::kConnected) write_pending(now);
}

void LinkClientDriver::write_pending(TimePoint now) noexcept {
  while (true) {
    const std::span<const std::uint8_t> data = client_.pending_tx();
    if (data.empty()) return;
    const hal::net::IoResult w = socket_.write(data);
    if (w.status == hal::net::NetStatus::kWouldBlock) return;
    if (w.status != hal::net::NetStatus::kOk) {
      ++counters_.write_errors;
      lost(now);
      return;
    }
    counters_.bytes_out += w.bytes;
    client_.consume_tx(w.bytes);
  }
}

}  // namespace nbvscout::link
