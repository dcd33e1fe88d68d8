// SPDX-License-Identifier: GPL-3.0-or-later
// The exact planar arrangement of the drawing's segments (CGAL Arrangement_2 over Epeck),
// exported as plain index-based types so no CGAL header leaks out of exact_segments.cpp.
#pragma once
#include <array>
#include <vector>

#include "smoothsketch/geometry.hpp"

namespace smoothsketch::arrangement_detail {

struct ArrHalfedge {
  int source = -1, target = -1;  // arrangement vertices
  int twin = -1, next = -1;      // next along the face boundary (face on the left)
  int face = -1;
  int segment = -1;    // input segment it lies on
  bool along = false;  // runs in the input segment's direction
};

struct ArrVertex {
  Vec2 point;                 // rounded to double
  std::vector<int> outgoing;  // outgoing half-edges in counter-clockwise order
};

struct ArrFace {
  bool unbounded = false;
  std::vector<int> ccbs;  // one half-edge per boundary cycle (outer first if bounded)
};

struct SegmentArrangement {
  std::vector<ArrVertex> vertices;
  std::vector<ArrHalfedge> halfedges;
  std::vector<ArrFace> faces;
  std::vector<int> point_vertex;                 // per input point
  std::vector<std::vector<int>> segment_pieces;  // per input segment: its half-edges, in order
};

// Segments are pairs of point indices, directed; they must not overlap (throws
// smoothsketch::Error saying where, in `frame`'s drawing coordinates, otherwise).
SegmentArrangement arrange_segments(const std::vector<Vec2>& points,
                                    const std::vector<std::array<int, 2>>& segments,
                                    const Frame& frame);

}  // namespace smoothsketch::arrangement_detail
