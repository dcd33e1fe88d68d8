// SPDX-License-Identifier: GPL-3.0-or-later
// Planar arrangement of closed oriented curves: crossings inserted as shared vertices, the
// curves split into runs (planar edges) at crossings and cusps, half-edges with the face on the
// LEFT, faces with several boundary walks, sheet counts.
#pragma once
#include <array>
#include <vector>

#include "smoothsketch/labeled_drawing.hpp"

namespace smoothsketch::labeling {

// One strand through a node: the curve, its point index there, its direction (prev -> next).
struct Pass {
  int curve = -1, index = -1;
  Vec2 dir;
  int run_in = -1, run_out = -1;
};

struct Node {
  Vec2 p;
  enum class Kind { Cusp, Crossing, Artificial } kind = Kind::Crossing;
  std::vector<Pass> passes;  // 1 for cusps and artificial vertices, 2 for crossings
};

// Segments begin .. end-1 (mod n) of one curve, between two nodes.
struct Run {
  int curve = -1, begin = -1, end = -1;  // point indices; end may be <= begin (wraps)
  int from_node = -1, to_node = -1;
  bool visible = false;
  int left_face = -1, right_face = -1;
};

struct Face {
  std::vector<int> walks;
  int sheets = 0;
  bool unbounded = false;
};

struct Arrangement {
  LabeledDrawing drawing;  // crossings inserted and listed, labels sized
  std::vector<Node> nodes;
  std::vector<Run> runs;
  std::vector<std::vector<int>> curve_runs;  // runs of each curve in order
  std::vector<std::vector<int>> walks;       // half-edges (2 r forward, 2 r + 1 backward)
  std::vector<int> walk_face;
  std::vector<Face> faces;
  int unbounded_face = -1;
  std::vector<int> node_of_point_flat;  // internal: per curve offset + index -> node or -1
  std::vector<int> curve_offset;
  int node_at(int curve, int index) const {
    return node_of_point_flat[curve_offset[curve] + index];
  }
  // Points of a run in order (begin .. end inclusive).
  std::vector<Vec2> run_points(int r) const;
};

// Throws smoothsketch::Error for non-generic input. Sheet counts may be negative (R0 is
// checked by the caller, which reports it).
// min_sine: crossings at a smaller angle (sine) are rejected as not transverse.
Arrangement build_arrangement(const LabeledDrawing& in, double min_sine = 0);

// Segment-segment crossings of all curves through a uniform grid:
// (curve a, segment i, t), (curve b, segment j, u), point.
struct SegmentCrossing {
  int ca, sa, cb, sb;
  double ta, tb;
  Vec2 p;
};
// `frame` says where a refused crossing is in the drawing's coordinates.
std::vector<SegmentCrossing> find_crossings(const std::vector<std::vector<Vec2>>& curves,
                                            const Frame& frame, double min_sine = 0);

bool point_in_polygon(const std::vector<Vec2>& poly, Vec2 p);  // crossing-number rule
int winding_number(const std::vector<Vec2>& closed_poly, Vec2 p);

}  // namespace smoothsketch::labeling
