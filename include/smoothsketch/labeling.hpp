// SPDX-License-Identifier: GPL-3.0-or-later
// Huffman labeling of a completed drawing (docs/design.md section 4): crossings, faces, sheet
// counts, a consistent labeling (if any) and the topology the labeling implies (section 6.4).
#pragma once
#include <string>
#include <vector>

#include "smoothsketch/deadline.hpp"
#include "smoothsketch/labeled_drawing.hpp"

namespace smoothsketch {

// One face of the completed drawing's arrangement.
struct LabelingFace {
  int sheets = 0;          // n(R) = 2 w(R)
  int boundary_walks = 0;  // chi(face) = 2 - walks
  bool unbounded = false;
  Vec2 sample;  // a point inside the face (well inside when possible)
};

struct LabelingOptions {
  long max_search_steps = 2'000'000;  // depth-first search budget over the unknowns
  double min_crossing_degrees = 0;    // reject crossings at a smaller angle (not transverse)
  bool face_samples = true;           // compute LabelingFace::sample (costs a grid search per face)
  Deadline deadline;                  // polled by the search (LimitError once it passes)
};

struct LabelingResult {
  bool consistent = false;
  std::string reason;      // why no labeling exists (empty when consistent)
  Vec2 where;              // where the first unavoidable violation was found
  LabeledDrawing drawing;  // crossings inserted, labels filled when consistent
  std::vector<LabelingFace> faces;
  int morse_euler_characteristic = 0;  // sum over turning points (6.4), no labels needed
  int euler_characteristic = 0;        // V - E + F of the panel complex
  int components = 0;                  // union-find over panels (needs the labels)
  int genus = 0;                       // total: (2 components - chi) / 2
};

// Input: closed oriented curves with per-segment visibility and cusps (labels and crossings are
// ignored and recomputed). A T-point is a vertex shared exactly by two curves. Throws
// smoothsketch::Error when the drawing is not generic (a triple point, a cusp on a crossing,
// overlapping or touching segments).
LabelingResult label_drawing(const LabeledDrawing& unlabeled, const LabelingOptions& options = {});

// Morse count of docs/design.md 6.4 over every non-cusp vertex (crossings must be inserted or not;
// they do not change the count).
int morse_euler_characteristic(const LabeledDrawing& drawing);

// n(P) = 2 * (sum of winding numbers of the curves around P).
int sheets_at(const LabeledDrawing& drawing, Vec2 p);

}  // namespace smoothsketch
