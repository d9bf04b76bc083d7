// TcpProxy: a real TCP forwarder on loopback between the robot's link
// client and the base, used by the tests to be the radio: it can black-hole
// traffic (a radio drop: bytes vanish, no FIN, no RST), lose only one
// direction, reset connections, and tamper with or inject frames. It
// forwards frame by frame (FrameParser), so hooks see whole frames.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "hal/net/socket_address.hpp"
#include "hal/net/tcp_listener.hpp"
#include "hal/net/tcp_socket.hpp"
#include "offboard_link/frame_parser.hpp"
#include "offboard_link/wire_format.hpp"

namespace nbvscout::link::test {

class TcpProxy {
 public:
  enum class Mode : std::uint8_t { kForward, kBlackhole, kLoseToRobot };
  using Frame = std::vector<std::uint8_t>;
  // Called for each whole frame in direction `d`; may modify it; false drops it.
  using Hook = std::function<bool(Direction d, Frame& frame)>;

  explicit TcpProxy(const hal::net::SocketAddress& upstream);
  [[nodiscard]] std::uint16_t port() const { return listener_.port(); }

  void step();
  void set_mode(Mode m) { mode_ = m; }
  void set_hook(Hook h) { hook_ = std::move(h); }
  // Resets (TCP RST) every connection on both sides.
  void reset_all();
  // Appends bytes to the newest connection's stream in direction d.
  void inject(Direction d, const Frame& bytes);
  // Every frame seen towards the robot, in order (before the hook).
  [[nodiscard]] const std::vector<Frame>& frames_to_robot() const { return seen_to_robot_; }
  [[nodiscard]] std::size_t connections() const { return pairs_.size(); }

 private:
  struct Side {
    hal::net::TcpSocket socket;
    std::vector<std::uint8_t> out;  // bytes waiting to be written to this side
    FrameParser parser;             // frames read from this side
  };
  struct Pair {
    Side robot;
    Side base;
    bool base_connected = false;
    bool dead = false;
  };

  void pump(Pair& p, Side& from, Side& to, Direction d);
  static bool flush(Side& s);

  hal::net::SocketAddress upstream_;
  hal::net::TcpListener listener_;
  std::vector<std::unique_ptr<Pair>> pairs_;
  Mode mode_ = Mode::kForward;
  Hook hook_;
  std::vector<Frame> seen_to_robot_;
};

}  // namespace nbvscout::link::test
