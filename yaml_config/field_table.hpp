// A typed field table: one row per configuration key of a library, giving
// its key path ("a.b" inside the section), unit, range, one-line doc, and
// the member of the library's config struct it sets (a chain of member
// pointers, so nested structs need no accessor). The default is the
// struct's own default member initialiser (printed from a value-initialised
// struct), so it is written once. Reading a section against its table
// rejects unknown keys, keys given twice, values of the wrong type and
// values out of range, each as one line `section.key: what is wrong` (the
// loader puts `FILE: ` in front); cross-field checks stay as code after the
// read. Printing lists every field as `section.key = value unit   (file)   #
// doc`, PX4 `param show` style, for --print-config.
//
// Supported member types: floating point (read as a number), integers
// (a whole number), bool, std::string, std::filesystem::path, enums and
// strings restricted to a list of names (Choice), and std::chrono
// durations (read and printed in seconds).
//
// Start-up only: allocates and uses yaml-cpp. Reading is O(keys x fields).
#pragma once

#include <yaml-cpp/yaml.h>

#include <chrono>
#include <filesystem>
#include <initializer_list>
#include <limits>
#include <ostream>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "yaml_config/compose.hpp"

namespace nbvscout::yaml_config {

// One allowed name of an enum (or restricted string) field.
struct Choice {
  std::string_view name;
  int value = 0;
};

inline constexpr double kNoLimit = std::numeric_limits<double>::infinity();

// The range of a numeric field: [min, max], either end open on request.
struct Range {
  double min = -kNoLimit;
  double max = kNoLimit;
  bool min_open = false;
  bool max_open = false;
};

// `where: must be a mapping`, `where.key: unknown key` or `where.key: given
// twice` for the first such key of `node` (nested through "a.b" keys); "" if
// none. An absent or null node has no keys.
[[nodiscard]] std::string check_keys(const YAML::Node& node, const std::string& where,
                                     const std::vector<std::string_view>& keys);

// The node at key path "a.b" of `node` (invalid if absent).
[[nodiscard]] YAML::Node at_path(const YAML::Node& node, std::string_view path);

// Sets the value at key path "a.b" of `root` (a mapping), making the mappings on the way.
void set_path(YAML::Node& root, std::string_view path, const std::string& value);

// `key = value unit   (file)   # doc`, the --print-config line.
void print_line(std::ostream& out, const std::string& key, const std::string& value, std::string_view unit,
                const std::string& file, std::string_view doc);

// Does `v` lie in `r`? "" if so, else "must be in [min, max] UNIT, got v".
[[nodiscard]] std::string out_of_range(double v, const Range& r, std::string_view unit);

// The shortest text that reads back as `v` (what --print-config prints).
[[nodiscard]] std::string exact_text(double v);

// `where.key`, or `key` when `where` is empty.
[[nodiscard]] std::string key_path(const std::string& where, std::string_view key);

template <class C>
struct Field {
  std::string_view key;   // "a.b", relative to the section
  std::string_view unit;  // "m", "s", "rad", ... or "" for a count or a name
  Range range;
  std::string_view doc;   // one line
  std::span<const Choice> choices;
  // Reads the node into the member: "" or what is wrong (without the key).
  std::string (*read)(C&, const YAML::Node&, const Field&) = nullptr;
  // The member's value as text.
  std::string (*show)(const C&, const Field&) = nullptr;
};

namespace detail {

template <auto First, auto... Rest, class S>
constexpr auto& member(S& s) {
  if constexpr (sizeof...(Rest) == 0) {
    return s.*First;
  } else {
    return member<Rest...>(s.*First);
  }
}

template <class T>
struct IsDuration : std::false_type {};
template <class R, class P>
struct IsDuration<std::chrono::duration<R, P>> : std::true_type {};

template <class T>
const char* kind() {
  if constexpr (std::is_same_v<T, bool>) {
    return "true or false";
  } else if constexpr (std::is_integral_v<T>) {
    return "a whole number";
  } else if constexpr (std::is_floating_point_v<T> || IsDuration<T>::value) {
    return "a number";
  } else if constexpr (std::is_same_v<T, std::filesystem::path>) {
    return "a path";
  } else {
    return "text";
  }
}

std::string names_of(std::span<const Choice> choices);
const Choice* find_choice(std::span<const Choice> choices, const std::string& name);
const Choice* find_value(std::span<const Choice> choices, int value);

template <class C, auto... Ms>
std::string read(C& c, const YAML::Node& v, const Field<C>& f) {
  auto& m = member<Ms...>(c);
  using T = std::remove_cvref_t<decltype(m)>;
  const std::string got = v.IsScalar() ? v.Scalar() : std::string("a list or map");
  if (!v.IsScalar()) return std::string("expected ") + kind<T>() + ", got '" + got + "'";
  try {
    if constexpr (std::is_enum_v<T>) {
      const Choice* ch = find_choice(f.choices, got);
      if (ch == nullptr) return "must be one of " + names_of(f.choices) + ", got '" + got + "'";
      m = static_cast<T>(ch->value);
    } else if constexpr (std::is_same_v<T, std::string>) {
      if (!f.choices.empty() && find_choice(f.choices, got) == nullptr) {
        return "must be one of " + names_of(f.choices) + ", got '" + got + "'";
      }
      m = got;
    } else if constexpr (std::is_same_v<T, bool>) {
      m = v.as<T>();
    } else if constexpr (std::is_same_v<T, std::filesystem::path>) {
      if (got.empty()) return "must be a path, got ''";
      m = got;
    } else if constexpr (std::is_integral_v<T>) {
      const long long n = v.as<long long>();
      const double d = static_cast<double>(n);
      if (std::string e = out_of_range(d, f.range, f.unit); !e.empty()) return e;
      if (d < static_cast<double>(std::numeric_limits<T>::min()) ||
          d > static_cast<double>(std::numeric_limits<T>::max())) {
        return out_of_range(d,
                            {static_cast<double>(std::numeric_limits<T>::min()),
                             static_cast<double>(std::numeric_limits<T>::max())},
                            f.unit);
      }
      m = static_cast<T>(n);
    } else if constexpr (IsDuration<T>::value) {
      const double s = v.as<double>();
      if (std::string e = out_of_range(s, f.range, f.unit); !e.empty()) return e;
      m = std::chrono::duration_cast<T>(std::chrono::duration<double>(s));
    } else {
      static_assert(std::is_floating_point_v<T>, "unsupported field type");
      const double d = v.as<double>();
      if (std::string e = out_of_range(d, f.range, f.unit); !e.empty()) return e;
      m = static_cast<T>(d);
    }
  } catch (const YAML::Exception&) {
    return std::string("expected ") + kind<T>() + ", got '" + got + "'";
  }
  return {};
}

template <class C, auto... Ms>
std::string show(const C& c, const Field<C>& f) {
  const auto& m = member<Ms...>(c);
  using T = std::remove_cvref_t<decltype(m)>;
  if constexpr (std::is_enum_v<T>) {
    const Choice* ch = find_value(f.choices, static_cast<int>(m));
    return ch != nullptr ? std::string(ch->name) : std::to_string(static_cast<int>(m));
  } else if constexpr (std::is_same_v<T, bool>) {
    return m ? "true" : "false";
  } else if constexpr (std::is_same_v<T, std::string>) {
    return m;
  } else if constexpr (std::is_same_v<T, std::filesystem::path>) {
    return m.string();
  } else if constexpr (std::is_integral_v<T>) {
    return std::to_string(m);
  } else if constexpr (IsDuration<T>::value) {
    return exact_text(std::chrono::duration<double>(m).count());
  } else {
    return exact_text(static_cast<double>(m));
  }
}

template <class M>
struct ClassOf;
template <class M, class S>
struct ClassOf<M S::*> {
  using type = S;
};

}  // namespace detail

// A row: field<&Config::a, &A::b>("a.b", "m", {0, 1}, "what it is").
template <auto First, auto... Rest>
[[nodiscard]] constexpr auto field(std::string_view key, std::string_view unit, Range range, std::string_view doc,
                         std::span<const Choice> choices = {}) {
  using C = typename detail::ClassOf<decltype(First)>::type;
  return Field<C>{key, unit, range, doc, choices, &detail::read<C, First, Rest...>, &detail::show<C, First, Rest...>};
}

enum class Presence { kRequired, kOptional };

// Reads `node` (the section; where: its name for messages, "" at the top)
// into `c`: unknown keys, keys given twice, wrong types and out-of-range
// values are errors ("where.key: what is wrong"); with kRequired a missing
// key is one too, with kOptional it keeps its default. `extra` keys are
// known but read by the caller. "" when all is well.
template <class C>
[[nodiscard]] std::string read_table(const YAML::Node& node, std::span<const Field<C>> table, C& c,
                                     const std::string& where, Presence presence,
                                     std::initializer_list<std::string_view> extra = {}) {
  std::vector<std::string_view> keys;
  for (const Field<C>& f : table) keys.push_back(f.key);
  for (const std::string_view k : extra) keys.push_back(k);
  if (std::string e = check_keys(node, where, keys); !e.empty()) return e;
  for (const Field<C>& f : table) {
    const YAML::Node v = at_path(node, f.key);
    if (!v || v.IsNull()) {
      if (presence == Presence::kRequired) return key_path(where, f.key) + ": missing";
      continue;
    }
    if (std::string e = f.read(c, v, f); !e.empty()) return key_path(where, f.key) + ": " + e;
  }
  return {};
}

// One line per field: `prefix.key = value unit   (file)   # doc`; the file is
// looked up in `origins` (relative to the section), "default" if absent.
template <class C>
void print_table(std::ostream& out, std::span<const Field<C>> table, const C& c, const std::string& prefix,
                 const Origins& origins) {
  for (const Field<C>& f : table) {
    const auto o = origins.find(std::string(f.key));
    print_line(out, key_path(prefix, f.key), f.show(c, f), f.unit, o == origins.end() ? "default" : o->second, f.doc);
  }
}

// Every field's value as a YAML document that read_table reads back.
template <class C>
[[nodiscard]] std::string dump_table(std::span<const Field<C>> table, const C& c) {
  YAML::Node root(YAML::NodeType::Map);
  for (const Field<C>& f : table) set_path(root, f.key, f.show(c, f));
  return emit(root) + "\n";
}

}  // namespace nbvscout::yaml_config
