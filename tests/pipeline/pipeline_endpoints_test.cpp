// SPDX-License-Identifier: GPL-3.0-or-later
// End to end on the corpus drawings with cusps and T-junctions: completion, paneling, the
// embedding's depth order and the surface chain together. The same bars as the closed
// drawings (pipeline_check.hpp), so a smooth, embedded, well-fitting mesh on every one.
#include <gtest/gtest.h>

#include <string>

#include "pipeline/pipeline_check.hpp"
#include "smoothsketch/sketch.hpp"

using namespace smoothsketch;
using smoothsketch::pipeline_test::check;
using smoothsketch::pipeline_test::Expect;

namespace {
Sketch corpus(const std::string& rel) {
  return read_sketch_file(std::string(SMOOTHSKETCH_TEST_DATA) + "/" + rel);
}
}  // namespace

TEST(PipelineEndpoints, BeanOneCuspOneT) { check(corpus("sketches/bean.json"), {0, 1}); }
TEST(PipelineEndpoints, SnakeCrossingItself) { check(corpus("sketches/snake.json"), {0, 1}); }
TEST(PipelineEndpoints, LegInFrontOfBody) { check(corpus("sketches/leg_front.json"), {0, 1}); }
TEST(PipelineEndpoints, TorusWithSwallowtails) {
  check(corpus("sketches/torus_swallowtail.json"), {1, 1});
}
TEST(PipelineEndpoints, BlobBehindBlob) { check(corpus("sketches/two_blobs.json"), {0, 2}); }
TEST(PipelineEndpoints, SphereBehindTorus) { check(corpus("sketches/torus_sphere.json"), {1, 2}); }
TEST(PipelineEndpoints, GeneratedBean) { check(corpus("generated/bean.json"), {0, 1}); }
TEST(PipelineEndpoints, DumbbellEndOn) { check(corpus("generated/dumbbell_endon.json"), {0, 2}); }

// The paper's chain (--surface paper): closed, of the right topology; it may intersect itself.
TEST(PipelineEndpoints, PaperSurfaceOnTheBeanIsClosedGenusZero) {
  PipelineOptions o;
  o.time_limit_seconds = 300;
  o.surface.method = SurfaceMethod::Paper;
  const PipelineResult r = run_pipeline(corpus("sketches/bean.json"), o);
  EXPECT_TRUE(test_common::is_closed_surface(r.mesh, test_common::genus(0)));
  EXPECT_GT(r.surface.spring_steps, 0);
}
