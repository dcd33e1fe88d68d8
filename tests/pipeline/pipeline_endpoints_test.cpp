// SPDX-License-Identifier: GPL-3.0-or-later
// End to end on the corpus drawings with cusps and T-junctions: completion, paneling, the
// embedding's depth order and the surface chain together. The same bars as the closed
// drawings (pipeline_check.hpp), so a smooth, embedded, well-fitting mesh on every one.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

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

// The paper's chain relaxes to a balance that stays on the drawing: on a thin tube (the snake)
// every vertex lies over the drawn band, near its strokes. A pressure past the widest part's
// balance swells it into balls far outside the outline (0.2 of the drawing's diagonal away).
TEST(PipelineEndpoints, PaperSurfaceOnATubeStaysOverTheDrawing) {
  const Sketch sketch = corpus("sketches/snake.json");
  PipelineOptions o;
  o.time_limit_seconds = 300;
  o.surface.method = SurfaceMethod::Paper;
  const PipelineResult r = run_pipeline(sketch, o);
  std::vector<Vec2> drawn;  // in the output frame, (x, -y_screen)
  for (const Stroke& s : sketch.strokes)
    for (const Vec2& p : s.points) drawn.push_back({p.x, -p.y});
  Vec2 lo = drawn.front(), hi = drawn.front();
  for (const Vec2& p : drawn) {
    lo = {std::min(lo.x, p.x), std::min(lo.y, p.y)};
    hi = {std::max(hi.x, p.x), std::max(hi.y, p.y)};
  }
  const double diagonal = std::hypot(hi.x - lo.x, hi.y - lo.y);
  double farthest = 0;
  for (const Vec3& v : r.mesh.vertices) {
    double nearest = std::numeric_limits<double>::infinity();
    for (const Vec2& p : drawn) nearest = std::min(nearest, std::hypot(v[0] - p.x, v[1] - p.y));
    farthest = std::max(farthest, nearest);
  }
  EXPECT_LT(farthest, 0.05 * diagonal);
  EXPECT_EQ(mesh_topology(r.mesh).genus, 0);
}
