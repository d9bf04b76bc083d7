#include "yaml_config/field_table.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>

namespace nbvscout::yaml_config {

namespace {

// The keys of `node` (a mapping at `where`, `prefix` inside the section).
std::string check_level(const YAML::Node& node, const std::string& where, const std::string& prefix,
                        const std::vector<std::string_view>& keys) {
  if (!node.IsMap()) return (where.empty() ? std::string("the document") : where) + ": must be a mapping";
  std::vector<std::string> seen;
  for (const auto& kv : node) {
    const std::string key = kv.first.as<std::string>();
    const std::string path = prefix.empty() ? key : prefix + "." + key;
    const std::string at = key_path(where, key);
    if (std::find(seen.begin(), seen.end(), key) != seen.end()) return at + ": given twice";
    seen.push_back(key);
    if (std::find(keys.begin(), keys.end(), path) != keys.end()) continue;
    const bool parent = std::any_of(keys.begin(), keys.end(), [&](std::string_view k) {
      return k.size() > path.size() && k.starts_with(path) && k[path.size()] == '.';
    });
    if (!parent) return at + (where.empty() && prefix.empty() ? ": unknown section" : ": unknown key");
    if (!kv.second || kv.second.IsNull()) continue;
    if (std::string e = check_level(kv.second, at, path, keys); !e.empty()) return e;
  }
  return {};
}

// As the messages print a number; whole numbers in full (a byte count, a port).
std::string number(double v) {
  if (std::isfinite(v) && v == std::round(v) && std::abs(v) < 1e15) return std::to_string(static_cast<long long>(v));
  return text_of(v);
}

}  // namespace

std::string key_path(const std::string& where, std::string_view key) {
  return where.empty() ? std::string(key) : where + "." + std::string(key);
}

std::string check_keys(const YAML::Node& node, const std::string& where, const std::vector<std::string_view>& keys) {
  if (!node || node.IsNull()) return {};
  return check_level(node, where, "", keys);
}

YAML::Node at_path(const YAML::Node& node, std::string_view path) {
  YAML::Node n;
  n.reset(node);
  while (true) {
    const std::size_t dot = path.find('.');
    const std::string key(path.substr(0, dot));
    if (!n || !n.IsMap()) return YAML::Node(YAML::NodeType::Undefined);
    const YAML::Node& here = n;
    const YAML::Node next = here[key];  // const: a lookup must not add the key
    if (!next) return YAML::Node(YAML::NodeType::Undefined);
    n.reset(next);
    if (dot == std::string_view::npos) return n;
    path.remove_prefix(dot + 1);
  }
}

void set_path(YAML::Node& root, std::string_view path, const std::string& value) {
  const std::size_t dot = path.find('.');
  const std::string key(path.substr(0, dot));
  if (dot == std::string_view::npos) {
    root[key] = value;
    return;
  }
  YAML::Node child = root[key];
  if (!child.IsMap()) child = YAML::Node(YAML::NodeType::Map);
  set_path(child, path.substr(dot + 1), value);
  root[key] = child;
}

std::string out_of_range(double v, const Range& r, std::string_view unit) {
  const bool low = r.min_open ? !(v > r.min) : !(v >= r.min);
  const bool high = r.max_open ? !(v < r.max) : !(v <= r.max);
  if (std::isfinite(v) && !low && !high) return {};
  std::string what = "must be ";
  if (std::isinf(r.min) && std::isinf(r.max)) {
    what.append("finite");
  } else if (std::isinf(r.max)) {
    what.append(r.min_open ? "> " : ">= ").append(number(r.min));
  } else if (std::isinf(r.min)) {
    what.append(r.max_open ? "< " : "<= ").append(number(r.max));
  } else {
    what.append("in ").append(r.min_open ? "(" : "[").append(number(r.min)).append(", ").append(number(r.max));
    what.append(r.max_open ? ")" : "]");
  }
  if (!unit.empty()) what.append(" ").append(unit);
  return what + ", got " + number(v);
}

std::string exact_text(double v) {
  char buf[32];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
  return ec == std::errc() ? std::string(buf, end) : text_of(v);
}

void print_line(std::ostream& out, const std::string& key, const std::string& value, std::string_view unit,
                const std::string& file, std::string_view doc) {
  out << key << " = " << value;
  if (!unit.empty()) out << ' ' << unit;
  out << "   (" << file << ")";
  if (!doc.empty()) out << "   # " << doc;
  out << '\n';
}

namespace detail {

std::string names_of(std::span<const Choice> choices) {
  std::string s;
  for (std::size_t i = 0; i < choices.size(); ++i) {
    if (i > 0) s.append(i + 1 == choices.size() ? " or " : ", ");
    s.append(choices[i].name);
  }
  return s;
}

const Choice* find_choice(std::span<const Choice> choices, const std::string& name) {
  const auto it = std::find_if(choices.begin(), choices.end(), [&](const Choice& c) { return c.name == name; });
  return it == choices.end() ? nullptr : &*it;
}

const Choice* find_value(std::span<const Choice> choices, int value) {
  const auto it = std::find_if(choices.begin(), choices.end(), [&](const Choice& c) { return c.value == value; });
  return it == choices.end() ? nullptr : &*it;
}

}  // namespace detail

}  // namespace nbvscout::yaml_config
