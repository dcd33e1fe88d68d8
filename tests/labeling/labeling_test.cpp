// SPDX-License-Identifier: GPL-3.0-or-later
// Huffman labeling of the reference completed drawings (docs/design.md section 8): exactly the
// reference labels, sheet counts, and the chi / components / genus of the table.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "smoothsketch/error.hpp"
#include "smoothsketch/labeling.hpp"

namespace smoothsketch {
namespace {

LabeledDrawing load(const std::string& name) {
  std::ifstream in(std::string(SMOOTHSKETCH_TEST_DATA) + "/completed/" + name + ".json");
  std::stringstream ss;
  ss << in.rdbuf();
  return read_labeled_drawing_json(ss.str());
}

struct Row {
  const char* name;
  int chi, components, genus, max_sheets;
};

class Reference : public ::testing::TestWithParam<Row> {};

TEST_P(Reference, LabelsAndTopologyMatchTheDesignNote) {
  const Row row = GetParam();
  const LabeledDrawing ref = load(row.name);
  LabeledDrawing input = ref;
  for (auto& c : input.curves) {
    c.label.assign(c.label.size(), 0);
    c.crossings.clear();
  }
  const LabelingResult r = label_drawing(input);
  ASSERT_TRUE(r.consistent) << r.reason;
  EXPECT_EQ(r.euler_characteristic, row.chi);
  EXPECT_EQ(r.morse_euler_characteristic, row.chi);
  EXPECT_EQ(r.components, row.components);
  EXPECT_EQ(r.genus, row.genus);
  int max_sheets = 0;
  for (const auto& f : r.faces) max_sheets = std::max(max_sheets, f.sheets);
  EXPECT_EQ(max_sheets, row.max_sheets);
  ASSERT_EQ(r.drawing.curves.size(), ref.curves.size());
  for (size_t c = 0; c < ref.curves.size(); ++c) {
    ASSERT_EQ(r.drawing.curves[c].points.size(), ref.curves[c].points.size()) << "crossings differ";
    EXPECT_EQ(r.drawing.curves[c].label, ref.curves[c].label) << row.name << " curve " << c;
    auto a = r.drawing.curves[c].crossings, b = ref.curves[c].crossings;
    std::sort(a.begin(), a.end());
    std::sort(b.begin(), b.end());
    EXPECT_EQ(a, b);
  }
}

INSTANTIATE_TEST_SUITE_P(Section8, Reference,
                         ::testing::Values(Row{"circle", 2, 1, 0, 2},
                                           Row{"torus_front", 0, 1, 1, 2}, Row{"bean", 2, 1, 0, 4},
                                           Row{"snake", 2, 1, 0, 4}, Row{"leg_front", 2, 1, 0, 4},
                                           Row{"torus_oblique", 0, 1, 1, 4},
                                           Row{"torus_swallowtail", 0, 1, 1, 4},
                                           Row{"two_blobs", 4, 2, 0, 4},
                                           Row{"torus_sphere", 2, 2, 1, 6}));

TEST(Labeling, BeanSheetsAreTwoAndFour) {
  const LabelingResult r = label_drawing(load("bean"));
  std::vector<int> bounded;
  for (const auto& f : r.faces)
    if (!f.unbounded) bounded.push_back(f.sheets);
  std::sort(bounded.begin(), bounded.end());
  EXPECT_EQ(bounded, (std::vector<int>{2, 4}));
}

TEST(Labeling, TorusFrontAnnulusHasTwoBoundaryWalks) {
  const LabelingResult r = label_drawing(load("torus_front"));
  int annuli = 0;
  for (const auto& f : r.faces) annuli += !f.unbounded && f.boundary_walks == 2 && f.sheets == 2;
  EXPECT_EQ(annuli, 1);
}

TEST(Labeling, RejectsTheBeanWithoutItsHiddenCusp) {
  LabeledDrawing d = load("bean");
  // Keep only the visible cusp (the one with a visible branch).
  auto& c = d.curves[0];
  const int n = static_cast<int>(c.points.size());
  std::vector<int> keep;
  for (int k : c.cusps)
    if (c.visible[k] || c.visible[(k + n - 1) % n]) keep.push_back(k);
  ASSERT_LT(keep.size(), c.cusps.size());
  c.cusps = keep;
  EXPECT_FALSE(label_drawing(d).consistent);
}

TEST(Labeling, RejectsAnAllHiddenCircleAndAClockwiseCircle) {
  LabeledDrawing d = load("circle");
  LabeledDrawing hidden = d;
  hidden.curves[0].visible.assign(hidden.curves[0].visible.size(), false);
  EXPECT_FALSE(label_drawing(hidden).consistent);
  LabeledDrawing cw = d;
  std::reverse(cw.curves[0].points.begin(), cw.curves[0].points.end());
  const LabelingResult r = label_drawing(cw);
  EXPECT_FALSE(r.consistent);
  EXPECT_NE(r.reason.find("clockwise"), std::string::npos) << r.reason;
}

TEST(Labeling, InsertsCrossingsIntoBothCurves) {
  // Two visible squares crossing twice: inconsistent, but the crossings are inserted into both.
  LabeledDrawing d;
  LabeledCurve a, b;
  a.points = {{0, 0}, {2, 0}, {2, 2}, {0, 2}};
  b.points = {{1, 1}, {3, 1}, {3, 3}, {1, 3}};
  a.visible = b.visible = {true, true, true, true};
  d.curves = {a, b};
  const LabelingResult r = label_drawing(d);
  EXPECT_FALSE(r.consistent);  // two visible contours cross
  EXPECT_NE(r.reason.find("two visible contours cross"), std::string::npos);
  ASSERT_EQ(r.drawing.curves[0].points.size(), 6u);
  ASSERT_EQ(r.drawing.curves[1].points.size(), 6u);
  EXPECT_EQ(r.drawing.curves[0].crossings.size(), 2u);
  EXPECT_EQ(r.drawing.curves[1].crossings.size(), 2u);
}

TEST(Labeling, RejectsTriplePoints) {
  LabeledDrawing d;
  for (double a : {0.0, 1.0, 2.0}) {
    LabeledCurve c;
    const double ca = std::cos(a), sa = std::sin(a);
    for (Vec2 p : std::vector<Vec2>{{-1, -0.1}, {1, -0.1}, {1, 0.1}, {-1, 0.1}})
      c.points.push_back({ca * p.x - sa * (p.y + 0.1), sa * p.x + ca * (p.y + 0.1)});
    c.visible.assign(4, true);
    d.curves.push_back(c);
  }
  // Three strips through (0,0) along their lower edges: the edges meet in one point.
  EXPECT_THROW(label_drawing(d), Error);
}

}  // namespace
}  // namespace smoothsketch
