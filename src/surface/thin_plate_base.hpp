// SPDX-License-Identifier: GPL-3.0-or-later
// The smoothest base over an obstacle: a thin-plate (bi-Laplacian) solve of the depth base
// under difference constraints base[front] - base[back] >= min_diff (surface stage, private).
#pragma once
#include <vector>

#include "smoothsketch/geometry.hpp"
#include "surface_steps.hpp"

namespace smoothsketch::surface {

struct PairBound {
  int front, back;
  double min_diff;  // base[front] - base[back] must be at least this
};

struct ThinPlateBaseOptions {
  // The pull toward the start base weighs as bending at wavelength ~ pull_length (world
  // units): features of the start base larger than that survive, smaller ones (its kinks)
  // are smoothed away; a held pair lifts its surroundings over about that distance.
  double pull_length = 0.5;
  int max_rounds = 30;    // active-set rounds (cheap: no refactorization)
  int max_columns = 800;  // vertices of held pairs whose response is computed (2 solves each)
  double add_fraction =
      1.0;              // a round holds the violated pairs at least this fraction of the worst
  double margin = 0.0;  // aimed past each bound, so a small residual stays on the safe side
};

struct ThinPlateBaseStats {
  int rounds = 0;
  int active = 0;              // pairs held at their bound in the last round
  double worst_violation = 0;  // max over pairs of min_diff - (base[front] - base[back])
};

// Minimizes b^T L M^-1 L b + 2 beta b^T L b + beta^2 (b - b0)^T M (b - b0), beta =
// 1 / pull_length^2 (planar cotangent Laplacian L, lumped planar areas M over `mesh`'s x, y),
// subject to the bounds, by a primal-dual active set loop (held pairs exactly at their bound
// through a Schur complement). When a limit stops the loop some bounds may be short (see
// stats); the caller repairs that.
std::vector<double> thin_plate_base(const TriMesh& mesh, const EdgeTable& edges,
                                    const std::vector<double>& b0,
                                    const std::vector<PairBound>& bounds,
                                    const ThinPlateBaseOptions& options = {},
                                    ThinPlateBaseStats* stats = nullptr);

}  // namespace smoothsketch::surface
