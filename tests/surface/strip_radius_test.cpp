// SPDX-License-Identifier: GPL-3.0-or-later
// The local radius the remesh targets take where a part is narrower than its patch's widest
// part: across a band, the band's own half-width, from its folds to its middle.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "surface/embedding_fixtures.hpp"
#include "surface/surface_steps.hpp"

namespace smoothsketch {
namespace {

std::vector<double> strip_radius_of(const Embedding& e) {
  const surface::EdgeTable edges = surface::edge_table(e.mesh);
  const surface::Patches patches = surface::fold_patches(e, edges);
  const surface::LiftResult lift = surface::lift_embedding(e, edges, patches);
  return surface::strip_radius(e.mesh, lift.h);
}

TEST(StripRadius, ABandHasItsOwnHalfWidthEverywhereAcrossIt) {
  // A ring 0.2 wide on a circle of radius 0.8: nearly a straight band of half-width 0.1.
  const std::vector<double> r = strip_radius_of(fixtures::front_torus(0.7, 0.9, 0.02));
  const auto [lo, hi] = std::minmax_element(r.begin(), r.end());
  EXPECT_GT(*lo, 0.085);
  EXPECT_LT(*hi, 0.115);
}

TEST(StripRadius, ADiscIsNeverTakenForANarrowBand) {
  // Radius 0.9: R / sqrt 2 at the centre (the patch radius there), R / 2 at the rim.
  const std::vector<double> r = strip_radius_of(fixtures::sphere(0.9, 0.05));
  const auto [lo, hi] = std::minmax_element(r.begin(), r.end());
  EXPECT_GT(*lo, 0.9 / 2 * 0.95);
  EXPECT_LT(*hi, 0.9 / std::sqrt(2.0) * 1.05);
}

}  // namespace
}  // namespace smoothsketch
