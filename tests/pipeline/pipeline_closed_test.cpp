// SPDX-License-Identifier: GPL-3.0-or-later
// End to end on drawings made only of closed contours: the same PanelComplex path that
// cusps and T-junctions use. Asserts the properties users judge the mesh by.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "common/closed_surface.hpp"
#include "pipeline/pipeline_check.hpp"
#include "smoothsketch/pipeline.hpp"
#include "smoothsketch/sketch.hpp"

using namespace smoothsketch;
using smoothsketch::pipeline_test::check;
using smoothsketch::pipeline_test::Expect;

namespace {
std::string data(const std::string& rel) { return std::string(SMOOTHSKETCH_TEST_DATA) + "/" + rel; }

Sketch circle(double cx, double cy, double r, bool ccw, int n = 64) {
  Sketch s;
  Stroke st;
  st.closed = true;
  for (int i = 0; i < n; ++i) {
    const double a =
        2 * M_PI * i / n * (ccw ? -1 : 1);  // screen y is down: ccw as seen = negative angle
    st.points.push_back({cx + r * std::cos(a), cy + r * std::sin(a)});
  }
  s.strokes.push_back(st);
  return s;
}
Sketch merged(Sketch a, const Sketch& b) {
  a.strokes.insert(a.strokes.end(), b.strokes.begin(), b.strokes.end());
  return a;
}

}  // namespace

TEST(PipelineClosed, CircleBecomesOneSphere) { check(circle(200, 200, 100, true), {0, 1}); }

TEST(PipelineClosed, FrontTorusHasGenusOne) {
  check(merged(circle(200, 200, 100, true), circle(200, 200, 40, false)), {1, 1});
}

TEST(PipelineClosed, DisjointShapesAreSeparateComponents) {
  check(merged(circle(100, 100, 50, true), circle(300, 100, 60, true)), {0, 2});
}

TEST(PipelineClosed, SmallShapeInFrontOfLargerOne) {
  // A circle inside a circle is first a hole (one body), then a part in front; drawn the same
  // way round and taken as drawn, a part in front.
  const Sketch s = merged(circle(200, 200, 120, true), circle(220, 180, 40, true));
  check(s, {1, 1});
  PipelineOptions second;
  second.alternative = 1;
  check(s, {0, 2}, second);
  PipelineOptions as_drawn;
  as_drawn.prepare.orient = PrepareOptions::Orient::AsDrawn;
  check(s, {0, 2}, as_drawn);
}

TEST(PipelineClosed, RingInsideRing) {
  Sketch s = merged(circle(200, 200, 150, true), circle(200, 200, 110, false));
  s = merged(s, merged(circle(200, 200, 80, true), circle(200, 200, 40, false)));
  check(s, {2, 2});
}

TEST(PipelineClosed, CorpusDrawings) {
  struct Case {
    const char* file;
    Expect e;
  };
  for (const Case& c :
       {Case{"sketches/circle.json", {0, 1}}, Case{"sketches/torus_front.json", {1, 1}},
        Case{"generated/peanut.json", {0, 1}}, Case{"generated/genus2_front.json", {2, 1}},
        Case{"generated/body_one_leg.json", {0, 1}}, Case{"generated/torus_tilted.json", {1, 1}}}) {
    SCOPED_TRACE(c.file);
    check(read_sketch_file(data(c.file)), c.e);
  }
}

TEST(PipelineClosed, TinyShapeBesideABigOne) {
  // Each body is meshed at its own size: the big sphere does not make the small one coarse.
  check(merged(circle(200, 200, 150, true), circle(420, 200, 8, true)), {0, 2});
}

TEST(PipelineClosed, FaceBudgetBoundsTheMesh) {
  // Past the budget every target edge grows alike: fewer faces, the same surface.
  const Sketch s = merged(circle(200, 200, 150, true), circle(420, 200, 8, true));
  PipelineOptions options;
  options.time_limit_seconds = 300;
  const size_t full = run_pipeline(s, options).mesh.faces.size();
  options.surface.face_budget = 2000;
  const PipelineResult r = run_pipeline(s, options);
  EXPECT_GT(full, 5000u);
  EXPECT_LT(r.mesh.faces.size(), 4000u);
  EXPECT_TRUE(test_common::is_closed_surface(r.mesh, test_common::components(2)));
}
