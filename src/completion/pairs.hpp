// SPDX-License-Identifier: GPL-3.0-or-later
// The endpoint table (docs/design.md 3.2) and the hidden paths joining an E to an S endpoint.
#pragma once
#include <vector>

#include "completion/completability.hpp"
#include "completion/hidden_cusp.hpp"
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

struct PathContext {
  const PreparedSketch* sketch = nullptr;
  const std::vector<EndpointGeom>* endpoints = nullptr;
  WalkModel walk;
  double opening = 10 * 3.14159265358979 / 180;  // radians
  double extra_cusp_penalty = 1.0;
  // Hidden contours lie on the surface, and the visible drawing's outer region is where no view
  // ray meets the surface: no hidden path may enter it (optional).
  const OuterRegion* outer = nullptr;
  double endpoint_clearance =
      0.003;  // hidden paths keep this far from other endpoints (never through one)
};

struct PathOption {
  HiddenPath path;
  double prior = 0;  // topology prior added to the energy for ranking
  double score() const { return path.energy + prior; }
};

// Every admissible path type for the pair (e: an E endpoint, s: an S endpoint), best first.
std::vector<PathOption> path_options(int e, int s, const PathContext& ctx);

}  // namespace smoothsketch::completion
