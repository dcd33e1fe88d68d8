// SPDX-License-Identifier: GPL-3.0-or-later
// Polyline helpers for the sketch stage (world frame, y up): arc length, resampling,
// smoothing, area, containment.
#pragma once
#include <vector>

#include "segment_grid.hpp"  // core's
#include "smoothsketch/geometry.hpp"

namespace smoothsketch::sketch_detail {

using core_detail::closest_on_segment;
using core_detail::Contact;
using core_detail::ray_hit;
using core_detail::segment_contact;
using core_detail::SegmentGrid;
using core_detail::SegmentRef;

using Polyline = std::vector<Vec2>;

// A closed stroke enclosing less area than this (world units, where the drawing spans 2) has no
// inside to mesh: it is refused as having zero area.
inline constexpr double kMinClosedArea = 1e-10;

// Number of segments of a polyline (closed: wraps around).
inline int segment_count(const Polyline& p, bool closed) {
  const int n = static_cast<int>(p.size());
  return closed ? n : n - 1;
}

double length(const Polyline& p, bool closed);

// Removes consecutive duplicate points (and a closed stroke's repeated last point).
// Returns the input indices of the kept points.
std::vector<int> remove_duplicates(Polyline& p, bool closed);

// Uniform arc-length resampling at about `spacing`, with at least `min_points` points.
// Open strokes keep both endpoints exactly.
Polyline resample(const Polyline& p, bool closed, double spacing, int min_points);

// Very light Taubin smoothing (shrink-free); open-stroke endpoints stay fixed.
void smooth(Polyline& p, bool closed, int passes);

// Shoelace area, positive for counter-clockwise in the world frame.
double signed_area(const Polyline& p);

// Sum of the absolute areas of the fan triangles from the first point: zero only when
// every point is on one line (a figure eight has zero signed area but not this).
double unsigned_area(const Polyline& p);

// Even-odd point-in-polygon test.
bool inside(const Polyline& polygon, Vec2 q);

// Point at arc length s from the start (clamped), for open polylines.
Vec2 point_at(const Polyline& p, double s);
// Point at arc length s back from the end (clamped).
Vec2 point_from_end(const Polyline& p, double s);

// Unit tangent at an open stroke's start / end, in the stroke direction, over arc length `span`.
Vec2 start_tangent(const Polyline& p, double span);
Vec2 end_tangent(const Polyline& p, double span);

}  // namespace smoothsketch::sketch_detail
