// SPDX-License-Identifier: GPL-3.0-or-later
// Stage 4: the topological embedding of Williams' surface (paper section 5.1).
#pragma once
#include <vector>

#include "smoothsketch/deadline.hpp"
#include "smoothsketch/geometry.hpp"
#include "smoothsketch/panels.hpp"

namespace smoothsketch {

// A closed, consistently oriented triangle mesh over the normalized drawing frame whose
// x, y project onto the completed drawing, with per-vertex provenance.
struct Embedding {
  TriMesh mesh;
  // Per vertex.
  std::vector<int> vertex_site;      // planar mesh point it sits over: same site => same (x, y)
  std::vector<int> vertex_panel;     // panel for interior vertices; -1 on contour edges
  std::vector<int> vertex_cluster;   // cluster of M for vertices over planar vertices; else -1
  std::vector<int> vertex_edge;      // planar edge for vertices on a contour edge; else -1
  std::vector<bool> vertex_on_fold;  // lies on a fold of M (a contour generator): keeps its (x, y)
  // Per face.
  std::vector<int> face_panel;
  // Copied from the complex for later stages.
  std::vector<Panel> panels;
  int euler_characteristic = 0, components = 0, genus = 0;
  // Depth of each cluster of the complex (its vertex of M), after the spring relaxation.
  std::vector<double> cluster_depth;
  // Diagnostics of the relaxation: iterations used, whether it met its tolerance, and how many
  // stacks had to be re-sorted afterwards (0 when the springs kept every order).
  int spring_iterations = 0;
  bool spring_converged = false;
  int stacks_resorted = 0;
};

struct EmbeddingOptions {
  double max_triangle_edge = 0.05;  // target planar edge length in the normalized frame
  // Mesh quality: CGAL's shape bound B = sin^2 of the smallest angle (0.02 ~ 8 degrees). Later
  // stages remesh, and the depth interpolation needs no quality, so this is kept low: the
  // drawing's dense polylines then grade into far fewer triangles.
  double triangle_shape_bound = 0.02;
  // The contours may be thinned for meshing by this fraction of max_triangle_edge (how far a
  // dropped drawing point may be from the mesh's contour); 0 keeps every drawing point.
  double contour_tolerance = 0.01;
  double inter_stack_spring = 1.3;  // the paper's constant
  double ordering_spring = 13.0;    // C in F(d) = C e^(1-d); >= 10 x inter-stack so order wins
  // Relaxation (coordinate descent on the springs' energy) stops when no coordinate moves more
  // than spring_tolerance in a sweep, or after spring_max_iterations sweeps.
  int spring_max_iterations = 20000;
  double spring_tolerance = 1e-9;
  // Panels of one stack are separated inside by +-panel_bump x (a bump of the face's inradius
  // scale) per sheet, so panels with identical boundaries (a sphere's two halves) come apart.
  double panel_bump = 1.0;
  Deadline deadline;  // polled by the spring relaxation, the meshing and the stitching
};

Embedding embed(const PanelComplex& complex, const EmbeddingOptions& options = {});

}  // namespace smoothsketch
