// SPDX-License-Identifier: GPL-3.0-or-later
// Hand-built embeddings (what the embedding stage produces) for surface tests: spheres,
// a front torus and a small sphere stacked in front of a big one.
#pragma once
#include <cmath>
#include <vector>

#include "smoothsketch/embedding.hpp"

namespace smoothsketch::fixtures {

// A planar triangulation of concentric rings (radii ascending; a first radius 0 is a centre
// point), counter-clockwise triangles.
struct Rings {
  std::vector<Vec2> points;
  std::vector<int> ring;  // ring index of each point
  std::vector<Tri> tris;
  std::vector<int> tri_ring;  // inner ring index of each triangle's band
};

inline Rings make_rings(const std::vector<double>& radii, double spacing, Vec2 centre = {0, 0}) {
  Rings r;
  std::vector<std::vector<int>> ids(radii.size());
  for (size_t i = 0; i < radii.size(); ++i) {
    const int n = radii[i] == 0
                      ? 1
                      : std::max(8, static_cast<int>(std::lround(2 * M_PI * radii[i] / spacing)));
    const double phase = 0.5 * static_cast<double>(i % 2);  // staggered rings
    for (int k = 0; k < n; ++k) {
      const double a = 2 * M_PI * (k + phase) / n;
      ids[i].push_back(static_cast<int>(r.points.size()));
      r.points.push_back({centre.x + radii[i] * std::cos(a), centre.y + radii[i] * std::sin(a)});
      r.ring.push_back(static_cast<int>(i));
    }
  }
  auto angle = [&](int id) {
    double a = std::atan2(r.points[id].y - centre.y, r.points[id].x - centre.x);
    return a < 0 ? a + 2 * M_PI : a;
  };
  for (size_t i = 0; i + 1 < radii.size(); ++i) {
    const auto &in = ids[i], &out = ids[i + 1];
    if (in.size() == 1) {
      for (size_t k = 0; k < out.size(); ++k) {
        r.tris.push_back({in[0], out[k], out[(k + 1) % out.size()]});
        r.tri_ring.push_back(static_cast<int>(i));
      }
      continue;
    }
    // Merge the two rings by angle; angles increase with the index within a ring.
    const size_t na = in.size(), nb = out.size();
    auto next_angle = [&](const std::vector<int>& ring, size_t k) {
      return k + 1 < ring.size() ? angle(ring[k + 1]) : angle(ring[0]) + 2 * M_PI;
    };
    size_t a = 0, b = 0;
    while (a < na || b < nb) {
      const double ta = a < na ? next_angle(in, a) : 1e9, tb = b < nb ? next_angle(out, b) : 1e9;
      if (ta < tb) {
        r.tris.push_back({in[a % na], out[b % nb], in[(a + 1) % na]});
        ++a;
      } else {
        r.tris.push_back({in[a % na], out[b % nb], out[(b + 1) % nb]});
        ++b;
      }
      r.tri_ring.push_back(static_cast<int>(i));
    }
  }
  // Make every triangle counter-clockwise.
  for (Tri& t : r.tris) {
    const Vec2 p = r.points[t[0]], q = r.points[t[1]], s = r.points[t[2]];
    if (cross(q - p, s - p) < 0) std::swap(t[1], t[2]);
  }
  return r;
}

// Builder: adds sheets (copies of a planar triangulation's triangles) to one embedding.
struct Builder {
  Embedding e;
  const Rings* rings = nullptr;
  int site_offset = 0;

  // Vertex per planar point for one sheet; `shared` gives an existing vertex to reuse.
  std::vector<int> copy_vertices(const std::vector<int>& shared, double z) {
    std::vector<int> id(rings->points.size(), -1);
    for (size_t p = 0; p < rings->points.size(); ++p) {
      if (!shared.empty() && shared[p] >= 0) {
        id[p] = shared[p];
        continue;
      }
      id[p] = static_cast<int>(e.mesh.vertices.size());
      e.mesh.vertices.push_back({rings->points[p].x, rings->points[p].y, z});
      e.vertex_site.push_back(site_offset + static_cast<int>(p));
      e.vertex_panel.push_back(-1);
      e.vertex_cluster.push_back(-1);
      e.vertex_edge.push_back(-1);
      e.vertex_on_fold.push_back(false);
    }
    return id;
  }
  void add_faces(const std::vector<int>& id, int panel, bool flip, int band_lo, int band_hi) {
    for (size_t t = 0; t < rings->tris.size(); ++t) {
      const int band = rings->tri_ring[t];
      if (band < band_lo || band >= band_hi) continue;
      Tri f{id[rings->tris[t][0]], id[rings->tris[t][1]], id[rings->tris[t][2]]};
      if (flip) std::swap(f[1], f[2]);
      e.mesh.faces.push_back(f);
      e.face_panel.push_back(panel);
      for (int v : f)
        if (e.vertex_panel[v] == -1) e.vertex_panel[v] = panel;
    }
  }
};

// Sheet 0 (front) and sheet 1 (back) of one disk, glued along the outer ring: a sphere.
inline Embedding sphere(double radius = 0.9, double spacing = 0.05, Vec2 centre = {0, 0}) {
  std::vector<double> radii{0};
  const int n = std::max(2, static_cast<int>(std::lround(radius / spacing)));
  for (int i = 1; i <= n; ++i) radii.push_back(radius * i / n);
  static thread_local Rings rings;
  rings = make_rings(radii, spacing, centre);
  Builder b;
  b.rings = &rings;
  b.e.panels = {{0, 0}, {0, 1}};
  const auto front = b.copy_vertices({}, 0.1);
  std::vector<int> shared(rings.points.size(), -1);
  for (size_t p = 0; p < rings.points.size(); ++p)
    if (rings.ring[p] == n) {
      shared[p] = front[p];
      b.e.vertex_on_fold[front[p]] = true;
    }
  const auto back = b.copy_vertices(shared, -0.1);
  b.add_faces(front, 0, false, 0, n);
  b.add_faces(back, 1, true, 0, n);
  b.e.euler_characteristic = 2;
  b.e.components = 1;
  b.e.genus = 0;
  return b.e;
}

// A front torus: two copies of an annulus glued along both rings.
inline Embedding front_torus(double inner = 0.35, double outer = 0.9, double spacing = 0.05) {
  std::vector<double> radii;
  const int n = std::max(2, static_cast<int>(std::lround((outer - inner) / spacing)));
  for (int i = 0; i <= n; ++i) radii.push_back(inner + (outer - inner) * i / n);
  static thread_local Rings rings;
  rings = make_rings(radii, spacing);
  Builder b;
  b.rings = &rings;
  b.e.panels = {{0, 0}, {0, 1}};
  const auto front = b.copy_vertices({}, 0.1);
  std::vector<int> shared(rings.points.size(), -1);
  for (size_t p = 0; p < rings.points.size(); ++p)
    if (rings.ring[p] == 0 || rings.ring[p] == n) {
      shared[p] = front[p];
      b.e.vertex_on_fold[front[p]] = true;
    }
  const auto back = b.copy_vertices(shared, -0.1);
  b.add_faces(front, 0, false, 0, n);
  b.add_faces(back, 1, true, 0, n);
  b.e.euler_characteristic = 0;
  b.e.components = 1;
  b.e.genus = 1;
  return b.e;
}

// A small sphere drawn in front of a big one (both centred): the inner disk has 4 sheets
// (small front, small back, big front, big back), the annulus 2.
inline Embedding stacked_spheres(double small_r = 0.4, double big_r = 0.9, double spacing = 0.05) {
  std::vector<double> radii{0};
  const int ns = std::max(2, static_cast<int>(std::lround(small_r / spacing)));
  const int nb = std::max(2, static_cast<int>(std::lround((big_r - small_r) / spacing)));
  for (int i = 1; i <= ns; ++i) radii.push_back(small_r * i / ns);
  for (int i = 1; i <= nb; ++i) radii.push_back(small_r + (big_r - small_r) * i / nb);
  const int outer = ns + nb;
  static thread_local Rings rings;
  rings = make_rings(radii, spacing);
  Builder b;
  b.rings = &rings;
  // Planar face 0 = inner disk, 1 = annulus.
  b.e.panels = {{0, 0}, {0, 1}, {0, 2}, {0, 3}, {1, 0}, {1, 1}};
  const auto a = b.copy_vertices({}, 0.3);  // small front (only inner points used)
  std::vector<int> shared(rings.points.size(), -1);
  for (size_t p = 0; p < rings.points.size(); ++p)
    if (rings.ring[p] == ns) {
      shared[p] = a[p];
      b.e.vertex_on_fold[a[p]] = true;
    }
  const auto bb = b.copy_vertices(shared, 0.2);  // small back
  const auto c = b.copy_vertices({}, 0.1);       // big front
  std::fill(shared.begin(), shared.end(), -1);
  for (size_t p = 0; p < rings.points.size(); ++p)
    if (rings.ring[p] == outer) {
      shared[p] = c[p];
      b.e.vertex_on_fold[c[p]] = true;
    }
  const auto d = b.copy_vertices(shared, -0.1);  // big back
  b.add_faces(a, 0, false, 0, ns);
  b.add_faces(bb, 1, true, 0, ns);
  b.add_faces(c, 2, false, 0, ns);
  b.add_faces(d, 3, true, 0, ns);
  b.add_faces(c, 4, false, ns, outer);
  b.add_faces(d, 5, true, ns, outer);
  // Drop vertices no face uses (the copies include points outside the inner disk).
  std::vector<int> remap(b.e.mesh.vertices.size(), -1);
  for (const Tri& f : b.e.mesh.faces)
    for (int v : f) remap[v] = 0;
  Embedding out = b.e;
  out.mesh.vertices.clear();
  out.vertex_site.clear();
  out.vertex_panel.clear();
  out.vertex_cluster.clear();
  out.vertex_edge.clear();
  out.vertex_on_fold.clear();
  for (size_t v = 0; v < remap.size(); ++v) {
    if (remap[v] < 0) continue;
    remap[v] = static_cast<int>(out.mesh.vertices.size());
    out.mesh.vertices.push_back(b.e.mesh.vertices[v]);
    out.vertex_site.push_back(b.e.vertex_site[v]);
    out.vertex_panel.push_back(b.e.vertex_panel[v]);
    out.vertex_cluster.push_back(-1);
    out.vertex_edge.push_back(-1);
    out.vertex_on_fold.push_back(b.e.vertex_on_fold[v]);
  }
  for (Tri& f : out.mesh.faces)
    for (int& v : f) v = remap[v];
  out.euler_characteristic = 4;
  out.components = 2;
  out.genus = 0;
  return out;
}

}  // namespace smoothsketch::fixtures
