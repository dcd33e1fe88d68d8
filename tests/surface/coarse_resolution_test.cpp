// SPDX-License-Identifier: GPL-3.0-or-later
// A coarser resolution meshes the same shape coarser: the depths do not swell and the mesh
// stays embedded without undoing its smoothing (the web app previews at a capped resolution).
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
  double depth = 0;  // the mesh's extent in z
  double p99 = 0;    // the 99th percentile of the angles between neighbouring faces
};

Meshed mesh_at(const Sketch& sketch, double resolution) {
  PipelineOptions o;
  o.time_limit_seconds = 300;
  o.surface.resolution = resolution;
  Meshed m{run_pipeline(sketch, o)};
  double lo = 1e300, hi = -1e300;
  for (const Vec3& v : m.r.mesh.vertices) {
    lo = std::min(lo, v[2]);
    hi = std::max(hi, v[2]);
  }
  m.depth = hi - lo;
  const surface::EdgeTable edges = surface::edge_table(m.r.mesh);
  std::vector<double> angles;
  for (const auto& f : edges.edge_faces)
    angles.push_back(fixtures::face_angle(m.r.mesh, f[0], f[1]));
  const auto at = angles.begin() + static_cast<std::ptrdiff_t>(0.99 * (angles.size() - 1));
  std::nth_element(angles.begin(), at, angles.end());
  m.p99 = *at;
  return m;
}

TEST(CoarseResolution, TorusBehindSphereKeepsItsShapeAtHalfResolution) {
  const Sketch sketch =
      read_sketch_file(std::string(SMOOTHSKETCH_TEST_DATA) + "/sketches/torus_sphere.json");
  const Meshed full = mesh_at(sketch, 1.0), half = mesh_at(sketch, 0.5);
  // Built on an embedding and stack gaps coarsened with the output, the lift's depths grew
  // 5x and 624 vertices were reverted (dihedral p99 107).
  fixtures::expect_sound_surface(half.r, 1, 2);
  EXPECT_LT(half.depth, 1.1 * full.depth);
  EXPECT_LT(half.p99, 25);
  EXPECT_LT(half.r.mesh.faces.size(), full.r.mesh.faces.size() / 2);
}

}  // namespace
}  // namespace smoothsketch
