#include "yaml_config/compose.hpp"

#include <algorithm>
#include <sstream>
#include <vector>

namespace nbvscout::yaml_config {

namespace fs = std::filesystem;

namespace {

std::string join(const std::string& where, const std::string& key) { return where.empty() ? key : where + "." + key; }

bool within(const std::string& path, const std::string& prefix) {
  return prefix.empty() || path == prefix || (path.starts_with(prefix) && path[prefix.size()] == '.');
}

void graft(Origins& into, const std::string& prefix, const Origins& from) {
  for (const auto& [path, file] : from) into[path.empty() ? prefix : join(prefix, path)] = file;
}

// `node` is a mapping with `file:`: its file (includes expanded) merged with its other keys.
// `origins` receives, relative to `node`, where each of its leaves came from;
// the overrides beside `file:` are written in `self`.
bool include(YAML::Node& node, const fs::path& dir, const std::string& where, std::string& error, int depth,
             fs::path& file_dir, std::string& file_name, Origins& origins, const std::string& self) {
  const YAML::Node file = node["file"];
  const std::string at = join(where, "file");
  if (depth >= kMaxDepth) {
    error = at + ": includes nest deeper than " + std::to_string(kMaxDepth) + " (a cycle?)";
    return false;
  }
  if (!file.IsScalar() || file.Scalar().empty()) {
    error = at + ": must be a path";
    return false;
  }
  const std::string spec = file.Scalar();
  const std::size_t hash = spec.find('#');
  fs::path p = spec.substr(0, hash);
  const std::string fragment = hash == std::string::npos ? std::string() : spec.substr(hash + 1);
  if (p.is_relative()) p = dir / p;
  YAML::Node doc;
  try {
    doc = YAML::LoadFile(p.string());
  } catch (const YAML::Exception& e) {
    error = at + ": cannot read " + p.string() + ": " + e.what();
    return false;
  }
  if (doc.IsNull()) doc = YAML::Node(YAML::NodeType::Map);
  if (!doc.IsMap()) {
    error = at + ": " + p.string() + " must hold a mapping";
    return false;
  }
  file_dir = p.parent_path();
  file_name = fragment.empty() ? p.string() : p.string() + "#" + fragment;
  std::string inner;
  Origins from_file;
  if (!expand_includes(doc, file_dir, "", inner, depth + 1, &from_file, p.string())) {
    error = where.empty() ? p.string() + ": " + inner : where + " (" + p.string() + "): " + inner;
    return false;
  }
  // file.yaml#a.b: the value at key path a.b of the file.
  for (std::size_t from = 0; !fragment.empty() && from <= fragment.size();) {
    const std::size_t dot = std::min(fragment.find('.', from), fragment.size());
    const std::string key = fragment.substr(from, dot - from);
    if (!doc.IsMap() || !doc[key]) {
      error = at + ": " + p.string() + " has no key " + fragment.substr(0, dot);
      return false;
    }
    doc = YAML::Clone(doc[key]);
    from = dot + 1;
  }
  origins = fragment.empty() ? from_file : origins_under(from_file, fragment);
  YAML::Node overrides(YAML::NodeType::Map);
  for (const auto& kv : node) {
    const std::string key = kv.first.as<std::string>();
    if (key != "file") overrides[key] = YAML::Clone(kv.second);
  }
  if (overrides.size() > 0) {
    if (!doc.IsMap()) {
      error = at + ": " + file_name + " is not a mapping, so nothing beside file: can override it";
      return false;
    }
    Origins from_here;
    if (!expand_includes(overrides, dir, where, error, depth + 1, &from_here, self)) return false;
    merge_into(doc, overrides);
    override_origins(origins, from_here);
  }
  node = doc;
  return true;
}

}  // namespace

void override_origins(Origins& into, const Origins& over) {
  for (const auto& [path, file] : over) {
    std::erase_if(into, [&](const auto& kv) { return within(kv.first, path) || within(path, kv.first); });
  }
  for (const auto& kv : over) into[kv.first] = kv.second;
}

void merge_into(YAML::Node target, const YAML::Node& over) {
  for (const auto& kv : over) {
    const std::string key = kv.first.as<std::string>();
    YAML::Node existing = target[key];
    if (existing && existing.IsMap() && kv.second.IsMap()) {
      merge_into(existing, kv.second);
    } else {
      target[key] = YAML::Clone(kv.second);
    }
  }
}

Origins origins_under(const Origins& all, const std::string& prefix) {
  Origins out;
  for (const auto& [path, file] : all) {
    if (within(path, prefix)) out[path.size() == prefix.size() ? std::string() : path.substr(prefix.size() + 1)] = file;
  }
  return out;
}

bool expand_includes(YAML::Node& node, const fs::path& dir, const std::string& where, std::string& error, int depth,
                     Origins* origins, const std::string& file) {
  Origins local;
  Origins& out = origins != nullptr ? *origins : local;
  if (!node.IsMap()) {
    out[""] = file;
    return true;
  }
  if (node["file"]) {
    fs::path file_dir;
    std::string file_name;
    return include(node, dir, where, error, depth, file_dir, file_name, out, file);
  }
  std::vector<std::string> keys;
  for (const auto& kv : node) {
    const std::string key = kv.first.as<std::string>();
    if (kv.second.IsMap()) {
      keys.push_back(key);
    } else {
      out[key] = file;
    }
  }
  for (const std::string& key : keys) {
    YAML::Node child = YAML::Clone(node[key]);
    Origins below;
    if (!expand_includes(child, dir, join(where, key), error, depth, &below, file)) return false;
    graft(out, key, below);
    node[key] = child;
  }
  return true;
}

std::optional<YAML::Node> load_composed(const fs::path& path, std::string& error, Origins* origins) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path.string());
  } catch (const YAML::BadFile& e) {
    error = path.string() + ": cannot read: " + e.what();
    return std::nullopt;
  } catch (const YAML::Exception& e) {
    error = path.string() + ": " + e.what();
    return std::nullopt;
  }
  const fs::path dir = path.parent_path().empty() ? fs::path(".") : path.parent_path();
  std::string why;
  try {
    if (!expand_includes(root, dir, "", why, 0, origins, path.string())) {
      error = path.string() + ": " + why;
      return std::nullopt;
    }
  } catch (const YAML::Exception& e) {
    error = path.string() + ": " + e.what();
    return std::nullopt;
  }
  return root;
}

bool compose_section(const YAML::Node& root, const char* name, const fs::path& dir, Section& out,
                     std::string& error, const std::string& file) {
  out.where = name;
  out.dir = dir;
  const YAML::Node given = root[name];
  if (!given) {
    error = std::string(name) + ": section missing";
    return false;
  }
  if (!given.IsMap()) {
    error = std::string(name) + ": must be a mapping (file: plus overrides, or the section inline)";
    return false;
  }
  YAML::Node node = YAML::Clone(given);
  out.origins.clear();
  if (node["file"]) {
    std::string file_name;
    if (!include(node, dir, name, error, 0, out.dir, file_name, out.origins, file)) return false;
    out.where = std::string(name) + " (" + file_name + ")";
  } else if (!expand_includes(node, dir, name, error, 0, &out.origins, file)) {
    return false;
  }
  out.node = node;
  out.text = emit(node);
  return true;
}

std::string text_of(double v) {
  std::ostringstream o;
  o << v;
  return o.str();
}

std::string emit(const YAML::Node& node) {
  YAML::Emitter emitter;
  emitter.SetDoublePrecision(17);
  emitter << node;
  return emitter.c_str();
}

std::string unknown_key(const YAML::Node& node, const std::string& where,
                        std::initializer_list<std::string_view> keys) {
  if (!node.IsMap()) return where + ": must be a mapping";
  for (const auto& kv : node) {
    const std::string key = kv.first.as<std::string>();
    if (std::find(keys.begin(), keys.end(), key) == keys.end()) return join(where, key) + ": unknown key";
  }
  return {};
}

}  // namespace nbvscout::yaml_config
