// SPDX-License-Identifier: GPL-3.0-or-later
// Radius of curvature of the lift per vertex (see surface_steps.hpp).
#include <algorithm>
#include <cmath>

#include "smoothsketch/tolerances.hpp"
#include "surface_steps.hpp"

namespace smoothsketch::surface {

namespace {
// The least edge length a turn is divided by: coincident vertices give a large, finite
// curvature instead of an infinite one.
constexpr double kMinEdgeLength = 1e-12;
}  // namespace

std::vector<double> curvature_radius(const TriMesh& lift, const EdgeTable& edges,
                                     const Patches& patches) {
  const size_t n = lift.vertices.size();
  std::vector<Vec3> normal(n, Vec3{0, 0, 0});
  for (const Tri& t : lift.faces) {
    const Vec3 an = cross(sub(lift.vertices[t[1]], lift.vertices[t[0]]),
                          sub(lift.vertices[t[2]], lift.vertices[t[0]]));
    for (int v : t)
      for (int k = 0; k < 3; ++k) normal[v][k] += an[k];
  }
  for (Vec3& nv : normal)
    if (const double l = norm(nv); l > 0)
      for (double& x : nv) x /= l;
  std::vector<char> near_fold(n, 0);
  for (const auto& e : edges.edges)
    if (patches.vertex_on_fold[e[0]] || patches.vertex_on_fold[e[1]])
      near_fold[e[0]] = near_fold[e[1]] = 1;
  std::vector<double> kappa(n, 0.0);
  for (const auto& e : edges.edges) {
    if (near_fold[e[0]] || near_fold[e[1]]) continue;
    const double turn = std::acos(std::clamp(dot(normal[e[0]], normal[e[1]]), -1.0, 1.0));
    const double k =
        turn / std::max(norm(sub(lift.vertices[e[0]], lift.vertices[e[1]])), kMinEdgeLength);
    kappa[e[0]] = std::max(kappa[e[0]], k);
    kappa[e[1]] = std::max(kappa[e[1]], k);
  }
  std::vector<double> radius(n);
  for (size_t v = 0; v < n; ++v) radius[v] = kappa[v] > 0 ? 1.0 / kappa[v] : 1e300;
  return radius;
}

double planar_gradient_norm(const TriMesh& m, const Tri& tri, const std::vector<double>& f) {
  const Vec3 &a = m.vertices[tri[0]], &b = m.vertices[tri[1]], &c = m.vertices[tri[2]];
  const double ux = b[0] - a[0], uy = b[1] - a[1], vx = c[0] - a[0], vy = c[1] - a[1];
  const double det = ux * vy - uy * vx;
  if (std::abs(det) < kNonZero) return 0;
  const double d1 = f[tri[1]] - f[tri[0]], d2 = f[tri[2]] - f[tri[0]];
  return std::hypot((d1 * vy - d2 * uy) / det, (d2 * ux - d1 * vx) / det);
}

std::vector<double> strip_radius(const TriMesh& mesh, const std::vector<double>& h) {
  std::vector<double> r(mesh.faces.size());
  for (size_t f = 0; f < mesh.faces.size(); ++f) {
    const Tri& tri = mesh.faces[f];
    const double mean = (h[tri[0]] + h[tri[1]] + h[tri[2]]) / 3;
    const double g = planar_gradient_norm(mesh, tri, h);
    r[f] = std::sqrt(std::max(2 * mean + g * g, 0.0));
  }
  return r;
}

}  // namespace smoothsketch::surface
