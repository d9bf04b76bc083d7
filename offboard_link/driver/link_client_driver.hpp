// LinkClientDriver: the robot's TCP connection to the base, the thin PX4
// style driver around the pure LinkClient. It owns the socket and
// hands the client its events, bytes and timestamps; the client decides
// when to connect, what to send and when to give up.
//
// service(now) never blocks: it closes the socket if the client dropped the
// session, starts a non-blocking connect when the client wants one, checks a
// connect in progress (zero-timeout poll), reads what has arrived, lets the
// client run its timers, and writes what the kernel takes now; anything
// left waits for the next call. The owner's loop sleeps in poll() on
// poll_request() together with its other devices and calls service() on
// every wake-up and at least every few tens of milliseconds (timers).
//
// Memory: a 4 KiB read buffer and the socket. service() is O(bytes moved),
// at most kMaxReadsPerService reads per call.
#pragma once

#include <poll.h>

#include <array>
#include <cstddef>
#include <cstdint>

#include "hal/net/socket_address.hpp"
#include "hal/net/tcp_socket.hpp"
#include "offboard_link/link_client.hpp"

namespace nbvscout::link {

class LinkClientDriver {
 public:
  struct Counters {
    std::uint64_t connect_attempts = 0;
    std::uint64_t connect_failures = 0;
    std::uint64_t read_errors = 0;  // includes the peer closing
    std::uint64_t write_errors = 0;
    std::uint64_t bytes_in = 0;
    std::uint64_t bytes_out = 0;
  };

  static constexpr std::size_t kMaxReadsPerService = 16;

  LinkClientDriver(const hal::net::SocketAddress& server, LinkClient& client) noexcept
      : server_(server), client_(client) {}

  // What to poll for (fd -1 while there is no socket: poll ignores it).
  [[nodiscard]] pollfd poll_request() const noexcept;
  void service(TimePoint now) noexcept;

  [[nodiscard]] const Counters& counters() const noexcept { return counters_; }
  [[nodiscard]] bool socket_open() const noexcept { return socket_.is_open(); }
  [[nodiscard]] int last_error() const noexcept { return socket_.last_error(); }

 private:
  enum class Phase : std::uint8_t { kNone, kConnecting, kConnected };

  void lost(TimePoint now) noexcept;
  void write_pending(TimePoint now) noexcept;

  hal::net::SocketAddress server_;
  LinkClient& client_;
  hal::net::TcpSocket socket_;
  Phase phase_ = Phase::kNone;
  std::array<std::uint8_t, 4096> rx_{};
  Counters counters_{};
};

}  // namespace nbvscout::link
