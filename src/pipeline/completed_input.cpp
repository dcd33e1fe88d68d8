// SPDX-License-Identifier: GPL-3.0-or-later
// run_pipeline_completed: the pipeline from a completed drawing (hidden contours given, e.g.
// edited by hand), checked by the completion's own rules, then the stages after completion.
#include <algorithm>
#include <cmath>

#include "smoothsketch/error.hpp"
#include "stage_clock.hpp"

namespace smoothsketch {

namespace {
// Curves whose lists do not fit their points are refused before any geometry.
void check_structure(const LabeledDrawing& d) {
  if (d.curves.empty()) throw Error("the completed drawing has no curves");
  for (std::size_t c = 0; c < d.curves.size(); ++c) {
    const LabeledCurve& k = d.curves[c];
    const int n = static_cast<int>(k.points.size());
    auto where = [&](const std::string& what) { return "curve " + std::to_string(c) + " " + what; };
    if (n < 3) throw Error(where("has fewer than 3 points"));
    if (k.visible.size() != k.points.size())
      throw Error(where("needs one visible flag per segment"));
    for (int i : k.cusps)
      if (i < 0 || i >= n)
        throw Error(
            where("lists cusp " + std::to_string(i) + " of its " + std::to_string(n) + " points"));
    for (int i : k.crossings)
      if (i < 0 || i >= n)
        throw Error(where("lists crossing " + std::to_string(i) + " of its " + std::to_string(n) +
                          " points"));
    for (int i = 0; i < n; ++i) {
      const int next = (i + 1) % n;
      if (k.points[i] != k.points[next]) continue;
      // Input points are y up; the place is said in the drawing's own frame (y down).
      const std::string place = point_text({k.points[i].x, -k.points[i].y});
      throw Error(where("has a zero-length segment: points " + std::to_string(i) + " and " +
                        std::to_string(next) + " are both at " + place),
                  -1, i, "move one of the two points, or drop the repeated one");
    }
  }
}

// The curve with a hidden segment nearest to `p` (the hidden contours are what gets edited),
// else the curve nearest to it.
int curve_near(const LabeledDrawing& d, Vec2 p) {
  int best = -1;
  double best_d = INFINITY;
  for (int pass = 0; pass < 2 && best < 0; ++pass)
    for (std::size_t c = 0; c < d.curves.size(); ++c) {
      const LabeledCurve& k = d.curves[c];
      const std::size_t n = k.points.size();
      for (std::size_t i = 0; i < n; ++i) {
        if (pass == 0 && k.visible[i]) continue;
        const double dist = point_segment_distance2(p, k.points[i], k.points[(i + 1) % n]);
        if (dist < best_d) {
          best_d = dist;
          best = static_cast<int>(c);
        }
      }
    }
  return best;
}

constexpr const char* kKeepInside =
    "keep each hidden contour inside the shape, behind the strokes it passes under, and "
    "crossing other contours at an angle";

// An inconsistent labeling: said at the curve with a hidden contour nearest to its place.
[[noreturn]] void refuse(const LabeledDrawing& d, const std::string& why, Vec2 where) {
  const bool placed = std::isfinite(where.x) && std::isfinite(where.y);
  const int curve = placed ? curve_near(d, where) : -1;
  std::string what =
      curve >= 0 ? "the hidden contour of curve " + std::to_string(curve) : "the completed drawing";
  if (placed) what += " near " + d.frame.where(where);
  throw NotCompletableError(what + " cannot be labeled: " + why, -1, -1, kKeepInside);
}

// A drawing the labeling refused as not generic: its curve, point, place and hint, as stated
// (its stroke is the curve, not a stroke of the drawing as drawn).
[[noreturn]] void refuse(const Error& e) {
  const std::string what =
      e.stroke() >= 0 ? "curve " + std::to_string(e.stroke()) : "the completed drawing";
  throw NotCompletableError(what + " cannot be labeled: " + e.message(), -1, e.point(),
                            e.hint().empty() ? kKeepInside : e.hint());
}

// The visible runs of the labeled curves: the drawing as used, for the report and the fit.
PreparedSketch visible_strokes(const LabeledDrawing& d, const Frame& frame) {
  PreparedSketch s;
  s.frame = frame;
  for (const LabeledCurve& k : d.curves) {
    const int n = static_cast<int>(k.points.size());
    int first = -1;  // a segment that starts a visible run
    for (int i = 0; i < n && first < 0; ++i)
      if (k.visible[i] && !k.visible[(i + n - 1) % n]) first = i;
    if (first < 0) {
      if (k.visible[0]) s.strokes.push_back({k.points, true});
      continue;
    }
    auto is_cusp = [&](int i) {
      return std::find(k.cusps.begin(), k.cusps.end(), i) != k.cusps.end();
    };
    auto end_at = [&](int point, bool start, Vec2 tangent) {
      Endpoint e;
      e.stroke = static_cast<int>(s.strokes.size());
      e.is_start = start;
      e.kind = is_cusp(point) ? EndpointKind::Cusp : EndpointKind::TJunction;
      e.position = k.points[point];
      e.tangent = normalized(tangent);
      s.endpoints.push_back(e);
    };
    for (int step = 0; step < n;) {
      const int i = (first + step) % n;
      if (!k.visible[i]) {
        ++step;
        continue;
      }
      Stroke st;
      st.points.push_back(k.points[i]);
      int j = i;
      while (step < n && k.visible[j]) {
        st.points.push_back(k.points[(j + 1) % n]);
        ++step;
        j = (first + step) % n;
      }
      const int last = (j + n) % n;
      end_at(i, true, k.points[(i + 1) % n] - k.points[i]);
      end_at(last, false, k.points[last] - k.points[(last + n - 1) % n]);
      s.source_stroke.push_back(-1);
      s.strokes.push_back(std::move(st));
    }
  }
  s.source_stroke.resize(s.strokes.size(), -1);
  return s;
}
}  // namespace

PipelineResult run_pipeline_completed(const LabeledDrawing& completed,
                                      const PipelineOptions& options) {
  PipelineResult r;
  pipeline_detail::StageClock clock(r, options);
  // The curves as a sketch in screen coordinates (y down): the limits, the coordinate checks
  // and the normalizing frame of any drawing.
  Sketch as_sketch;
  for (const LabeledCurve& k : completed.curves) {
    Stroke st{{}, true};
    st.points.reserve(k.points.size());
    for (Vec2 p : k.points) st.points.push_back({p.x, -p.y});
    as_sketch.strokes.push_back(std::move(st));
  }
  check_sketch_limits(as_sketch, options.limits);
  clock.run("label", [&] {
    check_structure(completed);
    const Frame frame = fit_frame(as_sketch);
    LabeledDrawing world = completed;
    world.frame = frame;  // the labeling's messages say places in the drawing's coordinates
    for (std::size_t c = 0; c < world.curves.size(); ++c)
      for (std::size_t i = 0; i < world.curves[c].points.size(); ++i)
        world.curves[c].points[i] = frame.to_world(as_sketch.strokes[c].points[i]);
    LabelingResult labeling;
    try {
      labeling = label_completed_drawing(world, clock.deadline());
    } catch (const LimitError&) {
      throw;
    } catch (const Error& e) {
      refuse(e);
    }
    if (!labeling.consistent) refuse(world, labeling.reason, labeling.where);
    r.labeled = std::move(labeling.drawing);
    r.prepared = visible_strokes(r.labeled, frame);
  });
  check_endpoint_limit(r.prepared, options.limits);
  pipeline_detail::mesh_labeled_drawing(r, clock, options);
  return r;
}

}  // namespace smoothsketch
