// SPDX-License-Identifier: GPL-3.0-or-later
// JSON views of pipeline results for the page: the report, the overlay, the fit figures.
// Everything geometric is in the drawing frame (screen coordinates, y down) so the page can
// draw it over the user's strokes without knowing the pipeline's normalized frame.
#pragma once
#include <nlohmann/json.hpp>

#include "smoothsketch/completion.hpp"
#include "smoothsketch/pipeline.hpp"
#include "smoothsketch/sketch.hpp"

namespace smoothsketch::server {

// Completed curves (visible/hidden segments, labels, cusps) plus hidden cusps and endpoints.
nlohmann::json overlay_json(const PreparedSketch& prepared, const LabeledDrawing& labeled,
                            const CompletionAlternative* alternative);

// Ranked completion alternatives, each with its own overlay.
nlohmann::json alternatives_json(const PreparedSketch& prepared, const Completion& completion);

// How well the mesh fits the drawing as used: the library's run_fit_json (the keys of
// `mesh --report`'s "fit"), at an interactive raster size; self-intersections untested (-1) on
// large meshes.
nlohmann::json fit_json(const PreparedSketch& prepared, const TriMesh& mesh);

// Counts, topology, stage times and (when asked: it costs more than the rest) the fit of one
// /api/mesh run.
nlohmann::json report_json(const PipelineResult& result, const PipelineOptions& options,
                           bool with_fit);

}  // namespace smoothsketch::server
