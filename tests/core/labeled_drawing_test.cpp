// SPDX-License-Identifier: GPL-3.0-or-later
#include <gtest/gtest.h>

#include "smoothsketch/labeled_drawing.hpp"

using namespace smoothsketch;

TEST(LabeledDrawingJson, WrittenDrawingReadsBackTheSame) {
  LabeledDrawing d;
  LabeledCurve c;
  c.points = {{0, 0}, {1, 0.25}, {0.5, 1}, {-0.125, 0.5}};
  c.visible = {true, false, false, true};
  c.label = {0, 1, 1, 0};
  c.cusps = {1};
  c.crossings = {3};
  d.curves = {c};
  const std::string text = write_labeled_drawing_json(d, "kite");
  ASSERT_TRUE(is_labeled_drawing_json(text));
  EXPECT_NE(text.find("\"name\":\"kite\""), std::string::npos);
  const LabeledDrawing back = read_labeled_drawing_json(text);
  ASSERT_EQ(back.curves.size(), 1u);
  const LabeledCurve& b = back.curves[0];
  EXPECT_EQ(b.points, c.points);
  EXPECT_EQ(b.visible, c.visible);
  EXPECT_EQ(b.label, c.label);
  EXPECT_EQ(b.cusps, c.cusps);
  EXPECT_EQ(b.crossings, c.crossings);
}
