// SPDX-License-Identifier: GPL-3.0-or-later
// The greedy beam search against an exhaustive one: on drawings of up to 10 endpoints, every
// pairing of stroke ends with every path option labeled, the best consistent configuration is
// the one the default search returns.
#include <gtest/gtest.h>

#include <string>

#include "smoothsketch/completion.hpp"

namespace smoothsketch {
namespace {

class ExhaustiveSearch : public ::testing::TestWithParam<const char*> {};

TEST_P(ExhaustiveSearch, BeamFindsTheExhaustiveMinimum) {
  const PreparedSketch ps =
      prepare_sketch(read_sketch_file(std::string(SMOOTHSKETCH_TEST_DATA) + "/" + GetParam()));
  ASSERT_GT(ps.endpoints.size(), 0u);
  ASSERT_LE(ps.endpoints.size(), 10u);
  const Completion greedy = complete_drawing(ps);
  CompletionOptions all;
  all.keep_configurations = 1 << 20;  // wider than the number of configurations
  all.candidates_per_endpoint = 1000;
  const Completion exhaustive = complete_drawing(ps, all);
  ASSERT_FALSE(greedy.alternatives.empty());
  ASSERT_FALSE(exhaustive.alternatives.empty());
  EXPECT_GE(exhaustive.configurations_checked, greedy.configurations_checked);
  EXPECT_NEAR(greedy.alternatives[0].score, exhaustive.alternatives[0].score, 1e-9);
  EXPECT_EQ(greedy.alternatives[0].genus, exhaustive.alternatives[0].genus);
  EXPECT_EQ(greedy.alternatives[0].components, exhaustive.alternatives[0].components);
}

INSTANTIATE_TEST_SUITE_P(
    Drawings, ExhaustiveSearch,
    ::testing::Values("sketches/bean.json", "sketches/snake.json", "sketches/leg_front.json",
                      "sketches/torus_swallowtail.json", "sketches/two_blobs.json",
                      "sketches/torus_sphere.json", "generated/dumbbell_endon.json",
                      "real/legs_overlap_a.json", "real/legs_overlap_c.json", "real/legged_05.json",
                      "real/twoparts_00.json", "real/head_01.json"));

}  // namespace
}  // namespace smoothsketch
