// SPDX-License-Identifier: GPL-3.0-or-later
// The closed-form hidden-cusp estimate against a seeded random-walk estimate (paper 4.2, fig. 11).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "completion/hidden_cusp.hpp"

namespace smoothsketch {
namespace {

using completion::WalkModel;
constexpr int WALKS = 36000;  // ~1 s of CPU for both fields; fewer walks give a noisy mode
constexpr double pi = std::numbers::pi;

// Occupation field of C1 random walks from (p, heading): heading diffuses with variance
// sigma2 per unit length, survival exp(-decay s) is carried as a weight (lower variance than
// killing the walks). Bins: x, y of size h over [x0, x0 + nx h) x [y0, y0 + ny h), headings of
// 2 pi / nt.
struct Field {
  double x0, y0, h;
  int nx, ny, nt;
  std::vector<double> w;
  double& at(int i, int j, int k) { return w[(static_cast<size_t>(k) * ny + j) * nx + i]; }
};

Field walk_field(Vec2 p, double heading, const WalkModel& m, int walks, unsigned seed) {
  Field f{-0.2, -0.5125, 0.025, 72, 52, 24, {}};  // y = 0.25 and heading 0 are bin centres
  f.w.assign(static_cast<size_t>(f.nx) * f.ny * f.nt, 0);
  std::mt19937 rng(seed);
  const double ds = 0.01;
  std::normal_distribution<double> turn(0, std::sqrt(m.sigma2 * ds));
  std::vector<double> weight;
  for (int k = 0; k * ds < 1.2; ++k) weight.push_back(std::exp(-m.decay * k * ds));
  for (int n = 0; n < walks; ++n) {
    double x = p.x, y = p.y, th = heading;
    for (int k = 1; k < static_cast<int>(weight.size()); ++k) {
      th += turn(rng);
      x += ds * std::cos(th);
      y += ds * std::sin(th);
      const int i = static_cast<int>(std::floor((x - f.x0) / f.h)),
                j = static_cast<int>(std::floor((y - f.y0) / f.h));
      if (i < 0 || j < 0 || i >= f.nx || j >= f.ny) continue;
      double a = std::fmod(th + pi / f.nt, 2 * pi);
      if (a < 0) a += 2 * pi;
      const int t = static_cast<int>(a / (2 * pi) * f.nt) % f.nt;
      f.at(i, j, t) += weight[k];
    }
  }
  return f;
}

TEST(HiddenCusp, ClosedFormAgreesWithRandomWalks) {
  // Two walks heading +x, half a unit apart (a T over a cusp, in the frame of 4.2's table).
  const Vec2 a{0, 0}, b{0, 0.5};
  // Low temperature (decay * sigma2 = 2, as the production model 1 x 2) so the histogram's
  // mode approaches the action minimum the closed form computes.
  WalkModel m;
  m.decay = 8;
  m.sigma2 = 0.25;
  const auto est = completion::most_likely_meeting(a, {1, 0}, b, {1, 0}, m, false);
  ASSERT_TRUE(est.found);
  Field fa = walk_field(a, 0, m, WALKS, 1), fb = walk_field(b, 0, m, WALKS, 2);
  // Product of the two fields, smoothed over neighbouring position bins; the mode excludes the
  // singular neighbourhood of both sources (as the estimate does).
  double best = -1;
  Vec2 mode;
  double mode_heading = 0;
  const double rmin = m.min_distance_fraction * norm(b - a);
  for (int k = 0; k < fa.nt; ++k)
    for (int j = 1; j + 1 < fa.ny; ++j)
      for (int i = 1; i + 1 < fa.nx; ++i) {
        const Vec2 c{fa.x0 + (i + 0.5) * fa.h, fa.y0 + (j + 0.5) * fa.h};
        if (norm(c - a) < rmin || norm(c - b) < rmin) continue;
        double v = 0;
        for (int dj = -1; dj <= 1; ++dj)
          for (int di = -1; di <= 1; ++di) v += fa.at(i + di, j + dj, k) * fb.at(i + di, j + dj, k);
        if (v > best) {
          best = v;
          mode = c;
          mode_heading = k * 2 * pi / fa.nt;
        }
      }
  ASSERT_GT(best, 0);
  if (mode_heading > pi) mode_heading -= 2 * pi;
  const double est_heading = std::atan2(est.direction.y, est.direction.x);
  // By symmetry both meet half-way across, heading +x; the distance ahead is the real test.
  EXPECT_NEAR(est.position.y, 0.25, 0.02);
  // The histogram's mode (bins of 0.025 and 15 degrees, sampling noise, and the density
  // prefactor the closed form drops) agrees within 20 % of |ab| and one heading bin
  // (measured: mode (0.738, 0.250, 0 deg), estimate (0.795, 0.250, 0 deg)).
  EXPECT_NEAR(mode.y, est.position.y, 0.05) << "random-walk mode at y = " << mode.y;
  EXPECT_NEAR(mode.x, est.position.x, 0.1) << "random-walk mode at x = " << mode.x;
  EXPECT_NEAR(est_heading, mode_heading, 0.27);
  // And the closed form itself: x = (36 alpha h^2 / decay)^(1/4) = 0.87 for the exact cubic
  // Hermite path; the 16-segment polyline's bending sum makes it a little shorter.
  EXPECT_NEAR(est.position.x, std::pow(36 * (1 / (2 * m.sigma2)) * 0.0625 / m.decay, 0.25), 0.1);
}

TEST(HiddenCusp, WedgeConstraintPutsTheSecondWalkOnTheLeft) {
  const WalkModel m;
  const auto left = completion::most_likely_meeting({0, 0}, {1, 0}, {0, 0.5}, {1, 0}, m, true);
  ASSERT_TRUE(left.found);  // b is left of a: allowed
  const auto right = completion::most_likely_meeting({0, 0.5}, {1, 0}, {0, 0}, {1, 0}, m, true);
  // b is right of a: the unconstrained optimum is excluded, a different (worse) one is found.
  EXPECT_TRUE(!right.found || right.energy > left.energy + 1e-6);
}

}  // namespace
}  // namespace smoothsketch
