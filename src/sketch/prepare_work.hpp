// SPDX-License-Identifier: GPL-3.0-or-later
// The sketch stage's working state between preprocessing steps (world frame).
#pragma once
#include <string>
#include <vector>

#include "sketch/polyline.hpp"
#include "smoothsketch/sketch.hpp"

namespace smoothsketch::sketch_detail {

struct Work {
  Frame frame;
  std::vector<Polyline> strokes;
  std::vector<bool> closed;
  std::vector<int> source;  // input stroke index of each working stroke (for messages)
  double tol = 0;           // snap tolerance, world units
  double spacing = 0;       // resampling spacing, world units
  const Sketch* input = nullptr;

  // Index of the input point of input stroke `source` nearest to world point w (-1 if none),
  // so messages can name a point the user drew.
  int input_point(int source, Vec2 w) const;

  // "(x, y)" of a world point in the input's screen coordinates, for messages.
  std::string where(Vec2 w) const;
};

// Joins open strokes whose endpoints touch (within tol) when they continue each other;
// throws when they touch but cannot be joined.
void merge_touching_endpoints(Work& w);

// Nesting depth of each closed stroke among the closed strokes (-1 for open strokes).
std::vector<int> nesting_depths(const std::vector<Polyline>& strokes,
                                const std::vector<bool>& closed);

// Re-orients closed strokes by nesting parity (even depth: counter-clockwise).
// `y_down` for screen coordinates, where counter-clockwise as seen has negative area.
void orient_by_nesting(std::vector<Polyline>& strokes, const std::vector<bool>& closed,
                       bool y_down);

// Throws when an outermost closed stroke runs clockwise (world frame).
void check_outer_orientation(const Work& w);

// Classifies open-stroke endpoints, snaps T endpoints onto their occluder and inserts the
// snapped point as an occluder vertex. Tangents are filled in by the caller.
std::vector<Endpoint> classify_endpoints(Work& w);

// Throws when strokes cross, touch or overlap anywhere except at T-junction points.
void check_contacts(const Work& w, const std::vector<Endpoint>& endpoints);

// Throws when a T's stem lies on its occluder's left (docs/design.md 3.3).
void check_t_sides(const Work& w, const std::vector<Endpoint>& endpoints);

}  // namespace smoothsketch::sketch_detail
