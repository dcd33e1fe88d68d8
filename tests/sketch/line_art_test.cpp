// Line art in any direction and in pieces: joining across gaps and overshoots, three ends
// meeting at a T-junction, exporter artefacts, and directions inferred for reversed strokes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "smoothsketch/completion.hpp"
#include "smoothsketch/pipeline.hpp"
#include "test_util.hpp"

using namespace smoothsketch;
using sketch_test::data_path;

namespace {

// Arc of the circle (cx, cy, r) in screen coordinates from angle a0 to a1 (radians, as seen:
// counter-clockwise on screen for a1 > a0), about 3 units between samples.
Stroke arc(double cx, double cy, double r, double a0, double a1) {
  Stroke s;
  const int n = std::max(4, static_cast<int>(std::abs(a1 - a0) * r / 3));
  for (int i = 0; i <= n; ++i) {
    const double a = a0 + (a1 - a0) * i / n;
    s.points.push_back({cx + r * std::cos(a), cy - r * std::sin(a)});
  }
  return s;
}

Stroke reversed(Stroke s) {
  std::reverse(s.points.begin(), s.points.end());
  return s;
}

double signed_area(const std::vector<Vec2>& p) {
  double a = 0;
  for (std::size_t i = 0; i < p.size(); ++i) a += cross(p[i], p[(i + 1) % p.size()]);
  return a / 2;
}

double perimeter(const std::vector<Vec2>& p) {
  double L = 0;
  for (std::size_t i = 0; i < p.size(); ++i) L += norm(p[(i + 1) % p.size()] - p[i]);
  return L;
}

constexpr double kPi = 3.14159265358979323846;

// One closed counter-clockwise (world) stroke tracing the circle of radius r (screen) once.
void expect_one_circle(const PreparedSketch& p, double r) {
  ASSERT_EQ(p.strokes.size(), 1u);
  EXPECT_TRUE(p.strokes[0].closed);
  EXPECT_TRUE(p.endpoints.empty());
  const double s = p.frame.scale;
  EXPECT_NEAR(signed_area(p.strokes[0].points), kPi * r * r * s * s, 0.02 * kPi * r * r * s * s);
  EXPECT_NEAR(perimeter(p.strokes[0].points), 2 * kPi * r * s, 0.02 * 2 * kPi * r * s);
}

}  // namespace

TEST(LineArt, PiecesAcrossSmallGapsJoinWhateverTheirDirections) {
  // Three arcs of one circle, 1 degree (about 1.7 units, under a sample) apart, one reversed,
  // listed out of order.
  const double d = kPi / 180;
  Sketch s;
  s.strokes = {arc(0, 0, 100, 2 * kPi / 3 + d, 4 * kPi / 3 - d),
               reversed(arc(0, 0, 100, d, 2 * kPi / 3 - d)),
               arc(0, 0, 100, 4 * kPi / 3 + d, 2 * kPi - d)};
  const PreparedSketch p = prepare_sketch(s);
  expect_one_circle(p, 100);
  const StrokeChanges c = stroke_changes(p);
  ASSERT_EQ(c.joined.size(), 1u);
  EXPECT_EQ(c.joined[0].size(), 3u);
  EXPECT_EQ(c.reversed, std::vector<int>{1});
}

TEST(LineArt, OvershootingPiecesJoinWithoutDoublingBack) {
  // Two halves of a circle, each running a sample or several past the other's end (an
  // exporter's overlap), one reversed: one circle, traced once (its perimeter and area).
  for (const double degrees : {1.0, 4.0}) {  // 4: the ends are 5 tolerances apart
    SCOPED_TRACE(degrees);
    const double o = degrees * kPi / 180;
    Sketch s;
    s.strokes = {arc(0, 0, 100, -o, kPi + o), reversed(arc(0, 0, 100, kPi - o, 2 * kPi + o))};
    expect_one_circle(prepare_sketch(s), 100);
  }
}

TEST(LineArt, ThreeEndsMeetingAreAJoinedOccluderAndAStemsT) {
  // A circle split where a stem from outside ends on it (as Freestyle splits an occluder at a
  // T-junction): the two arcs join into one closed occluder and the stem ends in a T on it.
  // Also with a gap of a sample at the split, and with a stem arriving obliquely.
  struct Case {
    double gap_degrees, stem_degrees;
  };
  for (const Case c : {Case{0, 90}, Case{1, 90}, Case{0, 45}, Case{1, 30}}) {
    SCOPED_TRACE(c.stem_degrees);
    const double g = c.gap_degrees * kPi / 180, a = c.stem_degrees * kPi / 180;
    Sketch s;
    s.strokes = {reversed(arc(0, 0, 100, -kPi / 2, kPi - g)), arc(0, 0, 100, kPi + g, 3 * kPi / 2)};
    Stroke stem;  // from the circle outwards, at angle a to its tangent (screen y down)
    for (int i = 0; i <= 40; ++i)
      stem.points.push_back({-100 - 2.0 * i * std::sin(a), -2.0 * i * std::cos(a)});
    s.strokes.push_back(stem);
    const PreparedSketch p = prepare_sketch(s);
    ASSERT_EQ(p.strokes.size(), 2u);
    const int circle = p.strokes[0].closed ? 0 : 1;
    ASSERT_TRUE(p.strokes[circle].closed);
    EXPECT_GT(signed_area(p.strokes[circle].points), 0);  // outermost: counter-clockwise
    ASSERT_EQ(p.endpoints.size(), 2u);
    int ts = 0;
    for (const Endpoint& e : p.endpoints) {
      if (e.kind != EndpointKind::TJunction) continue;
      ++ts;
      EXPECT_EQ(e.occluder, circle);
      EXPECT_NEAR(norm(p.frame.to_screen(e.position) - Vec2{-100, 0}), 0, 0.5);
    }
    EXPECT_EQ(ts, 1);
  }
}

TEST(LineArt, AStemStoppingOnePenSampleShortOfItsOccluderIsATJunction) {
  // A stem drawn inwards towards a circle, its last sample one pen sample short of it. Drawn
  // with coarse samples (3% of the drawing's diagonal apart) the pen would have touched
  // the circle at the next sample: a T-junction. The same gap drawn with fine samples is
  // deliberate: the stem ends in a cusp.
  for (const double step : {12.0, 2.0}) {
    SCOPED_TRACE(step);
    Stroke circle = arc(0, 0, 100, 0, 2 * kPi);
    circle.points.pop_back();
    circle.closed = true;
    const double gap = 10;  // 2.5% of the diagonal: beyond the 1% snap tolerance
    Stroke stem;            // from outside the circle towards it, ending `gap` short
    for (double x = -250; x <= -100 - gap + 1e-9; x += step) stem.points.push_back({x, 0});
    if (stem.points.back().x < -100 - gap - 1e-9) stem.points.push_back({-100 - gap, 0});
    Sketch s;
    s.strokes = {circle, stem};
    const PreparedSketch p = prepare_sketch(s);
    ASSERT_EQ(p.endpoints.size(), 2u);
    const Endpoint& near_end =
        norm(p.frame.to_screen(p.endpoints[0].position) - Vec2{-100, 0}) <
                norm(p.frame.to_screen(p.endpoints[1].position) - Vec2{-100, 0})
            ? p.endpoints[0]
            : p.endpoints[1];
    if (step > 10) {
      EXPECT_EQ(near_end.kind, EndpointKind::TJunction);
      EXPECT_NEAR(norm(p.frame.to_screen(near_end.position) - Vec2{-100, 0}), 0, 0.5);
    } else {
      EXPECT_EQ(near_end.kind, EndpointKind::Cusp);
    }
  }
}

TEST(LineArt, StrokesDoublingBackForAFewSamplesAreCleaned) {
  // A closed circle whose pen goes back over itself for two samples in two places, plus a
  // duplicate point: the same circle as drawn cleanly.
  Stroke c = arc(0, 0, 100, 0, 2 * kPi);
  c.points.pop_back();
  c.closed = true;
  c.points.insert(c.points.begin() + 40, {c.points[38], c.points[39], c.points[39]});
  c.points.insert(c.points.begin() + 150, {c.points[148]});
  Sketch s;
  s.strokes = {c};
  expect_one_circle(prepare_sketch(s), 100);
}

TEST(LineArt, DrawingsWithEveryStrokeReversedGetTheirDirectionsBack) {
  for (const char* name : {"bean", "leg_front", "two_blobs", "snake", "torus_swallowtail"}) {
    SCOPED_TRACE(name);
    const Sketch drawn = read_sketch_file(data_path(std::string("sketches/") + name + ".json"));
    PreparedSketch original = prepare_sketch(drawn);
    EXPECT_TRUE(stroke_changes(original).reversed.empty());  // consistent: kept as drawn
    Sketch flipped = drawn;
    for (Stroke& st : flipped.strokes) st = reversed(st);
    PreparedSketch p = prepare_sketch(flipped);
    const Completion a = complete_choosing_directions(original, {});
    const Completion b = complete_choosing_directions(p, {});
    ASSERT_EQ(p.strokes.size(), original.strokes.size());
    for (std::size_t k = 0; k < p.strokes.size(); ++k) {
      // The same direction as drawn originally: start and end swapped back.
      const auto& u = original.strokes[k].points;
      const auto& v = p.strokes[k].points;
      if (original.strokes[k].closed)
        EXPECT_GT(signed_area(u) * signed_area(v), 0) << "stroke " << k;
      else
        EXPECT_LT(norm(u.front() - v.front()), 1e-4) << "stroke " << k;
    }
    EXPECT_EQ(b.alternatives.front().genus, a.alternatives.front().genus);
    EXPECT_EQ(b.alternatives.front().components, a.alternatives.front().components);
  }
}
