// SPDX-License-Identifier: GPL-3.0-or-later
// The planar graph of a completed drawing: vertices (crossings, cusps, artificial), edges
// between them, faces with boundary walks and sheet counts; checks of the labeling rules.
#pragma once
#include <vector>

#include "smoothsketch/panels.hpp"

namespace smoothsketch::panels {

struct PlanarGraph {
  std::vector<PlanarVertex> vertices;
  std::vector<PlanarEdge> edges;
  std::vector<PlanarFace> faces;
  // Where each vertex came from, for messages: (curve, point index), point -1 if computed.
  std::vector<std::pair<int, int>> vertex_origin;
  // At crossings: the two strands as (incoming edge, outgoing edge); empty otherwise.
  std::vector<std::vector<std::pair<int, int>>> strands;
  // Outgoing planar half-edges at each vertex, counter-clockwise.
  std::vector<std::vector<int>> outgoing;
  Frame frame;  // the drawing's, for messages
};

// Builds the graph with the exact arrangement, computes sheet counts and checks rules R0-R5
// of docs/design.md (section 4.2). Throws smoothsketch::Error naming the curve and point.
PlanarGraph build_planar_graph(const LabeledDrawing& drawing);

int halfedge_source(const PlanarGraph& g, int h);
int halfedge_target(const PlanarGraph& g, int h);
// Unit direction in which half-edge h leaves its source.
Vec2 halfedge_direction(const PlanarGraph& g, int h);
int halfedge_face(const PlanarGraph& g, int h);

// Splits edge e at polyline point k (0 < k < size-1), adding a vertex of the given kind and
// updating the faces' boundary walks. Returns the new vertex.
int split_edge(PlanarGraph& g, int e, int k, PlanarVertex::Kind kind);

}  // namespace smoothsketch::panels
