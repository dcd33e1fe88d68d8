// SPDX-License-Identifier: GPL-3.0-or-later
// A drawing made with a mouse (light noise, then rounded to whole pixels) has the same stroke
// ends as the clean drawing: the same kinds, tangents within a few degrees, and the same
// default completion. The tangents feed the figural-completion energy and the hidden cusps.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <string>

#include "smoothsketch/completion.hpp"

namespace smoothsketch {
namespace {

Sketch load(const std::string& rel) {
  return read_sketch_file(std::string(SMOOTHSKETCH_TEST_DATA) + "/" + rel);
}

// A copy drawn with a mouse: noise of deviation `sigma` pixels on every sample, then whole pixels.
Sketch mouse_copy(Sketch s, double sigma, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, sigma);
  for (Stroke& k : s.strokes) {
    Stroke out = k;
    out.points.clear();
    for (Vec2 p : k.points) {
      const Vec2 q{std::round(p.x + noise(rng)), std::round(p.y + noise(rng))};
      if (out.points.empty() || !(out.points.back() == q)) out.points.push_back(q);
    }
    k = out;
  }
  return s;
}

double degrees_between(Vec2 a, Vec2 b) {
  const double c = dot(a, b) / (norm(a) * norm(b));
  return std::acos(std::clamp(c, -1.0, 1.0)) * 180.0 / std::numbers::pi;
}

struct Case {
  const char* file;
  int genus, components;
};

class PenNoise : public ::testing::TestWithParam<Case> {};

// The worst change of an end tangent from the clean drawing's over 6 noisy copies (degrees);
// each copy must have the clean drawing's ends and the shape's default topology.
double worst_tangent_change(const Case& c, double sigma) {
  const Sketch drawn = load(c.file);
  const PreparedSketch clean = prepare_sketch(drawn);
  EXPECT_FALSE(clean.endpoints.empty());
  double worst = 0;
  for (unsigned seed = 1; seed <= 6; ++seed) {
    const PreparedSketch noisy = prepare_sketch(mouse_copy(drawn, sigma, seed));
    EXPECT_EQ(noisy.endpoints.size(), clean.endpoints.size()) << "seed " << seed;
    for (const Endpoint& e : clean.endpoints) {
      const Endpoint* match = nullptr;
      for (const Endpoint& f : noisy.endpoints)
        if (f.kind == e.kind && f.is_start == e.is_start &&
            (!match || norm(f.position - e.position) < norm(match->position - e.position)))
          match = &f;
      if (!match) {
        ADD_FAILURE() << "seed " << seed << ": an end changed kind";
        continue;
      }
      worst = std::max(worst, degrees_between(e.tangent, match->tangent));
    }
    const Completion done = complete_drawing(noisy);
    EXPECT_FALSE(done.alternatives.empty()) << "seed " << seed;
    if (done.alternatives.empty()) continue;
    EXPECT_EQ(done.alternatives[0].genus, c.genus) << "seed " << seed;
    EXPECT_EQ(done.alternatives[0].components, c.components) << "seed " << seed;
  }
  return worst;
}

// The chord over 2 x tol moves by at most 4.7 degrees here;
// over a quarter tol (about one sample), 5-11.
TEST_P(PenNoise, MouseCopiesKeepEndTangentsAndTopology) {
  const double worst = worst_tangent_change(GetParam(), 0.3);
  EXPECT_LE(worst, 6.0);
  RecordProperty("worst_tangent_change_deg", std::to_string(worst));
}

INSTANTIATE_TEST_SUITE_P(Drawings, PenNoise,
                         ::testing::Values(Case{"sketches/bean.json", 0, 1},
                                           Case{"real/head_01.json", 0, 1},
                                           Case{"real/genus2_05.json", 2, 1},
                                           Case{"real/legged_05.json", 0, 1}));

}  // namespace
}  // namespace smoothsketch
