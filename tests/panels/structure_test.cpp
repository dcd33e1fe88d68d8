// SPDX-License-Identifier: GPL-3.0-or-later
// Clusters, depth order and extra vertices against the worked examples of docs/design.md (8),
// closed-stroke drawings, unlisted crossings and rejected labelings.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <set>

#include "panels/drawings.hpp"
#include "smoothsketch/error.hpp"
#include "smoothsketch/panels.hpp"

using namespace smoothsketch;

namespace {
// A cluster as a sorted list of (face sheets, sheet) pairs, e.g. {(2,0),(4,1)} = {R0, T1}.
using Signature = std::vector<std::pair<int, int>>;
Signature signature(const PanelComplex& pc, const Cluster& c) {
  Signature s;
  for (auto [k, i] : c.members) s.push_back({pc.faces[pc.corners[k].face].sheets, i});
  std::sort(s.begin(), s.end());
  return s;
}
std::vector<int> vertices_of_kind(const PanelComplex& pc, PlanarVertex::Kind kind) {
  std::vector<int> v;
  for (size_t i = 0; i < pc.vertices.size(); ++i)
    if (pc.vertices[i].kind == kind) v.push_back(static_cast<int>(i));
  return v;
}
std::vector<const Cluster*> stack(const PanelComplex& pc, int v) {
  std::vector<const Cluster*> s;
  for (const Cluster& c : pc.clusters)
    if (c.vertex == v) s.push_back(&c);
  std::sort(s.begin(), s.end(), [](auto a, auto b) { return a->depth_rank < b->depth_rank; });
  return s;
}
}  // namespace

TEST(BeanClusters, MatchTheWorkedExample) {
  const PanelComplex pc = build_panels(testdata::load_completed("bean"));
  const auto crossings = vertices_of_kind(pc, PlanarVertex::Kind::Crossing);
  const auto cusps = vertices_of_kind(pc, PlanarVertex::Kind::Cusp);
  ASSERT_EQ(crossings.size(), 1u);
  ASSERT_EQ(cusps.size(), 2u);
  const int X = crossings[0];
  // c1 is the visible cusp (a visible branch), c2 the hidden one.
  bool c0_hidden_only = true;
  for (const PlanarEdge& e : pc.edges)
    if ((e.from == cusps[0] || e.to == cusps[0]) && e.visible) c0_hidden_only = false;
  const int c1 = c0_hidden_only ? cusps[1] : cusps[0], c2 = c0_hidden_only ? cusps[0] : cusps[1];
  // X: {R0b, R1b, T0, T1} in front of {R0a, R1a, T2, T3}; R's two corners at X are split.
  auto sx = stack(pc, X);
  ASSERT_EQ(sx.size(), 2u);
  EXPECT_EQ(signature(pc, *sx[0]), (Signature{{2, 0}, {2, 1}, {4, 0}, {4, 1}}));
  EXPECT_EQ(signature(pc, *sx[1]), (Signature{{2, 0}, {2, 1}, {4, 2}, {4, 3}}));
  std::set<int> r_corners;
  for (const Cluster* c : sx)
    for (auto [k, i] : c->members)
      if (pc.faces[pc.corners[k].face].sheets == 2) r_corners.insert(k);
  EXPECT_EQ(r_corners.size(), 2u) << "the pinched region must have two corners at X";
  // c1: {T0, T1, T2, R0} (the cusp cluster) in front of {T3, R1}.
  auto s1 = stack(pc, c1);
  ASSERT_EQ(s1.size(), 2u);
  EXPECT_EQ(signature(pc, *s1[0]), (Signature{{2, 0}, {4, 0}, {4, 1}, {4, 2}}));
  EXPECT_EQ(signature(pc, *s1[1]), (Signature{{2, 1}, {4, 3}}));
  // c2: {T0, R0} in front of the cusp cluster {T1, T2, T3, R1}.
  auto s2 = stack(pc, c2);
  ASSERT_EQ(s2.size(), 2u);
  EXPECT_EQ(signature(pc, *s2[0]), (Signature{{2, 0}, {4, 0}}));
  EXPECT_EQ(signature(pc, *s2[1]), (Signature{{2, 1}, {4, 1}, {4, 2}, {4, 3}}));
  EXPECT_TRUE(s1[0]->fold && s2[1]->fold && sx[0]->fold && sx[1]->fold);
  EXPECT_FALSE(s1[1]->fold);
  // Counts of the coarse complex: 6 - 10 + 6 = 2.
  EXPECT_EQ(pc.clusters.size(), 6u);
  EXPECT_EQ(pc.sheet_edges.size(), 10u);
  EXPECT_EQ(pc.extra_vertices, 0);
}

TEST(ExtraVertices, WhereTheDesignNoteFindsThem) {
  const std::map<std::string, int> expected = {
      {"circle", 0},    {"torus_front", 0}, {"bean", 0},         {"torus_swallowtail", 0},
      {"leg_front", 2}, {"snake", 4},       {"torus_oblique", 2}};
  for (const auto& [name, n] : expected) {
    const PanelComplex pc = build_panels(testdata::load_completed(name));
    EXPECT_EQ(pc.extra_vertices, n) << name;
    EXPECT_EQ(static_cast<int>(vertices_of_kind(pc, PlanarVertex::Kind::Extra).size()), n) << name;
    // After insertion no two M-edges of an edge share both end clusters.
    std::set<std::tuple<int, int, int>> ends;
    for (const SheetEdge& se : pc.sheet_edges)
      EXPECT_TRUE(ends.insert({se.edge, se.from_cluster, se.to_cluster}).second) << name;
  }
}

TEST(ExtraVertices, LegBodyArcHasTwoOverEdges) {
  // Figure 16: before the extra vertices, the body's hidden arc (label 2) carries two "over"
  // M-edges with the same end clusters; afterwards both halves' over edges end in distinct
  // clusters.
  const PanelComplex pc = build_panels(testdata::load_completed("leg_front"));
  int split_hidden_label2 = 0;
  for (int v : vertices_of_kind(pc, PlanarVertex::Kind::Extra))
    for (const PlanarEdge& e : pc.edges)
      if (e.to == v && !e.visible && e.label == 2) ++split_hidden_label2;
  EXPECT_EQ(split_hidden_label2, 1);
}

TEST(DepthOrder, CrossingStacksFollowTheTable) {
  // At every crossing of the snake (n = 0 outside): occluder fold in front of occluded fold.
  const PanelComplex pc = build_panels(testdata::load_completed("snake"));
  for (int v : vertices_of_kind(pc, PlanarVertex::Kind::Crossing)) {
    auto s = stack(pc, v);
    for (size_t r = 0; r < s.size(); ++r) EXPECT_EQ(s[r]->depth_rank, static_cast<int>(r));
    // Within every corner, sheets go front to back through clusters of increasing rank.
    for (const Cluster* c : s)
      for (auto [k, i] : c->members) {
        if (i + 1 < pc.faces[pc.corners[k].face].sheets) {
          EXPECT_LE(c->depth_rank, pc.clusters[pc.corner_clusters[k][i + 1]].depth_rank);
        }
      }
  }
}

struct ClosedCase {
  std::string name;
  std::vector<std::vector<Vec2>> strokes;
  int chi, components, genus;
};

void PrintTo(const ClosedCase& c, std::ostream* os) { *os << c.name; }

std::vector<ClosedCase> closed_cases() {
  using testdata::circle;
  return {
      {"circle", {circle(0, 0, 0.9)}, 2, 1, 0},
      {"front_torus", {circle(0, 0, 0.9), circle(0, 0, 0.4, 32, true)}, 0, 1, 1},
      {"two_circles", {circle(-0.5, 0, 0.4), circle(0.5, 0, 0.4)}, 4, 2, 0},
      {"nested_in_front", {circle(0, 0, 0.9), circle(0.1, 0, 0.3, 32)}, 4, 2, 0},
      {"ring_in_ring",
       {circle(0, 0, 0.95), circle(0, 0, 0.7, 48, true), circle(0, 0, 0.5),
        circle(0, 0, 0.25, 32, true)},
       0,
       2,
       2},
  };
}

class ClosedStrokes : public ::testing::TestWithParam<ClosedCase> {};

TEST_P(ClosedStrokes, Topology) {
  const auto& c = GetParam();
  const PanelComplex pc = build_panels(closed_strokes_as_labeled_drawing(c.strokes));
  EXPECT_EQ(pc.euler_characteristic, c.chi);
  EXPECT_EQ(pc.components, c.components);
  EXPECT_EQ(pc.genus, c.genus);
  EXPECT_EQ(pc.extra_vertices, 0);
  // One artificial vertex per loop.
  EXPECT_EQ(vertices_of_kind(pc, PlanarVertex::Kind::Artificial).size(), c.strokes.size());
}

INSTANTIATE_TEST_SUITE_P(Panels, ClosedStrokes, ::testing::ValuesIn(closed_cases()),
                         [](const auto& info) { return info.param.name; });

TEST(UnlistedCrossings, AreFoundByTheArrangement) {
  for (const std::string name : {"two_blobs", "leg_front", "snake", "torus_sphere"}) {
    LabeledDrawing d = testdata::load_completed(name);
    const PanelComplex listed = build_panels(d);
    for (auto& c : d.curves) c.crossings.clear();
    const PanelComplex found = build_panels(d);
    EXPECT_EQ(found.euler_characteristic, listed.euler_characteristic) << name;
    EXPECT_EQ(found.components, listed.components) << name;
    EXPECT_EQ(found.clusters.size(), listed.clusters.size()) << name;
  }
}

TEST(UnlistedCrossings, OccluderWithoutTheCrossingPoint) {
  // Remove each crossing point from the curve that passes over it (its label does not change
  // there): the exact intersection then lies beside the occluded curve's point.
  for (const std::string name : {"two_blobs", "leg_front", "snake"}) {
    const LabeledDrawing original = testdata::load_completed(name);
    LabeledDrawing d = original;
    int removed = 0;
    for (auto& c : d.curves) {
      const int n = static_cast<int>(c.points.size());
      std::vector<int> drop;
      for (int k : c.crossings)
        if (c.label[(k + n - 1) % n] == c.label[k] && c.visible[(k + n - 1) % n] == c.visible[k])
          drop.push_back(k);
      std::sort(drop.rbegin(), drop.rend());
      for (int k : drop) {
        c.points.erase(c.points.begin() + k);
        c.visible.erase(c.visible.begin() + k);
        c.label.erase(c.label.begin() + k);
        for (int& x : c.cusps)
          if (x > k) --x;
        ++removed;
      }
      c.crossings.clear();
    }
    ASSERT_GT(removed, 0) << name;
    const PanelComplex a = build_panels(original), b = build_panels(d);
    EXPECT_EQ(b.euler_characteristic, a.euler_characteristic) << name;
    EXPECT_EQ(b.components, a.components) << name;
    EXPECT_EQ(b.clusters.size(), a.clusters.size()) << name;
    EXPECT_EQ(vertices_of_kind(b, PlanarVertex::Kind::Crossing).size(),
              vertices_of_kind(a, PlanarVertex::Kind::Crossing).size())
        << name;
  }
}

namespace {
std::string error_of(const LabeledDrawing& d) {
  try {
    build_panels(d);
  } catch (const Error& e) {
    return e.what();
  }
  return {};
}
}  // namespace

TEST(Rejected, ClockwiseOuterContour) {
  const std::string m =
      error_of(closed_strokes_as_labeled_drawing({testdata::circle(0, 0, 0.9, 40, true)}));
  EXPECT_NE(m.find("inconsistent"), std::string::npos) << m;
  EXPECT_NE(m.find("counter-clockwise"), std::string::npos) << m;
}

TEST(Rejected, TwoVisibleContoursCrossing) {
  const std::string m = error_of(closed_strokes_as_labeled_drawing(
      {testdata::circle(-0.3, 0, 0.5), testdata::circle(0.3, 0.01, 0.5)}));
  EXPECT_NE(m.find("two visible contours cross"), std::string::npos) << m;
}

TEST(Rejected, HiddenCircle) {
  LabeledDrawing d = closed_strokes_as_labeled_drawing({testdata::circle(0, 0, 0.9)});
  std::fill(d.curves[0].visible.begin(), d.curves[0].visible.end(), false);
  std::fill(d.curves[0].label.begin(), d.curves[0].label.end(), 1);
  const std::string m = error_of(d);
  EXPECT_NE(m.find("(R2)"), std::string::npos) << m;
}

TEST(Rejected, BeanWithoutItsHiddenCusp) {
  LabeledDrawing d = testdata::load_completed("bean");
  auto& cusps = d.curves[0].cusps;
  ASSERT_EQ(cusps.size(), 2u);
  cusps.pop_back();  // the label now changes at a regular point
  const std::string m = error_of(d);
  EXPECT_NE(m.find("(R3)"), std::string::npos) << m;
  EXPECT_NE(m.find("stroke 0"), std::string::npos) << m;
}

TEST(Rejected, WrongOccluder) {
  // two_blobs with the occluded (label-2) strand's labels lowered to 0 where hidden.
  LabeledDrawing d = testdata::load_completed("two_blobs");
  for (auto& c : d.curves)
    for (size_t i = 0; i < c.label.size(); ++i)
      if (c.label[i] == 2) c.label[i] = 1;
  const std::string m = error_of(d);
  EXPECT_NE(m.find("(R4)"), std::string::npos) << m;
}
