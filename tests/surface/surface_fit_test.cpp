// SPDX-License-Identifier: GPL-3.0-or-later
// The bar, measured by the project's own fit report, on hand-built embeddings whose
// drawings are known: IoU, contour distance, dihedral p99, roundness, no self-intersection.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>

#include "smoothsketch/eval.hpp"
#include "smoothsketch/mesh_io.hpp"
#include "smoothsketch/surface.hpp"
#include "surface/embedding_fixtures.hpp"

namespace smoothsketch {
namespace {

// A closed circle stroke in screen coordinates (y down) drawn counter-clockwise on screen.
Stroke circle(double cx, double cy, double r, bool ccw = true, int n = 128) {
  Stroke s;
  s.closed = true;
  for (int k = 0; k < n; ++k) {
    const double a = 2 * M_PI * k / n * (ccw ? 1 : -1);
    s.points.push_back({cx + r * std::cos(a), -(cy + r * std::sin(a))});
  }
  return s;
}

void expect_bar(const Sketch& sketch, const TriMesh& mesh, int components, int genus,
                const char* name, double max_dihedral_p99 = 20.0) {
  if (const char* dir = std::getenv("SMOOTHSKETCH_DUMP")) {
    write_mesh(mesh, std::string(dir) + "/" + name + ".ply");
    render_png(mesh, &sketch, std::string(dir) + "/" + name + ".png");
  }
  const FitReport r = evaluate_fit(sketch, mesh);
  SCOPED_TRACE(name);
  EXPECT_TRUE(r.topology.closed());
  EXPECT_TRUE(r.topology.edge_manifold());
  EXPECT_GT(r.topology.signed_volume, 0);
  EXPECT_EQ(r.topology.components, components);
  EXPECT_EQ(r.topology.genus, genus);
  EXPECT_EQ(r.self_intersections, 0);
  EXPECT_GE(r.iou, 0.97);
  EXPECT_LE(r.drawing_to_mesh.p95, 0.01);
  EXPECT_LE(r.mesh_to_drawing.p95, 0.01);
  EXPECT_LE(r.dihedral_p99, max_dihedral_p99);
  EXPECT_GE(r.roundness, 0.5);
  EXPECT_LE(r.roundness, 4.0);
  std::printf("%s: iou %.4f d2m p95 %.5f m2d p95 %.5f dihedral p99 %.1f roundness %.2f faces %zu\n",
              name, r.iou, r.drawing_to_mesh.p95, r.mesh_to_drawing.p95, r.dihedral_p99,
              r.roundness, mesh.faces.size());
}

TEST(SurfaceFit, Sphere) {
  Sketch s;
  s.strokes = {circle(0, 0, 0.9)};
  expect_bar(s, smooth_surface(fixtures::sphere(0.9, 0.05)), 1, 0, "sphere");
}

TEST(SurfaceFit, SmallSphere) {
  Sketch s;
  s.strokes = {circle(0.2, 0.1, 0.25)};
  // Only 5 embedding edges across: the remesher's per-patch target follows the radius.
  expect_bar(s, smooth_surface(fixtures::sphere(0.25, 0.05, {0.2, 0.1})), 1, 0, "small_sphere");
}

TEST(SurfaceFit, FrontTorus) {
  Sketch s;
  s.strokes = {circle(0, 0, 0.9), circle(0, 0, 0.35, false)};
  expect_bar(s, smooth_surface(fixtures::front_torus(0.35, 0.9, 0.05)), 1, 1, "torus");
}

TEST(SurfaceFit, StackedSpheres) {
  Sketch s;
  s.strokes = {circle(0, 0, 0.9), circle(0, 0, 0.4)};
  expect_bar(s, smooth_surface(fixtures::stacked_spheres(0.4, 0.9, 0.05)), 2, 0, "stacked");
}

}  // namespace
}  // namespace smoothsketch
