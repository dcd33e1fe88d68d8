// SPDX-License-Identifier: GPL-3.0-or-later
// Stage 3: Williams' paneling of a completed, labeled drawing (paper section 5).
#pragma once
#include <array>
#include <string>
#include <vector>

#include "smoothsketch/arrangement.hpp"
#include "smoothsketch/deadline.hpp"
#include "smoothsketch/labeled_drawing.hpp"

namespace smoothsketch {

// The planar vertices, edges and faces are the completed drawing's arrangement
// (smoothsketch/arrangement.hpp).
struct Panel {
  int face = -1;
  int sheet = 0;  // 0 = front-most; even sheets face the viewer
};

// One occurrence of a planar vertex in a face boundary walk: the sector between the half-edge
// `in` (ending at the vertex) and `out` = the next half-edge of the walk. A face that touches
// itself at a vertex has two corners there (the paper's closed-region subtlety).
struct Corner {
  int vertex = -1, face = -1;
  int in = -1, out = -1;  // planar half-edges
  double angle = 0;       // of the sector, in (0, 2 pi]
};

// One vertex of Williams' surface M: a class of (corner, sheet) pairs over a planar vertex.
struct Cluster {
  int vertex = -1;                           // planar vertex
  int depth_rank = 0;                        // 0 = front-most cluster of its stack
  std::vector<std::pair<int, int>> members;  // (corner id, sheet)
  bool fold = false;   // members of both parities: a fold or cusp point of the projection
  int component = -1;  // connected component of M
};

// One edge of M over a planar edge: which panel sides it joins and its end clusters.
struct SheetEdge {
  int edge = -1;  // planar edge
  enum class Kind { Fold, Over, Under } kind = Kind::Over;
  std::array<int, 2> panels{-1, -1};  // fold: both panels on the left face; else left, right
  std::array<int, 2> sides{-1, -1};   // the two panel sides: (planar half-edge, sheet) packed as
                                      // half-edge * 65536 + sheet; see side_sheet_edge
  int from_cluster = -1, to_cluster = -1;
};

struct ComponentTopology {
  int euler_characteristic = 0, genus = 0, panels = 0;
};

struct PanelComplex {
  std::vector<PlanarVertex> vertices;
  std::vector<PlanarEdge> edges;
  std::vector<PlanarFace> faces;
  std::vector<Panel> panels;
  std::vector<Cluster> clusters;
  std::vector<SheetEdge> sheet_edges;
  std::vector<Corner> corners;
  std::vector<int> corner_start, corner_end;      // per planar half-edge: its corners
  std::vector<std::vector<int>> corner_clusters;  // per corner: cluster of each sheet
  std::vector<std::vector<int>> side_sheet_edge;  // per planar half-edge: M-edge of each sheet
  std::vector<int> face_first_panel;              // panel (R, i) = face_first_panel[R] + i
  std::vector<int> panel_component;
  std::vector<ComponentTopology> component_topology;
  int extra_vertices = 0;  // mid-edge vertices added (paper 5)
  // Combinatorial topology of M (docs/design.md 6.4).
  int euler_characteristic = 0;
  int components = 0;
  int genus = 0;  // total
};

struct PanelOptions {
  Deadline deadline;  // polled between the paneling steps (LimitError once it passes)
};

// Throws smoothsketch::Error when the labeling is inconsistent (e.g. a negative sheet count).
PanelComplex build_panels(const LabeledDrawing& drawing, const PanelOptions& options = {});

}  // namespace smoothsketch
