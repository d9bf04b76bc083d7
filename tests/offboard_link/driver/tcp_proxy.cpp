#include "tests/offboard_link/driver/tcp_proxy.hpp"

#include <gtest/gtest.h>

#include <array>

namespace nbvscout::link::test {

TcpProxy::TcpProxy(const hal::net::SocketAddress& upstream) : upstream_(upstream) {
  const std::optional<hal::net::SocketAddress> any = hal::net::SocketAddress::parse("127.0.0.1", 0);
  EXPECT_EQ(listener_.listen(*any), hal::net::NetStatus::kOk);
}

void TcpProxy::reset_all() {
  for (auto& p : pairs_) {
    p->robot.socket.abort();
    p->base.socket.abort();
  }
  pairs_.clear();
}

void TcpProxy::inject(Direction d, const Frame& bytes) {
  if (pairs_.empty()) return;
  Side& to = d == Direction::kBaseToRobot ? pairs_.back()->robot : pairs_.back()->base;
  to.out.insert(to.out.end(), bytes.begin(), bytes.end());
}

bool TcpProxy::flush(Side& s) {
  while (!s.out.empty()) {
    const hal::net::IoResult w = s.socket.write(s.out);
    if (w.status == hal::net::NetStatus::kWouldBlock) return true;
    if (w.status != hal::net::NetStatus::kOk) return false;
    s.out.erase(s.out.begin(), s.out.begin() + static_cast<std::ptrdiff_t>(w.bytes));
  }
  return true;
}

void TcpProxy::pump(Pair& p, Side& from, Side& to, Direction d) {
  std::array<std::uint8_t, 8192> buffer{};
  while (true) {
    const hal::net::IoResult r = from.socket.read(buffer);
    if (r.status == hal::net::NetStatus::kWouldBlock) return;
    if (r.status != hal::net::NetStatus::kOk) {
      p.dead = true;
      return;
    }
    const bool lose = mode_ == Mode::kBlackhole || (mode_ == Mode::kLoseToRobot && d == Direction::kBaseToRobot);
    if (lose) continue;
    const std::span<const std::uint8_t> bytes(buffer.data(), r.bytes);
    const HeaderStatus h = from.parser.feed(bytes, [&](const FrameHeader&, std::span<const std::uint8_t> f) {
      Frame frame(f.begin(), f.end());
      if (d == Direction::kBaseToRobot) seen_to_robot_.push_back(frame);
      if (hook_ && !hook_(d, frame)) return;
      to.out.insert(to.out.end(), frame.begin(), frame.end());
    });
    if (h != HeaderStatus::kOk) {  // not frames (a test's garbage): pass the raw bytes on
      from.parser.reset();
      to.out.insert(to.out.end(), bytes.begin(), bytes.end());
    }
  }
}

void TcpProxy::step() {
  while (std::optional<hal::net::TcpSocket> s = listener_.accept()) {
    auto p = std::make_unique<Pair>();
    p->robot.socket = std::move(*s);
    const hal::net::NetStatus c = p->base.socket.connect(upstream_);
    p->base_connected = c == hal::net::NetStatus::kOk;
    if (c == hal::net::NetStatus::kError) p->dead = true;
    pairs_.push_back(std::move(p));
  }
  for (auto& p : pairs_) {
    if (p->dead) continue;
    if (!p->base_connected) {
      const hal::net::NetStatus c = p->base.socket.finish_connect();
      if (c == hal::net::NetStatus::kError) p->dead = true;
      if (c != hal::net::NetStatus::kOk) continue;
      p->base_connected = true;
    }
    pump(*p, p->robot, p->base, Direction::kRobotToBase);
    pump(*p, p->base, p->robot, Direction::kBaseToRobot);
    if (!flush(p->robot) || !flush(p->base)) p->dead = true;
  }
  // A connection one side closed is closed on the other side too (FIN).
  std::erase_if(pairs_, [](const std::unique_ptr<Pair>& p) { return p->dead; });
}

}  // namespace nbvscout::link::test
