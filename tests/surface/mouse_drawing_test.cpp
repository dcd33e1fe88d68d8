// SPDX-License-Identifier: GPL-3.0-or-later
// A drawing in a mouse's integer pixels is the same shape as the clean drawing: the rounding
// next to its T-junctions must not throw a leg back (the depth order's stack gaps and the
// thin-plate base's bounds are continuous in what the rounding moves).
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "smoothsketch/pipeline.hpp"
#include "smoothsketch/sketch.hpp"
#include "surface/face_angles.hpp"
#include "surface/sound_surface.hpp"
#include "surface/surface_steps.hpp"

namespace smoothsketch {
namespace {

struct Meshed {
  PipelineResult r;
  double depth = 0, width = 0;  // the mesh's extent in z and in x
  double worst = 0;             // the largest angle between neighbouring faces, degrees
};

Meshed mesh_of(const std::string& name) {
  PipelineOptions o;
  o.time_limit_seconds = 300;
  Meshed m{
      run_pipeline(read_sketch_file(std::string(SMOOTHSKETCH_TEST_DATA) + "/real/" + name), o)};
  double zlo = 1e300, zhi = -1e300, xlo = 1e300, xhi = -1e300;
  for (const Vec3& v : m.r.mesh.vertices) {
    zlo = std::min(zlo, v[2]);
    zhi = std::max(zhi, v[2]);
    xlo = std::min(xlo, v[0]);
    xhi = std::max(xhi, v[0]);
  }
  m.depth = zhi - zlo;
  m.width = xhi - xlo;
  const surface::EdgeTable edges = surface::edge_table(m.r.mesh);
  for (const auto& f : edges.edge_faces)
    m.worst = std::max(m.worst, fixtures::face_angle(m.r.mesh, f[0], f[1]));
  return m;
}

TEST(MouseDrawing, FourLeggedBodyInIntegerPixelsKeepsTheCleanDrawingsDepth) {
  const Meshed clean = mesh_of("legs_overlap_c.json"), mouse = mesh_of("legs_overlap_c_mouse.json");
  // Stiff pairs beside a T-junction (a sheet vertex a hair from its fold held a fixed gap
  // from it) tilted the base: a leg thrown 3.6 drawing widths back, 24 vertices reverted,
  // worst crease 180 degrees.
  fixtures::expect_sound_surface(mouse.r, 0, 1);
  EXPECT_LT(mouse.depth, 1.2 * clean.depth);
  EXPECT_LT(mouse.depth, mouse.width);
  EXPECT_LT(mouse.worst, 120);
}

}  // namespace
}  // namespace smoothsketch
