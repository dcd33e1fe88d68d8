// End to end on drawings made only of closed contours: the same PanelComplex path that
// cusps and T-junctions use. Asserts the properties users judge the mesh by.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "smoothsketch/eval.hpp"
#include "smoothsketch/mesh_topology.hpp"
#include "smoothsketch/pipeline.hpp"
#include "smoothsketch/self_intersections.hpp"
#include "smoothsketch/sketch.hpp"

using namespace smoothsketch;

namespace {
std::string data(const std::string& rel) { return std::string(SMOOTHSKETCH_TEST_DATA) + "/" + rel; }

Sketch circle(double cx, double cy, double r, bool ccw, int n = 64) {
  Sketch s;
  Stroke st;
  st.closed = true;
  for (int i = 0; i < n; ++i) {
    const double a = 2 * M_PI * i / n * (ccw ? -1 : 1);  // screen y is down: ccw as seen = negative angle
    st.points.push_back({cx + r * std::cos(a), cy + r * std::sin(a)});
  }
  s.strokes.push_back(st);
  return s;
}
Sketch merged(Sketch a, const Sketch& b) {
  a.strokes.insert(a.strokes.end(), b.strokes.begin(), b.strokes.end());
  return a;
}

struct Expect {
  int genus, components;
};

void check(const Sketch& sketch, Expect e) {
  // Geometry, not speed, is under test here (sanitizer builds run several times slower);
  // the program's own time limit has tests of its own.
  PipelineOptions options;
  options.time_limit_seconds = 300;
  const PipelineResult r = run_pipeline(sketch, options);
  const MeshTopology t = mesh_topology(r.mesh);
  EXPECT_TRUE(t.closed());
  EXPECT_TRUE(t.edge_manifold());
  EXPECT_TRUE(t.oriented());
  EXPECT_GT(t.signed_volume, 0) << "normals must point outward";
  EXPECT_EQ(t.genus, e.genus);
  EXPECT_EQ(t.components, e.components);
  EXPECT_EQ(r.panels.euler_characteristic, t.euler_characteristic);
  EXPECT_TRUE(self_intersecting_pairs(r.mesh, 1).empty());
  // The fit users judge: silhouette and visible contours match the drawing, not a pancake.
  EvalOptions eo;
  eo.self_intersections = false;
  eo.raster = 384;
  const FitReport fit = evaluate_fit(sketch, r.mesh, eo);
  EXPECT_GE(fit.iou, 0.97);
  EXPECT_LE(fit.drawing_to_mesh.p95, 0.01);
  EXPECT_LE(fit.mesh_to_drawing.p95, 0.01);
  EXPECT_GE(fit.roundness, 0.5);
  EXPECT_LE(fit.roundness, 4.0);
  // Output frame: every vertex projects inside the drawing's bounding box (x, -y).
  double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
  for (const Stroke& s : sketch.strokes)
    for (Vec2 p : s.points) x0 = std::min(x0, p.x), x1 = std::max(x1, p.x), y0 = std::min(y0, p.y), y1 = std::max(y1, p.y);
  const double tol = 0.02 * std::hypot(x1 - x0, y1 - y0);
  for (const Vec3& v : r.mesh.vertices) {
    ASSERT_GE(v[0], x0 - tol);
    ASSERT_LE(v[0], x1 + tol);
    ASSERT_GE(-v[1], y0 - tol);
    ASSERT_LE(-v[1], y1 + tol);
  }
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
  check(merged(circle(200, 200, 120, true), circle(220, 180, 40, true)), {0, 2});
}

TEST(PipelineClosed, RingInsideRing) {
  Sketch s = merged(circle(200, 200, 150, true), circle(200, 200, 110, false));
  s = merged(s, merged(circle(200, 200, 80, true), circle(200, 200, 40, false)));
  check(s, {2, 2});
}

TEST(PipelineClosed, CorpusDrawings) {
  struct Case { const char* file; Expect e; };
  for (const Case& c : {Case{"sketches/circle.json", {0, 1}}, Case{"sketches/torus_front.json", {1, 1}},
                        Case{"generated/peanut.json", {0, 1}}, Case{"generated/genus2_front.json", {2, 1}},
                        Case{"generated/body_one_leg.json", {0, 1}}, Case{"generated/torus_tilted.json", {1, 1}}}) {
    SCOPED_TRACE(c.file);
    check(read_sketch_file(data(c.file)), c.e);
  }
}
