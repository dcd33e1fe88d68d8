// SPDX-License-Identifier: GPL-3.0-or-later
// Edge table, the planar cotangent weight and area, and the cut of the embedding along its folds.
#include <algorithm>
#include <cmath>
#include <numeric>

#include "smoothsketch/error.hpp"
#include "smoothsketch/tolerances.hpp"
#include "surface_steps.hpp"

namespace smoothsketch::surface {

namespace {
// A corner whose sine is below this fraction of its cosine is degenerate (its cotangent is
// the clamp's floor).
constexpr double kDegenerateSine = 1e-14;
// The least cotangent weight.
constexpr double kMinCot = 1e-2;
}  // namespace

double planar_cot(const Vec3& a, const Vec3& b, const Vec3& c) {
  const double ux = b[0] - a[0], uy = b[1] - a[1], vx = c[0] - a[0], vy = c[1] - a[1];
  const double cr = std::abs(ux * vy - uy * vx);
  const double d = ux * vx + uy * vy;
  if (cr < kDegenerateSine * (std::abs(d) + kNonZero)) return kMinCot;
  return std::max(d / cr, kMinCot);
}

double planar_area(const Vec3& a, const Vec3& b, const Vec3& c) {
  return 0.5 * std::abs((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]));
}

PlanarWeights planar_weights(const TriMesh& m, const EdgeTable& t) {
  const int nv = static_cast<int>(m.vertices.size());
  const int nf = static_cast<int>(m.faces.size());
  std::vector<double> w(t.edges.size(), 0.0), mass(nv, 0.0);
  for (int f = 0; f < nf; ++f) {
    const Tri& tri = m.faces[f];
    const double a = planar_area(m.vertices[tri[0]], m.vertices[tri[1]], m.vertices[tri[2]]);
    for (int k = 0; k < 3; ++k) {
      mass[tri[k]] += a / 3;
      // The edge (k, k+1) is opposite corner k+2.
      const double c = planar_cot(m.vertices[tri[(k + 2) % 3]], m.vertices[tri[k]],
                                  m.vertices[tri[(k + 1) % 3]]);
      w[t.face_edges[f][k]] += 0.5 * c;
    }
  }
  return {std::move(w), std::move(mass)};
}

EdgeTable edge_table(const TriMesh& mesh) {
  // Each undirected edge is kept in the bucket of its smaller end (buckets are a few entries
  // long): linear time, no hashing.
  const size_t n = mesh.vertices.size();
  std::vector<int> start(n + 1, 0);
  for (const Tri& f : mesh.faces)
    for (int k = 0; k < 3; ++k) {
      const int a = std::min(f[k], f[(k + 1) % 3]);
      if (a < 0 || static_cast<size_t>(std::max(f[k], f[(k + 1) % 3])) >= n)
        throw Error("surface: a face refers to a vertex that does not exist");
      ++start[a + 1];
    }
  for (size_t v = 0; v < n; ++v) start[v + 1] += start[v];
  std::vector<int> fill(start.begin(), start.end() - 1), bucket(start[n], -1);  // edge ids
  EdgeTable t;
  t.face_edges.resize(mesh.faces.size());
  t.edges.reserve(3 * mesh.faces.size() / 2 + 1);  // exact for a closed mesh
  t.edge_faces.reserve(3 * mesh.faces.size() / 2 + 1);
  for (size_t f = 0; f < mesh.faces.size(); ++f) {
    for (int k = 0; k < 3; ++k) {
      int a = mesh.faces[f][k], b = mesh.faces[f][(k + 1) % 3];
      if (a > b) std::swap(a, b);
      int id = -1;
      for (int i = start[a]; i < fill[a]; ++i)
        if (t.edges[bucket[i]][1] == b) id = bucket[i];
      if (id < 0) {
        id = static_cast<int>(t.edges.size());
        bucket[fill[a]++] = id;
        t.edges.push_back({a, b});
        t.edge_faces.push_back({static_cast<int>(f), -1});
      } else {
        auto& ef = t.edge_faces[id];
        if (ef[1] != -1) throw Error("surface: the embedding has a non-manifold edge");
        ef[1] = static_cast<int>(f);
      }
      t.face_edges[f][k] = id;
    }
  }
  return t;
}

namespace {
int root(std::vector<int>& p, int x) {
  while (p[x] != x) x = p[x] = p[p[x]];
  return x;
}
}  // namespace

Patches fold_patches(const Embedding& e, const EdgeTable& t) {
  const size_t nf = e.mesh.faces.size();
  auto sheet = [&](int f) {
    if (f < 0 || static_cast<size_t>(f) >= e.face_panel.size()) return 0;
    const int p = e.face_panel[f];
    return p >= 0 && static_cast<size_t>(p) < e.panels.size() ? e.panels[p].sheet : 0;
  };
  Patches out;
  out.edge_is_fold.assign(t.edges.size(), false);
  out.vertex_on_fold.assign(e.mesh.vertices.size(), false);
  std::vector<int> parent(nf);
  std::iota(parent.begin(), parent.end(), 0);
  for (size_t i = 0; i < t.edges.size(); ++i) {
    const auto [f, g] = t.edge_faces[i];
    if (g < 0) throw Error("surface: the embedding is not closed (a boundary edge)");
    if ((sheet(f) - sheet(g)) % 2 != 0) {
      out.edge_is_fold[i] = true;
      out.vertex_on_fold[t.edges[i][0]] = out.vertex_on_fold[t.edges[i][1]] = true;
    } else {
      parent[root(parent, f)] = root(parent, g);
    }
  }
  out.face_patch.assign(nf, -1);
  std::vector<int> id(nf, -1);
  for (size_t f = 0; f < nf; ++f) {
    const int r = root(parent, static_cast<int>(f));
    if (id[r] < 0) id[r] = out.count++;
    out.face_patch[f] = id[r];
  }
  return out;
}

VertexNeighbours vertex_neighbours(const TriMesh& mesh) {
  VertexNeighbours n;
  n.start.assign(mesh.vertices.size() + 1, 0);
  for (const Tri& t : mesh.faces)
    for (int v : t) ++n.start[v + 1];
  for (size_t v = 0; v < mesh.vertices.size(); ++v) n.start[v + 1] += n.start[v];
  n.neighbour.resize(n.start.back());
  std::vector<int> fill(n.start.begin(), n.start.end() - 1);
  for (const Tri& t : mesh.faces)
    for (int k = 0; k < 3; ++k) n.neighbour[fill[t[k]]++] = t[(k + 1) % 3];
  return n;
}

NeighbourAverage neighbour_average(const TriMesh& mesh, const EdgeTable& t, const MoveMask& mask) {
  const size_t n = mesh.vertices.size();
  NeighbourAverage a;
  a.degree.assign(n, 0);
  for (const auto& e : t.edges) {
    a.degree[e[0]]++;
    a.degree[e[1]]++;
  }
  a.start.assign(n + 1, 0);
  for (size_t v = 0; v < n; ++v) a.start[v + 1] = a.start[v] + a.degree[v];
  a.neighbour.resize(a.start[n]);
  a.weight.resize(a.start[n]);
  std::vector<int> fill(a.start.begin(), a.start.end() - 1);
  for (const auto& e : t.edges) {
    a.neighbour[fill[e[0]]++] = e[1];
    a.neighbour[fill[e[1]]++] = e[0];
  }
  for (size_t v = 0; v < n; ++v) {
    const int b = a.start[v], end = a.start[v + 1];
    if (!mask.on_fold(v)) {
      for (int k = b; k < end; ++k) a.weight[k] = 1.0 / (end - b);
      continue;
    }
    // Fold vertex: one unit per neighbour along the fold, one per sheet.
    int along = 0, above = 0, below = 0;
    auto side = [&](int w) {
      return mask.on_fold(w) ? 0 : mesh.vertices[w][2] > mesh.vertices[v][2] ? 1 : -1;
    };
    for (int k = b; k < end; ++k) {
      const int s = side(a.neighbour[k]);
      (s == 0 ? along : s > 0 ? above : below)++;
    }
    const double units = along + (above > 0) + (below > 0);
    for (int k = b; k < end; ++k) {
      const int s = side(a.neighbour[k]);
      a.weight[k] = (s == 0 ? 1.0 : 1.0 / (s > 0 ? above : below)) / units;
    }
  }
  return a;
}

}  // namespace smoothsketch::surface
