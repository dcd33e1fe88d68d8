// SPDX-License-Identifier: GPL-3.0-or-later
// Local mending of intersections: smoothed positions go back to embedded ones only where needed.
#include <gtest/gtest.h>

#include <cmath>

#include "smoothsketch/self_intersections.hpp"
#include "surface/surface_steps.hpp"

namespace smoothsketch {
namespace {

// Two unit spheres (latitude-longitude meshes, outward), centred at (0, 0, 0) and (dx, 0, 0).
TriMesh two_spheres(double dx) {
  constexpr int kRings = 12, kSegments = 24;
  TriMesh m;
  for (double cx : {0.0, dx}) {
    const int o = static_cast<int>(m.vertices.size());
    m.vertices.push_back({cx, 0, 1});  // north pole
    for (int r = 1; r < kRings; ++r)
      for (int k = 0; k < kSegments; ++k) {
        const double t = M_PI * r / kRings, p = 2 * M_PI * k / kSegments;
        m.vertices.push_back(
            {cx + std::sin(t) * std::cos(p), std::sin(t) * std::sin(p), std::cos(t)});
      }
    m.vertices.push_back({cx, 0, -1});  // south pole
    auto id = [&](int r, int k) { return o + 1 + (r - 1) * kSegments + (k % kSegments); };
    const int south = static_cast<int>(m.vertices.size()) - 1;
    for (int k = 0; k < kSegments; ++k) {
      m.faces.push_back({o, id(1, k), id(1, k + 1)});
      for (int r = 1; r + 1 < kRings; ++r) {
        m.faces.push_back({id(r, k), id(r + 1, k), id(r + 1, k + 1)});
        m.faces.push_back({id(r, k), id(r + 1, k + 1), id(r, k + 1)});
      }
      m.faces.push_back({id(kRings - 1, k), south, id(kRings - 1, k + 1)});
    }
  }
  return m;
}

// The restricted test finds exactly the full test's pairs that involve the given faces.
TEST(SelfIntersections, RestrictedToSomeFacesFindsTheirPairsOnly) {
  const TriMesh m = two_spheres(1.5);
  const auto all = self_intersecting_pairs(m);
  ASSERT_GT(all.size(), 10u);
  const int half = static_cast<int>(m.faces.size() / 2);  // the first sphere's faces
  std::vector<int> first, pole_caps;
  for (int f = 0; f < half; ++f) first.push_back(f);
  for (int f = 0; f < 24; ++f)
    pole_caps.push_back(f * 22);  // the north cap, far from the other sphere
  const auto touching = self_intersecting_pairs_touching(m, first);
  EXPECT_EQ(touching.size(), all.size());  // every pair has one face on each sphere
  EXPECT_TRUE(self_intersecting_pairs_touching(m, pole_caps).empty());
  // One intersecting face: its pairs, no more.
  const int f = all.front().first;
  size_t expected = 0;
  for (auto [a, b] : all) expected += a == f || b == f;
  const auto one = self_intersecting_pairs_touching(m, {f});
  EXPECT_EQ(one.size(), expected);
  for (auto [a, b] : one) EXPECT_TRUE(a == f || b == f);
}

TEST(RevertWhereIntersecting, PutsBackOnlyWhatIsNeeded) {
  const TriMesh safe = two_spheres(2.2);
  TriMesh moved = safe;
  // "Smoothing" pushed a point of the second body into the first and moved another harmlessly.
  const int n = static_cast<int>(safe.vertices.size()) / 2;
  int tip = n;  // the second sphere's vertex nearest the first
  for (int v = n; v < 2 * n; ++v)
    if (safe.vertices[v][0] < safe.vertices[tip][0]) tip = v;
  moved.vertices[tip][0] -= 0.6;
  moved.vertices[0][2] = 1.05;  // the first sphere's north pole
  ASSERT_FALSE(self_intersecting_pairs(moved, 1).empty());
  int reverted = 0;
  EXPECT_TRUE(surface::revert_where_intersecting(moved, safe, reverted));
  EXPECT_TRUE(self_intersecting_pairs(moved, 1).empty());
  EXPECT_GT(reverted, 0);
  EXPECT_EQ(moved.vertices[tip][0], safe.vertices[tip][0]);
  EXPECT_EQ(moved.vertices[0][2], 1.05);  // far from the tangle: kept
  EXPECT_LT(reverted, n / 4);             // a neighbourhood, not a body
}

TEST(RevertWhereIntersecting, GivesUpWhenTheSafeStateIsNotSafe) {
  const TriMesh overlapping = two_spheres(0.5);
  TriMesh m = overlapping;
  int reverted = 0;
  EXPECT_FALSE(surface::revert_where_intersecting(m, overlapping, reverted));
}

}  // namespace
}  // namespace smoothsketch
