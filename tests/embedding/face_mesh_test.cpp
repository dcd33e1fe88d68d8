// SPDX-License-Identifier: GPL-3.0-or-later
// The planar mesher's strict mode (used over thinned contours): segments that CGAL would split
// at another point, or two segments over the same two points, are refused, not meshed wrongly.
#include <gtest/gtest.h>

#include "embedding/face_mesh.hpp"
#include "smoothsketch/error.hpp"

using namespace smoothsketch;
using embedding::mesh_regions;
using embedding::MeshInput;

namespace {
// A unit square, counter-clockwise, meshed inside.
MeshInput square() {
  MeshInput in;
  in.points = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  for (int i = 0; i < 4; ++i) {
    in.segments.push_back({i, (i + 1) % 4});
    in.meshed.push_back({true, false});
  }
  in.max_edge = 0.5;
  return in;
}
}  // namespace

TEST(FaceMesh, StrictModeMeshesAPlainDrawing) {
  MeshInput in = square();
  in.segments_must_be_edges = true;
  EXPECT_FALSE(mesh_regions(in).triangles.empty());
}

TEST(FaceMesh, StrictModeRefusesASegmentThroughAnotherPoint) {
  MeshInput in = square();
  in.points.push_back({0.5, 0.0});  // on the bottom side, of another (open) contour
  in.points.push_back({0.5, 0.5});
  in.segments.push_back({4, 5});
  in.meshed.push_back({true, true});
  EXPECT_NO_THROW(mesh_regions(in));  // as before: CGAL splits the side there
  in.segments_must_be_edges = true;
  EXPECT_THROW(mesh_regions(in), Error);
}

TEST(FaceMesh, StrictModeRefusesTwoSegmentsOverTheSamePoints) {
  MeshInput in = square();
  in.segments.push_back({2, 1});  // a second contour thinned onto the right side
  in.meshed.push_back({false, true});
  in.segments_must_be_edges = true;
  EXPECT_THROW(mesh_regions(in), Error);
}
