// SPDX-License-Identifier: GPL-3.0-or-later
#include "panel_mesh.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <deque>
#include <unordered_map>

#include "contour_thinning.hpp"
#include "face_mesh.hpp"
#include "smoothsketch/error.hpp"

namespace smoothsketch::embedding {

namespace {
uint64_t key(int a, int b) {
  return (static_cast<uint64_t>(static_cast<uint32_t>(a)) << 32) | static_cast<uint32_t>(b);
}

// The mesh over contours thinned to chord_tolerance (absolute; 0: as drawn).
PanelMesh mesh_over_contours(const PanelComplex& pc, double max_edge, double shape_bound,
                             double chord_tolerance);
}  // namespace

PanelMesh build_panel_mesh(const PanelComplex& pc, double max_edge, double shape_bound,
                           double contour_tolerance) {
  // Thinned contours can meet where the drawing's do not (two curves closer than the
  // tolerance): then the whole drawing is meshed again over its own polylines.
  if (contour_tolerance > 0) try {
      return mesh_over_contours(pc, max_edge, shape_bound, contour_tolerance * max_edge);
    } catch (const LimitError&) {
      throw;
    } catch (const Error&) {
    }
  return mesh_over_contours(pc, max_edge, shape_bound, 0.0);
}

namespace {
// A Vertex site per arrangement vertex, numbered as the vertices, each a mesher input point.
void add_vertex_sites(const PanelComplex& pc, MeshInput& in, PanelMesh& pm) {
  const int nv = static_cast<int>(pc.vertices.size());
  for (int v = 0; v < nv; ++v) {
    in.points.push_back(pc.vertices[v].position);
    Site s;
    s.kind = Site::Kind::Vertex;
    s.position = pc.vertices[v].position;
    s.vertex = v;
    pm.sites.push_back(s);
  }
}

// Each edge's polyline as meshed: its points, their arc lengths and sites.
struct ContourSamples {
  std::vector<std::vector<int>> edge_sites;
  std::vector<std::vector<double>> arc;
  std::vector<std::vector<Vec2>> poly;
  std::vector<std::pair<int, int>> segment_origin;  // (edge, segment of poly[edge])
};

// Sites along each edge (its polyline, thinned, with long segments subdivided to max_edge
// since the mesher leaves the contour segments alone), and the edge's constraint segments.
ContourSamples add_contour_sites(const PanelComplex& pc, double max_edge, double chord_tolerance,
                                 MeshInput& in, PanelMesh& pm) {
  ContourSamples cs;
  auto& edge_sites = cs.edge_sites;
  auto& arc = cs.arc;
  auto& poly = cs.poly;
  auto& segment_origin = cs.segment_origin;
  edge_sites.resize(pc.edges.size());
  arc.resize(pc.edges.size());
  poly.resize(pc.edges.size());
  std::vector<std::vector<Vec2>> lines;
  lines.reserve(pc.edges.size());
  for (const PlanarEdge& pe : pc.edges) lines.push_back(pe.polyline);
  lines = thinned_contours(lines, max_edge, chord_tolerance);
  for (size_t e = 0; e < pc.edges.size(); ++e) {
    const PlanarEdge& pe = pc.edges[e];
    auto& mp = poly[e];
    const std::vector<Vec2>& line = lines[e];
    for (size_t k = 0; k + 1 < line.size(); ++k) {
      const Vec2 a = line[k], b = line[k + 1];
      const int pieces = std::max(1, static_cast<int>(std::ceil(norm(b - a) / max_edge)));
      for (int j = 0; j < pieces; ++j)
        mp.push_back(j == 0 ? a : a + (static_cast<double>(j) / pieces) * (b - a));
    }
    mp.push_back(line.back());
    arc[e].push_back(0);
    for (size_t k = 1; k < mp.size(); ++k)
      arc[e].push_back(arc[e].back() + norm(mp[k] - mp[k - 1]));
    edge_sites[e].push_back(pe.from);
    for (size_t k = 1; k + 1 < mp.size(); ++k) {
      edge_sites[e].push_back(static_cast<int>(in.points.size()));
      in.points.push_back(mp[k]);
      Site s;
      s.kind = Site::Kind::Edge;
      s.position = mp[k];
      s.edge = static_cast<int>(e);
      s.lambda = arc[e][k] / arc[e].back();
      pm.sites.push_back(s);
    }
    edge_sites[e].push_back(pe.to);
    const bool left = pc.faces[pe.left_face].sheets > 0, right = pc.faces[pe.right_face].sheets > 0;
    for (size_t k = 0; k + 1 < mp.size(); ++k) {
      in.segments.push_back({edge_sites[e][k], edge_sites[e][k + 1]});
      in.meshed.push_back({left, right});
      segment_origin.push_back({static_cast<int>(e), static_cast<int>(k)});
    }
  }
  return cs;
}

// Steiner points: on a segment (an Edge site) or inside a face (face found later).
void add_steiner_sites(const MeshInput& in, const MeshOutput& out, const ContourSamples& cs,
                       PanelMesh& pm) {
  for (size_t p = in.points.size(); p < out.points.size(); ++p) {
    Site s;
    s.position = out.points[p];
    if (out.on_segment[p] >= 0) {
      const auto [e, k] = cs.segment_origin[out.on_segment[p]];
      s.kind = Site::Kind::Edge;
      s.edge = e;
      s.lambda = (cs.arc[e][k] + norm(out.points[p] - cs.poly[e][k])) / cs.arc[e].back();
    }
    pm.sites.push_back(s);
  }
}

// The constrained sub-edges: consecutive sites along each edge, directed along it.
class Constraints {
 public:
  // (edge, a->b runs along it), or (-1, false) for an unconstrained pair.
  std::pair<int, bool> find(int a, int b) const {
    if (auto it = constrained_.find(key(a, b)); it != constrained_.end()) return {it->second, true};
    if (auto it = constrained_.find(key(b, a)); it != constrained_.end())
      return {it->second, false};
    return {-1, false};
  }
  void add(int a, int b, int edge) { constrained_[key(a, b)] = edge; }

 private:
  std::unordered_map<uint64_t, int> constrained_;  // directed (a, b) along edge -> edge
};

// `first_steiner`: the first site the mesher added (the sites from there on are its own).
Constraints constrained_sub_edges(const PanelComplex& pc, const ContourSamples& cs,
                                  size_t first_steiner, const PanelMesh& pm) {
  const auto& arc = cs.arc;
  std::vector<std::vector<std::pair<double, int>>> along(pc.edges.size());
  for (size_t e = 0; e < pc.edges.size(); ++e)
    for (size_t k = 0; k < cs.edge_sites[e].size(); ++k)
      along[e].push_back({arc[e][k], cs.edge_sites[e][k]});
  for (size_t p = 0; p < pm.sites.size(); ++p)
    if (pm.sites[p].kind == Site::Kind::Edge && p >= first_steiner)
      along[pm.sites[p].edge].push_back(
          {pm.sites[p].lambda * arc[pm.sites[p].edge].back(), static_cast<int>(p)});
  Constraints constrained;
  for (size_t e = 0; e < pc.edges.size(); ++e) {
    auto& l = along[e];
    std::sort(l.begin(), l.end());
    for (size_t k = 0; k + 1 < l.size(); ++k)
      constrained.add(l[k].second, l[k + 1].second, static_cast<int>(e));
  }
  return constrained;
}

// Triangles as site triples, with adjacency by directed edge, and each one's face.
struct Triangles {
  std::vector<Tri> tris;
  std::unordered_map<uint64_t, int> half;  // directed edge -> triangle
  std::vector<int> face;
  void index_tri(int t) {
    for (int j = 0; j < 3; ++j) half[key(tris[t][j], tris[t][(j + 1) % 3])] = t;
  }
};

Triangles index_triangles(const std::vector<Tri>& triangles) {
  Triangles tm;
  tm.tris = triangles;
  for (size_t t = 0; t < tm.tris.size(); ++t) tm.index_tri(static_cast<int>(t));
  return tm;
}

// Faces by flooding from constrained sides across unconstrained edges; Interior sites take the
// face of their triangles.
void flood_faces(const PanelComplex& pc, const Constraints& constraints, Triangles& tm,
                 PanelMesh& pm) {
  const auto& tris = tm.tris;
  auto& face = tm.face;
  face.assign(tris.size(), -1);
  std::deque<int> queue;
  for (size_t t = 0; t < tris.size(); ++t)
    for (int j = 0; j < 3 && face[t] < 0; ++j) {
      const auto [e, fwd] = constraints.find(tris[t][j], tris[t][(j + 1) % 3]);
      if (e >= 0) {
        face[t] = fwd ? pc.edges[e].left_face : pc.edges[e].right_face;
        queue.push_back(static_cast<int>(t));
      }
    }
  while (!queue.empty()) {
    const int t = queue.front();
    queue.pop_front();
    for (int j = 0; j < 3; ++j) {
      const int a = tris[t][j], b = tris[t][(j + 1) % 3];
      if (constraints.find(a, b).first >= 0) continue;
      auto it = tm.half.find(key(b, a));
      if (it != tm.half.end() && face[it->second] < 0) {
        face[it->second] = face[t];
        queue.push_back(it->second);
      }
    }
  }
  for (size_t t = 0; t < tris.size(); ++t) {
    if (face[t] < 0) throw Error("internal: a mesh triangle belongs to no face");
    for (int j = 0; j < 3; ++j) {
      Site& s = pm.sites[tris[t][j]];
      if (s.kind == Site::Kind::Interior) s.face = face[t];
    }
  }
}

bool on_drawing(const PanelMesh& pm, int s) { return pm.sites[s].kind != Site::Kind::Interior; }

int add_interior_site(PanelMesh& pm, Vec2 p, int f) {
  Site s;
  s.position = p;
  s.face = f;
  pm.sites.push_back(s);
  return static_cast<int>(pm.sites.size()) - 1;
}

// Split chords: unconstrained edges with both ends on the drawing.
void split_chords(const Constraints& constraints, Triangles& tm, PanelMesh& pm) {
  auto& tris = tm.tris;
  auto& face = tm.face;
  std::vector<std::pair<int, int>> chords;
  for (size_t t = 0; t < tris.size(); ++t)
    for (int j = 0; j < 3; ++j) {
      const int a = tris[t][j], b = tris[t][(j + 1) % 3];
      if (a < b && on_drawing(pm, a) && on_drawing(pm, b) && constraints.find(a, b).first < 0)
        chords.push_back({a, b});
    }
  for (auto [a, b] : chords) {
    const int t1 = tm.half.at(key(a, b)), t2 = tm.half.at(key(b, a));
    auto third = [&](int t, int x, int y) {
      for (int v : tris[t])
        if (v != x && v != y) return v;
      return -1;
    };
    const int c = third(t1, a, b), d = third(t2, a, b);
    const int m =
        add_interior_site(pm, 0.5 * (pm.sites[a].position + pm.sites[b].position), face[t1]);
    tm.half.erase(key(a, b));
    tm.half.erase(key(b, a));
    tris[t1] = {a, m, c};
    tris[t2] = {b, m, d};
    tris.push_back({m, b, c});
    tris.push_back({m, a, d});
    face.push_back(face[t1]);
    face.push_back(face[t2]);
    for (int t : {t1, t2, static_cast<int>(tris.size()) - 2, static_cast<int>(tris.size()) - 1})
      tm.index_tri(t);
  }
}

// Triangles bounded by the drawing alone get a centroid.
void split_drawing_triangles(Triangles& tm, PanelMesh& pm) {
  auto& tris = tm.tris;
  auto& face = tm.face;
  const size_t before = tris.size();
  for (size_t t = 0; t < before; ++t) {
    const auto [a, b, c] = tris[t];
    if (!on_drawing(pm, a) || !on_drawing(pm, b) || !on_drawing(pm, c)) continue;
    const int m = add_interior_site(
        pm, (1.0 / 3) * (pm.sites[a].position + pm.sites[b].position + pm.sites[c].position),
        face[t]);
    tris[t] = {a, b, m};
    tris.push_back({b, c, m});
    tris.push_back({c, a, m});
    face.push_back(face[t]);
    face.push_back(face[t]);
    for (int u : {static_cast<int>(t), static_cast<int>(tris.size()) - 2,
                  static_cast<int>(tris.size()) - 1})
      tm.index_tri(u);
  }
}

// Numbers the Interior sites that lie in a face.
void number_interior_sites(PanelMesh& pm) {
  for (Site& s : pm.sites)
    if (s.kind == Site::Kind::Interior && s.face >= 0) s.interior = pm.interior_sites++;
}

// Resolve corners: Edge sites by the triangle's face, Vertex sites by turning clockwise
// around the vertex to the constrained edge that leaves it with the face on its left.
void resolve_corners(const PanelComplex& pc, const Constraints& constraints, const Triangles& tm,
                     PanelMesh& pm) {
  const auto& tris = tm.tris;
  const auto& face = tm.face;
  pm.triangles.resize(tris.size());
  pm.triangle_face = face;
  for (size_t t = 0; t < tris.size(); ++t) {
    for (int j = 0; j < 3; ++j) {
      CornerRef& r = pm.triangles[t][j];
      r.site = tris[t][j];
      const Site& s = pm.sites[r.site];
      if (s.kind == Site::Kind::Edge) {
        r.halfedge = 2 * s.edge + (pc.edges[s.edge].left_face == face[t] ? 0 : 1);
      } else if (s.kind == Site::Kind::Vertex) {
        int u = static_cast<int>(t), p = tris[t][(j + 1) % 3];
        for (size_t guard = 0;; ++guard) {
          if (guard > tris.size()) throw Error("internal: no contour edge around a vertex");
          const auto [e, fwd] = constraints.find(r.site, p);
          if (e >= 0) {
            r.corner = pc.corner_start[2 * e + (fwd ? 0 : 1)];
            break;
          }
          u = tm.half.at(key(p, r.site));
          for (int i = 0; i < 3; ++i)
            if (tris[u][i] == r.site) {
              p = tris[u][(i + 1) % 3];
              break;
            }
        }
        if (pc.corners[r.corner].face != face[t])
          throw Error("internal: a triangle corner in the wrong face");
      }
    }
  }
}

PanelMesh mesh_over_contours(const PanelComplex& pc, double max_edge, double shape_bound,
                             double chord_tolerance) {
  PanelMesh pm;
  MeshInput in;
  in.max_edge = max_edge;
  in.shape_bound = shape_bound;
  in.segments_must_be_edges = chord_tolerance > 0;
  add_vertex_sites(pc, in, pm);
  const ContourSamples cs = add_contour_sites(pc, max_edge, chord_tolerance, in, pm);
  const MeshOutput out = mesh_regions(in);
  add_steiner_sites(in, out, cs, pm);
  const Constraints constraints = constrained_sub_edges(pc, cs, in.points.size(), pm);
  Triangles tm = index_triangles(out.triangles);
  flood_faces(pc, constraints, tm, pm);
  split_chords(constraints, tm, pm);
  split_drawing_triangles(tm, pm);
  number_interior_sites(pm);
  resolve_corners(pc, constraints, tm, pm);
  return pm;
}

}  // namespace

}  // namespace smoothsketch::embedding
