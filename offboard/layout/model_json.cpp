#include "offboard/layout/model_json.hpp"

#include <cmath>
#include <istream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <ostream>

#include "offboard/layout/millimetres.hpp"

namespace nbvscout::layout {

namespace {

using nlohmann::json;

constexpr int kVersion = 1;
constexpr std::int64_t kMaxMm = std::int64_t{1} << 40;  // 1.1e9 m: far beyond any building, far inside Clipper's range

json point(core::Vec2 p) { return json::array({p.x, p.y}); }

bool get_number(const json& j, const char* key, double& out, std::string& error, const std::string& where) {
  const auto it = j.find(key);
  if (it == j.end() || !it->is_number() || !std::isfinite(it->get<double>())) {
    error = where + "." + key + ": expected a finite number";
    return false;
  }
  out = it->get<double>();
  return true;
}

bool get_bool(const json& j, const char* key, bool& out, std::string& error, const std::string& where) {
  const auto it = j.find(key);
  if (it == j.end() || !it->is_boolean()) {
    error = where + "." + key + ": expected true or false";
    return false;
  }
  out = it->get<bool>();
  return true;
}

bool get_count(const json& j, const char* key, std::uint32_t& out, std::string& error, const std::string& where) {
  const auto it = j.find(key);
  if (it == j.end() || !it->is_number_unsigned() || it->get<std::uint64_t>() > 0xffffffffULL) {
    error = where + "." + key + ": expected a count";
    return false;
  }
  out = static_cast<std::uint32_t>(it->get<std::uint64_t>());
  return true;
}

bool get_point(const json& j, core::Vec2& out, std::string& error, const std::string& where) {
  if (!j.is_array() || j.size() != 2 || !j[0].is_number() || !j[1].is_number()) {
    error = where + ": expected [x, y]";
    return false;
  }
  out = {j[0].get<double>(), j[1].get<double>()};
  if (!std::isfinite(out.x) || !std::isfinite(out.y)) {
    error = where + ": not finite";
    return false;
  }
  return true;
}

// An integer coordinate in millimetres within +-kMaxMm.
bool millimetres(const json& v) {
  if (v.is_number_unsigned()) return v.get<std::uint64_t>() <= static_cast<std::uint64_t>(kMaxMm);
  if (!v.is_number_integer()) return false;
  const auto x = v.get<std::int64_t>();
  return x >= -kMaxMm && x <= kMaxMm;
}

bool get_array(const json& root, const char* key, const json*& out, std::string& error) {
  const auto it = root.find(key);
  if (it == root.end() || !it->is_array()) {
    error = std::string(key) + ": expected an array";
    return false;
  }
  out = &*it;
  return true;
}

}  // namespace

void write_model_json(const LayoutModel& model, std::ostream& out) {
  json j;
  j["format"] = "nbvscout-layout";
  j["version"] = kVersion;
  j["units"] = {{"region", "integer millimetres, world frame"},
                {"labels", "S solid, F free, edge i runs from vertex i to i + 1"},
                {"objects", "metres"},
                {"angles", "radians, counter-clockwise"},
                {"t", "seconds, as logged"}};
  json region = json::array();
  for (const LabelledRing& r : model.region.rings) {
    json vertices = json::array();
    std::string labels;
    for (std::size_t i = 0; i < r.size(); ++i) {
      vertices.push_back(json::array({r.path[i].X, r.path[i].Y}));
      labels.push_back(r.labels[i] == EdgeLabel::kSolid ? 'S' : 'F');
    }
    region.push_back({{"vertices", std::move(vertices)}, {"labels", std::move(labels)}});
  }
  j["region"] = std::move(region);
  json small = json::array();
  for (const SmallObject& o : model.small_objects.objects()) {
    small.push_back({{"x", o.centre.x}, {"y", o.centre.y}, {"radius_m", o.radius_m}, {"sightings", o.sightings}});
  }
  j["small_objects"] = std::move(small);
  json transients = json::array();
  for (const TransientObject& t : model.transients) {
    json line = json::array();
    for (const core::Vec2& p : t.polyline) line.push_back(point(p));
    transients.push_back({{"step", t.step}, {"polyline", std::move(line)}});
  }
  j["transients"] = std::move(transients);
  json path = json::array();
  for (const SensingPosition& s : model.path) {
    path.push_back({{"t", s.stamp_s},
                    {"x", s.pose.x},
                    {"y", s.pose.y},
                    {"theta", s.pose.theta},
                    {"merged", s.merged},
                    {"reliable", s.reliable}});
  }
  j["path"] = std::move(path);
  json views = json::array();
  for (const MergedView& v : model.views) {
    json segments = json::array();
    for (const LocalSegment& s : v.segments) {
      segments.push_back(json::array({s.a.x, s.a.y, s.b.x, s.b.y, s.a_real_end ? 1 : 0, s.b_real_end ? 1 : 0,
                                      s.a_half_gap_m, s.b_half_gap_m}));
    }
    views.push_back({{"step", v.step}, {"x", v.pose.x}, {"y", v.pose.y}, {"theta", v.pose.theta},
                     {"segments", std::move(segments)}});
  }
  j["views"] = std::move(views);
  out << j.dump() << "\n";
}

bool read_model_json(std::istream& in, LayoutModel& model, std::string& error) {
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const json root = json::parse(text, nullptr, false);
  if (root.is_discarded()) {
    error = "not valid JSON";
    return false;
  }
  if (!root.is_object() || !root.contains("format") || root["format"] != json("nbvscout-layout")) {
    error = "format: expected \"nbvscout-layout\"";
    return false;
  }
  if (!root.contains("version") || !root["version"].is_number_integer() || root["version"].get<int>() != kVersion) {
    error = "version: expected " + std::to_string(kVersion);
    return false;
  }
  LayoutModel m{SafeRegion{}, {}, model.small_objects, {}, {}};
  const json* region = nullptr;
  const json* small = nullptr;
  const json* transients = nullptr;
  const json* path = nullptr;
  const json* views = nullptr;
  if (!get_array(root, "region", region, error) || !get_array(root, "small_objects", small, error) ||
      !get_array(root, "transients", transients, error) || !get_array(root, "path", path, error) ||
      !get_array(root, "views", views, error)) {
    return false;
  }
  for (std::size_t k = 0; k < region->size(); ++k) {
    const json& r = (*region)[k];
    const std::string where = "region[" + std::to_string(k) + "]";
    if (!r.is_object() || !r.contains("vertices") || !r["vertices"].is_array() || !r.contains("labels") ||
        !r["labels"].is_string()) {
      error = where + ": expected {\"vertices\": [...], \"labels\": \"...\"}";
      return false;
    }
    const json& vs = r["vertices"];
    const std::string labels = r["labels"].get<std::string>();
    if (vs.size() < 3 || labels.size() != vs.size()) {
      error = where + ": needs at least 3 vertices and one label per vertex";
      return false;
    }
    LabelledRing ring;
    for (std::size_t i = 0; i < vs.size(); ++i) {
      const json& v = vs[i];
      if (!v.is_array() || v.size() != 2 || !millimetres(v[0]) || !millimetres(v[1])) {
        error = where + ".vertices[" + std::to_string(i) + "]: expected [x_mm, y_mm] integers";
        return false;
      }
      if (labels[i] != 'S' && labels[i] != 'F') {
        error = where + ".labels[" + std::to_string(i) + "]: expected S or F";
        return false;
      }
      ring.path.emplace_back(v[0].get<ClipperLib::cInt>(), v[1].get<ClipperLib::cInt>());
      ring.labels.push_back(labels[i] == 'S' ? EdgeLabel::kSolid : EdgeLabel::kFree);
    }
    m.region.rings.push_back(std::move(ring));
  }
  std::vector<SmallObject> objects;
  for (std::size_t k = 0; k < small->size(); ++k) {
    const json& o = (*small)[k];
    const std::string where = "small_objects[" + std::to_string(k) + "]";
    SmallObject s;
    if (!o.is_object() || !get_number(o, "x", s.centre.x, error, where) ||
        !get_number(o, "y", s.centre.y, error, where) || !get_number(o, "radius_m", s.radius_m, error, where) ||
        !get_count(o, "sightings", s.sightings, error, where)) {
      if (error.empty()) error = where + ": expected an object";
      return false;
    }
    objects.push_back(s);
  }
  m.small_objects.assign(std::move(objects));
  for (std::size_t k = 0; k < transients->size(); ++k) {
    const json& t = (*transients)[k];
    const std::string where = "transients[" + std::to_string(k) + "]";
    TransientObject obj;
    if (!t.is_object() || !get_count(t, "step", obj.step, error, where) || !t.contains("polyline") ||
        !t["polyline"].is_array()) {
      if (error.empty()) error = where + ": expected {\"step\", \"polyline\"}";
      return false;
    }
    for (std::size_t i = 0; i < t["polyline"].size(); ++i) {
      core::Vec2 p;
      if (!get_point(t["polyline"][i], p, error, where + ".polyline[" + std::to_string(i) + "]")) return false;
      obj.polyline.push_back(p);
    }
    m.transients.push_back(std::move(obj));
  }
  for (std::size_t k = 0; k < path->size(); ++k) {
    const json& s = (*path)[k];
    const std::string where = "path[" + std::to_string(k) + "]";
    SensingPosition p;
    if (!s.is_object() || !get_number(s, "t", p.stamp_s, error, where) || !get_number(s, "x", p.pose.x, error, where) ||
        !get_number(s, "y", p.pose.y, error, where) || !get_number(s, "theta", p.pose.theta, error, where) ||
        !get_bool(s, "merged", p.merged, error, where) || !get_bool(s, "reliable", p.reliable, error, where)) {
      if (error.empty()) error = where + ": expected an object";
      return false;
    }
    m.path.push_back(p);
  }
  for (std::size_t k = 0; k < views->size(); ++k) {
    const json& v = (*views)[k];
    const std::string where = "views[" + std::to_string(k) + "]";
    MergedView view;
    if (!v.is_object() || !get_count(v, "step", view.step, error, where) ||
        !get_number(v, "x", view.pose.x, error, where) || !get_number(v, "y", view.pose.y, error, where) ||
        !get_number(v, "theta", view.pose.theta, error, where) || !v.contains("segments") ||
        !v["segments"].is_array()) {
      if (error.empty()) error = where + ": expected {\"step\", \"x\", \"y\", \"theta\", \"segments\"}";
      return false;
    }
    for (std::size_t i = 0; i < v["segments"].size(); ++i) {
      const json& s = v["segments"][i];
      bool ok = s.is_array() && s.size() == 8;
      for (std::size_t c = 0; ok && c < 8; ++c) ok = s[c].is_number() && std::isfinite(s[c].get<double>());
      if (!ok) {
        error = where + ".segments[" + std::to_string(i) + "]: expected 8 numbers";
        return false;
      }
      LocalSegment seg;
      seg.a = {s[0].get<double>(), s[1].get<double>()};
      seg.b = {s[2].get<double>(), s[3].get<double>()};
      seg.a_real_end = s[4].get<double>() != 0.0;
      seg.b_real_end = s[5].get<double>() != 0.0;
      seg.a_half_gap_m = s[6].get<double>();
      seg.b_half_gap_m = s[7].get<double>();
      view.segments.push_back(seg);
    }
    m.views.push_back(std::move(view));
  }
  model = std::move(m);
  return true;
}

}  // namespace nbvscout::layout
