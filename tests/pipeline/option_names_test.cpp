// SPDX-License-Identifier: GPL-3.0-or-later
// Library messages name options by their library names; the apps say them in their own terms.
#include <gtest/gtest.h>

#include <string>

#include "smoothsketch/error.hpp"
#include "smoothsketch/option_names.hpp"
#include "smoothsketch/pipeline.hpp"
#include "smoothsketch/sketch.hpp"

using namespace smoothsketch;

TEST(OptionNames, EachAppSaysTheOptionItsWay) {
  const std::string hint =
      "lower SurfaceOptions::resolution or raise PipelineLimits::max_triangles";
  EXPECT_EQ(in_app_terms(hint, OptionWording::CommandLine),
            "lower --resolution or raise --max-triangles");
  // The web API has a resolution parameter but no triangle limit a request could raise.
  EXPECT_EQ(in_app_terms(hint, OptionWording::WebApi),
            "lower resolution or raise PipelineLimits::max_triangles");
  EXPECT_EQ(in_app_terms(hint, OptionWording::Python), "lower resolution or raise max_triangles");
  EXPECT_EQ(in_app_terms("nothing to say", OptionWording::CommandLine), "nothing to say");
}

TEST(OptionNames, LibraryLimitMessagesNameNoCommandLineFlag) {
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
