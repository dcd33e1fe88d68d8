// SPDX-License-Identifier: GPL-3.0-or-later
// The planar arrangement of a completed drawing's curves (docs/design.md 4.1): vertices at
// crossings, cusps and one artificial vertex per loop with neither; edges the curve pieces
// between them; faces with their boundary walks and sheet counts. The labeling searches labels
// on it and the paneling glues panels over it; two builders make it (docs/design.md 9).
#pragma once
#include <utility>
#include <vector>

#include "smoothsketch/labeled_drawing.hpp"

namespace smoothsketch {

struct PlanarVertex {
  Vec2 position;
  enum class Kind { Regular, Cusp, Crossing, Artificial, Extra } kind = Kind::Regular;
};

// Planar half-edges are numbered 2e (along edge e, face = its left face) and 2e+1 (against it,
// face = its right face); each has its face on the left.
inline int halfedge_edge(int h) { return h / 2; }
inline bool halfedge_forward(int h) { return h % 2 == 0; }

struct PlanarEdge {
  int from = -1, to = -1;      // planar vertices, in the contour's direction
  std::vector<Vec2> polyline;  // from .. to, inclusive
  int label = 0;               // Huffman label d
  bool visible = false;
  int curve = -1;                       // LabeledDrawing curve it lies on
  int left_face = -1, right_face = -1;  // left face has n+2 sheets, right face n
};

struct PlanarFace {
  // Boundary walks (outer first for bounded faces), each a cycle of planar half-edges walked
  // with the face on the left.
  std::vector<std::vector<int>> boundary;
  int sheets = 0;  // n(R) = 2 w(R)
  int euler = 1;   // chi(face) = 2 - #boundary walks; the unbounded face is not meshed
  bool unbounded = false;
};

struct PlanarArrangement {
  std::vector<PlanarVertex> vertices;
  std::vector<PlanarEdge> edges;  // as built: each curve's edges together, in its direction
  std::vector<PlanarFace> faces;
  int unbounded_face = -1;
  // Where each vertex came from, for messages: (curve, point index), point -1 if computed.
  std::vector<std::pair<int, int>> vertex_origin;
  // Per vertex, each curve strand through it as (incoming edge, outgoing edge): two at a
  // crossing, one elsewhere.
  std::vector<std::vector<std::pair<int, int>>> strands;
  // Outgoing half-edges at each vertex, counter-clockwise.
  std::vector<std::vector<int>> outgoing;
  Frame frame;  // the drawing's, for messages
};

int halfedge_source(const PlanarArrangement& a, int h);
int halfedge_target(const PlanarArrangement& a, int h);
int halfedge_face(const PlanarArrangement& a, int h);
// Unit direction in which half-edge h leaves its source.
Vec2 halfedge_direction(const PlanarArrangement& a, int h);
// The points of a boundary walk in order, each once (a closed polygon).
std::vector<Vec2> walk_polygon(const PlanarArrangement& a, const std::vector<int>& walk);
// Direction of a strand through its vertex: from the point before it to the point after it.
Vec2 strand_direction(const PlanarArrangement& a, std::pair<int, int> strand);

// Sheet counts n(R): 0 outside, crossing a contour from its right to its left adds 2. False
// when the counts are inconsistent (the curves are not closed or not oriented alike).
bool assign_sheet_counts(PlanarArrangement& a);

// Splits edge e at polyline point k (0 < k < size-1), adding a vertex of the given kind and
// updating the faces' boundary walks. Returns the new vertex.
int split_edge(PlanarArrangement& a, int e, int k, PlanarVertex::Kind kind);

// The floating-point builder, for the labeling (which runs once per candidate completion):
// finds the crossings of the curves (labels and listed crossings are ignored), inserts each as a
// point of both curves and arranges the result. Throws smoothsketch::Error for non-generic input
// (a triple point, a cusp on a crossing, touching or overlapping curves, a crossing at an angle
// whose sine is below min_sine). Sheet counts may be negative (the labeling reports it).
struct ArrangedDrawing {
  LabeledDrawing drawing;  // crossings inserted and listed, labels 0
  PlanarArrangement arrangement;
  std::vector<int> edge_first_point;  // per edge: index of its `from` point in its curve
};
ArrangedDrawing arrange_inserting_crossings(const LabeledDrawing& unlabeled, double min_sine = 0);

// The exact builder (CGAL's Arrangement_2), for the paneling: any completed, labeled drawing,
// crossings listed or not; edges carry their labels. Throws smoothsketch::Error naming the curve
// and point for overlapping segments, triple points, a cusp on a crossing, a label or visibility
// change at a regular point, or inconsistent sheet counts.
PlanarArrangement arrange_exactly(const LabeledDrawing& drawing);

}  // namespace smoothsketch
