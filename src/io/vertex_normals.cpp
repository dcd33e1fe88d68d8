// SPDX-License-Identifier: GPL-3.0-or-later
#include "vertex_normals.hpp"

#include <cmath>

namespace smoothsketch {

std::vector<std::array<float, 3>> vertex_normals(const TriMesh& mesh) {
  // The cross product's length is twice the face's area: summing it weights by area.
  std::vector<Vec3> sum(mesh.vertices.size(), Vec3{0, 0, 0});
  for (const Tri& f : mesh.faces) {
    const Vec3& a = mesh.vertices[f[0]];
    const Vec3 n = cross(sub(mesh.vertices[f[1]], a), sub(mesh.vertices[f[2]], a));
    if (!std::isfinite(n[0]) || !std::isfinite(n[1]) || !std::isfinite(n[2])) continue;
    for (int i : f)
      for (int k = 0; k < 3; ++k) sum[i][k] += n[k];
  }
  std::vector<std::array<float, 3>> out(sum.size());
  for (std::size_t i = 0; i < sum.size(); ++i) {
    const double len = norm(sum[i]);
    if (len > 0 && std::isfinite(len))
      out[i] = {static_cast<float>(sum[i][0] / len), static_cast<float>(sum[i][1] / len),
                static_cast<float>(sum[i][2] / len)};
    else
      out[i] = {0, 0, 1};
  }
  return out;
}

}  // namespace smoothsketch
