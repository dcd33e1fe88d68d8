// SPDX-License-Identifier: GPL-3.0-or-later
// The one entry point the apps use: drawing in, mesh and report out.
#pragma once
#include <cstddef>
#include <functional>
#include <map>
#include <optional>
#include <string>

#include "smoothsketch/completion.hpp"
#include "smoothsketch/deadline.hpp"
#include "smoothsketch/embedding.hpp"
#include "smoothsketch/panels.hpp"
#include "smoothsketch/sketch.hpp"
#include "smoothsketch/surface.hpp"

namespace smoothsketch {

enum class Stage { Embedding, Final };

// Size limits on one drawing (README "Limits"); going past one throws LimitError.
struct PipelineLimits {
  std::size_t max_points = 2'000'000;  // input points over all strokes
  std::size_t max_strokes = 10'000;    // input strokes
  std::size_t max_endpoints = 200;     // open-stroke ends after preparation (T-junctions + cusps)
  std::size_t max_triangles = 2'000'000;  // triangles of the embedding and of the output mesh
};

struct PipelineOptions {
  PrepareOptions prepare;
  CompletionOptions completion;
  EmbeddingOptions embedding;
  SurfaceOptions surface;
  Stage stop_after = Stage::Final;
  int alternative = 0;                               // which ranked completion to use
  double time_limit_seconds = 5;                     // the program's own limit on one drawing
  std::function<void(const std::string&)> progress;  // optional status callback
  PipelineLimits limits;
  // Optional: polled between stages and by long loops (through the Deadline handed to the
  // stages); returning true stops the pipeline with a LimitError (e.g. a watchdog fired).
  std::function<bool()> cancelled;
};

struct PipelineResult {
  PreparedSketch prepared;
  // Empty alternatives for closed-stroke drawings; the readings of the directions used, and of
  // other directions when `alternative` is past those (DirectionReadings::AsNeeded).
  Completion completion;
  LabeledDrawing labeled;
  PanelComplex panels;
  Embedding embedding;
  TriMesh mesh;  // output frame: drawing units, (x, -y_screen, z)
  std::map<std::string, double> stage_ms;
  SurfaceReport surface;  // what the surface stage did (steps, fallbacks)
};

PipelineResult run_pipeline(const Sketch& sketch, const PipelineOptions& options = {});

// The pipeline from a completed drawing (smoothsketch-completed: hidden contours given, e.g.
// edited by hand) in drawing units with y up, (x, -y_screen), as `complete --json` writes it.
// Checked by the rules each completion is (label_completed_drawing), then panels, embedding
// and surface as run_pipeline. PipelineResult::prepared holds the frame and the visible runs as
// strokes; `completion` is empty. Throws NotCompletableError naming the curve and the place
// (screen frame) when the drawing cannot be labeled, Error when it is malformed.
PipelineResult run_pipeline_completed(const LabeledDrawing& completed,
                                      const PipelineOptions& options = {});

// Which readings complete_choosing_directions works out.
enum class DirectionReadings {
  All,       // those of every direction set tried: the lists of alternatives
  AsNeeded,  // the chosen directions' own, and the others' only when `alternative` is past them
};

// complete_drawing, with the directions of the strokes preparation left open chosen by the
// completions (docs/completion.md, "Readings of other directions"): the undecided open strokes,
// and the reversible closed ones in drawings without endpoints. A drawing that completes as
// drawn keeps its directions unless closed strokes are weighed; otherwise the lowest-scoring
// reversal wins. The readings of the other directions (up to 4 weighed strokes) follow its
// readings among the alternatives, by score; each says which strokes it reverses. `sketch`
// takes the directions of alternative `alternative` (the first when there is no such
// alternative), and the completion's endpoints and pairs are those of that sketch. With
// `AsNeeded`, alternative K is the same reading as with `All`, but the list may stop at the
// chosen directions' readings (a mesh needs one reading; a list of alternatives needs them all).
Completion complete_choosing_directions(PreparedSketch& sketch, const CompletionOptions& options,
                                        int alternative = 0,
                                        DirectionReadings readings = DirectionReadings::All);

// The pipeline's deadline for a run starting now: time_limit_seconds plus `cancelled`.
Deadline pipeline_deadline(const PipelineOptions& options);
// Throws LimitError when the sketch has more points or strokes than `limits` allow.
void check_sketch_limits(const Sketch& sketch, const PipelineLimits& limits);
// Throws LimitError when the prepared drawing has more open-stroke ends than `limits` allow.
void check_endpoint_limit(const PreparedSketch& prepared, const PipelineLimits& limits);

}  // namespace smoothsketch
