#include "completion/hidden_cusp.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <vector>

#include "completion/compass_search.hpp"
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

std::vector<MeetingPoint> likely_meetings(Vec2 a, Vec2 da, Vec2 b, Vec2 db, const WalkModel& model,
                                          bool b_on_left, const MeetingFilter& admissible,
                                          int count) {
  const double D = std::max(norm(b - a), 1e-9);
  const Eval f{
      a, normalized(da), b, normalized(db), model, b_on_left, model.min_distance_fraction * D};
  const Vec2 mid = 0.5 * (a + b), u = (1 / D) * (b - a), v = left_normal(u);
  auto at = [&](double x, double y) { return mid + D * x * u + D * y * v; };
  auto heading = [](double phi) { return Vec2{std::cos(phi), std::sin(phi)}; };
  // Coarse grid over a box around both sources and 12 headings, then a compass search.
  struct State {
    double energy;
    std::array<double, 3> x;  // box coordinates and heading
  };
  std::vector<State> grid;
  const int g = 9, nphi = 12;
  for (int iy = 0; iy < g; ++iy)
    for (int ix = 0; ix < g; ++ix) {
      const double x = -2.0 + 4.0 * ix / (g - 1), y = -2.0 + 4.0 * iy / (g - 1);
      for (int k = 0; k < nphi; ++k) {
        const double phi = 2 * std::numbers::pi * k / nphi;
        const double e = f(at(x, y), phi, 8);
        if (std::isfinite(e)) grid.push_back({e, {x, y, phi}});
      }
    }
  // The first minimum in grid order among equal energies, as a strict < scan would find it.
  std::stable_sort(grid.begin(), grid.end(),
                   [](const State& p, const State& q) { return p.energy < q.energy; });
  auto allowed = [&](const std::array<double, 3>& x) {
    return !admissible || admissible(at(x[0], x[1]), heading(x[2]));
  };
  auto objective = [&](const std::array<double, 3>& x) -> double {
    const double e = f(at(x[0], x[1]), x[2], 16);
    return e < INFINITY && allowed(x) ? e : INFINITY;
  };
  // Each minimum is searched from the best allowed grid state at least half the sources'
  // distance from the states already used: the admissible set may be split by the strokes.
  std::vector<MeetingPoint> out;
  std::vector<std::array<double, 3>> seeds;
  for (const State& s : grid) {
    if (static_cast<int>(seeds.size()) == count) break;
    bool near_seed = false;
    for (const auto& q : seeds)
      near_seed = near_seed || std::hypot(q[0] - s.x[0], q[1] - s.x[1]) < 0.5;
    if (near_seed || !allowed(s.x)) continue;
    seeds.push_back(s.x);
    std::array<double, 3> x = s.x;
    const double e = compass_search(objective, x, objective(x), {0.25, 0.25, 0.25});
    if (!std::isfinite(e)) continue;
    const Vec2 pos = at(x[0], x[1]);
    bool same = false;
    for (const auto& m : out) same = same || norm(m.position - pos) < 0.05 * D;
    if (!same) out.push_back({pos, heading(x[2]), e, true});
  }
  std::sort(out.begin(), out.end(),
            [](const MeetingPoint& p, const MeetingPoint& q) { return p.energy < q.energy; });
  return out;
}

MeetingPoint most_likely_meeting(Vec2 a, Vec2 da, Vec2 b, Vec2 db, const WalkModel& model,
                                 bool b_on_left) {
  const auto m = likely_meetings(a, da, b, db, model, b_on_left, {}, 1);
  if (m.empty()) return {{}, {}, INFINITY, false};
  return m.front();
}

}  // namespace smoothsketch::completion
