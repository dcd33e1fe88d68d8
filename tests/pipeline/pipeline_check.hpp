// SPDX-License-Identifier: GPL-3.0-or-later
// The properties users judge a mesh by, asserted end to end (shared by the pipeline tests).
#pragma once
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "common/closed_surface.hpp"
#include "smoothsketch/eval.hpp"
#include "smoothsketch/mesh_topology.hpp"
#include "smoothsketch/pipeline.hpp"
#include "smoothsketch/self_intersections.hpp"

namespace smoothsketch::pipeline_test {

struct Expect {
  int genus, components;
};

inline void check(const Sketch& sketch, Expect e, PipelineOptions options = {}) {
  // Geometry, not speed, is under test here (sanitizer builds run several times slower);
  // the program's own time limit has tests of its own.
  options.time_limit_seconds = 300;
  const PipelineResult r = run_pipeline(sketch, options);
  EXPECT_TRUE(test_common::is_closed_surface(r.mesh, test_common::genus(e.genus, e.components)));
  EXPECT_EQ(r.panels.euler_characteristic, mesh_topology(r.mesh).euler_characteristic);
  EXPECT_TRUE(self_intersecting_pairs(r.mesh, 1).empty());
  // Embedded by construction, not by undoing the smoothing somewhere.
  EXPECT_FALSE(r.surface.fell_back);
  EXPECT_FALSE(r.surface.remesh_failed);
  EXPECT_EQ(r.surface.reverted_vertices, 0);
  // The fit users judge: silhouette and visible contours match the drawing, not a pancake.
  EvalOptions eo;
  eo.self_intersections = false;
  eo.raster = 384;
  const FitReport fit = evaluate_fit(drawing_as_used(r.prepared), r.mesh, eo);  // as the apps do
  EXPECT_GE(fit.iou, 0.97);
  EXPECT_LE(fit.drawing_to_mesh.p95, 0.01);
  EXPECT_LE(fit.mesh_to_drawing.p95, 0.01);
  EXPECT_LE(fit.dihedral_p99, 20.0) << "the smoothness bar (docs/pipeline.md)";
  EXPECT_GE(fit.roundness, 0.5);
  EXPECT_LE(fit.roundness, 4.0);
  // Output frame: every vertex projects inside the drawing's bounding box (x, -y).
  double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
  for (const Stroke& s : sketch.strokes)
    for (Vec2 p : s.points) {
      x0 = std::min(x0, p.x);
      x1 = std::max(x1, p.x);
      y0 = std::min(y0, p.y);
      y1 = std::max(y1, p.y);
    }
  const double tol = 0.02 * std::hypot(x1 - x0, y1 - y0);
  for (const Vec3& v : r.mesh.vertices) {
    ASSERT_GE(v[0], x0 - tol);
    ASSERT_LE(v[0], x1 + tol);
    ASSERT_GE(-v[1], y0 - tol);
    ASSERT_LE(-v[1], y1 + tol);
  }
}
}  // namespace smoothsketch::pipeline_test
