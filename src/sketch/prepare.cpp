// SPDX-License-Identifier: GPL-3.0-or-later
// prepare_sketch: normalization into the world frame, resampling, light smoothing,
// endpoint classification and the consistency checks, in that order.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "input_checks.hpp"
#include "prepare_work.hpp"
#include "smoothsketch/error.hpp"
#include "smoothsketch/sketch.hpp"

namespace smoothsketch {
namespace sketch_detail {

std::string Work::where(Vec2 w) const { return frame.where(w); }

int Work::input_point(int source, Vec2 w) const {
  if (!input || source < 0 || source >= static_cast<int>(input->strokes.size())) return -1;
  const Vec2 s = frame.to_screen(w);
  const auto& pts = input->strokes[source].points;
  int best = -1;
  double bd = INFINITY;
  for (int i = 0; i < static_cast<int>(pts.size()); ++i)
    if (const double d = norm(pts[i] - s); d < bd) {
      bd = d;
      best = i;
    }
  return best;
}

namespace {

void check_limits(const Sketch& sketch, const PrepareOptions& o) {
  const std::size_t n = sketch.strokes.size();
  if (n == 0) throw Error("the sketch has no strokes");
  if (n > o.max_strokes)
    throw LimitError("the sketch has " + std::to_string(n) + " strokes, more than the limit of " +
                         std::to_string(o.max_strokes),
                     -1, -1, "PrepareOptions::max_strokes");
  std::size_t total = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t m = sketch.strokes[k].points.size();
    if (m > o.max_points_per_stroke)
      throw LimitError("stroke has " + std::to_string(m) + " points, more than the limit of " +
                           std::to_string(o.max_points_per_stroke),
                       static_cast<int>(k), -1, "PrepareOptions::max_points_per_stroke");
    total += m;
  }
  if (total > o.max_total_points)
    throw LimitError("the sketch has " + std::to_string(total) +
                         " points, more than the limit of " + std::to_string(o.max_total_points),
                     -1, -1, "PrepareOptions::max_total_points");
}

}  // namespace
}  // namespace sketch_detail

namespace {
// A drawing must span more than this (input units) so that the frame's scale, 2 / extent,
// stays finite.
constexpr double kSmallestExtent = 1e-304;
// ... and more than this fraction of its distance from the origin, so that its coordinates keep
// enough significant digits of the shape.
constexpr double kSmallestRelativeExtent = 1e-9;
// The finest resampling spacing (world units): a snap tolerance of 0 must not ask for
// infinitely many points.
constexpr double kFinestSpacing = 1e-6;
}  // namespace

Frame fit_frame(const Sketch& sketch) {
  using sketch_detail::check_coordinate;
  double x0 = INFINITY, y0 = INFINITY, x1 = -INFINITY, y1 = -INFINITY, mag = 0;
  for (std::size_t k = 0; k < sketch.strokes.size(); ++k) {
    const auto& pts = sketch.strokes[k].points;
    for (std::size_t i = 0; i < pts.size(); ++i) {
      const Vec2 p = pts[i];
      check_coordinate(p.x, static_cast<int>(k), static_cast<int>(i));
      check_coordinate(p.y, static_cast<int>(k), static_cast<int>(i));
      x0 = std::min(x0, p.x);
      x1 = std::max(x1, p.x);
      y0 = std::min(y0, p.y);
      y1 = std::max(y1, p.y);
      mag = std::max({mag, std::fabs(p.x), std::fabs(p.y)});
    }
  }
  const double extent = std::max(x1 - x0, y1 - y0);
  if (!(extent > 0)) throw Error("the drawing has zero extent (all points are the same)");
  if (extent < kSmallestExtent || extent < kSmallestRelativeExtent * mag)
    throw LimitError("the drawing is too small to be represented accurately", -1, -1,
                     "scale the drawing up or move it nearer the origin");
  Frame f;
  f.scale = 2.0 / extent;
  f.cx = 0.5 * (x0 + x1);
  f.cy = 0.5 * (y0 + y1);
  return f;
}

bool orient_from_name(const std::string& name, PrepareOptions::Orient* orient) {
  if (name == "infer" || name == "auto") {
    *orient = PrepareOptions::Orient::Infer;
    return true;
  }
  if (name == "keep" || name == "as-drawn") {
    *orient = PrepareOptions::Orient::AsDrawn;
    return true;
  }
  return false;
}

namespace {
// The strokes in the world frame, each refused when too short or without area; the world
// extent's diagonal sets the snap tolerance and, through it, the resampling spacing.
void normalize_strokes(const Sketch& sketch, const PrepareOptions& options,
                       sketch_detail::Work& w) {
  using namespace sketch_detail;
  const Deadline& deadline = options.deadline;
  double x0 = INFINITY, y0 = INFINITY, x1 = -INFINITY, y1 = -INFINITY;
  for (int k = 0; k < static_cast<int>(sketch.strokes.size()); ++k) {
    deadline.poll("preparing the drawing: normalizing", 64);
    const Stroke& s = sketch.strokes[k];
    if (s.closed && s.points.size() < 3) throw Error("closed stroke has fewer than 3 points", k);
    if (s.points.size() < 2) throw Error("stroke has fewer than 2 points", k);
    Polyline p;
    p.reserve(s.points.size());
    for (Vec2 q : s.points) {
      p.push_back(w.frame.to_world(q));
      x0 = std::min(x0, p.back().x);
      x1 = std::max(x1, p.back().x);
      y0 = std::min(y0, p.back().y);
      y1 = std::max(y1, p.back().y);
    }
    remove_duplicates(p, s.closed);
    if (p.size() < 2) throw Error("zero-length stroke (all its points are the same)", k);
    if (s.closed && p.size() < 3) throw Error("closed stroke has zero area", k);
    if (s.closed && unsigned_area(p) < kMinClosedArea)
      throw Error("closed stroke has zero area", k);
    w.strokes.push_back(std::move(p));
    w.closed.push_back(s.closed);
    w.source.push_back(k);
    w.pieces.push_back({{k, false}});
  }
  const double diag = std::hypot(x1 - x0, y1 - y0);
  w.tol = options.snap_tolerance * diag;
  if (!(options.resample_spacing > 0)) throw Error("resample_spacing must be positive");
  // Keep the resampling fine enough to resolve the snap tolerance.
  w.spacing = std::min(options.resample_spacing, std::max(w.tol, kFinestSpacing));
}

// Inferring the orientation: spikes off, redundant fragments dropped, chains joined. As
// drawn: only the touching endpoints merged.
void join_strokes(sketch_detail::Work& w, bool infer) {
  using namespace sketch_detail;
  if (infer) {
    for (std::size_t k = 0; k < w.strokes.size(); ++k)
      remove_spikes(w.strokes[k], w.closed[k], w.tol);
    drop_redundant_fragments(w);
    join_chains(w);
    drop_redundant_fragments(w);
  } else {
    merge_touching_endpoints(w);
  }
}

// Resample: uniform spacing, but never fewer than 12 points on a closed stroke (small
// strokes get a finer spacing so they keep their shape). Count first, allocate after.
void resample_strokes(sketch_detail::Work& w, const PrepareOptions& options) {
  using namespace sketch_detail;
  const Deadline& deadline = options.deadline;
  auto spacing_of = [&](double L, bool c) { return std::min(w.spacing, L / (c ? 24.0 : 8.0)); };
  double expected_points = 0;
  for (std::size_t k = 0; k < w.strokes.size(); ++k) {
    const double L = length(w.strokes[k], w.closed[k]);
    expected_points += std::max(L / spacing_of(L, w.closed[k]), 12.0) + 1;
  }
  if (expected_points > static_cast<double>(options.max_prepared_points))
    throw LimitError("the strokes are too long: resampling would give more than " +
                         std::to_string(options.max_prepared_points) + " points",
                     -1, -1, "PrepareOptions::max_prepared_points, or a larger resample_spacing");
  for (std::size_t k = 0; k < w.strokes.size(); ++k) {
    deadline.poll("preparing the drawing: resampling", 64);
    const bool c = w.closed[k];
    const double L = length(w.strokes[k], c);
    w.strokes[k] = resample(w.strokes[k], c, spacing_of(L, c), c ? 12 : 5);
    smooth(w.strokes[k], c, 1);
  }
}

// Each endpoint's position and tangent (over twice the snap tolerance) on its final stroke.
void place_endpoints(const sketch_detail::Work& w, std::vector<Endpoint>& endpoints) {
  using namespace sketch_detail;
  const double span = 2 * w.tol;
  for (Endpoint& e : endpoints) {
    const Polyline& p = w.strokes[e.stroke];
    e.tangent = e.is_start ? start_tangent(p, span) : end_tangent(p, span);
    e.position = e.is_start ? p.front() : p.back();
  }
}

PreparedSketch prepared(sketch_detail::Work& w, sketch_detail::OpenDirections& open,
                        std::vector<Endpoint>& endpoints) {
  PreparedSketch out;
  out.frame = w.frame;
  out.source_stroke = w.source;
  out.pieces = std::move(w.pieces);
  out.undecided = std::move(open.undecided);
  out.reversible = std::move(open.reversible);
  for (std::size_t k = 0; k < w.strokes.size(); ++k)
    out.strokes.push_back({std::move(w.strokes[k]), w.closed[k]});
  out.endpoints = std::move(endpoints);
  return out;
}
}  // namespace

PreparedSketch prepare_sketch(const Sketch& sketch, const PrepareOptions& options) {
  using namespace sketch_detail;
  check_limits(sketch, options);
  const Deadline& deadline = options.deadline;
  Work w;
  w.input = &sketch;
  w.frame = fit_frame(sketch);
  normalize_strokes(sketch, options, w);
  deadline.check("preparing the drawing: normalizing");
  const bool infer = options.orient == PrepareOptions::Orient::Infer;
  join_strokes(w, infer);
  deadline.check("preparing the drawing: joining strokes");

  w.end_sampling.clear();
  for (const Polyline& p : w.strokes)
    w.end_sampling.push_back({end_sampling(p, true), end_sampling(p, false)});
  resample_strokes(w, options);
  deadline.check("preparing the drawing: resampling");
  std::vector<Endpoint> endpoints = classify_endpoints(w);
  deadline.check("preparing the drawing: classifying endpoints");
  sketch_detail::OpenDirections open;
  if (infer) open = orient_strokes(w, endpoints);
  check_contacts(w, endpoints);
  deadline.check("preparing the drawing: checking crossings");
  check_outer_orientation(w);
  place_endpoints(w, endpoints);
  check_t_sides(w, endpoints);
  return prepared(w, open, endpoints);
}

}  // namespace smoothsketch
