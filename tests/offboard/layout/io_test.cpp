// Model I/O: JSON export and import, the SVG drawing, and the YAML
// configuration (config/layout.yaml against the built-in defaults).
#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <set>
#include <sstream>

#include "offboard/layout/layout_builder.hpp"
#include "offboard/layout/layout_config.hpp"
#include "offboard/layout/millimetres.hpp"
#include "offboard/layout/model_json.hpp"
#include "offboard/layout/model_svg.hpp"
#include "tests/support/scene.hpp"

namespace nbvscout::layout {
namespace {

LayoutModel small_model() {
  test::Scene s;
  s.box({-3.0, -2.0}, {5.0, 3.0});
  s.box({2.0, 0.98}, {2.04, 1.02});
  LayoutParams params;
  LayoutBuilder builder(params);
  (void)builder.add_at(test::local_model(s, core::Pose2{0.0, 0.0, 0.2}, params), core::Pose2{0.0, 0.0, 0.2}, false);
  (void)builder.add_at(test::local_model(s, core::Pose2{0.6, 0.3, 0.5}, params), core::Pose2{0.6, 0.3, 0.5}, true);
  LayoutModel m = builder.model();
  m.transients.push_back(TransientObject{{{1.0, 1.0}, {1.5, 1.2}}, 1});
  return m;
}

TEST(ModelJson, ExportThenImportIsExact) {
  const LayoutModel m = small_model();
  ASSERT_FALSE(m.region.empty());
  ASSERT_FALSE(m.small_objects.objects().empty());
  std::stringstream text;
  write_model_json(m, text);
  LayoutModel back;
  std::string error;
  ASSERT_TRUE(read_model_json(text, back, error)) << error;
  ASSERT_EQ(back.region.rings.size(), m.region.rings.size());
  for (std::size_t k = 0; k < m.region.rings.size(); ++k) {
    EXPECT_EQ(back.region.rings[k].path, m.region.rings[k].path);
    EXPECT_EQ(back.region.rings[k].labels, m.region.rings[k].labels);
  }
  ASSERT_EQ(back.small_objects.objects().size(), m.small_objects.objects().size());
  EXPECT_DOUBLE_EQ(back.small_objects.objects()[0].centre.x, m.small_objects.objects()[0].centre.x);
  EXPECT_EQ(back.small_objects.objects()[0].sightings, m.small_objects.objects()[0].sightings);
  ASSERT_EQ(back.transients.size(), 1U);
  EXPECT_EQ(back.transients[0].step, 1U);
  EXPECT_DOUBLE_EQ(back.transients[0].polyline[1].y, 1.2);
  ASSERT_EQ(back.path.size(), 2U);
  EXPECT_DOUBLE_EQ(back.path[1].pose.theta, m.path[1].pose.theta);
  EXPECT_EQ(back.path[1].merged, m.path[1].merged);
  ASSERT_EQ(back.views.size(), m.views.size());
  ASSERT_EQ(back.views[1].segments.size(), m.views[1].segments.size());
  EXPECT_DOUBLE_EQ(back.views[1].segments[0].b.x, m.views[1].segments[0].b.x);
  EXPECT_EQ(back.views[1].segments[0].b_real_end, m.views[1].segments[0].b_real_end);
  EXPECT_NEAR(back.region.area_m2(), m.region.area_m2(), 1e-12);
}

TEST(ModelJson, BadInputIsRejectedWithItsPlaceAndLeavesTheModelAlone) {
  const LayoutModel original = small_model();
  std::stringstream good;
  write_model_json(original, good);
  const std::string text = good.str();
  const auto rejects = [&](const std::string& input, const std::string& where) {
    LayoutModel m = original;
    std::stringstream in(input);
    std::string error;
    EXPECT_FALSE(read_model_json(in, m, error)) << input.substr(0, 80);
    EXPECT_NE(error.find(where), std::string::npos) << error;
    EXPECT_EQ(m.region.rings.size(), original.region.rings.size());
  };
  rejects("{not json", "not valid JSON");
  rejects(R"({"format": "something else", "version": 1})", "format");
  rejects(std::regex_replace(text, std::regex("\"version\":1"), "\"version\":2"), "version");
  rejects(std::regex_replace(text, std::regex("\"labels\":\"[SF]"), "\"labels\":\"X", std::regex_constants::format_first_only),
          "labels");
  rejects(std::regex_replace(text, std::regex("\"vertices\":\\[\\[(-?[0-9]+)"), "\"vertices\":[[0.5",
                             std::regex_constants::format_first_only),
          "region[0].vertices[0]");
  rejects(std::regex_replace(text, std::regex("\"labels\":\"[SF]+\""), "\"labels\":\"SF\"",
                             std::regex_constants::format_first_only),
          "one label per vertex");
  rejects(std::regex_replace(text, std::regex("\"sightings\":[0-9]+"), "\"sightings\":-1",
                             std::regex_constants::format_first_only),
          "small_objects[0].sightings");
  rejects(std::regex_replace(text, std::regex("\"merged\":(true|false)"), "\"merged\":3",
                             std::regex_constants::format_first_only),
          "path[0].merged");
}

TEST(ModelSvg, DrawsRegionEdgesObjectsAndPath) {
  const LayoutModel m = small_model();
  std::stringstream out;
  write_svg(m, out);
  const std::string svg = out.str();
  EXPECT_EQ(svg.rfind("<?xml", 0), 0U);
  for (const char* id : {"safe-region", "solid-edges", "free-edges", "small-objects", "transient-objects", "path"}) {
    EXPECT_NE(svg.find(std::string("id=\"") + id + "\""), std::string::npos) << id;
  }
  const auto count = [&](const std::string& what) {
    std::size_t n = 0;
    for (std::size_t p = svg.find(what); p != std::string::npos; p = svg.find(what, p + 1)) ++n;
    return n;
  };
  EXPECT_EQ(count("<circle"), m.path.size());
  EXPECT_EQ(count("<rect") - 1, m.small_objects.objects().size());  // less the background
  EXPECT_GE(count("<polyline"), 3U);
  EXPECT_NE(svg.find("</svg>"), std::string::npos);
}

TEST(LayoutConfig, TheShippedFileHoldsEveryKeyAndTheDefaults) {
  std::string error;
  const std::optional<LayoutConfig> c =
      load_layout_config(std::string(NBVSCOUT_SOURCE_DIR) + "/config/layout.yaml", error);
  ASSERT_TRUE(c) << error;
  // sensing: is config/sensing.yaml, the LMS 2xx in mm mode (R 8 m); the
  // built-in R is 12 m, the CARMEN logs' cm mode. All else is the default.
  LayoutConfig expected;
  expected.layout.sensing.max_range_m = 8.0;
  EXPECT_EQ(dump_layout_config(*c), dump_layout_config(expected));
  // Every key the loader knows is written in the file (all documented
  // there) or in the files it names.
  std::stringstream file;
  for (const char* name : {"/config/layout.yaml", "/config/sensing.yaml", "/config/robot_geometry.yaml"}) {
    std::ifstream in(std::string(NBVSCOUT_SOURCE_DIR) + name);
    file << in.rdbuf();
  }
  const std::regex key("^\\s*([a-z_]+):", std::regex::multiline);
  std::set<std::string> in_file;
  const std::string text = file.str();
  for (auto it = std::sregex_iterator(text.begin(), text.end(), key); it != std::sregex_iterator(); ++it) {
    in_file.insert((*it)[1]);
  }
  const std::string dumped = dump_layout_config(LayoutConfig{});
  std::size_t known = 0;
  for (auto it = std::sregex_iterator(dumped.begin(), dumped.end(), key); it != std::sregex_iterator(); ++it) {
    EXPECT_TRUE(in_file.count((*it)[1]) == 1) << (*it)[1];
    ++known;
  }
  EXPECT_GT(known, 50U);
}

TEST(LayoutConfig, DumpReadsBackToTheSameValues) {
  LayoutConfig c;
  c.layout.sensing.max_range_m = 7.25;
  c.layout.align.samples = 17;
  c.layout.align.use_endpoints = false;
  c.fit.epsilon_m = 0.02;
  std::string error;
  const std::optional<LayoutConfig> back = parse_layout_config(dump_layout_config(c), error);
  ASSERT_TRUE(back) << error;
  EXPECT_EQ(back->layout.sensing.max_range_m, 7.25);
  EXPECT_EQ(back->layout.align.samples, 17U);
  EXPECT_FALSE(back->layout.align.use_endpoints);
  EXPECT_EQ(back->fit.epsilon_m, 0.02);
  EXPECT_EQ(dump_layout_config(*back), dump_layout_config(c));
}

TEST(LayoutConfig, MistakesAreErrorsNotDefaults) {
  const auto error_of = [](const std::string& yaml) {
    std::string error;
    EXPECT_FALSE(parse_layout_config(yaml, error)) << yaml;
    return error;
  };
  EXPECT_NE(error_of("sensing:\n  max_rang_m: 5\n").find("sensing.max_rang_m: unknown key"), std::string::npos);
  EXPECT_NE(error_of("sensor:\n  max_range_m: 5\n").find("sensor: unknown section"), std::string::npos);
  EXPECT_NE(error_of("sensing:\n  max_range_m: five\n").find("sensing.max_range_m: expected a number, got 'five'"), std::string::npos);
  EXPECT_NE(error_of("alignment:\n  samples: -3\n").find("alignment.samples: must be in [0, 4294967295], got -3"), std::string::npos);
  EXPECT_NE(error_of("alignment:\n  samples: 2.5\n").find("alignment.samples: expected a whole number, got '2.5'"), std::string::npos);
  EXPECT_NE(error_of("sensing:\n  max_incidence_rad: 1.58\n").find("max_incidence_rad"), std::string::npos);
  EXPECT_NE(error_of("fit:\n  epsilon_m: 0\n").find("fit:"), std::string::npos);
  EXPECT_NE(error_of("sensing: [1, 2]\n").find("sensing: must be a mapping"), std::string::npos);
  EXPECT_NE(error_of("sensing:\n  fov_rad: [1]\n").find("sensing.fov_rad: expected a number, got 'a list or map'"), std::string::npos);
  EXPECT_NE(error_of("[: bad").find("YAML"), std::string::npos);
  std::string error;
  EXPECT_TRUE(parse_layout_config("", error)) << error;  // all defaults
  EXPECT_FALSE(load_layout_config("/nonexistent/layout.yaml", error));
  EXPECT_NE(error.find("cannot read"), std::string::npos);
}

}  // namespace
}  // namespace nbvscout::layout
