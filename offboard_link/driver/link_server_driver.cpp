#include "offboard_link/driver/link_server_driver.hpp"

#include <poll.h>

namespace nbvscout::link {

void LinkServerDriver::close(LinkServer::ConnectionId id) {
  sockets_.erase(id);
  server_.on_closed(id);
}

void LinkServerDriver::abort_all() {
  for (auto& [id, socket] : sockets_) {
    socket.abort();
    server_.on_closed(id);
  }
  sockets_.clear();
}

void LinkServerDriver::run_once(std::chrono::milliseconds timeout, TimePoint now) {
  std::vector<pollfd> fds;
  std::vector<LinkServer::ConnectionId> ids;
  fds.push_back(pollfd{listener_.fd(), POLLIN, 0});
  for (const auto& [id, socket] : sockets_) {
    short events = POLLIN;
    if (!server_.pending_tx(id).empty()) events |= POLLOUT;
    fds.push_back(pollfd{socket.fd(), events, 0});
    ids.push_back(id);
  }
  (void)::poll(fds.data(), fds.size(), static_cast<int>(timeout.count()));

  while (std::optional<hal::net::TcpSocket> s = listener_.accept()) {
    const LinkServer::ConnectionId id = next_id_++;
    sockets_.emplace(id, std::move(*s));
    server_.on_accepted(id, now);
  }
  std::vector<LinkServer::ConnectionId> gone;
  for (const LinkServer::ConnectionId id : ids) {
    hal::net::TcpSocket& socket = sockets_.at(id);
    while (true) {
      const hal::net::IoResult r = socket.read(rx_);
      if (r.status == hal::net::NetStatus::kWouldBlock) break;
      if (r.status != hal::net::NetStatus::kOk) {
        gone.push_back(id);
        break;
      }
      server_.on_bytes(id, std::span<const std::uint8_t>(rx_.data(), r.bytes), now);
    }
  }
  for (const LinkServer::ConnectionId id : gone) close(id);
  server_.tick(now);
  for (const LinkServer::ConnectionId id : server_.take_closes()) close(id);
  gone.clear();
  for (auto& [id, socket] : sockets_) {
    while (true) {
      const std::span<const std::uint8_t> data = server_.pending_tx(id);
      if (data.empty()) break;
      const hal::net::IoResult w = socket.write(data);
      if (w.status == hal::net::NetStatus::kWouldBlock) break;
      if (w.status != hal::net::NetStatus::kOk) {
        gone.push_back(id);
        break;
      }
      server_.consume_tx(id, w.bytes);
    }
  }
  for (const LinkServer::ConnectionId id : gone) close(id);
}

}  // namespace nbvscout::link
