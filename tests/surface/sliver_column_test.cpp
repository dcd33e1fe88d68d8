// SPDX-License-Identifier: GPL-3.0-or-later
// Steep sheets beside a visible fold near a T-junction: the remesher's single splits left
// columns of needles from one vertex down the sheet (every half leaned across the surface, the
// next needle lying along it), and smoothing folded them into creases. The needles are split
// together as a fan.
#include <gtest/gtest.h>

#include <string>

#include "smoothsketch/mesh_topology.hpp"
#include "smoothsketch/pipeline.hpp"
#include "smoothsketch/sketch.hpp"
#include "surface/face_angles.hpp"
#include "surface/surface_steps.hpp"

namespace smoothsketch {
namespace {

// The largest angle between neighbouring faces of the default mesh, in degrees.
double worst_crease(const std::string& file) {
  PipelineOptions o;
  o.time_limit_seconds = 300;
  const PipelineResult r =
      run_pipeline(read_sketch_file(std::string(SMOOTHSKETCH_TEST_DATA) + file), o);
  const MeshTopology t = mesh_topology(r.mesh);
  EXPECT_TRUE(t.closed() && t.edge_manifold() && t.oriented());
  EXPECT_FALSE(r.surface.fell_back);
  EXPECT_EQ(r.surface.reverted_vertices, 0);
  return fixtures::worst_face_angle(r.mesh, surface::edge_table(r.mesh).edge_faces);
}

// With the needles split one at a time: 157, 91 and 72 degrees.
TEST(SliverColumn, TorusHoleEndsAreNotPinched) {
  EXPECT_LT(worst_crease("/sketches/torus_swallowtail.json"), 90);
}
TEST(SliverColumn, TorusRimBesideATJunctionIsNotCreased) {
  EXPECT_LT(worst_crease("/real/torus_06.json"), 60);
}
TEST(SliverColumn, LeggedBodyAtATJunctionIsNotCreased) {
  EXPECT_LT(worst_crease("/real/legged_07.json"), 60);
}

}  // namespace
}  // namespace smoothsketch
