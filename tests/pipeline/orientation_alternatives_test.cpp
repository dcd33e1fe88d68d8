// SPDX-License-Identifier: GPL-3.0-or-later
// Readings that differ in a stroke's direction are alternatives: a circle inside a circle is a
// hole or a part in front, the likelier first, whichever way it was drawn.
#include <gtest/gtest.h>

#include <cmath>

#include "smoothsketch/mesh_topology.hpp"
#include "smoothsketch/pipeline.hpp"

using namespace smoothsketch;

namespace {

constexpr double kPi = 3.14159265358979323846;

// A closed circle, counter-clockwise on screen when `ccw` (screen y down).
Stroke circle(double r, bool ccw) {
  Stroke s;
  s.closed = true;
  for (int i = 0; i < 120; ++i) {
    const double a = (ccw ? 1 : -1) * 2 * kPi * i / 120;
    s.points.push_back({r * std::cos(a), -r * std::sin(a)});
  }
  return s;
}

double signed_area(const std::vector<Vec2>& p) {
  double a = 0;
  for (std::size_t i = 0; i < p.size(); ++i) a += cross(p[i], p[(i + 1) % p.size()]);
  return a / 2;
}

Sketch ring(bool inner_ccw) {
  Sketch s;
  s.strokes = {circle(100, true), circle(40, inner_ccw)};
  return s;
}

MeshTopology topology_of(const Sketch& s, int alternative) {
  PipelineOptions o;
  o.alternative = alternative;
  o.time_limit_seconds = 300;  // geometry, not speed, is under test (sanitizer builds are slow)
  return mesh_topology(run_pipeline(s, o).mesh);
}

}  // namespace

TEST(OrientationAlternatives, ACircleInsideACircleIsAHoleOrAPartInFront) {
  // However the inner circle is drawn: first the likelier reading (one body with a hole, by
  // the one-body prior), then the other (a part in front).
  for (const bool inner_ccw : {true, false}) {
    SCOPED_TRACE(inner_ccw);
    PreparedSketch p = prepare_sketch(ring(inner_ccw));
    const Completion first = complete_choosing_directions(p, {});
    ASSERT_EQ(first.alternatives.size(), 2u);
    EXPECT_EQ(first.alternatives[0].genus, 1);
    EXPECT_EQ(first.alternatives[0].components, 1);
    EXPECT_TRUE(first.alternatives[0].reversed_strokes.empty());
    EXPECT_EQ(first.alternatives[1].genus, 0);
    EXPECT_EQ(first.alternatives[1].components, 2);
    EXPECT_EQ(first.alternatives[1].reversed_strokes, std::vector<int>{1});
    EXPECT_LT(signed_area(p.strokes[1].points), 0) << "a hole runs clockwise (world frame)";
    EXPECT_EQ(stroke_changes(p).reversed.size(), inner_ccw ? 1u : 0u);

    PreparedSketch q = prepare_sketch(ring(inner_ccw));
    const Completion second = complete_choosing_directions(q, {}, 1);
    ASSERT_EQ(second.alternatives.size(), 2u) << "the same list, whichever is used";
    EXPECT_EQ(second.alternatives[1].components, 2);
    EXPECT_GT(signed_area(q.strokes[1].points), 0) << "a part in front runs counter-clockwise";
    EXPECT_EQ(stroke_changes(q).reversed.size(), inner_ccw ? 0u : 1u);

    const MeshTopology t0 = topology_of(ring(inner_ccw), 0);
    const MeshTopology t1 = topology_of(ring(inner_ccw), 1);
    EXPECT_TRUE(t0.closed() && t1.closed());
    EXPECT_EQ(t0.genus, 1);
    EXPECT_EQ(t0.components, 1);
    EXPECT_EQ(t1.genus, 0);
    EXPECT_EQ(t1.components, 2);
  }
}

TEST(OrientationAlternatives, DirectionsAsDrawnAreNotVariedWhenTheUserKeepsThem) {
  PrepareOptions keep;
  keep.orient = PrepareOptions::Orient::AsDrawn;
  PreparedSketch p = prepare_sketch(ring(true), keep);
  EXPECT_TRUE(p.reversible.empty());
  const Completion c = complete_choosing_directions(p, {});
  EXPECT_EQ(c.alternatives.size(), 1u);
}
