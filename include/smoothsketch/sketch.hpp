// SPDX-License-Identifier: GPL-3.0-or-later
// Stage 1: the user's drawing. Reading (JSON, SVG), validation and preprocessing.
#pragma once
#include <cstddef>
#include <string>
#include <vector>

#include "smoothsketch/deadline.hpp"
#include "smoothsketch/geometry.hpp"

namespace smoothsketch {

// A stroke as the user drew it, in screen coordinates (y down), in drawing units.
struct Stroke {
  std::vector<Vec2> points;
  bool closed = false;
};

// The drawing as read from a file: strokes in screen coordinates, in file order.
struct Sketch {
  std::vector<Stroke> strokes;
};

// Readers. Throw smoothsketch::Error naming the stroke / point on bad input.
Sketch read_sketch_json(const std::string& text);
Sketch read_sketch_svg(const std::string& text);
Sketch read_sketch_file(const std::string& path);  // by extension: .json or .svg
// The same, polling `deadline` while reading (LimitError naming the reader once it passes).
Sketch read_sketch_json(const std::string& text, const Deadline& deadline);
Sketch read_sketch_svg(const std::string& text, const Deadline& deadline);
Sketch read_sketch_file(const std::string& path, const Deadline& deadline);
std::string write_sketch_json(const Sketch& sketch);

enum class EndpointKind { TJunction, Cusp };

// An open stroke's free or touching end, in the normalized world frame.
struct Endpoint {
  int stroke = -1;        // index into PreparedSketch::strokes
  bool is_start = false;  // S (stroke starts here) or E (stroke ends here)
  EndpointKind kind = EndpointKind::Cusp;
  Vec2 position;            // for a T: snapped exactly onto the occluder
  Vec2 tangent;             // unit stroke tangent at the end, in the stroke's direction
  int occluder = -1;        // T only: stroke the endpoint touches
  int occluder_point = -1;  // T only: index of the occluder vertex the endpoint was snapped to
};

struct PrepareOptions {
  // Infer: strokes are joined where their ends meet and every stroke's direction is inferred
  // (closed strokes by nesting, open ones by the T-junction and outer-contour rules).
  // AsDrawn: directions and pieces as drawn; inconsistencies are refused.
  enum class Orient { AsDrawn, Infer, Auto = Infer } orient = Orient::Infer;
  double resample_spacing = 0.02;  // in the normalized frame (drawing spans [-1,1])
  double snap_tolerance = 0.01;    // fraction of the bounding-box diagonal (the interface rule)
  // Limits (LimitError beyond them). Input points are decimated by resampling, so a
  // 10^6-point stroke is fine; the resampled drawing is bounded separately.
  std::size_t max_strokes = 10000;
  std::size_t max_points_per_stroke = 2000000;
  std::size_t max_total_points = 4000000;
  std::size_t max_prepared_points = 500000;  // after resampling
  Deadline deadline;                         // polled by the long loops (never expires by default)
};

// The drawing ready for completion: normalized world frame, resampled, lightly smoothed,
// T endpoints snapped onto (and inserted as a vertex of) their occluder.
// Guarantees: no consecutive duplicate points; closed strokes have >= 12 points and no
// repeated last point; strokes neither cross, touch nor overlap anywhere except that a T
// endpoint is exactly a vertex of its occluder; outermost closed strokes run counter-
// clockwise; endpoints lists each open stroke's start then end, in stroke order.
struct PreparedSketch {
  Frame frame;
  std::vector<Stroke> strokes;  // world frame (y up); the surface is on each stroke's left
  std::vector<Endpoint> endpoints;
  // Input stroke index of each prepared stroke (strokes whose endpoints touch and continue
  // each other are joined into one, so indices can differ from the input's).
  std::vector<int> source_stroke;
  // The input strokes each prepared stroke is made of, in order along it; `reversed` when the
  // piece runs against the direction it was drawn in.
  struct Piece {
    int input_stroke = -1;
    bool reversed = false;
  };
  std::vector<std::vector<Piece>> pieces;
  // Open strokes whose direction no rule fixed (the completion's energy decides them).
  std::vector<int> undecided;
  // Closed strokes inside others, free of T-junctions: holes or parts in front. They keep the
  // direction drawn (or the nesting rule's); their reversals are offered as alternatives.
  std::vector<int> reversible;
  bool has_endpoints() const { return !endpoints.empty(); }
};

PreparedSketch prepare_sketch(const Sketch& sketch, const PrepareOptions& options = {});

// The drawing as the pipeline used it (joined, re-oriented, resampled), in the input's screen
// coordinates: what a mesh's fit to "the drawing" is measured against.
Sketch drawing_as_used(const PreparedSketch& prepared);

// For reports: input strokes that run against their drawn direction, and the groups of input
// strokes joined into one (each in order along the joined stroke).
struct StrokeChanges {
  std::vector<int> reversed;
  std::vector<std::vector<int>> joined;
};
StrokeChanges stroke_changes(const PreparedSketch& sketch);
// The input strokes the given prepared strokes are made of, sorted.
std::vector<int> input_strokes(const PreparedSketch& sketch, const std::vector<int>& prepared);

// The orient option's names: "infer" (or "auto"), "keep" (or "as-drawn"). False for others.
bool orient_from_name(const std::string& name, PrepareOptions::Orient* orient);
inline constexpr const char* kOrientHelp =
    "infer (default: join pieces, infer every stroke's direction) | keep (as drawn); "
    "auto = infer, as-drawn = keep";

// The same drawing with the given strokes reversed (endpoints, tangents and T-junction
// indices follow; pieces record the reversal).
PreparedSketch reverse_strokes(const PreparedSketch& sketch, const std::vector<int>& strokes);

}  // namespace smoothsketch
