// The paper's mass-spring inflation: length springs + area-proportional pressure springs.
#include <algorithm>
#include <cmath>

#include "surface/surface_steps.hpp"

namespace smoothsketch::surface {

namespace {
Vec3 sub(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
Vec3 crossp(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
double len(const Vec3& a) { return std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]); }
}  // namespace

// Forces per vertex: sum over edges of (x_j - x_i) (rest length zero, unit stiffness) plus
// pressure * (area-weighted normal)/3 from each incident face, scaled so that both terms
// have the units of length: pressure / mean edge length. Damped explicit steps (overdamped
// dynamics); each step is clamped to `step` mean edge lengths so it never tangles.
int mass_spring_inflate(TriMesh& mesh, const MoveMask& mask, const InflateOptions& o) {
  const EdgeTable t = edge_table(mesh);
  const size_t n = mesh.vertices.size();
  if (n == 0 || t.edges.empty()) return 0;
  double mean = 0;
  for (const auto& e : t.edges) mean += len(sub(mesh.vertices[e[0]], mesh.vertices[e[1]]));
  mean /= static_cast<double>(t.edges.size());
  std::vector<int> degree(n, 0);
  for (const auto& e : t.edges) degree[e[0]]++, degree[e[1]]++;
  int steps = 0;
  std::vector<Vec3> force(n);
  for (; steps < o.max_steps; ++steps) {
    std::fill(force.begin(), force.end(), Vec3{0, 0, 0});
    for (const auto& e : t.edges) {
      const Vec3 d = sub(mesh.vertices[e[1]], mesh.vertices[e[0]]);
      for (int c = 0; c < 3; ++c) force[e[0]][c] += d[c], force[e[1]][c] -= d[c];
    }
    for (const Tri& f : mesh.faces) {
      const Vec3 an = crossp(sub(mesh.vertices[f[1]], mesh.vertices[f[0]]), sub(mesh.vertices[f[2]], mesh.vertices[f[0]]));
      for (int v : f)
        for (int c = 0; c < 3; ++c) force[v][c] += o.pressure * an[c] / (6.0 * mean);
    }
    double biggest = 0;
    for (size_t v = 0; v < n; ++v) {
      Vec3 d{};
      for (int c = 0; c < 3; ++c)
        d[c] = (mask.free.empty() || mask.free[v][c]) ? force[v][c] / (2.0 * degree[v] + 1e-12) : 0.0;
      const double l = len(d), cap = o.step * mean;
      const double s = l > cap ? cap / l : 1.0;
      for (int c = 0; c < 3; ++c) mesh.vertices[v][c] += s * d[c];
      biggest = std::max(biggest, s * l);
    }
    if (biggest < o.tol * mean) break;
  }
  return steps;
}

}  // namespace smoothsketch::surface
