// SPDX-License-Identifier: GPL-3.0-or-later
// The sketch stage's working state between preprocessing steps (world frame).
#pragma once
#include <array>
#include <string>
#include <vector>

#include "polyline.hpp"
#include "smoothsketch/sketch.hpp"

namespace smoothsketch::sketch_detail {

struct Work {
  Frame frame;
  std::vector<Polyline> strokes;
  std::vector<bool> closed;
  std::vector<int> source;  // input stroke index of each working stroke (for messages)
  std::vector<std::vector<PreparedSketch::Piece>> pieces;  // input pieces of each working stroke
  double tol = 0;                                          // snap tolerance, world units
  double spacing = 0;                                      // resampling spacing, world units
  // The pen's sampling at each open stroke's start and end, measured before resampling.
  std::vector<std::array<double, 2>> end_sampling;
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

// Joins open strokes whose ends meet (within a tolerance set by the snap tolerance and the
// pen's sampling, across small gaps and overshoots) regardless of their directions; where
// three or more ends meet, the two that continue each other best are joined.
void join_chains(Work& w);

// Removes exporter artefacts from a stroke: spikes where it doubles back on itself.
void remove_spikes(Polyline& p, bool closed, double tol);

// Smooths a stroke along arc length when the pen's noise on it (the median distance of its
// points from that smoothing) is well above a clean stroke's.
// Returns whether it did.
bool denoise(Polyline& p, bool closed, double tol, const Deadline& deadline = {});

// Drops short open fragments lying along other strokes (left over where pieces overlapped).
void drop_redundant_fragments(Work& w);

// What the direction rules left open (PreparedSketch::undecided and ::reversible).
struct OpenDirections {
  std::vector<int> undecided;
  std::vector<int> reversible;
};

// Infers every stroke's direction after classification (closed: nesting parity; open:
// T-junction sides, outer contours), reversing strokes and remapping `endpoints`, unless the
// drawing is consistent as drawn.
OpenDirections orient_strokes(Work& w, std::vector<Endpoint>& endpoints);

// Reverses working stroke k, remapping endpoints that lie on it or on it as occluder.
void reverse_stroke(Work& w, std::vector<Endpoint>& endpoints, int k);

// The pen's sampling at one end of a stroke: the longest of its last three segments.
double end_sampling(const Polyline& p, bool at_start);

// How far apart two ends (or an end and the stroke it runs into) may be and still meet: the
// snap tolerance, widened to the pen's sampling (a gap is at most about one sample), never
// beyond three tolerances.
double pen_reach(double tol, double sampling);

// Nesting depth of each closed stroke among the closed strokes (-1 for open strokes).
std::vector<int> nesting_depths(const std::vector<Polyline>& strokes,
                                const std::vector<bool>& closed);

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
