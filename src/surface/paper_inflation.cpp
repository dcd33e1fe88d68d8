// SPDX-License-Identifier: GPL-3.0-or-later
// Zero-length springs pull with the surface's size, the pressure pushes with its area, so each
// round part balances at one curvature set by the pressure (a part whose rim is wider than
// that radius has no balance and swells). One constant pressure for the whole drawing, as in
// the paper: the largest whose balance the relaxation reaches without leaving the outline.
#include "paper_inflation.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include <Eigen/SparseCore>
#include <Eigen/SparseLU>

namespace smoothsketch::surface {

namespace {
// The z system's relative diagonal boost: keeps it non-singular where a component has no held
// vertex in z.
constexpr double kZDiagonalBoost = 1e-9;
// The drawn region's least cell size, so a zero margin still gives a finite grid.
constexpr double kMinCell = 1e-6;
// A triangle of planar doubled area below this is too thin to mark cells.
constexpr double kMinPlanarDet = 1e-14;
// How far outside a triangle (in barycentric terms) a cell centre may round and still be in.
constexpr double kBaryMargin = 1e-9;
// The least mean edge length the equilibrium pressure is divided by.
constexpr double kMinMeanEdge = 1e-12;
// Relaxation per pressure: at most this many implicit rounds, converged once no vertex moves
// more than kTolerance mean edge lengths in a round.
constexpr int kMaxRounds = 100;
constexpr double kTolerance = 1e-3;
// The ladder: the balance pressure of the smoothed mesh times sqrt(2)^k (k up from 0 while
// it holds, down from 0 until it does), then kBisections halvings of the last step (in log):
// the pressure within 2^(1/16) of the limit.
constexpr int kLadder = 16, kBisections = 3;

double mean_edge_length(const TriMesh& m) {
  const EdgeTable t = edge_table(m);
  double sum = 0;
  for (const auto& e : t.edges) sum += norm(sub(m.vertices[e[0]], m.vertices[e[1]]));
  return t.edges.empty() ? 0.0 : sum / static_cast<double>(t.edges.size());
}

using SpMat = Eigen::SparseMatrix<double>;

// Connected component of each vertex (over the faces).
std::vector<int> vertex_components(const TriMesh& m, int& count) {
  std::vector<int> parent(m.vertices.size());
  for (size_t v = 0; v < parent.size(); ++v) parent[v] = static_cast<int>(v);
  auto find = [&](int v) {
    while (parent[v] != v) v = parent[v] = parent[parent[v]];
    return v;
  };
  for (const Tri& t : m.faces) {
    parent[find(t[1])] = find(t[0]);
    parent[find(t[2])] = find(t[0]);
  }
  std::vector<int> label(parent.size(), -1), out(parent.size());
  count = 0;
  for (size_t v = 0; v < parent.size(); ++v) {
    int& l = label[find(static_cast<int>(v))];
    if (l < 0) l = count++;
    out[v] = l;
  }
  return out;
}

// The springs' stiffness, one matrix per coordinate (x and y share theirs): row v is
// degree (x_v - neighbour average), or the identity where the coordinate is held. z is held
// nowhere, so a small diagonal fixes its free translation.
struct Springs {
  std::array<Eigen::SparseLU<SpMat>, 2> solver;  // [0]: x and y, [1]: z
  std::vector<int> component;
  int components = 0;
  bool ok = false;
};

void factor(const MoveMask& mask, const NeighbourAverage& avg, size_t n, Springs& s) {
  s.ok = true;
  for (int which = 0; which < 2; ++which) {
    std::vector<Eigen::Triplet<double>> t;
    for (size_t v = 0; v < n; ++v) {
      const bool held = !mask.free.empty() && !mask.free[v][which == 0 ? 0 : 2];
      const int i = static_cast<int>(v);
      const double d = avg.degree[v];
      if (held || avg.start[v] == avg.start[v + 1]) {
        t.emplace_back(i, i, 1.0);
        continue;
      }
      t.emplace_back(i, i, d * (1.0 + (which == 1 ? kZDiagonalBoost : 0.0)));
      for (int k = avg.start[v]; k < avg.start[v + 1]; ++k)
        t.emplace_back(i, avg.neighbour[k], -d * avg.weight[k]);
    }
    SpMat a(static_cast<int>(n), static_cast<int>(n));
    a.setFromTriplets(t.begin(), t.end());
    s.solver[which].compute(a);
    s.ok = s.ok && s.solver[which].info() == Eigen::Success;
  }
}

// The pressure springs' push per vertex at unit pressure: a third of each incident face's
// area along its normal (none in z on a fold, where the surface is vertical).
std::vector<Vec3> area_push(const TriMesh& m, const MoveMask& mask) {
  std::vector<Vec3> f(m.vertices.size(), Vec3{0, 0, 0});
  for (const Tri& tri : m.faces) {
    const Vec3& p = m.vertices[tri[0]];
    const Vec3 an = cross(sub(m.vertices[tri[1]], p), sub(m.vertices[tri[2]], p));
    for (int v : tri)
      for (int c = 0; c < 3; ++c) f[v][c] += an[c] / 6.0;
  }
  for (size_t v = 0; v < f.size(); ++v)
    if (mask.on_fold(v)) f[v][2] = 0;
  return f;
}

// Relaxes at `pressure` (per unit length) by rounds of: the springs' balance against the push
// of the current shape, solved exactly. True once converged with every vertex inside `region`.
bool relax(TriMesh& m, const MoveMask& mask, const Springs& springs, const DrawnRegion& region,
           double pressure, double mean, int& rounds, const Deadline& deadline) {
  const size_t n = m.vertices.size();
  Eigen::VectorXd rhs(static_cast<Eigen::Index>(n));
  for (int r = 0; r < kMaxRounds; ++r) {
    deadline.check("the surface stage's mass-spring inflation");
    ++rounds;
    const std::vector<Vec3> push = area_push(m, mask);
    TriMesh next = m;
    for (int c = 0; c < 3; ++c) {
      for (size_t v = 0; v < n; ++v) {
        const bool held = !mask.free.empty() && !mask.free[v][c];
        rhs[static_cast<Eigen::Index>(v)] = held ? m.vertices[v][c] : pressure * push[v][c];
      }
      const Eigen::VectorXd x = springs.solver[c == 2 ? 1 : 0].solve(rhs);
      for (size_t v = 0; v < n; ++v) next.vertices[v][c] = x[static_cast<Eigen::Index>(v)];
    }
    // Nothing holds a body in depth, and the push on its folds has no z part, so it has a net
    // push in z: keep each body's mean depth (the springs and the push only shape it).
    std::vector<double> shift(springs.components, 0), count(springs.components, 0);
    for (size_t v = 0; v < n; ++v) {
      shift[springs.component[v]] += m.vertices[v][2] - next.vertices[v][2];
      count[springs.component[v]] += 1;
    }
    for (size_t v = 0; v < n; ++v) {
      const int k = springs.component[v];
      next.vertices[v][2] += shift[k] / count[k];
    }
    double moved = 0;
    for (size_t v = 0; v < n; ++v)
      moved = std::max(moved, norm(sub(next.vertices[v], m.vertices[v])));
    if (!std::isfinite(moved)) return false;
    m = std::move(next);
    if (region.outside(m) > 0) return false;
    if (moved < kTolerance * mean) return true;
  }
  return false;
}
}  // namespace

DrawnRegion::DrawnRegion(const TriMesh& e, double margin) {
  if (e.vertices.empty()) return;
  cell_ = std::max(margin / 2, kMinCell);
  double x1 = e.vertices[0][0], y1 = e.vertices[0][1];
  x0_ = x1;
  y0_ = y1;
  for (const Vec3& p : e.vertices) {
    x0_ = std::min(x0_, p[0]);
    y0_ = std::min(y0_, p[1]);
    x1 = std::max(x1, p[0]);
    y1 = std::max(y1, p[1]);
  }
  const int pad = 3;
  x0_ -= pad * cell_;
  y0_ -= pad * cell_;
  nx_ = static_cast<int>(std::ceil((x1 - x0_) / cell_)) + pad + 1;
  ny_ = static_cast<int>(std::ceil((y1 - y0_) / cell_)) + pad + 1;
  std::vector<char> core(static_cast<size_t>(nx_) * ny_, 0);
  auto cell_of = [&](double v, double o) { return static_cast<int>(std::floor((v - o) / cell_)); };
  for (const Vec3& p : e.vertices)
    core[static_cast<size_t>(cell_of(p[1], y0_)) * nx_ + cell_of(p[0], x0_)] = 1;
  for (const Tri& t : e.faces) {
    const Vec3 &a = e.vertices[t[0]], &b = e.vertices[t[1]], &c = e.vertices[t[2]];
    const double det = (b[0] - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (b[1] - a[1]);
    if (std::abs(det) < kMinPlanarDet) continue;
    const int i0 = cell_of(std::min({a[0], b[0], c[0]}), x0_);
    const int i1 = cell_of(std::max({a[0], b[0], c[0]}), x0_);
    const int j0 = cell_of(std::min({a[1], b[1], c[1]}), y0_);
    const int j1 = cell_of(std::max({a[1], b[1], c[1]}), y0_);
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i) {
        const double x = x0_ + (i + 0.5) * cell_, y = y0_ + (j + 0.5) * cell_;
        const double u = ((x - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (y - a[1])) / det;
        const double v = ((b[0] - a[0]) * (y - a[1]) - (x - a[0]) * (b[1] - a[1])) / det;
        if (u >= -kBaryMargin && v >= -kBaryMargin && u + v <= 1 + kBaryMargin)
          core[static_cast<size_t>(j) * nx_ + i] = 1;
      }
  }
  // Grown by two cells (the margin): a vertex on the outline may sit in a cell whose centre
  // is just outside every triangle.
  in_.assign(core.size(), 0);
  for (int j = 0; j < ny_; ++j)
    for (int i = 0; i < nx_; ++i) {
      if (!core[static_cast<size_t>(j) * nx_ + i]) continue;
      for (int dj = -2; dj <= 2; ++dj)
        for (int di = -2; di <= 2; ++di) {
          const int a = i + di, b = j + dj;
          if (a >= 0 && b >= 0 && a < nx_ && b < ny_) in_[static_cast<size_t>(b) * nx_ + a] = 1;
        }
    }
}

bool DrawnRegion::contains(const Vec3& p) const {
  const double fi = std::floor((p[0] - x0_) / cell_), fj = std::floor((p[1] - y0_) / cell_);
  if (!(fi >= 0 && fj >= 0 && fi < nx_ && fj < ny_)) return false;
  return in_[static_cast<size_t>(fj) * nx_ + static_cast<size_t>(fi)] != 0;
}

int DrawnRegion::outside(const TriMesh& m) const {
  int n = 0;
  for (const Vec3& p : m.vertices) n += contains(p) ? 0 : 1;
  return n;
}

PaperInflation inflate_within_outline(TriMesh& m, const MoveMask& mask, const NeighbourAverage& avg,
                                      const DrawnRegion& region, double inflation,
                                      const Deadline& deadline) {
  PaperInflation out;
  const double mean = mean_edge_length(m);
  // Per unit length, as mass_spring_inflate's pressure is per mean edge length.
  const double base = equilibrium_pressure(m, mask, avg, false) / std::max(mean, kMinMeanEdge);
  if (!(base > 0) || !(inflation > 0) || avg.neighbour.empty()) return out;
  Springs springs;
  factor(mask, avg, m.vertices.size(), springs);
  springs.component = vertex_components(m, springs.components);
  if (!springs.ok) return out;
  auto attempt = [&](double p) {
    TriMesh trial = m;
    if (!relax(trial, mask, springs, region, p, mean, out.steps, deadline)) return false;
    m = std::move(trial);
    return true;
  };
  // lo holds (m is its balance), hi does not; 0: not found yet.
  double lo = 0, hi = 0;
  for (int k = 0; k <= kLadder && hi == 0; ++k) {
    const double p = base * std::pow(std::sqrt(2.0), k);
    (attempt(p) ? lo : hi) = p;
  }
  for (int k = -1; k >= -kLadder && lo == 0; --k) {
    const double p = base * std::pow(std::sqrt(2.0), k);
    (attempt(p) ? lo : hi) = p;
  }
  for (int b = 0; b < kBisections && lo > 0 && hi > 0; ++b) {
    const double p = std::sqrt(lo * hi);
    (attempt(p) ? lo : hi) = p;
  }
  out.pressure = lo;
  out.converged = lo > 0;
  if (lo > 0 && inflation != 1.0) {
    out.pressure = lo * inflation;
    out.converged = relax(m, mask, springs, region, out.pressure, mean, out.steps, deadline);
  }
  return out;
}

}  // namespace smoothsketch::surface
