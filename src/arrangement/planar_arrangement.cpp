// SPDX-License-Identifier: GPL-3.0-or-later
// What both builders share: half-edge access, sheet counts, splitting an edge.
#include <deque>

#include "smoothsketch/arrangement.hpp"

namespace smoothsketch {

int halfedge_source(const PlanarArrangement& a, int h) {
  const PlanarEdge& e = a.edges[halfedge_edge(h)];
  return halfedge_forward(h) ? e.from : e.to;
}
int halfedge_target(const PlanarArrangement& a, int h) { return halfedge_source(a, h ^ 1); }
int halfedge_face(const PlanarArrangement& a, int h) {
  const PlanarEdge& e = a.edges[halfedge_edge(h)];
  return halfedge_forward(h) ? e.left_face : e.right_face;
}
Vec2 halfedge_direction(const PlanarArrangement& a, int h) {
  const auto& p = a.edges[halfedge_edge(h)].polyline;
  const size_t n = p.size();
  return halfedge_forward(h) ? normalized(p[1] - p[0]) : normalized(p[n - 2] - p[n - 1]);
}
std::vector<Vec2> walk_polygon(const PlanarArrangement& a, const std::vector<int>& walk) {
  std::vector<Vec2> poly;
  for (int h : walk) {
    const auto& p = a.edges[halfedge_edge(h)].polyline;
    if (halfedge_forward(h))
      poly.insert(poly.end(), p.begin(), p.end() - 1);
    else
      poly.insert(poly.end(), p.rbegin(), p.rend() - 1);
  }
  return poly;
}
Vec2 strand_direction(const PlanarArrangement& a, std::pair<int, int> strand) {
  const auto& in = a.edges[strand.first].polyline;
  return normalized(a.edges[strand.second].polyline[1] - in[in.size() - 2]);
}

bool assign_sheet_counts(PlanarArrangement& a) {
  std::vector<std::vector<std::pair<int, int>>> adj(a.faces.size());  // (face, delta)
  for (const PlanarEdge& e : a.edges) {
    adj[e.right_face].push_back({e.left_face, +2});
    adj[e.left_face].push_back({e.right_face, -2});
  }
  std::vector<bool> seen(a.faces.size(), false);
  std::deque<int> queue{a.unbounded_face};
  seen[a.unbounded_face] = true;
  a.faces[a.unbounded_face].sheets = 0;
  while (!queue.empty()) {
    const int f = queue.front();
    queue.pop_front();
    for (auto [g, delta] : adj[f]) {
      const int n = a.faces[f].sheets + delta;
      if (!seen[g]) {
        seen[g] = true;
        a.faces[g].sheets = n;
        queue.push_back(g);
      } else if (a.faces[g].sheets != n) {
        return false;
      }
    }
  }
  return true;
}

int split_edge(PlanarArrangement& a, int e, int k, PlanarVertex::Kind kind) {
  PlanarEdge tail = a.edges[e];
  PlanarEdge& head = a.edges[e];
  const int v = static_cast<int>(a.vertices.size());
  a.vertices.push_back({head.polyline[k], kind});
  a.vertex_origin.push_back({head.curve, -1});
  const int e2 = static_cast<int>(a.edges.size());
  tail.polyline.assign(head.polyline.begin() + k, head.polyline.end());
  tail.from = v;
  head.polyline.resize(k + 1);
  head.to = v;
  a.edges.push_back(tail);
  a.outgoing.push_back({2 * e2, 2 * e + 1});
  // The old end vertex's outgoing backward half-edge is now that of e2.
  for (int& h : a.outgoing[a.edges[e2].to])
    if (h == 2 * e + 1) {
      h = 2 * e2 + 1;
      break;
    }
  for (PlanarFace& f : a.faces)
    for (auto& walk : f.boundary) {
      std::vector<int> w;
      for (int h : walk) {
        if (h == 2 * e) {
          w.push_back(2 * e);
          w.push_back(2 * e2);
        } else if (h == 2 * e + 1) {
          w.push_back(2 * e2 + 1);
          w.push_back(2 * e + 1);
        } else
          w.push_back(h);
      }
      walk = std::move(w);
    }
  for (auto& st : a.strands)
    for (auto& [in, out] : st)
      if (in == e) in = e2;
  a.strands.push_back({{e, e2}});
  return v;
}

}  // namespace smoothsketch
