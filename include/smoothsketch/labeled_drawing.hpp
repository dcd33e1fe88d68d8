// SPDX-License-Identifier: GPL-3.0-or-later
// The completed, Huffman-labeled drawing: the input of the paneling stage.
// Same content as the `smoothsketch-completed` JSON format (docs/formats.md).
#pragma once
#include <string>
#include <vector>

#include "smoothsketch/geometry.hpp"

namespace smoothsketch {

// A closed oriented polyline (surface on its left). Segment i runs from points[i] to
// points[(i+1) % n]; visible[i] and label[i] belong to segment i. Cusps and crossings are
// point indices; every crossing of two curves (or a curve with itself) is a point of both.
struct LabeledCurve {
  std::vector<Vec2> points;
  std::vector<bool> visible;
  std::vector<int> label;
  std::vector<int> cusps;
  std::vector<int> crossings;
};

struct LabeledDrawing {
  std::vector<LabeledCurve> curves;  // normalized world frame, y up
  Frame frame;                       // the drawing's, for messages (identity when read from JSON)
};

// smoothsketch-completed JSON (read: any frame; write: the frame given by the caller).
LabeledDrawing read_labeled_drawing_json(const std::string& text);
std::string write_labeled_drawing_json(const LabeledDrawing& drawing, const std::string& name = {});

// A drawing of closed strokes only (no cusps, no T-junctions) is already complete: every
// stroke is a visible curve with label 0.
LabeledDrawing closed_strokes_as_labeled_drawing(
    const std::vector<std::vector<Vec2>>& closed_world_strokes);

}  // namespace smoothsketch
