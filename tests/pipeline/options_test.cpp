// SPDX-License-Identifier: GPL-3.0-or-later
// One option table for both apps; library messages name options by their library names.
#include <gtest/gtest.h>

#include <set>
#include <string>

#include "smoothsketch/error.hpp"
#include "smoothsketch/options.hpp"
#include "smoothsketch/pipeline.hpp"
#include "smoothsketch/sketch.hpp"

using namespace smoothsketch;

TEST(Options, DefaultsAreTheLibrarysAndInRange) {
  const PipelineOptions library;
  EXPECT_DOUBLE_EQ(pipeline_option_spec("resolution").default_number(), library.surface.resolution);
  EXPECT_DOUBLE_EQ(pipeline_option_spec("max_triangles").default_number(),
                   double(library.limits.max_triangles));
  EXPECT_EQ(pipeline_option_spec("orient").default_choice(), "infer");
  std::set<std::string> names;
  for (const OptionSpec& s : pipeline_option_specs()) {
    EXPECT_TRUE(names.insert(s.name).second) << s.name << " twice";
    if (s.is_choice()) {
      PipelineOptions o;
      EXPECT_TRUE(s.set_choice(o, s.default_choice())) << s.name;
      EXPECT_FALSE(s.set_choice(o, "no such choice")) << s.name;
    } else {
      EXPECT_LE(s.min, s.default_number()) << s.name;
      EXPECT_GE(s.max, s.default_number()) << s.name;
    }
  }
  EXPECT_THROW(pipeline_option_spec("no_such_option"), std::out_of_range);
}

TEST(Options, EveryAlternativeInRangeIsOneTheCompletionCanList) {
  const OptionSpec& s = pipeline_option_spec("alternative");
  EXPECT_EQ(s.min, 0);
  EXPECT_EQ(s.max + 1, CompletionOptions{}.max_alternatives);
}

TEST(Options, SettingAnOptionSetsItsField) {
  PipelineOptions o;
  pipeline_option_spec("inflation").set_number(o, 2.5);
  pipeline_option_spec("max_points").set_number(o, 1234);
  pipeline_option_spec("surface").set_choice(o, "paper");
  EXPECT_DOUBLE_EQ(o.surface.inflation, 2.5);
  EXPECT_EQ(o.limits.max_points, 1234u);
  EXPECT_EQ(o.prepare.max_total_points, 1234u);  // one limit, checked where it applies
  EXPECT_EQ(o.surface.method, SurfaceMethod::Paper);
}

TEST(Options, EachAppSaysTheOptionItsWay) {
  const std::string hint =
      "lower SurfaceOptions::resolution or raise PipelineLimits::max_triangles";
  auto web = [](const OptionSpec& s) { return s.web_api ? s.name : ""; };
  // The web API has a resolution parameter but no triangle limit a request could raise.
  EXPECT_EQ(in_app_terms(hint, web), "lower resolution or raise PipelineLimits::max_triangles");
  EXPECT_EQ(in_app_terms(hint, [](const OptionSpec& s) { return "<" + s.name + ">"; }),
            "lower <resolution> or raise <max_triangles>");
  EXPECT_EQ(in_app_terms("nothing to say", web), "nothing to say");
}

TEST(Options, LibraryLimitMessagesNameNoCommandLineFlag) {
  PipelineOptions options;
  options.time_limit_seconds = 300;  // sanitizer builds are slow
  options.limits.max_triangles = 10;
  const Sketch bean = read_sketch_file(std::string(SMOOTHSKETCH_TEST_DATA) + "/sketches/bean.json");
  try {
    run_pipeline(bean, options);
    FAIL() << "10 triangles cannot hold the bean";
  } catch (const LimitError& e) {
    EXPECT_NE(std::string(e.hint()).find("PipelineLimits::max_triangles"), std::string::npos)
        << e.what();
    EXPECT_EQ(std::string(e.what()).find("--"), std::string::npos) << e.what();
  }
}
