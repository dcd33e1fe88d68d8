// SPDX-License-Identifier: GPL-3.0-or-later
// Consistent Huffman labels for an arrangement (docs/design.md 4.2 R0-R5, algorithm 4.3).
#pragma once
#include <string>
#include <vector>

#include "smoothsketch/arrangement.hpp"
#include "smoothsketch/deadline.hpp"

namespace smoothsketch::labeling {

struct HuffmanResult {
  bool ok = false;
  std::vector<int> run_label;  // per edge
  std::string reason;          // the deepest violation found when !ok
  Vec2 where;
};

// Labels propagate along each curve from a visible run (label 0); the unknowns (sign of each
// hidden cusp, front strand at each hidden/hidden crossing) are searched depth-first in the
// order the walk meets them, pruning on R1, R2, R5 and on curves that do not close. Curves
// coupled by hidden/hidden crossings are solved together, others independently.
// `deadline` is polled by the search (LimitError once it passes).
HuffmanResult solve_labels(const PlanarArrangement& A, int curves, long max_steps,
                           const Deadline& deadline = {});

}  // namespace smoothsketch::labeling
