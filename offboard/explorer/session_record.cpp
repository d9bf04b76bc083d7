#include "offboard/explorer/session_record.hpp"

#include <nlohmann/json.hpp>

#include <array>
#include <string_view>

namespace nbvscout::explorer {

namespace {

constexpr std::array<std::string_view, 10> kNames = {"model",     "goal",        "goal_failed",
                                                     "arrived",   "view_done",   "complete",
                                                     "robot_boot", "relocalised", "relocalisation_failed",
                                                     "path"};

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
