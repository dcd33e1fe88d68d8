// SPDX-License-Identifier: GPL-3.0-or-later
// The planar arrangement both builders make: Euler's formula V - E + F = 1 + C, closed boundary
// walks using every half-edge once, strands and sheet counts; the floating-point builder (the
// labeling's) and the exact one (the paneling's) agree on every reference drawing.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <numeric>

#include "panels/drawings.hpp"
#include "smoothsketch/arrangement.hpp"

namespace smoothsketch {
namespace {

// Connected components of the planar graph (vertices joined by edges).
int components(const PlanarArrangement& a) {
  std::vector<int> parent(a.vertices.size());
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](int x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  for (const PlanarEdge& e : a.edges) parent[find(e.from)] = find(e.to);
  int n = 0;
  for (size_t v = 0; v < parent.size(); ++v) n += find(static_cast<int>(v)) == static_cast<int>(v);
  return n;
}

int euler(const PlanarArrangement& a) {
  return static_cast<int>(a.vertices.size() - a.edges.size() + a.faces.size());
}

// Every half-edge lies on exactly one boundary walk, of the face on its left, and each walk is
// closed: a half-edge ends where the next one starts.
void expect_closed_walks(const PlanarArrangement& a) {
  std::vector<int> seen(2 * a.edges.size(), 0);
  int unbounded = 0;
  for (size_t f = 0; f < a.faces.size(); ++f) {
    unbounded += a.faces[f].unbounded;
    EXPECT_EQ(a.faces[f].euler,
              2 - static_cast<int>(a.faces[f].boundary.size()) - (a.faces[f].unbounded ? 1 : 0));
    for (const auto& walk : a.faces[f].boundary)
      for (size_t t = 0; t < walk.size(); ++t) {
        ++seen[walk[t]];
        EXPECT_EQ(halfedge_face(a, walk[t]), static_cast<int>(f));
        EXPECT_EQ(halfedge_target(a, walk[t]), halfedge_source(a, walk[(t + 1) % walk.size()]));
      }
  }
  EXPECT_EQ(unbounded, 1);
  EXPECT_TRUE(a.faces[a.unbounded_face].unbounded);
  EXPECT_EQ(a.faces[a.unbounded_face].sheets, 0);
  for (int s : seen) EXPECT_EQ(s, 1);
}

// Two strands at a crossing, one elsewhere, each entering and leaving the vertex on one curve;
// across an edge the sheet count rises by 2 from right to left.
void expect_strands_and_sheets(const PlanarArrangement& a) {
  for (size_t v = 0; v < a.vertices.size(); ++v) {
    const bool crossing = a.vertices[v].kind == PlanarVertex::Kind::Crossing;
    ASSERT_EQ(a.strands[v].size(), crossing ? 2u : 1u);
    for (auto [in, out] : a.strands[v]) {
      EXPECT_EQ(a.edges[in].to, static_cast<int>(v));
      EXPECT_EQ(a.edges[out].from, static_cast<int>(v));
      EXPECT_EQ(a.edges[in].curve, a.edges[out].curve);
    }
    EXPECT_EQ(a.outgoing[v].size(), 2 * a.strands[v].size());
  }
  for (const PlanarEdge& e : a.edges)
    EXPECT_EQ(a.faces[e.left_face].sheets, a.faces[e.right_face].sheets + 2);
}

std::map<PlanarVertex::Kind, int> kinds(const PlanarArrangement& a) {
  std::map<PlanarVertex::Kind, int> k;
  for (const PlanarVertex& v : a.vertices) ++k[v.kind];
  return k;
}

std::vector<int> sheet_counts(const PlanarArrangement& a) {
  std::vector<int> s;
  for (const PlanarFace& f : a.faces) s.push_back(f.sheets);
  std::sort(s.begin(), s.end());
  return s;
}

// Two counter-clockwise squares overlapping in a square: 2 crossings, 4 edges, 4 faces
// (outside 0 sheets, each square alone 2, the overlap 4); V - E + F = 2.
LabeledDrawing two_squares() {
  LabeledDrawing d;
  LabeledCurve a, b;
  a.points = {{0, 0}, {2, 0}, {2, 2}, {0, 2}};
  b.points = {{1, 1}, {3, 1}, {3, 3}, {1, 3}};
  a.visible = b.visible = {true, true, true, true};
  a.label = b.label = {0, 0, 0, 0};
  d.curves = {a, b};
  return d;
}

TEST(Arrangement, TwoOverlappingSquaresByBothBuilders) {
  const ArrangedDrawing fp = arrange_inserting_crossings(two_squares());
  const PlanarArrangement exact = arrange_exactly(two_squares());
  for (const PlanarArrangement* a : {&fp.arrangement, &exact}) {
    EXPECT_EQ(a->vertices.size(), 2u);
    EXPECT_EQ(a->edges.size(), 4u);
    EXPECT_EQ(a->faces.size(), 4u);
    EXPECT_EQ(euler(*a), 2);
    EXPECT_EQ(sheet_counts(*a), (std::vector<int>{0, 2, 2, 4}));
    expect_closed_walks(*a);
    expect_strands_and_sheets(*a);
  }
  // The floating-point builder inserts the crossings (1, 2) and (2, 1) into both squares.
  for (const LabeledCurve& c : fp.drawing.curves) {
    EXPECT_EQ(c.points.size(), 6u);
    EXPECT_EQ(c.crossings.size(), 2u);
  }
}

TEST(Arrangement, NestedCirclesMakeAFaceWithAHole) {
  // A CCW circle around a CW one: one artificial vertex each, the ring's face has two walks.
  auto inner = testdata::circle(0, 0, 0.4);
  std::reverse(inner.begin(), inner.end());
  const PlanarArrangement a =
      arrange_exactly(closed_strokes_as_labeled_drawing({testdata::circle(0, 0, 0.9), inner}));
  EXPECT_EQ(a.vertices.size(), 2u);
  EXPECT_EQ(kinds(a)[PlanarVertex::Kind::Artificial], 2);
  EXPECT_EQ(a.faces.size(), 3u);
  EXPECT_EQ(euler(a), 1 + components(a));  // 2 - 2 + 3 = 3 = 1 + 2 components
  int ring = 0;
  for (const PlanarFace& f : a.faces) ring += f.boundary.size() == 2 && !f.unbounded;
  EXPECT_EQ(ring, 1);
  expect_closed_walks(a);
  expect_strands_and_sheets(a);
}

TEST(Arrangement, SplittingAnEdgeKeepsTheStructure) {
  PlanarArrangement a = arrange_exactly(testdata::load_completed("bean"));
  const int chi = euler(a);
  const int e = 0, k = static_cast<int>(a.edges[0].polyline.size()) / 2;
  ASSERT_GT(k, 0);
  const int v = split_edge(a, e, k, PlanarVertex::Kind::Extra);
  EXPECT_EQ(euler(a), chi);
  EXPECT_EQ(a.edges[e].to, v);
  EXPECT_EQ(a.edges.back().from, v);
  expect_closed_walks(a);
  expect_strands_and_sheets(a);
}

class Reference : public ::testing::TestWithParam<testdata::CorpusCase> {};

TEST_P(Reference, BothBuildersMakeTheSameArrangement) {
  const LabeledDrawing labeled = testdata::load_completed(GetParam().name);
  const PlanarArrangement exact = arrange_exactly(labeled);
  const PlanarArrangement fp = arrange_inserting_crossings(labeled).arrangement;
  for (const PlanarArrangement* a : {&exact, &fp}) {
    EXPECT_EQ(euler(*a), 1 + components(*a));
    expect_closed_walks(*a);
    expect_strands_and_sheets(*a);
  }
  EXPECT_EQ(exact.vertices.size(), fp.vertices.size());
  EXPECT_EQ(exact.edges.size(), fp.edges.size());
  EXPECT_EQ(exact.faces.size(), fp.faces.size());
  EXPECT_EQ(kinds(exact), kinds(fp));
  EXPECT_EQ(sheet_counts(exact), sheet_counts(fp));
  // Both split each curve at the same points, into the same edges, in the same order.
  for (size_t e = 0; e < std::min(exact.edges.size(), fp.edges.size()); ++e) {
    EXPECT_EQ(exact.edges[e].curve, fp.edges[e].curve);
    EXPECT_EQ(exact.edges[e].polyline.front(), fp.edges[e].polyline.front());
    EXPECT_EQ(exact.edges[e].visible, fp.edges[e].visible);
  }
}

INSTANTIATE_TEST_SUITE_P(Section8, Reference, ::testing::ValuesIn(testdata::corpus()));

}  // namespace
}  // namespace smoothsketch
