// Stage 4: the topological embedding of Williams' surface (paper section 5.1).
#pragma once
#include <vector>

#include "smoothsketch/geometry.hpp"
#include "smoothsketch/panels.hpp"

namespace smoothsketch {

// A closed, consistently oriented triangle mesh over the normalized drawing frame whose
// x, y project onto the completed drawing, with per-vertex provenance.
struct Embedding {
  TriMesh mesh;
  // Per vertex.
  std::vector<int> vertex_site;    // planar mesh point it sits over: same site => same (x, y)
  std::vector<int> vertex_panel;   // panel for interior vertices; -1 on contour edges
  std::vector<int> vertex_cluster; // cluster of M for vertices over planar vertices; else -1
  std::vector<int> vertex_edge;    // planar edge for vertices on a contour edge; else -1
  std::vector<bool> vertex_on_fold;// lies on a fold of M (a contour generator): keeps its (x, y)
  // Per face.
  std::vector<int> face_panel;
  // Copied from the complex for later stages.
  std::vector<Panel> panels;
  int euler_characteristic = 0, components = 0, genus = 0;
};

struct EmbeddingOptions {
  double max_triangle_edge = 0.05;  // target planar edge length in the normalized frame
  double inter_stack_spring = 1.3;  // the paper's constant
  double ordering_spring = 13.0;    // C in F(d) = C e^(1-d); >= 10 x inter-stack so order wins
};

Embedding embed(const PanelComplex& complex, const EmbeddingOptions& options = {});

}  // namespace smoothsketch
