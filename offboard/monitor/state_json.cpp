#include "offboard/monitor/state_json.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>

#include "offboard/layout/millimetres.hpp"

namespace nbvscout::monitor {

namespace {

using nlohmann::json;

struct Bounds {
  double min_x = std::numeric_limits<double>::infinity();
  double min_y = std::numeric_limits<double>::infinity();
  double max_x = -std::numeric_limits<double>::infinity();
  double max_y = -std::numeric_limits<double>::infinity();

  void add(double x, double y, double r = 0.0) {
    if (!std::isfinite(x) || !std::isfinite(y)) return;
    min_x = std::min(min_x, x - r);
    min_y = std::min(min_y, y - r);
    max_x = std::max(max_x, x + r);
    max_y = std::max(max_y, y + r);
  }
  [[nodiscard]] json to_json() const {
    if (min_x > max_x) return nullptr;
    return json::array({min_x, min_y, max_x, max_y});
  }
};

// Finite numbers only: JSON has no NaN, and nlohmann writes null for one.
double finite(double v) { return std::isfinite(v) ? v : 0.0; }

json points(const std::vector<core::Vec2>& line, Bounds& b) {
  json out = json::array();
  for (const core::Vec2& p : line) {
    out.push_back(json::array({finite(p.x), finite(p.y)}));
    b.add(p.x, p.y);
  }
  return out;
}

}  // namespace

std::string monitor_state_json(const layout::LayoutModel& model, const MonitorView& view, std::uint64_t seq) {
  Bounds bounds;
  json j;
  j["format"] = "nbvscout-monitor";
  j["version"] = 1;
  j["seq"] = seq;
  j["units"] = {{"positions", "metres, world frame (REP-103)"},
                {"angles", "radians, counter-clockwise"},
                {"gain", "square metres"}};
  json region = json::array();
  for (const layout::LabelledRing& r : model.region.rings) {
    json pts = json::array();
    std::string labels;
    for (std::size_t i = 0; i < r.size(); ++i) {
      const double x = layout::to_m(r.path[i].X);
      const double y = layout::to_m(r.path[i].Y);
      pts.push_back(json::array({x, y}));
      bounds.add(x, y);
      labels.push_back(r.labels[i] == layout::EdgeLabel::kSolid ? 'S' : 'F');
    }
    region.push_back({{"points", std::move(pts)}, {"labels", std::move(labels)}});
  }
  j["region"] = std::move(region);
  json small = json::array();
  for (const layout::SmallObject& o : model.small_objects.objects()) {
    small.push_back({{"x", finite(o.centre.x)}, {"y", finite(o.centre.y)}, {"radius_m", finite(o.radius_m)}});
    bounds.add(o.centre.x, o.centre.y, o.radius_m);
  }
  j["small_objects"] = std::move(small);
  json transients = json::array();
  for (const layout::TransientObject& t : model.transients) transients.push_back(points(t.polyline, bounds));
  j["transients"] = std::move(transients);

  j["robot"] = {{"x", finite(view.robot.x)}, {"y", finite(view.robot.y)}, {"theta", finite(view.robot.theta)}};
  bounds.add(view.robot.x, view.robot.y);
  j["trail"] = points(view.trail, bounds);
  j["sensing"] = points(view.sensing_positions, bounds);
  j["path"] = points(view.planned_path, bounds);
  if (view.goal) {
    j["goal"] = {{"x", finite(view.goal->x)}, {"y", finite(view.goal->y)}};
    bounds.add(view.goal->x, view.goal->y);
  } else {
    j["goal"] = nullptr;
  }
  json candidates = json::array();
  for (const ScoredCandidate& c : view.candidates) {
    candidates.push_back(json::array({finite(c.x), finite(c.y), finite(c.gain), finite(c.goodness)}));
    bounds.add(c.x, c.y);
  }
  j["candidates"] = std::move(candidates);
  j["bounds"] = bounds.to_json();
  j["views"] = view.views;
  j["path_m"] = finite(view.path_m);
  json closed = json::array();
  for (const ClosedFreeEdge& c : view.closed_edges) {
    closed.push_back({{"a", json::array({finite(c.a.x), finite(c.a.y)})},
                      {"b", json::array({finite(c.b.x), finite(c.b.y)})},
                      {"reason", c.reason}});
  }
  j["free_edges"] = {{"count", view.free_edges_left},
                     {"longest_m", finite(view.longest_free_edge_m)},
                     {"closed", std::move(closed)}};
  json loops = json::array();
  for (const LoopClosure& l : view.loop_closures) {
    loops.push_back(json::array({finite(l.a.x), finite(l.a.y), finite(l.b.x), finite(l.b.y)}));
  }
  j["graph"] = {{"loops", std::move(loops)},
                {"optimisations", view.optimisations},
                {"max_shift_m", finite(view.graph_shift_m)}};
  j["phase"] = view.phase;
  j["paused"] = view.paused;
  j["continuous"] = view.continuous;
  j["robot_connected"] = view.robot_connected;
  j["protective_stop"] = {{"active", view.protective_stop}, {"count", view.protective_stops}};
  j["message"] = view.message;
  json scan = json::array();
  Bounds ignored;  // a scan reaches far beyond the model; it does not widen the view
  for (const auto& line : view.scan) scan.push_back(points(line, ignored));
  j["scan"] = std::move(scan);
  // Invalid UTF-8 in a message must not throw: replace it.
  return j.dump(-1, ' ', false, json::error_handler_t::replace);
}

}  // namespace nbvscout::monitor
