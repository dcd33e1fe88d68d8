// SPDX-License-Identifier: GPL-3.0-or-later
#include "paneling.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <numeric>
#include <string>

#include "smoothsketch/error.hpp"

namespace smoothsketch::panels {

namespace {

// A cluster's local degree (its corners' signed angle sum in turns) is 0 or 1 up to this
// rounding of the angles; anything else is a branch point.
constexpr double kDegreeSlack = 1e-6;

struct UnionFind {
  std::vector<int> parent;
  explicit UnionFind(size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  int find(int a) {
    while (parent[a] != a) a = parent[a] = parent[parent[a]];
    return a;
  }
  void unite(int a, int b) { parent[find(a)] = find(b); }
};

int pack(int h, int sheet) { return h * 65536 + sheet; }
int side_halfedge(int side) { return side / 65536; }
int side_sheet(int side) { return side % 65536; }

Error vertex_error(const PlanarArrangement& g, int v, const std::string& what) {
  const Vec2 p = g.vertices[v].position;
  return Error(what + " at " + g.frame.where(p), g.vertex_origin[v].first,
               g.vertex_origin[v].second, "the labeling is inconsistent");
}

// One panel per sheet of each face, a face's panels numbered consecutively from its first.
void make_panels(const PlanarArrangement& g, PanelComplex& pc) {
  const int nf = static_cast<int>(g.faces.size());
  pc.panels.clear();
  pc.face_first_panel.assign(nf, -1);
  for (int f = 0; f < nf; ++f) {
    if (g.faces[f].sheets > 0) pc.face_first_panel[f] = static_cast<int>(pc.panels.size());
    for (int i = 0; i < g.faces[f].sheets; ++i) pc.panels.push_back({f, i});
  }
}

// Gluings (docs/design.md 6.2): one M-edge per pair of panel sides; every side must be glued.
void glue_panel_sides(const PlanarArrangement& g, PanelComplex& pc) {
  const int ne = static_cast<int>(g.edges.size());
  const int nh = 2 * ne;
  auto sheets_of = [&](int h) { return g.faces[halfedge_face(g, h)].sheets; };
  auto panel_of = [&](int h, int i) { return pc.face_first_panel[halfedge_face(g, h)] + i; };
  pc.sheet_edges.clear();
  pc.side_sheet_edge.assign(nh, {});
  for (int h = 0; h < nh; ++h) pc.side_sheet_edge[h].assign(sheets_of(h), -1);
  for (int e = 0; e < ne; ++e) {
    const int d = g.edges[e].label, nb = sheets_of(2 * e);
    auto add = [&](SheetEdge::Kind kind, int ha, int ia, int hb, int ib) {
      SheetEdge se;
      se.edge = e;
      se.kind = kind;
      se.sides = {pack(ha, ia), pack(hb, ib)};
      se.panels = {panel_of(ha, ia), panel_of(hb, ib)};
      pc.side_sheet_edge[ha][ia] = pc.side_sheet_edge[hb][ib] =
          static_cast<int>(pc.sheet_edges.size());
      pc.sheet_edges.push_back(se);
    };
    for (int i = 0; i < d; ++i) add(SheetEdge::Kind::Over, 2 * e, i, 2 * e + 1, i);
    add(SheetEdge::Kind::Fold, 2 * e, d, 2 * e, d + 1);
    for (int i = d + 2; i < nb; ++i) add(SheetEdge::Kind::Under, 2 * e, i, 2 * e + 1, i - 2);
  }
  for (int h = 0; h < nh; ++h)
    for (int s : pc.side_sheet_edge[h])
      if (s < 0)
        throw Error("internal: an unglued panel side on contour " +
                    std::to_string(g.edges[h / 2].curve));
}

// Orientability (docs/design.md 6.4): with panel (R, i) oriented by (-1)^i, a fold joins sheets
// of opposite parity along one half-edge and over/under joins equal parities across twins.
void check_orientable(const PanelComplex& pc) {
  for (const SheetEdge& se : pc.sheet_edges) {
    const int a = se.sides[0], b = se.sides[1];
    const bool same_halfedge = side_halfedge(a) == side_halfedge(b);
    const bool same_parity = side_sheet(a) % 2 == side_sheet(b) % 2;
    if (same_halfedge == same_parity)
      throw Error("internal: a gluing reverses the panels' orientation");
  }
}

// The panel side glued to sheet i of half-edge h.
int glued_side(const PanelComplex& pc, int h, int i) {
  const SheetEdge& se = pc.sheet_edges[pc.side_sheet_edge[h][i]];
  return se.sides[0] == pack(h, i) ? se.sides[1] : se.sides[0];
}

// A corner per consecutive pair of half-edges on each face's boundary walks, with its angle
// inside the face in (0, 2 pi].
void make_corners(const PlanarArrangement& g, PanelComplex& pc) {
  const int nh = 2 * static_cast<int>(g.edges.size());
  pc.corners.clear();
  pc.corner_start.assign(nh, -1);
  pc.corner_end.assign(nh, -1);
  for (int f = 0; f < static_cast<int>(g.faces.size()); ++f)
    for (const auto& walk : g.faces[f].boundary)
      for (size_t t = 0; t < walk.size(); ++t) {
        Corner k;
        k.in = walk[t];
        k.out = walk[(t + 1) % walk.size()];
        k.face = f;
        k.vertex = halfedge_target(g, k.in);
        const Vec2 a = halfedge_direction(g, k.out), b = halfedge_direction(g, k.in ^ 1);
        double ang = std::atan2(b.y, b.x) - std::atan2(a.y, a.x);
        while (ang <= 0) ang += 2 * std::numbers::pi;
        while (ang > 2 * std::numbers::pi) ang -= 2 * std::numbers::pi;
        k.angle = ang;
        pc.corner_end[k.in] = pc.corner_start[k.out] = static_cast<int>(pc.corners.size());
        pc.corners.push_back(k);
      }
}

// Link graph over panel-corners (docs/design.md 6.3): a panel-corner is linked to the corners its
// two sides are glued to; the clusters are the graph's components, numbered in corner order.
void link_clusters(const PlanarArrangement& g, PanelComplex& pc) {
  std::vector<int> node_base(pc.corners.size() + 1, 0);
  for (size_t k = 0; k < pc.corners.size(); ++k)
    node_base[k + 1] = node_base[k] + g.faces[pc.corners[k].face].sheets;
  UnionFind uf(node_base.back());
  for (size_t k = 0; k < pc.corners.size(); ++k) {
    const Corner& c = pc.corners[k];
    for (int i = 0; i < g.faces[c.face].sheets; ++i) {
      const int me = node_base[k] + i;
      // Side at the end of `in`.
      const int p = glued_side(pc, c.in, i);
      const int pk = side_halfedge(p) == c.in ? pc.corner_end[c.in] : pc.corner_start[c.in ^ 1];
      uf.unite(me, node_base[pk] + side_sheet(p));
      // Side at the start of `out`.
      const int q = glued_side(pc, c.out, i);
      const int qk = side_halfedge(q) == c.out ? pc.corner_start[c.out] : pc.corner_end[c.out ^ 1];
      uf.unite(me, node_base[qk] + side_sheet(q));
    }
  }
  pc.clusters.clear();
  pc.corner_clusters.assign(pc.corners.size(), {});
  std::map<int, int> cluster_of_root;
  for (size_t k = 0; k < pc.corners.size(); ++k) {
    const int n = g.faces[pc.corners[k].face].sheets;
    for (int i = 0; i < n; ++i) {
      const int r = uf.find(node_base[k] + i);
      auto [it, fresh] = cluster_of_root.try_emplace(r, static_cast<int>(pc.clusters.size()));
      if (fresh) pc.clusters.push_back({pc.corners[k].vertex, 0, {}, false, -1});
      pc.clusters[it->second].members.push_back({static_cast<int>(k), i});
      pc.corner_clusters[k].push_back(it->second);
    }
  }
}

// Local degree check: sum (-1)^i angle / 2 pi is 0 (fold point) or +-1; anything else is a
// branch point, which no immersed surface has.
void check_local_degrees(const PlanarArrangement& g, PanelComplex& pc) {
  for (Cluster& cl : pc.clusters) {
    double deg = 0;
    bool even = false, odd = false;
    for (auto [k, i] : cl.members) {
      deg += (i % 2 ? -1 : 1) * pc.corners[k].angle / (2 * std::numbers::pi);
      (i % 2 ? odd : even) = true;
    }
    cl.fold = even && odd;
    if (std::abs(deg) > kDegreeSlack && std::abs(std::abs(deg) - 1) > kDegreeSlack)
      throw vertex_error(
          g, cl.vertex,
          "a vertex of the surface is a branch point (local degree " + std::to_string(deg) + ")");
  }
}

// Depth order per stack: consecutive distinct clusters of each corner, front to back, ranked by
// Kahn's algorithm at each vertex; ties go to the smaller mean sheet index relative to the
// corner's depth.
void rank_cluster_depths(const PlanarArrangement& g, PanelComplex& pc) {
  std::vector<std::vector<int>> stack(g.vertices.size());
  for (size_t c = 0; c < pc.clusters.size(); ++c)
    stack[pc.clusters[c].vertex].push_back(static_cast<int>(c));
  std::vector<std::vector<int>> behind(pc.clusters.size());
  std::vector<int> indegree(pc.clusters.size(), 0);
  for (size_t k = 0; k < pc.corners.size(); ++k) {
    const auto& seq = pc.corner_clusters[k];
    std::vector<int> order;
    for (int c : seq)
      if (order.empty() || order.back() != c) {
        if (std::find(order.begin(), order.end(), c) != order.end())
          throw vertex_error(g, pc.corners[k].vertex,
                             "two clusters of a vertex interleave in depth");
        order.push_back(c);
      }
    for (size_t t = 0; t + 1 < order.size(); ++t) {
      behind[order[t]].push_back(order[t + 1]);
      ++indegree[order[t + 1]];
    }
  }
  auto mean_sheet = [&](int c) {
    double s = 0;
    for (auto [k, i] : pc.clusters[c].members) s += (i + 0.5) / g.faces[pc.corners[k].face].sheets;
    return s / pc.clusters[c].members.size();
  };
  for (size_t v = 0; v < stack.size(); ++v) {
    std::vector<int> ready, done;
    for (int c : stack[v])
      if (indegree[c] == 0) ready.push_back(c);
    while (!ready.empty()) {
      auto best = std::min_element(ready.begin(), ready.end(),
                                   [&](int a, int b) { return mean_sheet(a) < mean_sheet(b); });
      const int c = *best;
      ready.erase(best);
      pc.clusters[c].depth_rank = static_cast<int>(done.size());
      done.push_back(c);
      for (int b : behind[c])
        if (--indegree[b] == 0) ready.push_back(b);
    }
    if (done.size() != stack[v].size())
      throw vertex_error(g, static_cast<int>(v),
                         "the clusters of a vertex have no consistent depth order");
  }
}

// End clusters of M-edges: those of a side along the edge's direction.
void set_sheet_edge_ends(PanelComplex& pc) {
  for (SheetEdge& se : pc.sheet_edges) {
    const int side = halfedge_forward(side_halfedge(se.sides[0])) ? se.sides[0] : se.sides[1];
    const int h = side_halfedge(side), i = side_sheet(side);
    se.from_cluster = pc.corner_clusters[pc.corner_start[h]][i];
    se.to_cluster = pc.corner_clusters[pc.corner_end[h]][i];
  }
}

// Topology (docs/design.md 6.4): components by union-find over panels along the gluings, then
// each component's Euler characteristic from clusters, M-edges and panels.
void count_topology(const PlanarArrangement& g, PanelComplex& pc) {
  UnionFind comp(pc.panels.size());
  for (const SheetEdge& se : pc.sheet_edges) comp.unite(se.panels[0], se.panels[1]);
  std::map<int, int> comp_id;
  pc.panel_component.assign(pc.panels.size(), -1);
  for (size_t p = 0; p < pc.panels.size(); ++p)
    pc.panel_component[p] =
        comp_id.try_emplace(comp.find(static_cast<int>(p)), static_cast<int>(comp_id.size()))
            .first->second;
  pc.components = static_cast<int>(comp_id.size());
  std::vector<int> V(pc.components, 0), E(pc.components, 0), F(pc.components, 0);
  pc.component_topology.assign(pc.components, {});
  for (size_t p = 0; p < pc.panels.size(); ++p) {
    F[pc.panel_component[p]] += g.faces[pc.panels[p].face].euler;
    ++pc.component_topology[pc.panel_component[p]].panels;
  }
  for (const SheetEdge& se : pc.sheet_edges) ++E[pc.panel_component[se.panels[0]]];
  for (Cluster& cl : pc.clusters) {
    auto [k, i] = cl.members.front();
    cl.component = pc.panel_component[pc.face_first_panel[pc.corners[k].face] + i];
    ++V[cl.component];
  }
  pc.euler_characteristic = 0;
  pc.genus = 0;
  for (int c = 0; c < pc.components; ++c) {
    const int chi = V[c] - E[c] + F[c];
    if (chi > 2 || chi % 2 != 0)
      throw Error("internal: a surface component has Euler characteristic " + std::to_string(chi));
    pc.component_topology[c].euler_characteristic = chi;
    pc.component_topology[c].genus = (2 - chi) / 2;
    pc.euler_characteristic += chi;
    pc.genus += (2 - chi) / 2;
  }
}

}  // namespace

void derive_paneling(const PlanarArrangement& g, PanelComplex& pc) {
  pc.vertices = g.vertices;
  pc.edges = g.edges;
  pc.faces = g.faces;
  make_panels(g, pc);
  glue_panel_sides(g, pc);
  check_orientable(pc);
  make_corners(g, pc);
  link_clusters(g, pc);
  check_local_degrees(g, pc);
  rank_cluster_depths(g, pc);
  set_sheet_edge_ends(pc);
  count_topology(g, pc);
}

std::vector<int> edges_needing_extra_vertex(const PanelComplex& pc) {
  std::vector<int> out;
  std::vector<std::map<std::pair<int, int>, int>> groups(pc.edges.size());
  for (const SheetEdge& se : pc.sheet_edges)
    if (++groups[se.edge][{se.from_cluster, se.to_cluster}] == 2) out.push_back(se.edge);
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

}  // namespace smoothsketch::panels
