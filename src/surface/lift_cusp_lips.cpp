// SPDX-License-Identifier: GPL-3.0-or-later
// Depth across the thin lip next to a cusp (see lift_cusp_lips.hpp).
#include "lift_cusp_lips.hpp"

#include <algorithm>
#include <cmath>

namespace smoothsketch::surface {

namespace {
struct FoldStep {
  int to;
  bool hidden;
};

double planar_distance(const TriMesh& m, int a, int b) {
  return std::hypot(m.vertices[a][0] - m.vertices[b][0], m.vertices[a][1] - m.vertices[b][1]);
}

bool over_planar_vertex(const Embedding& e, int v) {
  return static_cast<size_t>(v) < e.vertex_cluster.size() && e.vertex_cluster[v] >= 0;
}

// The fold polyline from the cusp c through its neighbour `first`, up to the next planar
// vertex of the drawing (excluded) or past `max_length`.
std::vector<int> branch(const Embedding& e, const std::vector<std::vector<FoldStep>>& folds, int c,
                        int first, double max_length) {
  std::vector<int> out;
  int prev = c, v = first;
  double length = planar_distance(e.mesh, c, v);
  while (!over_planar_vertex(e, v) && folds[v].size() == 2 && length <= max_length) {
    out.push_back(v);
    const int next = folds[v][0].to == prev ? folds[v][1].to : folds[v][0].to;
    length += planar_distance(e.mesh, v, next);
    prev = v;
    v = next;
  }
  return out;
}
}  // namespace

std::vector<PairBound> cusp_lip_bounds(const Embedding& e, const EdgeTable& t, const Patches& pt,
                                       const CuspLipOptions& o) {
  const TriMesh& m = e.mesh;
  const size_t nv = m.vertices.size();
  // A fold is hidden where something lies in front of it: the front one of its two panels is
  // not the front-most sheet of their face (as in fold_visibility.cpp).
  std::vector<std::vector<FoldStep>> folds(nv);
  for (size_t i = 0; i < t.edges.size(); ++i) {
    if (!pt.edge_is_fold[i]) continue;
    const auto [f, g] = t.edge_faces[i];
    const bool hidden =
        std::min(e.panels[e.face_panel[f]].sheet, e.panels[e.face_panel[g]].sheet) > 0;
    const auto [a, b] = t.edges[i];
    folds[a].push_back({b, hidden});
    folds[b].push_back({a, hidden});
  }
  const double max_width = o.max_width * o.scale;
  const double l23 = o.depth_factor * std::cbrt(o.scale * o.scale);
  std::vector<PairBound> out;
  for (size_t c = 0; c < nv; ++c) {
    const int ci = static_cast<int>(c);
    if (!over_planar_vertex(e, ci)) continue;
    for (const FoldStep& vis : folds[c])
      for (const FoldStep& hid : folds[c]) {
        if (vis.hidden || !hid.hidden) continue;
        // A cusp: both branches leave on one side (at a T-junction they continue straight on).
        const Vec3 &pc = m.vertices[c], &pa = m.vertices[vis.to], &pb = m.vertices[hid.to];
        if ((pa[0] - pc[0]) * (pb[0] - pc[0]) + (pa[1] - pc[1]) * (pb[1] - pc[1]) <= 0) continue;
        const std::vector<int> front = branch(e, folds, ci, vis.to, 4 * max_width);
        const std::vector<int> back = branch(e, folds, ci, hid.to, 8 * max_width);
        if (back.empty()) continue;
        for (int v : front) {
          int q = back[0];
          double w = planar_distance(m, v, q);
          for (int b : back)
            if (const double d = planar_distance(m, v, b); d < w) {
              w = d;
              q = b;
            }
          if (w > max_width) break;  // the lip has opened: the model no longer holds
          out.push_back({v, q, l23 * std::cbrt(2 * w)});
        }
      }
  }
  return out;
}

}  // namespace smoothsketch::surface
