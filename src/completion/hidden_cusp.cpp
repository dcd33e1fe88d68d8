// SPDX-License-Identifier: GPL-3.0-or-later
#include "completion/hidden_cusp.hpp"

#include <cmath>
#include <numbers>

#include "completion/energy.hpp"

namespace smoothsketch::completion {

double walk_energy(Vec2 p0, Vec2 d0, Vec2 p1, Vec2 d1, const WalkModel& m, int samples) {
  const auto P = sample(elastica_bezier(p0, d0, p1, d1), samples);
  double length = 0, bending = 0;
  std::vector<double> l(P.size() - 1);
  for (size_t i = 0; i + 1 < P.size(); ++i) length += l[i] = norm(P[i + 1] - P[i]);
  for (size_t i = 1; i + 1 < P.size(); ++i) {
    const double dth = angle_between(P[i] - P[i - 1], P[i + 1] - P[i]);
    bending += dth * dth / std::max(0.5 * (l[i - 1] + l[i]), 1e-12);
  }
  return m.decay * length + bending / (2 * m.sigma2);
}

namespace {

struct Eval {
  const Vec2 a, da, b, db;
  const WalkModel& m;
  bool b_on_left;
  double rmin;
  double operator()(Vec2 h, double phi, int samples) const {
    if (norm(h - a) < rmin || norm(h - b) < rmin) return INFINITY;
    const Vec2 d{std::cos(phi), std::sin(phi)};
    if (b_on_left) {
      // Points of both paths shortly before the meeting point: b's must be the more leftward.
      const Vec2 qa = elastica_bezier(a, da, h, d).at(0.8),
                 qb = elastica_bezier(b, db, h, d).at(0.8);
      if (cross(d, qb - h) <= cross(d, qa - h)) return INFINITY;
    }
    return walk_energy(a, da, h, d, m, samples) + walk_energy(b, db, h, d, m, samples);
  }
};

}  // namespace

MeetingPoint most_likely_meeting(Vec2 a, Vec2 da, Vec2 b, Vec2 db, const WalkModel& model,
                                 bool b_on_left) {
  const double D = std::max(norm(b - a), 1e-9);
  const Eval f{
      a, normalized(da), b, normalized(db), model, b_on_left, model.min_distance_fraction * D};
  const Vec2 mid = 0.5 * (a + b), u = (1 / D) * (b - a), v = left_normal(u);
  MeetingPoint best;
  best.energy = INFINITY;
  double bx = 0, by = 0, bphi = 0;
  // Coarse grid over a box around both sources and 12 headings, then a pattern search.
  const int g = 9, nphi = 12;
  for (int iy = 0; iy < g; ++iy)
    for (int ix = 0; ix < g; ++ix) {
      const double x = -2.0 + 4.0 * ix / (g - 1), y = -2.0 + 4.0 * iy / (g - 1);
      const Vec2 h = mid + D * x * u + D * y * v;
      for (int k = 0; k < nphi; ++k) {
        const double phi = 2 * std::numbers::pi * k / nphi;
        const double e = f(h, phi, 8);
        if (e < best.energy) best.energy = e, bx = x, by = y, bphi = phi;
      }
    }
  if (!std::isfinite(best.energy)) return best;
  auto at = [&](double x, double y) { return mid + D * x * u + D * y * v; };
  double e = f(at(bx, by), bphi, 16);
  double sx = 0.25, sphi = 0.25;
  for (int round = 0; round < 7; ++round) {
    bool improved = true;
    for (int it = 0; it < 8 && improved; ++it) {
      improved = false;
      const double cand[6][3] = {{sx, 0, 0},  {-sx, 0, 0},  {0, sx, 0},
                                 {0, -sx, 0}, {0, 0, sphi}, {0, 0, -sphi}};
      for (const auto& c : cand) {
        const double e2 = f(at(bx + c[0], by + c[1]), bphi + c[2], 16);
        if (e2 < e) e = e2, bx += c[0], by += c[1], bphi += c[2], improved = true;
      }
    }
    sx *= 0.5, sphi *= 0.5;
  }
  best.found = std::isfinite(e);
  best.energy = e;
  best.position = at(bx, by);
  best.direction = {std::cos(bphi), std::sin(bphi)};
  return best;
}

}  // namespace smoothsketch::completion
