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
PanelMesh mesh_over_contours(const PanelComplex& pc, double max_edge, double shape_bound,
                             double chord_tolerance) {
  PanelMesh pm;
  const int nv = static_cast<int>(pc.vertices.size());
  MeshInput in;
  in.max_edge = max_edge;
  in.shape_bound = shape_bound;
  in.segments_must_be_edges = chord_tolerance > 0;
  for (int v = 0; v < nv; ++v) {
    in.points.push_back(pc.vertices[v].position);
    Site s;
    s.kind = Site::Kind::Vertex;
    s.position = pc.vertices[v].position;
    s.vertex = v;
    pm.sites.push_back(s);
  }
  // Sites along each edge (its polyline, thinned, with long segments subdivided to max_edge
  // since the mesher leaves the contour segments alone), and the edge's constraint segments.
  std::vector<std::vector<int>> edge_sites(pc.edges.size());
  std::vector<std::vector<double>> arc(pc.edges.size());
  std::vector<std::vector<Vec2>> poly(pc.edges.size());
  std::vector<std::pair<int, int>> segment_origin;  // (edge, segment of poly[edge])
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
  const MeshOutput out = mesh_regions(in);
  // Steiner points: on a segment (an Edge site) or inside a face (face found below).
  for (size_t p = in.points.size(); p < out.points.size(); ++p) {
    Site s;
    s.position = out.points[p];
    if (out.on_segment[p] >= 0) {
      const auto [e, k] = segment_origin[out.on_segment[p]];
      s.kind = Site::Kind::Edge;
      s.edge = e;
      s.lambda = (arc[e][k] + norm(out.points[p] - poly[e][k])) / arc[e].back();
    }
    pm.sites.push_back(s);
  }
  // Constrained sub-edges: consecutive sites along each edge, directed along it.
  std::vector<std::vector<std::pair<double, int>>> along(pc.edges.size());
  for (size_t e = 0; e < pc.edges.size(); ++e)
    for (size_t k = 0; k < edge_sites[e].size(); ++k)
      along[e].push_back({arc[e][k], edge_sites[e][k]});
  for (size_t p = 0; p < pm.sites.size(); ++p)
    if (pm.sites[p].kind == Site::Kind::Edge && p >= in.points.size())
      along[pm.sites[p].edge].push_back(
          {pm.sites[p].lambda * arc[pm.sites[p].edge].back(), static_cast<int>(p)});
  std::unordered_map<uint64_t, int> constrained;  // directed (a, b) along edge -> edge
  for (size_t e = 0; e < pc.edges.size(); ++e) {
    auto& l = along[e];
    std::sort(l.begin(), l.end());
    for (size_t k = 0; k + 1 < l.size(); ++k)
      constrained[key(l[k].second, l[k + 1].second)] = static_cast<int>(e);
  }
  auto constraint = [&](int a, int b) -> std::pair<int, bool> {  // (edge, a->b runs along it)
    if (auto it = constrained.find(key(a, b)); it != constrained.end()) return {it->second, true};
    if (auto it = constrained.find(key(b, a)); it != constrained.end()) return {it->second, false};
    return {-1, false};
  };

  // Triangles as site triples, with adjacency by directed edge.
  std::vector<Tri> tris = out.triangles;
  std::unordered_map<uint64_t, int> half;  // directed edge -> triangle
  auto index_tri = [&](int t) {
    for (int j = 0; j < 3; ++j) half[key(tris[t][j], tris[t][(j + 1) % 3])] = t;
  };
  for (size_t t = 0; t < tris.size(); ++t) index_tri(static_cast<int>(t));
  // Faces by flooding from constrained sides across unconstrained edges.
  std::vector<int> face(tris.size(), -1);
  std::deque<int> queue;
  for (size_t t = 0; t < tris.size(); ++t)
    for (int j = 0; j < 3 && face[t] < 0; ++j) {
      const auto [e, fwd] = constraint(tris[t][j], tris[t][(j + 1) % 3]);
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
      if (constraint(a, b).first >= 0) continue;
      auto it = half.find(key(b, a));
      if (it != half.end() && face[it->second] < 0) {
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
  auto on_drawing = [&](int s) { return pm.sites[s].kind != Site::Kind::Interior; };
  auto new_interior = [&](Vec2 p, int f) {
    Site s;
    s.position = p;
    s.face = f;
    pm.sites.push_back(s);
    return static_cast<int>(pm.sites.size()) - 1;
  };
  // Split chords: unconstrained edges with both ends on the drawing.
  std::vector<std::pair<int, int>> chords;
  for (size_t t = 0; t < tris.size(); ++t)
    for (int j = 0; j < 3; ++j) {
      const int a = tris[t][j], b = tris[t][(j + 1) % 3];
      if (a < b && on_drawing(a) && on_drawing(b) && constraint(a, b).first < 0)
        chords.push_back({a, b});
    }
  for (auto [a, b] : chords) {
    const int t1 = half.at(key(a, b)), t2 = half.at(key(b, a));
    auto third = [&](int t, int x, int y) {
      for (int v : tris[t])
        if (v != x && v != y) return v;
      return -1;
    };
    const int c = third(t1, a, b), d = third(t2, a, b);
    const int m = new_interior(0.5 * (pm.sites[a].position + pm.sites[b].position), face[t1]);
    half.erase(key(a, b));
    half.erase(key(b, a));
    tris[t1] = {a, m, c};
    tris[t2] = {b, m, d};
    tris.push_back({m, b, c});
    tris.push_back({m, a, d});
    face.push_back(face[t1]);
    face.push_back(face[t2]);
    for (int t : {t1, t2, static_cast<int>(tris.size()) - 2, static_cast<int>(tris.size()) - 1})
      index_tri(t);
  }
  // Triangles bounded by the drawing alone get a centroid.
  const size_t before = tris.size();
  for (size_t t = 0; t < before; ++t) {
    const auto [a, b, c] = tris[t];
    if (!on_drawing(a) || !on_drawing(b) || !on_drawing(c)) continue;
    const int m = new_interior(
        (1.0 / 3) * (pm.sites[a].position + pm.sites[b].position + pm.sites[c].position), face[t]);
    tris[t] = {a, b, m};
    tris.push_back({b, c, m});
    tris.push_back({c, a, m});
    face.push_back(face[t]);
    face.push_back(face[t]);
    for (int u : {static_cast<int>(t), static_cast<int>(tris.size()) - 2,
                  static_cast<int>(tris.size()) - 1})
      index_tri(u);
  }
  for (Site& s : pm.sites)
    if (s.kind == Site::Kind::Interior && s.face >= 0) s.interior = pm.interior_sites++;

  // Resolve corners: Edge sites by the triangle's face, Vertex sites by turning clockwise
  // around the vertex to the constrained edge that leaves it with the face on its left.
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
          const auto [e, fwd] = constraint(r.site, p);
          if (e >= 0) {
            r.corner = pc.corner_start[2 * e + (fwd ? 0 : 1)];
            break;
          }
          u = half.at(key(p, r.site));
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
  return pm;
}

}  // namespace

}  // namespace smoothsketch::embedding
