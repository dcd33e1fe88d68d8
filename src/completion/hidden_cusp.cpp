// SPDX-License-Identifier: GPL-3.0-or-later
#include "hidden_cusp.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <vector>

#include "compass_search.hpp"
#include "energy.hpp"

namespace smoothsketch::completion {

namespace {
// The shortest length (world units) bending is measured over and the smallest distance between
// the two ends: keep a coincident sample or a pair of coincident ends from dividing by 0.
constexpr double kShortestSpan = 1e-12;
constexpr double kShortestDistance = 1e-9;
}  // namespace

double walk_energy(Vec2 p0, Vec2 d0, Vec2 p1, Vec2 d1, const WalkModel& model, int samples) {
  const auto P = sample(elastica_bezier(p0, d0, p1, d1), samples);
  double length = 0, bending = 0;
  std::vector<double> l(P.size() - 1);
  for (size_t i = 0; i + 1 < P.size(); ++i) length += l[i] = norm(P[i + 1] - P[i]);
  for (size_t i = 1; i + 1 < P.size(); ++i) {
    const double dth = angle_between(P[i] - P[i - 1], P[i + 1] - P[i]);
    bending += dth * dth / std::max(0.5 * (l[i - 1] + l[i]), kShortestSpan);
  }
  return model.decay * length + bending / (2 * model.sigma2);
}

bool MeetingSearch::Action::allowed_side(Vec2 h, Vec2 d) const {
  if (!b_on_left) return true;
  // Points of both paths shortly before the meeting point: b's must be the more leftward.
  const Vec2 qa = elastica_bezier(a, da, h, d).at(0.8), qb = elastica_bezier(b, db, h, d).at(0.8);
  return cross(d, qb - h) > cross(d, qa - h);
}

double MeetingSearch::Action::operator()(Vec2 h, double phi, int samples) const {
  if (norm(h - a) < rmin || norm(h - b) < rmin) return INFINITY;
  const Vec2 d{std::cos(phi), std::sin(phi)};
  if (!allowed_side(h, d)) return INFINITY;
  return walk_energy(a, da, h, d, m, samples) + walk_energy(b, db, h, d, m, samples);
}

MeetingSearch::MeetingSearch(Vec2 a, Vec2 da, Vec2 b, Vec2 db, const WalkModel& model,
                             bool b_on_left)
    : D_(std::max(norm(b - a), kShortestDistance)),
      mid_(0.5 * (a + b)),
      u_((1 / D_) * (b - a)),
      v_(left_normal(u_)),
      action_{a,
              normalized(da),
              b,
              normalized(db),
              model,
              b_on_left,
              model.min_distance_fraction * D_} {
  // A coarse grid over a box around both sources and 12 headings, best first (the first
  // minimum in grid order among equal energies, as a strict < scan would find it).
  const int g = 9, nphi = 12;
  for (int iy = 0; iy < g; ++iy)
    for (int ix = 0; ix < g; ++ix) {
      const double x = -2.0 + 4.0 * ix / (g - 1), y = -2.0 + 4.0 * iy / (g - 1);
      for (int k = 0; k < nphi; ++k) {
        const double phi = 2 * std::numbers::pi * k / nphi;
        const double e = action_(at(x, y), phi, 8);
        if (std::isfinite(e)) grid_.push_back({e, {x, y, phi}});
      }
    }
  std::stable_sort(grid_.begin(), grid_.end(),
                   [](const State& p, const State& q) { return p.energy < q.energy; });
}

Vec2 MeetingSearch::at(double x, double y) const { return mid_ + D_ * x * u_ + D_ * y * v_; }

MeetingPoint MeetingSearch::most_likely() const {
  const auto m = most_likely_admissible({}, 1);
  if (m.empty()) return {{}, {}, INFINITY, false};
  return m.front();
}

std::vector<MeetingPoint> MeetingSearch::most_likely_admissible(const MeetingFilter& admissible,
                                                                int count) const {
  auto heading = [](double phi) { return Vec2{std::cos(phi), std::sin(phi)}; };
  auto allowed = [&](const std::array<double, 3>& x) {
    return !admissible || admissible(at(x[0], x[1]), heading(x[2]));
  };
  auto objective = [&](const std::array<double, 3>& x, double bound) -> double {
    const double e = action_(at(x[0], x[1]), x[2], 16);
    if (e >= bound) return e;
    return allowed(x) ? e : INFINITY;
  };
  // Each minimum is searched from the best allowed grid state at least half the sources'
  // distance from the states already used: the admissible set may be split by the strokes.
  // Runners-up are sought among the first kMaxSeedTests states; the first minimum in the whole
  // grid, since a thin admissible set (a path squeezed inside a narrow part of the drawing)
  // may hold only a few states far down the energy order.
  std::vector<MeetingPoint> out;
  std::vector<std::array<double, 3>> seeds;
  int tested = 0;
  for (const State& s : grid_) {
    if (static_cast<int>(seeds.size()) == count || (tested >= kMaxSeedTests && !seeds.empty()))
      break;
    bool near_seed = false;
    for (const auto& q : seeds)
      near_seed = near_seed || std::hypot(q[0] - s.x[0], q[1] - s.x[1]) < 0.5;
    if (near_seed) continue;
    ++tested;
    if (!allowed(s.x)) continue;
    seeds.push_back(s.x);
    std::array<double, 3> x = s.x;
    const double e = compass_search(objective, x, objective(x, INFINITY), {0.25, 0.25, 0.25});
    if (!std::isfinite(e)) continue;
    const Vec2 pos = at(x[0], x[1]);
    bool same = false;
    for (const auto& m : out) same = same || norm(m.position - pos) < 0.05 * D_;
    if (!same) out.push_back({pos, heading(x[2]), e, true});
  }
  std::sort(out.begin(), out.end(),
            [](const MeetingPoint& p, const MeetingPoint& q) { return p.energy < q.energy; });
  return out;
}

MeetingPoint most_likely_meeting(Vec2 a, Vec2 da, Vec2 b, Vec2 db, const WalkModel& model,
                                 bool b_on_left) {
  return MeetingSearch(a, da, b, db, model, b_on_left).most_likely();
}

}  // namespace smoothsketch::completion
