// SPDX-License-Identifier: GPL-3.0-or-later
// Pen-noise removal: a noisy stroke is smoothed back toward the curve drawn; a clean stroke,
// corners and all, and a stroke sampled too sparsely to show noise are left as drawn.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "sketch/prepare_work.hpp"

using namespace smoothsketch;
using sketch_detail::denoise;
using sketch_detail::Polyline;

namespace {

constexpr double kTol = 0.03;  // snap tolerance of a drawing 3 units across
constexpr double kRadius = 0.5;

// Open arc of a circle of radius kRadius about the origin, `n` samples over `turn` radians.
Polyline arc(int n, double turn) {
  Polyline p;
  for (int i = 0; i < n; ++i) {
    const double a = turn * i / (n - 1);
    p.push_back({kRadius * std::cos(a), kRadius * std::sin(a)});
  }
  return p;
}

Polyline with_noise(Polyline p, double sigma, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, sigma);
  for (Vec2& q : p) q = {q.x + noise(rng), q.y + noise(rng)};
  return p;
}

double rms_off_circle(const Polyline& p) {
  double sum = 0;
  for (Vec2 q : p) sum += std::pow(norm(q) - kRadius, 2);
  return std::sqrt(sum / static_cast<double>(p.size()));
}

}  // namespace

TEST(Denoise, JitteredArcIsSmoothedTowardTheArc) {
  for (unsigned seed = 1; seed <= 5; ++seed) {
    Polyline p = with_noise(arc(400, 1.5 * std::numbers::pi), 0.1 * kTol, seed);
    const double before = rms_off_circle(p);
    ASSERT_TRUE(denoise(p, false, kTol)) << "seed " << seed;
    EXPECT_LT(rms_off_circle(p), 0.5 * before) << "seed " << seed;
    // The ends stay on the arc, within the noise, and near where they were drawn.
    EXPECT_LT(std::fabs(norm(p.front()) - kRadius), 0.2 * kTol) << "seed " << seed;
    EXPECT_LT(std::fabs(norm(p.back()) - kRadius), 0.2 * kTol) << "seed " << seed;
  }
}

TEST(Denoise, CleanStrokesAreLeftAsDrawn) {
  // An arc of radius 17 tol and a closed square with sharp corners.
  Polyline tight = arc(400, 1.9 * std::numbers::pi);
  EXPECT_FALSE(denoise(tight, false, kTol));
  Polyline square;
  for (int side = 0; side < 4; ++side)
    for (int i = 0; i < 100; ++i) {
      const double t = i / 100.0;
      const Vec2 corners[] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
      square.push_back(corners[side] + t * (corners[(side + 1) % 4] - corners[side]));
    }
  const Polyline drawn = square;
  EXPECT_FALSE(denoise(square, true, kTol));
  EXPECT_EQ(square, drawn);
}

TEST(Denoise, SparseSamplesAreNotReadAsNoise) {
  // 40 samples over 2.4 units: one every 0.06, farther apart than the smoothing reaches.
  Polyline p = with_noise(arc(40, 1.5 * std::numbers::pi), 0.1 * kTol, 3);
  EXPECT_FALSE(denoise(p, false, kTol));
}
