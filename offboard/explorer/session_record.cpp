#include "offboard/explorer/session_record.hpp"

#include <nlohmann/json.hpp>

#include <array>
#include <string_view>

namespace nbvscout::explorer {

namespace {

constexpr std::array<std::string_view, 11> kNames = {"model",     "goal",        "goal_failed",
                                                     "arrived",   "view_done",   "complete",
                                                     "robot_boot", "relocalised", "relocalisation_failed",
                                                     "path",      "graph"};

constexpr std::array<std::string_view, 3> kEdgeKinds = {"odometry", "alignment", "loop"};

// An edge as {"from", "to", "z": [x, y, theta], "info": the upper triangle
// of the information row by row (6 numbers), "kind"}.
nlohmann::json edge_json(const posegraph::Edge& e) {
  const Eigen::Matrix3d& m = e.information;
  return nlohmann::json{{"from", e.from},
                        {"to", e.to},
                        {"z", {e.measurement.x, e.measurement.y, e.measurement.theta}},
                        {"info", {m(0, 0), m(0, 1), m(0, 2), m(1, 1), m(1, 2), m(2, 2)}},
                        {"kind", kEdgeKinds[static_cast<std::size_t>(e.kind)]}};
}

bool numbers(const nlohmann::json& a, std::size_t n, double* out) {
  if (!a.is_array() || a.size() != n) return false;
  for (std::size_t i = 0; i < n; ++i) {
    if (!a[i].is_number()) return false;
    out[i] = a[i].get<double>();
  }
  return true;
}

bool parse_edge(const nlohmann::json& j, posegraph::Edge& e) {
  if (!j.is_object() || !j.contains("from") || !j["from"].is_number_unsigned() || !j.contains("to") ||
      !j["to"].is_number_unsigned() || !j.contains("z") || !j.contains("info") || !j.contains("kind") ||
      !j["kind"].is_string()) {
    return false;
  }
  std::array<double, 3> z{};
  std::array<double, 6> u{};
  if (!numbers(j["z"], 3, z.data()) || !numbers(j["info"], 6, u.data())) return false;
  const std::string kind = j["kind"].get<std::string>();
  std::size_t k = 0;
  while (k < kEdgeKinds.size() && kEdgeKinds[k] != kind) ++k;
  if (k == kEdgeKinds.size()) return false;
  e.from = j["from"].get<std::uint32_t>();
  e.to = j["to"].get<std::uint32_t>();
  e.measurement = core::Pose2{z[0], z[1], z[2]};
  e.information << u[0], u[1], u[2], u[1], u[3], u[4], u[2], u[4], u[5];
  e.kind = static_cast<posegraph::EdgeKind>(k);
  return true;
}

// A u64 boot id as 16 hex digits: JSON numbers are read back as doubles.
std::string boot_text(std::uint64_t boot) {
  std::string out(16, '0');
  for (std::size_t i = 0; i < 16; ++i) out[15 - i] = "0123456789abcdef"[(boot >> (4U * i)) & 0xFU];
  return out;
}

bool parse_boot(const std::string& text, std::uint64_t& boot) {
  if (text.size() != 16) return false;
  boot = 0;
  for (const char c : text) {
    std::uint64_t d = 0;
    if (c >= '0' && c <= '9') {
      d = static_cast<std::uint64_t>(c - '0');
    } else if (c >= 'a' && c <= 'f') {
      d = static_cast<std::uint64_t>(c - 'a' + 10);
    } else {
      return false;
    }
    boot = (boot << 4U) | d;
  }
  return true;
}

}  // namespace

std::vector<std::uint8_t> encode_session_record(const SessionRecord& r) {
  nlohmann::json j;
  j["kind"] = kNames[static_cast<std::size_t>(r.kind)];
  switch (r.kind) {
    case SessionRecordKind::kModel:
      j["model_seq"] = r.model_seq;
      j["view_stop"] = r.view_stop;
      j["estimate"] = {r.estimate.x, r.estimate.y, r.estimate.theta};
      j["merged"] = r.merged;
      j["reliable"] = r.reliable;
      if (!r.edges.empty()) {
        nlohmann::json edges = nlohmann::json::array();
        for (const posegraph::Edge& e : r.edges) edges.push_back(edge_json(e));
        j["edges"] = std::move(edges);
      }
      break;
    case SessionRecordKind::kGoal:
      j["point"] = {r.point.x, r.point.y};
      j["user"] = r.user;
      break;
    case SessionRecordKind::kGoalFailed:
      j["point"] = {r.point.x, r.point.y};
      j["reason"] = r.reason;
      break;
    case SessionRecordKind::kArrived:
      j["point"] = {r.point.x, r.point.y};
      break;
    case SessionRecordKind::kViewDone:
      j["point"] = {r.point.x, r.point.y};
      j["views"] = r.views;
      j["path_m"] = r.path_m;
      break;
    case SessionRecordKind::kComplete:
      j["reason"] = r.reason;
      break;
    case SessionRecordKind::kRobotBoot:
      j["boot"] = boot_text(r.robot_boot_id);
      j["relocalise"] = r.relocalise;
      j["pose"] = {r.pose.x, r.pose.y, r.pose.theta};
      break;
    case SessionRecordKind::kRelocalised:
      j["count"] = r.count;
      j["point"] = {r.point.x, r.point.y};
      j["quality"] = r.quality;
      break;
    case SessionRecordKind::kRelocalisationFailed:
      j["count"] = r.count;
      j["quality"] = r.quality;
      j["reason"] = r.reason;
      break;
    case SessionRecordKind::kPath:
      j["path_m"] = r.path_m;
      j["boot"] = boot_text(r.robot_boot_id);
      j["pose"] = {r.pose.x, r.pose.y, r.pose.theta};
      break;
    case SessionRecordKind::kGraph: {
      nlohmann::json poses = nlohmann::json::array();
      for (const core::Pose2& p : r.poses) poses.push_back({p.x, p.y, p.theta});
      j["poses"] = std::move(poses);
      j["count"] = r.count;
      j["shift_m"] = r.shift_m;
      break;
    }
  }
  const std::string text = j.dump();
  return {text.begin(), text.end()};
}

std::optional<SessionRecord> decode_session_record(std::span<const std::uint8_t> bytes, std::string& error) {
  const nlohmann::json j = nlohmann::json::parse(bytes.begin(), bytes.end(), nullptr, false);
  if (j.is_discarded() || !j.is_object() || !j.contains("kind") || !j["kind"].is_string()) {
    error = "session record: not a JSON object with a kind";
    return std::nullopt;
  }
  SessionRecord r;
  const std::string kind = j["kind"].get<std::string>();
  std::size_t k = 0;
  while (k < kNames.size() && kNames[k] != kind) ++k;
  if (k == kNames.size()) {
    error = "session record: unknown kind '" + kind + "'";
    return std::nullopt;
  }
  r.kind = static_cast<SessionRecordKind>(k);
  const auto number = [&](const char* key, double& out) {
    if (!j.contains(key) || !j[key].is_number()) return false;
    out = j[key].get<double>();
    return true;
  };
  const auto array = [&](const char* key, std::size_t n, double* out) {
    if (!j.contains(key) || !j[key].is_array() || j[key].size() != n) return false;
    for (std::size_t i = 0; i < n; ++i) {
      if (!j[key][i].is_number()) return false;
      out[i] = j[key][i].get<double>();
    }
    return true;
  };
  const auto flag = [&](const char* key, bool& out) {
    if (!j.contains(key) || !j[key].is_boolean()) return false;
    out = j[key].get<bool>();
    return true;
  };
  const auto text = [&](const char* key, std::string& out) {
    if (!j.contains(key) || !j[key].is_string()) return false;
    out = j[key].get<std::string>();
    return true;
  };
  const auto boot = [&](std::uint64_t& out) {
    std::string t;
    return text("boot", t) && parse_boot(t, out);
  };
  const auto pose3 = [&](const char* key, core::Pose2& out) {
    std::array<double, 3> v{};
    if (!array(key, 3, v.data())) return false;
    out = core::Pose2{v[0], v[1], v[2]};
    return true;
  };
  bool ok = true;
  double count = 0.0;
  double seq = 0.0;
  double stop = 0.0;
  double views = 0.0;
  std::array<double, 3> pose{};
  std::array<double, 2> point{};
  switch (r.kind) {
    case SessionRecordKind::kModel:
      ok = number("model_seq", seq) && number("view_stop", stop) && array("estimate", 3, pose.data()) &&
           flag("merged", r.merged) && flag("reliable", r.reliable);
      r.model_seq = static_cast<std::uint32_t>(seq);
      r.view_stop = static_cast<std::uint8_t>(stop);
      r.estimate = core::Pose2{pose[0], pose[1], pose[2]};
      if (ok && j.contains("edges")) {
        ok = j["edges"].is_array();
        for (std::size_t i = 0; ok && i < j["edges"].size(); ++i) {
          posegraph::Edge e;
          ok = parse_edge(j["edges"][i], e);
          r.edges.push_back(e);
        }
      }
      break;
    case SessionRecordKind::kGoal:
      ok = array("point", 2, point.data()) && flag("user", r.user);
      break;
    case SessionRecordKind::kGoalFailed:
      ok = array("point", 2, point.data()) && text("reason", r.reason);
      break;
    case SessionRecordKind::kArrived:
      ok = array("point", 2, point.data());
      break;
    case SessionRecordKind::kViewDone:
      ok = array("point", 2, point.data()) && number("views", views) && number("path_m", r.path_m);
      r.views = static_cast<std::uint32_t>(views);
      break;
    case SessionRecordKind::kComplete:
      ok = text("reason", r.reason);
      break;
    case SessionRecordKind::kRobotBoot:
      ok = boot(r.robot_boot_id) && flag("relocalise", r.relocalise) && pose3("pose", r.pose);
      break;
    case SessionRecordKind::kRelocalised:
      ok = number("count", count) && array("point", 2, point.data()) && number("quality", r.quality);
      break;
    case SessionRecordKind::kRelocalisationFailed:
      ok = number("count", count) && number("quality", r.quality) && text("reason", r.reason);
      break;
    case SessionRecordKind::kPath:
      ok = number("path_m", r.path_m) && boot(r.robot_boot_id) && pose3("pose", r.pose);
      break;
    case SessionRecordKind::kGraph:
      ok = number("count", count) && number("shift_m", r.shift_m) && j.contains("poses") && j["poses"].is_array();
      for (std::size_t i = 0; ok && i < j["poses"].size(); ++i) {
        std::array<double, 3> p{};
        ok = numbers(j["poses"][i], 3, p.data());
        r.poses.push_back(core::Pose2{p[0], p[1], p[2]});
      }
      break;
  }
  r.count = static_cast<std::uint32_t>(count);
  r.point = core::Vec2{point[0], point[1]};
  if (!ok) {
    error = "session record '" + kind + "': a field is missing or has the wrong type";
    return std::nullopt;
  }
  return r;
}

}  // namespace nbvscout::explorer
