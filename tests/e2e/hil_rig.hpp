// HilRig: the whole system of a hardware-in-the-loop run, as the e2e and
// full-system browser tests start it: nbvscout-sim (world, LMS emulator on
// a real pty, drives on the virtual CAN bus), nbvscout-onboard and
// nbvscout-nbv over the authenticated TCP link on loopback, on one floor
// plan, in a fresh temporary directory (key, configs, journal, outputs).
// The onboard program's link may point at any port (a TcpProxy in front of
// nbvscout-nbv). stop_all() ends every child (SIGINT, then SIGKILL) and the
// destructor removes the directory, also after a failure (print_tails()
// shows what the children said). The virtual CAN bus is an abstract socket
// name private to this rig, gone with its two processes.
//
// Test tooling. Memory: the children's captured stdout. Complexity: pump()
// reads what the children wrote so far; the waits poll every 20 ms.
#pragma once

#include <nlohmann/json.hpp>

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <ostream>
#include <optional>
#include <string>
#include <vector>

#include "core/pose2.hpp"
#include "core/vec2.hpp"
#include "sim/world/geometry.hpp"
#include "tests/support/child_process.hpp"

namespace nbvscout::e2e_test {

class HilRig {
 public:
  using Child = onboard_test::Child;

  // `map`: a ROS map_server YAML; `start`: the robot's power-on pose in it.
  HilRig(std::string map, core::Pose2 start);
  ~HilRig();
  HilRig(const HilRig&) = delete;
  HilRig& operator=(const HilRig&) = delete;

  [[nodiscard]] bool ok() const { return !dir_.empty(); }
  [[nodiscard]] const std::filesystem::path& dir() const { return dir_; }
  [[nodiscard]] const std::string& map() const { return map_; }
  [[nodiscard]] core::Pose2 start() const { return start_; }
  // The last `bytes` of each child's output, for a failed test's log.
  void print_tails(std::ostream& out, std::size_t bytes = 3000);

  // Keys that override config/sim.yaml for start_sim() (YAML text, e.g.
  // "laser:\n  range_sigma_m: 0.0\n"); written into the rig's directory.
  void set_sim_overrides(const std::string& yaml);
  // nbvscout-nbv's planner strategy (planner.yaml's `strategy`), before start_nbv().
  void set_planner_strategy(const std::string& strategy);
  // Each returns false (with the child's output in `error`) when the child
  // did not come up in time.
  [[nodiscard]] bool start_sim(std::string& error);
  // nbvscout-nbv on link port `port` (0: any), with `extra` arguments
  // (e.g. --max-views 3); link_port() then tells it.
  [[nodiscard]] bool start_nbv(Child& nbv, std::uint16_t port, std::string& error,
                               const std::vector<std::string>& extra = {});
  [[nodiscard]] bool start_onboard(std::uint16_t server_port, std::string& error);
  // SIGKILLs nbvscout-onboard and reaps it (its output so far is kept);
  // start_onboard() then starts a new one: a new robot boot. Its exit status.
  std::optional<int> kill_onboard();

  Child& sim() { return sim_; }
  Child& onboard() { return onboard_; }
  Child& nbv() { return nbv_; }
  [[nodiscard]] std::uint16_t link_port() const { return link_port_; }
  // The monitor URL nbvscout-nbv `nbv` printed (with its ?token=), empty if none yet.
  [[nodiscard]] static std::string monitor_url(Child& nbv);

  void pump();
  void pump_for(std::chrono::milliseconds d);
  // Waits, pumping, until `text` appears in `c`'s output at or after `from`.
  [[nodiscard]] bool wait_for(Child& c, const std::string& text, std::chrono::milliseconds timeout,
                              std::size_t from = 0);
  // Waits for `c` to exit: its status, or nullopt on timeout.
  [[nodiscard]] std::optional<int> wait_exit(Child& c, std::chrono::milliseconds timeout);

  // The simulator's latest ground-truth `state` line, if any.
  [[nodiscard]] std::optional<nlohmann::json> latest_sim_state();
  // A map-frame pose in the layout's frame (the odometry frame at power-on,
  // whose origin is the start pose), and back.
  [[nodiscard]] core::Vec2 map_to_layout(core::Vec2 p) const;
  [[nodiscard]] core::Vec2 layout_to_map(core::Vec2 p) const;
  // Lines of `c`'s output whose JSON has "type": `type`.
  [[nodiscard]] static std::size_t count_type(const std::string& out, const std::string& type);
  [[nodiscard]] nlohmann::json report() const;
  // The ground-truth coverage of nbvscout-nbv's out/layout.json (sim/eval:
  // the process knows no floor plan), with its configuration's robot
  // radius; nullopt with `error` set when something does not load.
  [[nodiscard]] std::optional<double> coverage(std::string& error) const;
  // The onboard program's exit report (its last JSON line), after it stopped.
  [[nodiscard]] nlohmann::json onboard_report();

  // Ends the robot side (onboard, then sim) with SIGINT; returns the sim's
  // exit status (3 after a collision).
  std::optional<int> stop_robot();
  void stop_all();

 private:
  void write_offboard_config();
  std::string map_;
  core::Pose2 start_;
  std::filesystem::path dir_;
  std::string bus_;
  std::string sim_config_;
  std::string strategy_;  // empty: planner.yaml's
  std::uint16_t link_port_ = 0;
  Child sim_;
  Child onboard_;
  Child nbv_;
};

}  // namespace nbvscout::e2e_test
