// SPDX-License-Identifier: GPL-3.0-or-later
// A thin tube's round cap: the embedding puts a fan of needles from one vertex to the finely
// sampled fold across it, and the remesher must split them down to the cap's tight radius.
#include <gtest/gtest.h>

#include <cmath>

#include "smoothsketch/mesh_topology.hpp"
#include "smoothsketch/pipeline.hpp"
#include "smoothsketch/sketch.hpp"
#include "surface/face_angles.hpp"
#include "surface/surface_steps.hpp"

namespace smoothsketch {
namespace {

// A stadium (two half circles of radius r joined by straight sides of length 2 half_length),
// counter-clockwise on screen.
Sketch capsule(double r, double half_length) {
  Stroke s;
  s.closed = true;
  constexpr int n = 40;
  constexpr double pi = 3.14159265358979323846;
  for (int side = 0; side < 2; ++side)
    for (int i = 0; i <= n; ++i) {
      const double t = pi * (side - 0.5 + static_cast<double>(i) / n);
      const double cx = side == 0 ? half_length : -half_length;
      s.points.push_back({400 + cx + r * std::cos(t), 300 + r * std::sin(t)});
    }
  return Sketch{{s}};
}

TEST(ThinCap, TubeCapsAreRoundNotCreased) {
  PipelineOptions o;
  o.time_limit_seconds = 300;
  const PipelineResult r = run_pipeline(capsule(20, 150), o);
  const MeshTopology t = mesh_topology(r.mesh);
  ASSERT_TRUE(t.closed() && t.edge_manifold() && t.oriented());
  EXPECT_EQ(t.genus, 0);
  EXPECT_FALSE(r.surface.fell_back);
  EXPECT_EQ(r.surface.reverted_vertices, 0);
  const double worst = fixtures::worst_face_angle(r.mesh, surface::edge_table(r.mesh).edge_faces);
  // The needles' splits were refused one at a time (each half stood across the cap), and
  // smoothing creased the long faces left: 63 degrees.
  EXPECT_LT(worst, 25);
}

}  // namespace
}  // namespace smoothsketch
