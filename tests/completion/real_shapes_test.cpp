// SPDX-License-Identifier: GPL-3.0-or-later
// Drawings traced from real shapes: the completion finds the shape they were traced from.
#include <gtest/gtest.h>

#include <string>

#include "completion/completability.hpp"
#include "completion/hidden_cusp.hpp"
#include "completion/pairs.hpp"
#include "smoothsketch/completion.hpp"

namespace smoothsketch {
namespace {

PreparedSketch load(const std::string& name) {
  return prepare_sketch(read_sketch_file(std::string(SMOOTHSKETCH_TEST_DATA) + "/real/" + name));
}

struct Truth {
  const char* file;
  int genus, components;
};

class RealShapes : public ::testing::TestWithParam<Truth> {};

TEST_P(RealShapes, DefaultCompletionHasTheTopologyOfTheShape) {
  const Completion c = complete_drawing(load(GetParam().file));
  ASSERT_FALSE(c.alternatives.empty());
  EXPECT_EQ(c.alternatives[0].genus, GetParam().genus);
  EXPECT_EQ(c.alternatives[0].components, GetParam().components);
}

// legged_05 and twoparts_00 bound the one-body prior from either side: the one-body reading
// costs 1.38 more energy than the separate-part one on the first, 1.99 on the second.
INSTANTIATE_TEST_SUITE_P(Corpus, RealShapes,
                         ::testing::Values(Truth{"legs_overlap_a.json", 0, 1},
                                           Truth{"legs_overlap_c.json", 0, 1},
                                           Truth{"legged_05.json", 0, 1},
                                           Truth{"twoparts_00.json", 0, 3},
                                           Truth{"head_01.json", 0, 1}));

// Paper figure 12: the far leg's T-junction and the near leg's cusp, whose most likely hidden
// cusp lies where it cannot be hidden. The completion takes the constrained optimum instead,
// also for the same drawing in a mouse's integer pixels, where the few states that can be
// hidden lie far down the search grid's energy order.
class Figure12 : public ::testing::TestWithParam<const char*> {};

TEST_P(Figure12, HiddenCuspIsPlacedWhereItCanBeHidden) {
  const PreparedSketch ps = load(GetParam());
  ASSERT_EQ(ps.endpoints.size(), 2u);
  const auto eps = completion::endpoint_table(ps);
  const completion::OuterRegion outer(ps);
  completion::PathContext ctx;
  ctx.sketch = &ps;
  ctx.endpoints = &eps;
  ctx.outer = &outer;
  const completion::VisibleStrokes visible(ps);
  ctx.strokes = &visible.grid;
  const int e = eps[0].info.is_end ? 0 : 1, s = 1 - e;
  ASSERT_NE(eps[e].info.is_t, eps[s].info.is_t);

  // The unconstrained most likely hidden cusp: its path enters the drawing's outer region or
  // crosses a visible stroke.
  const completion::MeetingPoint free = completion::free_hidden_cusp(e, s, ctx);
  ASSERT_TRUE(free.found);
  const HiddenPath free_path = completion::through_hidden_cusp(e, s, ctx, free);
  EXPECT_TRUE(!completion::admissible(free_path, ctx) ||
              completion::crosses_visible(free_path, ctx));

  const Completion c = complete_drawing(ps);
  ASSERT_FALSE(c.alternatives.empty());
  const CompletionAlternative& a = c.alternatives[0];
  EXPECT_EQ(a.components, 1);
  EXPECT_EQ(a.genus, 0);
  ASSERT_EQ(a.paths.size(), 1u);
  const HiddenPath& p = a.paths[0];
  EXPECT_EQ(p.kind, PathKind::ThroughCusp);
  ASSERT_EQ(p.hidden_cusps.size(), 1u);
  for (size_t i = 1; i + 1 < p.points.size(); ++i) EXPECT_FALSE(outer.outer(p.points[i])) << i;
  EXPECT_FALSE(completion::crosses_visible(p, ctx));
  // The hidden cusp moved: the constrained optimum is not the free one.
  EXPECT_GT(norm(p.points[p.hidden_cusps[0]] - free.position), 0.01);
}

INSTANTIATE_TEST_SUITE_P(TracedAndMouse, Figure12,
                         ::testing::Values("legs_overlap_a.json", "legs_overlap_a_mouse.json"));

// A head with two round ears behind it, each ear's contour ending in two T-junctions on the head
// (drawn by hand, like the corpus's head_00 and head_04). The one-body reading, each ear a back
// leg (figure 13), is offered; it is not the default (docs/completion.md says why).
TEST(EarsBehindAHead, TheOneBodyReadingIsOfferedWithEachEarABackLeg) {
  const PreparedSketch ps = load("head_ears_behind.json");
  ASSERT_EQ(ps.endpoints.size(), 4u);
  for (const Endpoint& e : ps.endpoints) EXPECT_EQ(e.kind, EndpointKind::TJunction);
  const Completion c = complete_drawing(ps);
  const completion::OuterRegion outer(ps);
  int one_body = 0;
  for (const CompletionAlternative& a : c.alternatives) {
    if (a.components != 1 || a.genus != 0) continue;
    bool each_ear_a_back_leg = a.paths.size() == 2;
    for (const HiddenPath& p : a.paths) {
      each_ear_a_back_leg =
          each_ear_a_back_leg && p.kind == PathKind::TwoCuspsU && p.hidden_cusps.size() == 2 &&
          ps.endpoints[p.from_endpoint].stroke == ps.endpoints[p.to_endpoint].stroke;
      for (size_t i = 1; i + 1 < p.points.size(); ++i) EXPECT_FALSE(outer.outer(p.points[i]));
    }
    one_body += each_ear_a_back_leg;
  }
  EXPECT_EQ(one_body, 1);
}

}  // namespace
}  // namespace smoothsketch
