// SPDX-License-Identifier: GPL-3.0-or-later
// Contour thinning for the planar mesh (see contour_thinning.hpp).
#include "contour_thinning.hpp"

#include <algorithm>
#include <cmath>

#include "segment_grid.hpp"

namespace smoothsketch::embedding {

namespace {
// A chord at most this fraction of the local width, so the mesher fits triangles across.
// Measured on the corpus (dihedral p99 after smoothing): 1 is better than 0.5 or 0.25, which
// crowd the folds next to cusps.
constexpr double kChordPerWidth = 1.0;
// Points one chord may skip: bounds the work on very dense input (a second pass thins again).
constexpr size_t kMaxSkipped = 64;
// More points than this after the light pass (a jittery pen the light pass cannot thin): the
// width queries would cost points x neighbours, so the polylines stay as drawn.
constexpr size_t kMaxPointsForWidths = 200000;

// Greedy: from each kept point, the farthest point (at most kMaxSkipped on) whose chord is no
// longer than limit() at either end and within tolerance of every point it skips.
template <class Limit>
std::vector<Vec2> thinned(const std::vector<Vec2>& p, double tolerance, Limit&& limit) {
  if (p.size() <= 2) return p;
  const double tol2 = tolerance * tolerance;
  std::vector<Vec2> out{p.front()};
  for (size_t i = 0; i + 1 < p.size();) {
    size_t j = i + 1;
    for (size_t k = i + 2; k < p.size() && k - i <= kMaxSkipped + 1; ++k) {
      const double chord = norm(p[k] - p[i]);
      if (chord > limit(i) || chord > limit(k)) break;
      bool close = true;
      for (size_t m = i + 1; m < k && close; ++m)
        close = point_segment_distance2(p[m], p[i], p[k]) <= tol2;
      if (!close) break;
      j = k;
    }
    out.push_back(p[j]);
    i = j;
  }
  return out;
}

std::vector<double> arc_lengths(const std::vector<Vec2>& p) {
  std::vector<double> s(p.size(), 0.0);
  for (size_t k = 1; k < p.size(); ++k) s[k] = s[k - 1] + norm(p[k] - p[k - 1]);
  return s;
}
}  // namespace

std::vector<std::vector<Vec2>> thinned_contours(const std::vector<std::vector<Vec2>>& lines,
                                                double max_chord, double tolerance) {
  if (!(tolerance > 0) || !(max_chord > 0)) return lines;
  // A light pass first (half the tolerance, short chords): few enough points to measure the
  // widths at, and close enough to the drawing that the widths hold for it too.
  std::vector<std::vector<Vec2>> light(lines.size());
  size_t light_points = 0;
  for (size_t e = 0; e < lines.size(); ++e) {
    light[e] = thinned(lines[e], 0.5 * tolerance, [&](size_t) { return 0.25 * max_chord; });
    light_points += light[e].size();
  }
  if (light_points > kMaxPointsForWidths) return lines;
  const double reach = max_chord / kChordPerWidth;  // wider than this does not limit a chord
  const core_detail::SegmentGrid grid(light, std::vector<bool>(light.size(), false),
                                      0.5 * max_chord);
  std::vector<std::vector<Vec2>> out(lines.size());
  for (size_t e = 0; e < light.size(); ++e) {
    const std::vector<Vec2>& p = light[e];
    const std::vector<double> s = arc_lengths(p);
    std::vector<double> width(p.size(), reach);
    for (size_t k = 0; k < p.size(); ++k)
      grid.visit_near(p[k], reach, [&](core_detail::SegmentRef r) {
        const double d = std::sqrt(point_segment_distance2(p[k], grid.a(r), grid.b(r)));
        if (d >= width[k]) return;
        if (r.stroke == static_cast<int>(e)) {  // the curve itself next to p, or its far side?
          const double s0 = s[r.index], s1 = s[r.index + 1];
          const double along = s[k] < s0 ? s0 - s[k] : s[k] > s1 ? s[k] - s1 : 0.0;
          if (along <= 2 * d) return;
        }
        width[k] = d;
      });
    out[e] = thinned(p, 0.5 * tolerance,
                     [&](size_t k) { return std::min(max_chord, kChordPerWidth * width[k]); });
  }
  return out;
}

}  // namespace smoothsketch::embedding
