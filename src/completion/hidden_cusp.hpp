// SPDX-License-Identifier: GPL-3.0-or-later
// Where a hidden cusp goes between a T and a cusp (paper 4.2, figure 11), without a table.
//
// The paper histograms ~10^8 C1 random walks once and looks the answer up. We use the
// closed form those walks approach instead. A C1 random walk whose heading diffuses with
// variance sigma2 per unit length and which dies at rate `decay` reaches a state (p, phi) along
// paths whose likelihood is exp(-A), with the Onsager-Machlup action
//   A = decay * L + (1 / (2 sigma2)) * int kappa^2 ds.
// In the small-noise (large-deviation) limit the most likely meeting point of the walks from
// both endpoints is the state minimizing A_a + A_b, each path taken as the paper's elastica
// Bezier (handles at 1/3). The argmin depends on decay*sigma2 only. tests/completion/
// hidden_cusp_test.cpp checks it against a seeded random-walk histogram at low temperature
// (same decay*sigma2). Very near a source the walk density is singular (every walk starts
// there), so meeting points closer than min_distance_fraction * |ab| to either source are
// excluded in the estimate and in the test alike. Unlike the table this is not scale
// invariant, which removes the paper's "unprincipled" assumption (4.2.1).
#pragma once
#include <array>
#include <functional>
#include <vector>

#include "smoothsketch/geometry.hpp"

namespace smoothsketch::completion {

struct WalkModel {
  double decay = 1.0;   // per unit length of the [-1,1]^2 frame
  double sigma2 = 2.0;  // heading variance per unit length (rad^2)
  double min_distance_fraction = 0.1;
};

// The action A of the elastica Bezier from (p0, d0) to p1 arriving with heading d1.
double walk_energy(Vec2 p0, Vec2 d0, Vec2 p1, Vec2 d1, const WalkModel& model, int samples = 16);

struct MeetingPoint {
  Vec2 position, direction;  // both walks arrive here heading `direction`
  double energy = 0;
  bool found = false;
};

using MeetingFilter = std::function<bool(Vec2 position, Vec2 heading)>;

// The search for the meeting state of walks from a (heading da) and from b (heading db): a
// coarse grid of the action, computed once, then compass searches from its best states.
class MeetingSearch {
 public:
  MeetingSearch(Vec2 a, Vec2 da, Vec2 b, Vec2 db, const WalkModel& model, bool b_on_left);
  // The most likely meeting state (found = false when there is none).
  MeetingPoint most_likely() const;
  // Up to `count` distinct local minima of the action among the states `admissible` accepts,
  // best first: the constrained most likely hidden cusp, for one that must lie where it can be
  // hidden (paper figure 12), with runners-up in other parts of the admissible set.
  std::vector<MeetingPoint> most_likely_admissible(const MeetingFilter& admissible,
                                                   int count) const;

 private:
  struct Action {
    Vec2 a, da, b, db;
    WalkModel m;
    bool b_on_left;
    double rmin;
    bool allowed_side(Vec2 h, Vec2 d) const;
    double operator()(Vec2 h, double phi, int samples) const;
  };
  struct State {
    double energy;
    std::array<double, 3> x;  // box coordinates and heading
  };
  Vec2 at(double x, double y) const;
  double D_;
  Vec2 mid_, u_, v_;
  Action action_;
  std::vector<State> grid_;
};

// Walks start at a heading da and at b heading db. With b_on_left, only meeting points where
// the walk from b arrives on the left of the walk from a are allowed (a cusp's wedge is on the
// left of both branches, docs/design.md 2.2).
MeetingPoint most_likely_meeting(Vec2 a, Vec2 da, Vec2 b, Vec2 db, const WalkModel& model,
                                 bool b_on_left);

}  // namespace smoothsketch::completion
