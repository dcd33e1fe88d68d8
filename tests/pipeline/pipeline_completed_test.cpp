// SPDX-License-Identifier: GPL-3.0-or-later
// The pipeline from a completed drawing whose hidden contours were edited by hand (the page's
// drag of a hidden cusp): a valid closed mesh that follows the edit, and an edit that takes a
// hidden contour across a visible stroke refused with the curve and the place.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include "common/closed_surface.hpp"
#include "smoothsketch/error.hpp"
#include "smoothsketch/labeled_drawing.hpp"
#include "smoothsketch/pipeline.hpp"
#include "smoothsketch/self_intersections.hpp"

using namespace smoothsketch;

namespace {
std::string text_of(const std::string& rel) {
  std::ifstream in(std::string(SMOOTHSKETCH_TEST_DATA) + "/" + rel);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The hand-completed bean (tests/data/completed): curve 0's hidden run goes from the visible
// cusp (point 144) round to the T point (point 0), with the hidden cusp at point 184.
constexpr int kRunBegin = 144, kRunEnd = 0, kHiddenCusp = 184;

// Drags point `handle` of the hidden run [begin, end] by `d`, the rest of the run following
// with a smooth falloff to its fixed ends (as the page does).
LabeledDrawing drag(LabeledDrawing d, int begin, int end, int handle, Vec2 shift) {
  LabeledCurve& c = d.curves[0];
  const int n = static_cast<int>(c.points.size());
  std::vector<int> run{begin};
  while (run.back() != end) run.push_back((run.back() + 1) % n);
  std::vector<double> arc{0};
  for (std::size_t k = 1; k < run.size(); ++k)
    arc.push_back(arc.back() + norm(c.points[run[k]] - c.points[run[k - 1]]));
  double at = 0;
  for (std::size_t k = 0; k < run.size(); ++k)
    if (run[k] == handle) at = arc[k];
  auto smooth = [](double t) { return t * t * (3 - 2 * t); };
  const std::vector<Vec2> before = c.points;
  for (std::size_t k = 0; k < run.size(); ++k) {
    const double t = arc[k] <= at ? arc[k] / at : (arc.back() - arc[k]) / (arc.back() - at);
    c.points[run[k]] = before[run[k]] + smooth(t) * shift;
  }
  return d;
}

PipelineOptions slow_ok() {
  PipelineOptions o;
  o.time_limit_seconds = 300;  // geometry is under test, not speed (sanitizer builds)
  return o;
}

// Largest distance from a point of `a` to its nearest point of `b`.
double farthest(const TriMesh& a, const TriMesh& b) {
  double worst = 0;
  for (const Vec3& p : a.vertices) {
    double best = INFINITY;
    for (const Vec3& q : b.vertices) best = std::min(best, norm(sub(p, q)));
    worst = std::max(worst, best);
  }
  return worst;
}
}  // namespace

TEST(PipelineCompleted, TheCompletedFileIsRoutedByItsFormatField) {
  EXPECT_TRUE(is_labeled_drawing_json(text_of("completed/bean.json")));
  EXPECT_FALSE(is_labeled_drawing_json(text_of("sketches/bean.json")));
  EXPECT_FALSE(is_labeled_drawing_json("{\"format\": 3}"));
}

TEST(PipelineCompleted, AnEditedHiddenCuspGivesAClosedMeshThatFollowsIt) {
  const LabeledDrawing as_completed = read_labeled_drawing_json(text_of("completed/bean.json"));
  const LabeledDrawing edited = drag(as_completed, kRunBegin, kRunEnd, kHiddenCusp, {0.2, 0});
  const PipelineResult before = run_pipeline_completed(as_completed, slow_ok());
  const PipelineResult after = run_pipeline_completed(edited, slow_ok());
  for (const PipelineResult* r : {&before, &after}) {
    EXPECT_TRUE(test_common::is_closed_surface(r->mesh, test_common::genus(0)));
    EXPECT_TRUE(self_intersecting_pairs(r->mesh, 1).empty());
    // The visible run is the drawing as used: the outline running on into the fold, from the
    // T to the cusp.
    ASSERT_EQ(r->prepared.strokes.size(), 1u);
    ASSERT_EQ(r->prepared.endpoints.size(), 2u);
    EXPECT_EQ(r->prepared.endpoints[0].kind, EndpointKind::TJunction);
    EXPECT_EQ(r->prepared.endpoints[1].kind, EndpointKind::Cusp);
  }
  // The hidden cusp is where it was dragged to, and the surface moved with it (the fold behind
  // reaches further in), by more than the remeshing's own jitter.
  bool cusp_moved = false;
  const Vec2 target = as_completed.curves[0].points[kHiddenCusp] + Vec2{0.2, 0};
  for (const LabeledCurve& c : after.labeled.curves)
    for (int i : c.cusps) {
      const Vec2 w = c.points[i];
      const Vec2 drawn = {w.x / after.prepared.frame.scale + after.prepared.frame.cx,
                          w.y / after.prepared.frame.scale - after.prepared.frame.cy};
      cusp_moved |= norm(drawn - target) < 1e-6;
    }
  EXPECT_TRUE(cusp_moved);
  EXPECT_GT(farthest(after.mesh, before.mesh), 0.05);
}

TEST(PipelineCompleted, AHiddenArcDraggedAcrossTheOutlineIsRefusedNamingTheCurve) {
  const LabeledDrawing as_completed = read_labeled_drawing_json(text_of("completed/bean.json"));
  // Up by 0.2 takes the hidden cusp over the bean's top outline, where there is no surface.
  const LabeledDrawing across = drag(as_completed, kRunBegin, kRunEnd, kHiddenCusp, {0, 0.2});
  try {
    run_pipeline_completed(across, slow_ok());
    FAIL() << "a hidden contour outside the shape was accepted";
  } catch (const NotCompletableError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("hidden contour of curve 0 near ("), std::string::npos) << m;
    EXPECT_NE(m.find("sheets"), std::string::npos) << m;
    // The place is in the drawing's coordinates (y down): by the dragged run, not in the
    // normalized frame the labeling works in.
    const Vec2 cusp = across.curves[0].points[kHiddenCusp];
    double x = NAN, y = NAN;
    ASSERT_EQ(std::sscanf(m.c_str() + m.find(" near (") + 7, "%lf, %lf", &x, &y), 2) << m;
    EXPECT_LT(norm(Vec2{x, y} - Vec2{cusp.x, -cusp.y}), 0.5) << m;
    EXPECT_NE(std::string(e.hint()).find("inside the shape"), std::string::npos);
  }
}

TEST(PipelineCompleted, ANonGenericDrawingIsRefusedNamingTheCurveThePointAndThePlace) {
  LabeledDrawing d = read_labeled_drawing_json(text_of("completed/bean.json"));
  // The bean's outline crosses its hidden run at point 0, the T point at (0, 1), y up.
  ASSERT_EQ(d.curves[0].crossings.front(), 0);
  d.curves[0].cusps.push_back(0);
  try {
    run_pipeline_completed(d, slow_ok());
    FAIL() << "a cusp on a crossing was accepted";
  } catch (const NotCompletableError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("curve 0 cannot be labeled: a cusp lies on a crossing at (0, -1)"),
              std::string::npos)
        << m;
    EXPECT_EQ(e.point(), 0);
    EXPECT_NE(e.hint().find("contours must be generic"), std::string::npos) << m;
  }
}

TEST(PipelineCompleted, MalformedCurvesAreRefusedBeforeAnyGeometry) {
  LabeledDrawing d = read_labeled_drawing_json(text_of("completed/bean.json"));
  d.curves[0].cusps.push_back(100000);
  EXPECT_THROW(run_pipeline_completed(d, slow_ok()), Error);
  d.curves[0].cusps.pop_back();
  d.curves[0].points[3] = {NAN, 0};
  EXPECT_THROW(run_pipeline_completed(d, slow_ok()), Error);
  EXPECT_THROW(run_pipeline_completed(LabeledDrawing{}, slow_ok()), Error);
}

TEST(PipelineCompleted, AZeroLengthSegmentIsInvalidInputNamingTheCurveAndThePlace) {
  LabeledDrawing d = read_labeled_drawing_json(text_of("completed/bean.json"));
  d.curves[0].points[kHiddenCusp + 1] = d.curves[0].points[kHiddenCusp];
  try {
    run_pipeline_completed(d, slow_ok());
    FAIL() << "a zero-length segment was accepted";
  } catch (const NotCompletableError& e) {
    FAIL() << "refused as not completable, not as invalid input: " << e.what();
  } catch (const Error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("curve 0 has a zero-length segment: points 184 and 185 are both at ("),
              std::string::npos)
        << m;
    EXPECT_EQ(e.point(), kHiddenCusp);
  }
}
