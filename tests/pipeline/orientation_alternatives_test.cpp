// SPDX-License-Identifier: GPL-3.0-or-later
// Readings that differ in a stroke's direction are alternatives: a circle inside a circle is a
// hole or a part in front, the likelier first, whichever way it was drawn.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "smoothsketch/mesh_topology.hpp"
#include "smoothsketch/pipeline.hpp"
#include "smoothsketch/sketch.hpp"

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

TEST(OrientationAlternatives, AMeshWorksOutOnlyTheReadingsItNeeds) {
  // Alternative K is the same reading either way; for the first, only the chosen directions'
  // readings are worked out, for one past them every direction's.
  PreparedSketch all = prepare_sketch(ring(true));
  const Completion listed = complete_choosing_directions(all, {});
  ASSERT_EQ(listed.alternatives.size(), 2u);
  for (int k : {0, 1}) {
    SCOPED_TRACE(k);
    PreparedSketch p = prepare_sketch(ring(true));
    const Completion c = complete_choosing_directions(p, {}, k, DirectionReadings::AsNeeded);
    ASSERT_EQ(c.alternatives.size(), k == 0 ? 1u : 2u);
    EXPECT_EQ(c.alternatives[k].genus, listed.alternatives[k].genus);
    EXPECT_EQ(c.alternatives[k].components, listed.alternatives[k].components);
    EXPECT_DOUBLE_EQ(c.alternatives[k].score, listed.alternatives[k].score);
    EXPECT_EQ(c.alternatives[k].reversed_strokes, listed.alternatives[k].reversed_strokes);
    EXPECT_EQ(signed_area(p.strokes[1].points) > 0, k == 1) << "the reading's directions";
  }
}

TEST(OrientationAlternatives, ReadingsDoNotDependOnTheDirectionsTheStrokesWereDrawnIn) {
  // Two cusp-to-cusp strokes no rule orients. The same drawing cut into pieces, some reversed,
  // and shuffled has the same readings: directions that need a widened beam to be consistent
  // at all are no likelier than the ones consistent with one beam.
  const std::string real = std::string(SMOOTHSKETCH_TEST_DATA) + "/real/";
  PreparedSketch p = prepare_sketch(read_sketch_file(real + "genus2_05.json"));
  PreparedSketch q = prepare_sketch(read_sketch_file(real + "genus2_05_scrambled.json"));
  ASSERT_EQ(p.undecided.size(), 2u);
  ASSERT_FALSE(stroke_changes(q).reversed.empty());
  const Completion a = complete_choosing_directions(p, {});
  const Completion b = complete_choosing_directions(q, {});
  ASSERT_EQ(b.alternatives.size(), a.alternatives.size());
  for (std::size_t k = 0; k < a.alternatives.size(); ++k) {
    SCOPED_TRACE(k);
    EXPECT_EQ(b.alternatives[k].genus, a.alternatives[k].genus);
    EXPECT_EQ(b.alternatives[k].components, a.alternatives[k].components);
  }
  EXPECT_EQ(a.alternatives.front().genus, 2);
  EXPECT_EQ(a.alternatives.front().components, 1);
}
