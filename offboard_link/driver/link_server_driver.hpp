// LinkServerDriver: the base's listening socket and robot connections
// around the pure LinkServer (offboard, not real-time, so it keeps
// its connections in a map and may wait in poll()).
//
// run_once() waits up to `timeout` for any socket, accepts every waiting
// connection, reads what arrived, lets the server run its timers, closes
// what the server dropped or the peer closed, and writes what the kernel
// takes now (all sockets are non-blocking; the rest waits for the next
// call).
//
// Memory: a map of sockets and a 16 KiB read buffer. O(connections + bytes)
// per call.
#pragma once

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <map>
#include <vector>

#include "hal/net/net_status.hpp"
#include "hal/net/socket_address.hpp"
#include "hal/net/tcp_listener.hpp"
#include "hal/net/tcp_socket.hpp"
#include "offboard_link/link_server.hpp"

namespace nbvscout::link {

class LinkServerDriver {
 public:
  explicit LinkServerDriver(LinkServer& server) : server_(server), rx_(16384) {}

  hal::net::NetStatus listen(const hal::net::SocketAddress& address) noexcept { return listener_.listen(address); }
  [[nodiscard]] std::uint16_t port() const noexcept { return listener_.port(); }
  [[nodiscard]] int last_error() const noexcept { return listener_.last_error(); }
  [[nodiscard]] std::size_t connections() const noexcept { return sockets_.size(); }

  void run_once(std::chrono::milliseconds timeout, TimePoint now);
  // Closes every connection abruptly (TCP reset), as a crashing base would.
  void abort_all();

 private:
  void close(LinkServer::ConnectionId id);

  LinkServer& server_;
  hal::net::TcpListener listener_;
  std::map<LinkServer::ConnectionId, hal::net::TcpSocket> sockets_;
  LinkServer::ConnectionId next_id_ = 1;
  std::vector<std::uint8_t> rx_;
};

}  // namespace nbvscout::link
