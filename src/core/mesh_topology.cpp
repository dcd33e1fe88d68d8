// SPDX-License-Identifier: GPL-3.0-or-later
#include "smoothsketch/mesh_topology.hpp"

#include <algorithm>
#include <numeric>
#include <utility>

namespace smoothsketch {

namespace {
int find_root(std::vector<int>& parent, int x) {
  while (parent[x] != x) x = parent[x] = parent[parent[x]];
  return x;
}
}  // namespace

double signed_volume(const TriMesh& mesh) {
  double v = 0;
  for (const Tri& f : mesh.faces) {
    const Vec3 &p = mesh.vertices[f[0]], &q = mesh.vertices[f[1]], &r = mesh.vertices[f[2]];
    v += p[0] * (q[1] * r[2] - q[2] * r[1]) - p[1] * (q[0] * r[2] - q[2] * r[0]) +
         p[2] * (q[0] * r[1] - q[1] * r[0]);
  }
  return v / 6.0;
}

MeshTopology mesh_topology(const TriMesh& mesh) {
  MeshTopology t;
  t.faces = static_cast<int>(mesh.faces.size());
  const int nv = static_cast<int>(mesh.vertices.size());
  // Directed edge counts tell boundary, non-manifold and misoriented edges apart: every
  // directed edge goes to the bucket of its smaller end as (larger end, forward?); a bucket
  // holds a few entries, so each undirected edge is found by a short scan (no sort, no map).
  std::vector<int> start(nv + 1, 0);
  std::vector<int> parent(nv);
  std::iota(parent.begin(), parent.end(), 0);
  std::vector<bool> used(nv, false);
  for (const Tri& f : mesh.faces)
    for (int k = 0; k < 3; ++k) {
      const int a = f[k], b = f[(k + 1) % 3];
      used[a] = true;
      ++start[std::min(a, b) + 1];
      parent[find_root(parent, a)] = find_root(parent, b);
    }
  for (int v = 0; v < nv; ++v) start[v + 1] += start[v];
  std::vector<std::pair<int, bool>> bucket(start[nv]);
  std::vector<int> fill(start.begin(), start.end() - 1);
  for (const Tri& f : mesh.faces)
    for (int k = 0; k < 3; ++k) {
      const int a = f[k], b = f[(k + 1) % 3];
      bucket[fill[std::min(a, b)]++] = {std::max(a, b), a < b};
    }
  t.signed_volume = signed_volume(mesh);
  for (int v = 0; v < nv; ++v) {
    const auto first = bucket.begin() + start[v], last = bucket.begin() + start[v + 1];
    std::sort(first, last);  // a handful of entries
    for (auto i = first; i != last;) {
      auto j = i;
      int forward = 0;
      while (j != last && j->first == i->first) forward += (j++)->second;
      const auto total = j - i;
      ++t.edges;
      if (total == 1)
        ++t.boundary_edges;
      else if (total > 2)
        ++t.nonmanifold_edges;
      else if (forward != 1)
        ++t.misoriented_edges;
      i = j;
    }
  }
  for (int v = 0; v < nv; ++v) {
    if (!used[v]) continue;
    ++t.vertices;
    if (find_root(parent, v) == v) ++t.components;
  }
  t.euler_characteristic = t.vertices - t.edges + t.faces;
  t.genus = (2 * t.components - t.euler_characteristic) / 2;
  return t;
}

}  // namespace smoothsketch
