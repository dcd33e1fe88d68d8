// SPDX-License-Identifier: GPL-3.0-or-later
// The planar mesh shared by every panel of a stack: one constrained Delaunay mesh of all faces,
// with each triangle's face and, per triangle corner, what the corner's point is in the complex.
#pragma once
#include <array>
#include <vector>

#include "smoothsketch/embedding.hpp"
#include "smoothsketch/panels.hpp"

namespace smoothsketch::embedding {

// What a mesh point is: a planar vertex, a point inside a planar edge, or a point inside a face.
struct Site {
  enum class Kind { Vertex, Edge, Interior } kind = Kind::Interior;
  Vec2 position;
  int vertex = -1;    // Vertex
  int edge = -1;      // Edge
  double lambda = 0;  // Edge: arc-length fraction along the edge, 0 at its start
  int face = -1;      // Interior
  int interior = -1;  // Interior: index among interior sites
};

// One corner of a triangle, resolved against the complex: for a Vertex site the corner of the
// planar face it lies in, for an Edge site the planar half-edge whose face is the triangle's.
struct CornerRef {
  int site = -1;
  int corner = -1;    // Vertex sites
  int halfedge = -1;  // Edge sites
};

struct PanelMesh {
  std::vector<Site> sites;
  int interior_sites = 0;
  std::vector<std::array<CornerRef, 3>> triangles;  // counter-clockwise
  std::vector<int> triangle_face;
};

// Meshes the faces with sheets, then splits every unconstrained edge whose two ends lie on the
// drawing and every triangle bounded by the drawing alone, so that each triangle has a point
// inside its face (panels of one stack then never share an edge they should not). The
// contours are thinned first (contour_thinning.hpp, to contour_tolerance x max_edge; at 0, or
// when thinned contours would meet anywhere, every contour is the drawing's own polyline).
PanelMesh build_panel_mesh(const PanelComplex& pc, double max_edge, double shape_bound,
                           double contour_tolerance = 0);

}  // namespace smoothsketch::embedding
