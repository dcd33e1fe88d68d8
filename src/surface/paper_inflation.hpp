// SPDX-License-Identifier: GPL-3.0-or-later
// The paper's inflation at the constant pressure it leaves open (--surface paper only).
#pragma once
#include "smoothsketch/deadline.hpp"
#include "smoothsketch/geometry.hpp"
#include "surface_steps.hpp"

namespace smoothsketch::surface {

// The drawn region: the embedding's faces projected onto the drawing plane, rasterized and
// grown by `margin` (how far a vertex may stray past the outline and still count as on it).
class DrawnRegion {
 public:
  DrawnRegion(const TriMesh& embedding, double margin);
  bool contains(const Vec3& p) const;
  // Vertices of `mesh` outside the region.
  int outside(const TriMesh& mesh) const;

 private:
  double x0_ = 0, y0_ = 0, cell_ = 1;
  int nx_ = 0, ny_ = 0;
  std::vector<char> in_;
};

struct PaperInflation {
  double pressure = 0;  // the constant pressure relaxed at (0: none)
  int steps = 0;        // relaxation steps over every pressure tried
  bool converged = false;
};

// Relaxes the mass-spring system at one constant pressure to convergence. The paper leaves
// the constant open; here it is the largest, on a geometric ladder refined by bisection, whose
// equilibrium stays inside `region`: past it the widest part's round cap has no balance and
// swells without end. `inflation` scales the pressure found (1 = that one).
PaperInflation inflate_within_outline(TriMesh& mesh, const MoveMask& mask,
                                      const NeighbourAverage& avg, const DrawnRegion& region,
                                      double inflation, const Deadline& deadline);

}  // namespace smoothsketch::surface
