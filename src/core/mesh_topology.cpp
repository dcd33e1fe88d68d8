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
    v += p[0] * (q[1] * r[2] - q[2] * r[1]) - p[1] * (q[0] * r[2] - q[2] * r[0]) + p[2] * (q[0] * r[1] - q[1] * r[0]);
  }
  return v / 6.0;
}

MeshTopology mesh_topology(const TriMesh& mesh) {
  MeshTopology t;
  t.faces = static_cast<int>(mesh.faces.size());
  const int nv = static_cast<int>(mesh.vertices.size());
  // Directed edge counts tell boundary, non-manifold and misoriented edges apart: every
  // directed edge as (min, max, forward?), sorted, so each undirected edge is one run.
  std::vector<std::pair<long long, bool>> uses;
  uses.reserve(3 * mesh.faces.size());
  std::vector<int> parent(nv);
  std::iota(parent.begin(), parent.end(), 0);
  std::vector<bool> used(nv, false);
  for (const Tri& f : mesh.faces) {
    for (int k = 0; k < 3; ++k) {
      const int a = f[k], b = f[(k + 1) % 3];
      used[a] = true;
      uses.emplace_back(static_cast<long long>(std::min(a, b)) * nv + std::max(a, b), a < b);
      parent[find_root(parent, a)] = find_root(parent, b);
    }
  }
  std::sort(uses.begin(), uses.end());
  t.signed_volume = signed_volume(mesh);
  for (size_t i = 0; i < uses.size();) {
    size_t j = i;
    int forward = 0;
    while (j < uses.size() && uses[j].first == uses[i].first) forward += uses[j++].second;
    const int total = static_cast<int>(j - i);
    ++t.edges;
    if (total == 1) ++t.boundary_edges;
    else if (total > 2) ++t.nonmanifold_edges;
    else if (forward != 1) ++t.misoriented_edges;
    i = j;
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
