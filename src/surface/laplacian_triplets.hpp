// SPDX-License-Identifier: GPL-3.0-or-later
// The edge-weighted Laplacian's entries, for Eigen's setFromTriplets.
#pragma once

#include <Eigen/SparseCore>
#include <vector>

#include "surface_steps.hpp"

namespace smoothsketch::surface {

// Appends each edge's four entries of L (weight w[i] on edge i) to lt.
inline void append_laplacian(const EdgeTable& t, const std::vector<double>& w,
                             std::vector<Eigen::Triplet<double>>& lt) {
  for (size_t i = 0; i < t.edges.size(); ++i) {
    const auto [a, b] = t.edges[i];
    lt.emplace_back(a, a, w[i]);
    lt.emplace_back(b, b, w[i]);
    lt.emplace_back(a, b, -w[i]);
    lt.emplace_back(b, a, -w[i]);
  }
}

}  // namespace smoothsketch::surface
