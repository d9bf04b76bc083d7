// Test helper: a small two-room scene, a robot whose odometry drifts from
// the true pose by a fixed transform after the first view, and the link
// LocalModels it would send (the scene ray cast, fitted by the onboard
// ScanFitter, its polylines copied as scan_to_link does), turned into the
// session's ModelEvents by the real LinkModelAdapter.
#pragma once

#include <deque>
#include <memory>
#include <numbers>
#include <vector>

#include "offboard/explorer/exploration_session.hpp"
#include "offboard/explorer/link_model_adapter.hpp"
#include "offboard/layout/layout_params.hpp"
#include "offboard/nbv/planner_params.hpp"
#include "offboard_link/local_model.hpp"
#include "onboard/fit/scan_fitter.hpp"
#include "tests/support/scene.hpp"

namespace nbvscout::explorer::test {

namespace lt = layout::test;

// Two 4 m x 3 m rooms side by side, joined by a 1 m door at x = 4.
inline lt::Scene two_rooms() {
  lt::Scene s;
  s.walls.push_back({{0, 0}, {8, 0}});
  s.walls.push_back({{8, 0}, {8, 3}});
  s.walls.push_back({{8, 3}, {0, 3}});
  s.walls.push_back({{0, 3}, {0, 0}});
  s.walls.push_back({{4, 0}, {4, 1}});
  s.walls.push_back({{4, 2}, {4, 3}});
  return s;
}

inline link::LocalModel link_model(const lt::Scene& scene, const core::Pose2& sensor, const core::Pose2& odometry,
                                   std::uint32_t seq) {
  lt::ScanSpec spec;
  spec.beams = 361;
  spec.max_range_m = 8.0;
  const core::Scan scan = lt::cast(scene, sensor, spec);
  auto fitter = std::make_unique<fit::ScanFitter>(fit::FitParams{});
  auto result = std::make_unique<fit::FitResult>();
  fitter->fit(scan, *result);
  link::LocalModel m;
  m.model_seq = seq;
  m.stamp_s = seq;
  m.odometry = core::Pose2{odometry.x, odometry.y, odometry.theta};
  m.sensor = link::SensorParams{std::numbers::pi, 0.0, 8.0, std::numbers::pi / 3.0};
  for (const fit::Polyline& p : result->polylines) {
    const auto v = result->vertices_of(p);
    std::vector<core::Point2f> copy;
    for (const core::Point2f& q : v) copy.push_back(core::Point2f{q.x, q.y});
    if (!m.add_polyline(copy)) break;
  }
  return m;
}

struct Rig {
  ExplorerParams params;
  layout::LayoutParams layout;
  nbv::PlannerParams planner;
  lt::Scene scene = two_rooms();
  core::Pose2 truth{2.0, 1.5, 0.0};   // robot, world frame
  core::Pose2 drift;                  // odometry = drift * truth
  std::uint32_t seq = 0;
  std::uint64_t boot = 0;               // the robot boot its models carry (0: unknown)
  std::deque<layout::LocalModel> locals;  // keeps the ModelEvents' models alive
  // What the process journals, in order: each received model, then the
  // session records of every call.
  struct Entry {
    bool is_model = false;
    link::LocalModel model;
    SessionRecord record;
  };
  std::vector<Entry> journal;
  double t = 0.0;

  Rig() {
    layout.sensing = layout::SensingModel{std::numbers::pi, 0.0, 8.0, std::numbers::pi / 3.0};
    planner.sensing.max_range_m = 8.0;
  }

  [[nodiscard]] core::Pose2 odometry() const { return drift.compose(truth); }
  void drive_to_odometry(core::Vec2 w) {
    const core::Vec2 p = drift.inverse().apply(w);
    truth = core::Pose2{p.x, p.y, truth.theta};
  }

  // The model the robot sends at its current pose, as the session sees it.
  ModelEvent model(std::uint8_t stop) {
    const link::LocalModel lm = link_model(scene, truth, odometry(), ++seq);
    LinkModelAdapter adapter(layout.local, params.beam_increment_rad);
    locals.emplace_back();
    if (!adapter.convert(lm, locals.back())) locals.back() = layout::LocalModel{};
    journal.push_back(Entry{true, lm, {}});
    return ModelEvent{lm.model_seq, stop, odometry(), &locals.back(), boot};
  }

  // Feeds one model and journals what the session asks to journal.
  void feed_model(ExplorationSession& s, std::uint8_t stop, Output& out) {
    const std::size_t before = out.records.size();
    s.on_model(t, model(stop), out);
    keep(out, before);
  }

  void keep(const Output& out, std::size_t before) {
    for (std::size_t i = before; i < out.records.size(); ++i) journal.push_back(Entry{false, {}, out.records[i]});
  }

  // A Status from the robot, its records journaled.
  void feed_status(ExplorationSession& s, link::RobotState state, Output& out) {
    const std::size_t before = out.records.size();
    s.on_status(t, status(state), out);
    keep(out, before);
  }

  // Replays the journal into a fresh session.
  // As the process does: a kModel record takes its model from those since
  // the last other record but kPath (a relocalisation view's records follow
  // its fourth model).
  void replay(ExplorationSession& s) const {
    LinkModelAdapter adapter(layout.local, params.beam_increment_rad);
    std::deque<std::pair<const link::LocalModel*, layout::LocalModel>> pending;
    for (const Entry& e : journal) {
      if (e.is_model) {
        pending.emplace_back(&e.model, layout::LocalModel{});
        if (!adapter.convert(e.model, pending.back().second)) pending.back().second = layout::LocalModel{};
      } else if (e.record.kind == SessionRecordKind::kModel) {
        for (auto it = pending.begin(); it != pending.end(); ++it) {
          if (it->first->model_seq != e.record.model_seq) continue;
          const core::Pose2 od = it->first->odometry;
          s.replay_model(ModelEvent{e.record.model_seq, e.record.view_stop, {od.x, od.y, od.theta}, &it->second, boot},
                         e.record);
          pending.erase(it);
          break;
        }
      } else {
        s.replay_record(e.record);
        if (e.record.kind != SessionRecordKind::kPath) pending.clear();
      }
    }
  }

  // The robot's four view stops, turning 90 deg between them.
  void view(ExplorationSession& s, Output& out, int stops = 4, int first = 1) {
    for (int k = first; k < first + stops; ++k) {
      if (k > first) truth.theta = core::wrap_angle(truth.theta + 0.5 * std::numbers::pi);
      t += 2.0;
      feed_model(s, static_cast<std::uint8_t>(k), out);
    }
    truth.theta = core::wrap_angle(truth.theta + 0.5 * std::numbers::pi);
  }

  StatusEvent status(link::RobotState state = link::RobotState::kMoving) const {
    return StatusEvent{odometry(), state, 0};
  }
};

inline const link::Command* last_of(const Output& out, link::CommandKind kind) {
  for (auto it = out.commands.rbegin(); it != out.commands.rend(); ++it) {
    if (it->kind == kind) return &*it;
  }
  return nullptr;
}

inline std::size_t count_of(const Output& out, link::CommandKind kind) {
  std::size_t n = 0;
  for (const link::Command& c : out.commands) n += c.kind == kind ? 1 : 0;
  return n;
}

inline std::size_t count_records(const Output& out, SessionRecordKind kind) {
  std::size_t n = 0;
  for (const SessionRecord& r : out.records) n += r.kind == kind ? 1 : 0;
  return n;
}

}  // namespace nbvscout::explorer::test
