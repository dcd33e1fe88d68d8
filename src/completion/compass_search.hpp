// SPDX-License-Identifier: GPL-3.0-or-later
// A derivative-free local minimizer for the few parameters of a hidden path (a meeting point,
// a bend, the legs of a U): the compass search of Kolda, Lewis & Torczon (SIAM Review 2003).
// Constraints enter as an objective of +infinity outside the admissible set.
#pragma once
#include <array>
#include <cstddef>

namespace smoothsketch::completion {

// Moves `x` along each axis by +-step (first improvement taken), `iterations` sweeps per round,
// halving the steps after each of `rounds` rounds. Returns f at the final x. f(y, bound) may
// return any value >= bound without finishing its work (a constraint check, say) when y cannot
// improve on bound.
// How many candidate starting points a constrained search tests for admissibility at most.
inline constexpr int kMaxSeedTests = 32;

template <std::size_t N, class F>
double compass_search(F&& f, std::array<double, N>& x, double fx, std::array<double, N> step,
                      int rounds = 7, int iterations = 8) {
  for (int round = 0; round < rounds; ++round) {
    bool improved = true;
    for (int it = 0; it < iterations && improved; ++it) {
      improved = false;
      for (std::size_t d = 0; d < N; ++d)
        for (double sign : {1.0, -1.0}) {
          std::array<double, N> y = x;
          y[d] += sign * step[d];
          const double fy = f(y, fx);
          if (fy < fx) {
            fx = fy;
            x = y;
            improved = true;
          }
        }
    }
    for (double& s : step) s *= 0.5;
  }
  return fx;
}

}  // namespace smoothsketch::completion
