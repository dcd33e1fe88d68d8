// SPDX-License-Identifier: GPL-3.0-or-later
// The paper's mass-spring inflation: length springs + area-proportional pressure springs.
#include <algorithm>
#include <cmath>

#include "smoothsketch/mesh_topology.hpp"
#include "surface_steps.hpp"

namespace smoothsketch::surface {

namespace {
// Added to a vertex's spring weight, so an isolated vertex (no neighbour) gets a zero move
// instead of a division by 0.
constexpr double kIsolatedWeight = 1e-12;

// Spring and unit-pressure forces per vertex (the two terms of mass_spring_inflate), and the
// enclosed volume, from the same cross products (p0 . ((p1 - p0) x (p2 - p0)) = p0 . (p1 x p2)).
struct Forces {
  std::vector<Vec3> spring, pressure;
  double volume = 0;
};
// Springs: degree x (balanced neighbour average - x), which off the folds is the plain sum of
// the edge vectors. A fold vertex's pressure has no z part: the surface is vertical there, so
// its normal is horizontal (the fans' imbalance would otherwise tilt it up or down).
void compute_forces(const TriMesh& mesh, const NeighbourAverage& avg, const MoveMask& mask,
                    double mean, Forces& f) {
  const size_t n = mesh.vertices.size();
  f.spring.resize(n);
  f.pressure.assign(n, Vec3{0, 0, 0});
  for (size_t v = 0; v < n; ++v) {
    const Vec3& x = mesh.vertices[v];
    Vec3 s{0, 0, 0};
    for (int k = avg.start[v]; k < avg.start[v + 1]; ++k) {
      const Vec3& y = mesh.vertices[avg.neighbour[k]];
      for (int c = 0; c < 3; ++c) s[c] += avg.weight[k] * (y[c] - x[c]);
    }
    for (int c = 0; c < 3; ++c) f.spring[v][c] = avg.degree[v] * s[c];
  }
  const double to_force = 1.0 / (6.0 * mean);
  double six_volume = 0;
  for (const Tri& tri : mesh.faces) {
    const Vec3& p = mesh.vertices[tri[0]];
    const Vec3 an = cross(sub(mesh.vertices[tri[1]], p), sub(mesh.vertices[tri[2]], p));
    six_volume += dot(p, an);
    for (int v : tri)
      for (int c = 0; c < 3; ++c) f.pressure[v][c] += an[c] * to_force;
  }
  f.volume = six_volume / 6.0;
  for (size_t v = 0; v < n; ++v)
    if (mask.on_fold(v)) f.pressure[v][2] = 0;
}

// Over the neighbour lists (each edge twice: the same mean).
double mean_edge(const TriMesh& mesh, const NeighbourAverage& a) {
  double mean = 0;
  for (size_t v = 0; v + 1 < a.start.size(); ++v)
    for (int k = a.start[v]; k < a.start[v + 1]; ++k)
      mean += norm(sub(mesh.vertices[v], mesh.vertices[a.neighbour[k]]));
  return mean / static_cast<double>(std::max<size_t>(a.neighbour.size(), 1));
}
}  // namespace

double equilibrium_pressure(const TriMesh& mesh, const MoveMask& mask, bool keep_outline) {
  return equilibrium_pressure(mesh, mask, neighbour_average(mesh, edge_table(mesh), mask),
                              keep_outline);
}

double equilibrium_pressure(const TriMesh& mesh, const MoveMask& mask, const NeighbourAverage& avg,
                            bool keep_outline) {
  if (avg.neighbour.empty()) return 0;
  Forces f;
  compute_forces(mesh, avg, mask, mean_edge(mesh, avg), f);
  // Along each vertex normal (the pressure force's own direction), over the vertices that
  // move in every direction: fold vertices move in z only and carry the outline, not the balance.
  double pull = 0, push = 0;
  for (size_t v = 0; v < mesh.vertices.size(); ++v) {
    if (!mask.free.empty() && !(mask.free[v][0] && mask.free[v][1] && mask.free[v][2])) continue;
    const double l = norm(f.pressure[v]);
    if (!(l > 0)) continue;
    double along = 0;
    for (int c = 0; c < 3; ++c) along += f.spring[v][c] * f.pressure[v][c] / l;
    // With the outline kept, a side-facing vertex hardly moves: it weighs as little here.
    const double w = keep_outline ? std::pow(f.pressure[v][2] / l, 2) : 1.0;
    pull += w * along;
    push += w * l;
  }
  return push > 0 ? std::max(0.0, -pull / push) : 0.0;
}

// Forces per vertex: sum over edges of (x_j - x_i) (rest length zero, unit stiffness) plus
// pressure * (area-weighted normal)/3 from each incident face, scaled so that both terms
// have the units of length: pressure / mean edge length. Damped explicit steps (overdamped
// dynamics); each step is clamped to `step` mean edge lengths so it never tangles.
int mass_spring_inflate(TriMesh& mesh, const MoveMask& mask, const InflateOptions& o) {
  if (mesh.vertices.empty()) return 0;
  return mass_spring_inflate(mesh, mask, neighbour_average(mesh, edge_table(mesh), mask), o);
}

int mass_spring_inflate(TriMesh& mesh, const MoveMask& mask, const NeighbourAverage& avg,
                        const InflateOptions& o) {
  const size_t n = mesh.vertices.size();
  if (n == 0 || avg.neighbour.empty()) return 0;
  const double mean = mean_edge(mesh, avg);
  const std::vector<int>& degree = avg.degree;
  int steps = 0;
  Forces f;
  const double volume0 = signed_volume(mesh);
  for (; steps < o.max_steps; ++steps) {
    o.deadline.check("the surface stage's mass-spring inflation");
    compute_forces(mesh, avg, mask, mean, f);
    // Zero-length springs pull in proportion to size and the push grows with area: at a fixed
    // pressure the balance is unstable (a balloon past it grows without end). A gas (pressure
    // times volume constant) makes it stable.
    const double volume = f.volume;
    const double pressure =
        o.gas_law && volume0 > 0 && volume > 0 ? o.pressure * volume0 / volume : o.pressure;
    double biggest = 0;
    for (size_t v = 0; v < n; ++v) {
      Vec3 d{};
      for (int c = 0; c < 3; ++c)
        d[c] = (mask.free.empty() || mask.free[v][c])
                   ? (f.spring[v][c] + pressure * f.pressure[v][c]) /
                         (2.0 * degree[v] + kIsolatedWeight)
                   : 0.0;
      // A fold free in x, y (hidden, or put back onto the drawing afterwards) is no outline
      // to keep.
      const bool hidden_fold = mask.on_fold(v) && !mask.free.empty() && mask.free[v][0];
      if (o.keep_outline && !hidden_fold) {
        // Where the surface turns to the side (normal near horizontal) a move in x, y would
        // carry the vertex past the drawn outline: scale it down by |n_z|.
        const double l = norm(f.pressure[v]);
        const double nz = l > 0 ? std::abs(f.pressure[v][2]) / l : 1.0;
        d[0] *= nz;
        d[1] *= nz;
      }
      const double l = norm(d), cap = o.step * mean;
      const double s = l > cap ? cap / l : 1.0;
      for (int c = 0; c < 3; ++c) mesh.vertices[v][c] += s * d[c];
      biggest = std::max(biggest, s * l);
    }
    if (biggest < o.tol * mean) break;
  }
  return steps;
}

}  // namespace smoothsketch::surface
