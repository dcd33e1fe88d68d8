// SPDX-License-Identifier: GPL-3.0-or-later
// Random drawings (circles and arcs, seeded) never crash the completion: each either completes
// to a labeled drawing that passes the paneling stage, or is rejected with a smoothsketch::Error.
#include <gtest/gtest.h>

#include <cstdio>
#include <numbers>
#include <random>

#include "drawings.hpp"
#include "smoothsketch/completion.hpp"
#include "smoothsketch/error.hpp"
#include "smoothsketch/panels.hpp"

namespace smoothsketch {
namespace {

TEST(RandomDrawings, CompleteOrRejectCleanly) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> U(-0.6, 0.6), R(0.2, 0.5), A(0, 2 * std::numbers::pi);
  int completed = 0, rejected = 0;
  for (int trial = 0; trial < 40; ++trial) {
    std::vector<Stroke> s;
    const int n = 1 + trial % 3;
    for (int k = 0; k < n; ++k) {
      const Vec2 c{U(rng), U(rng)};
      const double r = R(rng);
      if (k == 0 || rng() % 2) {
        s.push_back(testing::circle(c, r, 150));
      } else {
        const double a0 = A(rng);
        s.push_back(testing::arc(c, r, a0, a0 + 1.5 + 3 * (rng() % 100) / 100.0, 0.01));
      }
    }
    Completion c;
    try {
      c = complete_drawing(testing::prepare_world(s));
    } catch (const Error&) {
      ++rejected;
      continue;
    }
    ASSERT_FALSE(c.alternatives.empty());
    for (const auto& a : c.alternatives) {
      PanelComplex pc;
      ASSERT_NO_THROW(pc = build_panels(a.labeled)) << "trial " << trial;
      EXPECT_EQ(pc.euler_characteristic, a.euler_characteristic) << "trial " << trial;
      EXPECT_EQ(pc.components, a.components) << "trial " << trial;
    }
    ++completed;
  }
  std::printf("%d completed, %d rejected\n", completed, rejected);
  EXPECT_GT(completed, 0);
  EXPECT_GT(rejected, 0);
}

}  // namespace
}  // namespace smoothsketch
