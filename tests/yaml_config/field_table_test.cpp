// The typed field table (yaml_config/field_table.hpp): types, ranges,
// unknown and repeated keys, nested key paths, defaults from the struct's
// initialisers, and the --print-config line format.
#include "yaml_config/field_table.hpp"

#include <gtest/gtest.h>

#include <array>
#include <sstream>

namespace nbvscout::yaml_config {
namespace {

enum class Mode { kFast, kSlow };
constexpr std::array<Choice, 2> kModes{{{"fast", static_cast<int>(Mode::kFast)}, {"slow", static_cast<int>(Mode::kSlow)}}};

struct Inner {
  double radius_m = 0.25;
};
struct Demo {
  double speed_m_s = 0.5;
  unsigned count = 3;
  bool on = true;
  std::string name = "lms";
  Mode mode = Mode::kFast;
  Inner inner;
  std::chrono::duration<double> timeout{1.5};
};

constexpr std::array<Field<Demo>, 7> kTable{
    field<&Demo::speed_m_s>("speed_m_s", "m/s", {0.0, 2.0, true}, "cruise speed"),
    field<&Demo::count>("count", "", {1, 16}, "scans"),
    field<&Demo::on>("on", "", {}, "switch"),
    field<&Demo::name>("name", "", {}, "a name"),
    field<&Demo::mode>("mode", "", {}, "how fast", kModes),
    field<&Demo::inner, &Inner::radius_m>("inner.radius_m", "m", {0.0, 1.0}, "disc radius"),
    field<&Demo::timeout>("timeout_s", "s", {0.0, 60.0, true}, "give up after"),
};

std::string read(const std::string& yaml, Demo& d, Presence p = Presence::kOptional) {
  return read_table<Demo>(YAML::Load(yaml), kTable, d, "demo", p);
}

TEST(FieldTable, ReadsEveryTypeAndNestedKeyPaths) {
  Demo d;
  ASSERT_EQ(read("{speed_m_s: 1.25, count: 16, on: false, name: x, mode: slow, inner: {radius_m: 0.5}, timeout_s: 2}", d),
            "");
  EXPECT_EQ(d.speed_m_s, 1.25);
  EXPECT_EQ(d.count, 16U);
  EXPECT_FALSE(d.on);
  EXPECT_EQ(d.name, "x");
  EXPECT_EQ(d.mode, Mode::kSlow);
  EXPECT_EQ(d.inner.radius_m, 0.5);
  EXPECT_EQ(d.timeout.count(), 2.0);
}

TEST(FieldTable, RangesAreCheckedWithTheirUnit) {
  Demo d;
  EXPECT_EQ(read("{speed_m_s: 0}", d), "demo.speed_m_s: must be in (0, 2] m/s, got 0");
  EXPECT_EQ(read("{count: 17}", d), "demo.count: must be in [1, 16], got 17");
  EXPECT_EQ(read("{count: -1}", d), "demo.count: must be in [1, 16], got -1");
  EXPECT_EQ(read("{inner: {radius_m: 1.5}}", d), "demo.inner.radius_m: must be in [0, 1] m, got 1.5");
  EXPECT_EQ(read("{timeout_s: .nan}", d), "demo.timeout_s: must be in (0, 60] s, got nan");
}

TEST(FieldTable, TypesAreChecked) {
  Demo d;
  EXPECT_EQ(read("{speed_m_s: fast}", d), "demo.speed_m_s: expected a number, got 'fast'");
  EXPECT_EQ(read("{count: 2.5}", d), "demo.count: expected a whole number, got '2.5'");
  EXPECT_EQ(read("{on: maybe}", d), "demo.on: expected true or false, got 'maybe'");
  EXPECT_EQ(read("{mode: medium}", d), "demo.mode: must be one of fast or slow, got 'medium'");
  EXPECT_EQ(read("{inner: [1, 2]}", d), "demo.inner: must be a mapping");
  EXPECT_EQ(read("{speed_m_s: [1]}", d), "demo.speed_m_s: expected a number, got 'a list or map'");
}

TEST(FieldTable, UnknownRepeatedAndMissingKeys) {
  Demo d;
  EXPECT_EQ(read("{speed_mm_s: 1}", d), "demo.speed_mm_s: unknown key");
  EXPECT_EQ(read("{inner: {radius_mm: 1}}", d), "demo.inner.radius_mm: unknown key");
  EXPECT_EQ(read("{count: 1, count: 2}", d), "demo.count: given twice");
  EXPECT_EQ(read("{count: 4}", d, Presence::kRequired), "demo.speed_m_s: missing");
  EXPECT_EQ(read("{count: 4, extra: 1}", d), "demo.extra: unknown key");
  EXPECT_EQ(read_table<Demo>(YAML::Load("{count: 4, extra: 1}"), kTable, d, "demo", Presence::kOptional, {"extra"}), "");
}

TEST(FieldTable, AnAbsentOptionalKeyKeepsTheStructsDefault) {
  Demo d;
  ASSERT_EQ(read("{count: 4}", d), "");
  EXPECT_EQ(d.speed_m_s, 0.5);
  EXPECT_EQ(d.inner.radius_m, 0.25);
  EXPECT_EQ(d.mode, Mode::kFast);
  EXPECT_EQ(d.count, 4U);
}

TEST(FieldTable, PrintsEveryFieldWithUnitFileAndDoc) {
  Demo d;
  ASSERT_EQ(read("{speed_m_s: 0.1, mode: slow, inner: {radius_m: 0.3333333333333333}}", d), "");
  const Origins origins{{"speed_m_s", "a.yaml"}, {"mode", "b.yaml"}, {"inner.radius_m", "c.yaml"}};
  std::ostringstream out;
  print_table<Demo>(out, kTable, d, "demo", origins);
  EXPECT_EQ(out.str(),
            "demo.speed_m_s = 0.1 m/s   (a.yaml)   # cruise speed\n"
            "demo.count = 3   (default)   # scans\n"
            "demo.on = true   (default)   # switch\n"
            "demo.name = lms   (default)   # a name\n"
            "demo.mode = slow   (b.yaml)   # how fast\n"
            "demo.inner.radius_m = 0.3333333333333333 m   (c.yaml)   # disc radius\n"
            "demo.timeout_s = 1.5 s   (default)   # give up after\n");
}

}  // namespace
}  // namespace nbvscout::yaml_config
