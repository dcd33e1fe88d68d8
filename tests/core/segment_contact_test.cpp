// SPDX-License-Identifier: GPL-3.0-or-later
#include <gtest/gtest.h>

#include <array>

#include "core/segment_grid.hpp"

using namespace smoothsketch;
using core_detail::Contact;
using core_detail::segment_contact;

namespace {
struct Met {
  Contact contact;
  Vec2 point;
};
Met meet(Vec2 a0, Vec2 a1, Vec2 b0, Vec2 b1) {
  Met m{Contact::None, {1e9, 1e9}};
  m.contact = segment_contact(a0, a1, b0, b1, &m.point);
  return m;
}
}  // namespace

TEST(SegmentContact, CrossingSegmentsCrossAtTheirIntersection) {
  const Met m = meet({0, 0}, {2, 2}, {0, 2}, {2, 0});
  EXPECT_EQ(m.contact, Contact::Cross);
  EXPECT_NEAR(m.point.x, 1, 1e-12);
  EXPECT_NEAR(m.point.y, 1, 1e-12);
}

TEST(SegmentContact, EachEndOnTheOtherSegmentIsATouchAtThatEnd) {
  // A T: the stem's end at (1, 0), on the bar from (0, 0) to (2, 0); the stem given either way
  // round and as either segment, so each of the four ends is the one that touches.
  const Vec2 bar0{0, 0}, bar1{2, 0}, foot{1, 0}, top{1, 1};
  for (const auto& [a0, a1, b0, b1] : {std::array<Vec2, 4>{bar0, bar1, foot, top},
                                       {bar0, bar1, top, foot},
                                       {foot, top, bar0, bar1},
                                       {top, foot, bar0, bar1}}) {
    const Met m = meet(a0, a1, b0, b1);
    EXPECT_EQ(m.contact, Contact::Touch);
    EXPECT_EQ(m.point, foot);
  }
  // Two segments sharing an end (neighbours along a stroke).
  const Met m = meet({0, 0}, {1, 0}, {1, 0}, {2, 1});
  EXPECT_EQ(m.contact, Contact::Touch);
  EXPECT_EQ(m.point, (Vec2{1, 0}));
}

TEST(SegmentContact, EndOnTheLineButBeyondTheSegmentIsNoContact) {
  EXPECT_EQ(meet({0, 0}, {2, 0}, {3, 0}, {3, 1}).contact, Contact::None);
  EXPECT_EQ(meet({3, 0}, {3, 1}, {0, 0}, {2, 0}).contact, Contact::None);
}

TEST(SegmentContact, CollinearSegmentsOverlapOrTouch) {
  EXPECT_EQ(meet({0, 0}, {2, 0}, {1, 0}, {3, 0}).contact, Contact::Overlap);
  EXPECT_EQ(meet({0, 0}, {1, 0}, {1, 0}, {3, 0}).contact, Contact::Touch);
  EXPECT_EQ(meet({0, 0}, {1, 0}, {2, 0}, {3, 0}).contact, Contact::None);
}
