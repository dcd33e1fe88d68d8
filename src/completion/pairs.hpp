// SPDX-License-Identifier: GPL-3.0-or-later
// The endpoint table (docs/design.md 3.2) and the hidden paths joining an E to an S endpoint.
#pragma once
#include <vector>

#include "completability.hpp"
#include "hidden_cusp.hpp"
#include "segment_grid.hpp"
#include "smoothsketch/completion.hpp"

namespace smoothsketch::completion {

// The endpoint with the direction its hidden polyline actually leaves (E) or arrives (S):
// the oriented tangent, opened away from the stroke at a cusp so the polylines never overlap.
struct EndpointGeom {
  CompletionEndpoint info;
  int stroke = -1;
  Vec2 stroke_tangent;
};

std::vector<EndpointGeom> endpoint_table(const PreparedSketch& sketch);

// The visible strokes' segments on a grid, for the crossing and clearance tests (it owns the
// polylines the grid refers to, so it is neither copied nor moved).
struct VisibleStrokes {
  explicit VisibleStrokes(const PreparedSketch& sketch);
  VisibleStrokes(const VisibleStrokes&) = delete;
  VisibleStrokes& operator=(const VisibleStrokes&) = delete;
  std::vector<core_detail::Polyline> lines;
  std::vector<bool> closed;
  core_detail::SegmentGrid grid;
};

struct PathContext {
  const PreparedSketch* sketch = nullptr;
  const std::vector<EndpointGeom>* endpoints = nullptr;
  WalkModel walk;
  double opening = 10 * 3.14159265358979 / 180;  // radians
  double extra_cusp_penalty = 0.0;
  // Hidden contours lie on the surface, and the visible drawing's outer region is where no view
  // ray meets the surface: no hidden path may enter it (optional).
  const OuterRegion* outer = nullptr;
  // The visible strokes, for preferring hidden paths that pass behind none of them (optional).
  const core_detail::SegmentGrid* strokes = nullptr;
  double endpoint_clearance =
      0.003;  // hidden paths keep this far from other endpoints (never through one)
};

struct PathOption {
  HiddenPath path;
  double prior = 0;  // topology prior added to the energy for ranking
  double score() const { return path.energy + prior; }
};

// Whether a path can be hidden where it lies: clear of the outer region and of other
// endpoints, turning the right way at its cusps, not crossing its own stroke at a cusp.
bool admissible(const HiddenPath& path, const PathContext& ctx);

// The T <-> cusp pair's most likely hidden cusp, unconstrained (paper 4.2), and the path
// through a given hidden cusp at the default opening.
MeetingPoint free_hidden_cusp(int e, int s, const PathContext& ctx);
HiddenPath through_hidden_cusp(int e, int s, const PathContext& ctx, const MeetingPoint& h);

// The paper's single-arc energy for the pair without placing the path (no admissibility, no
// hidden cusps): a cheap ranking of an endpoint's possible partners.
double arc_energy_estimate(int e, int s, const PathContext& ctx);

// Whether the path crosses a visible stroke anywhere but at its own ends.
bool crosses_visible(const HiddenPath& path, const PathContext& ctx);

// Every admissible path type for the pair (e: an E endpoint, s: an S endpoint), best first.
std::vector<PathOption> path_options(int e, int s, const PathContext& ctx);

}  // namespace smoothsketch::completion
