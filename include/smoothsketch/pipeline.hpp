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
  Completion completion;  // empty alternatives for closed-stroke drawings
  LabeledDrawing labeled;
  PanelComplex panels;
  Embedding embedding;
  TriMesh mesh;  // output frame: drawing units, (x, -y_screen, z)
  std::map<std::string, double> stage_ms;
  SurfaceReport surface;  // what the surface stage did (steps, fallbacks)
};

PipelineResult run_pipeline(const Sketch& sketch, const PipelineOptions& options = {});

// complete_drawing, with the directions of the strokes preparation left open chosen by the
// completions (docs/completion.md, "Readings of other directions"): the undecided open strokes,
// and the reversible closed ones in drawings without endpoints. A drawing that completes as
// drawn keeps its directions unless closed strokes are weighed; otherwise the lowest-scoring
// reversal wins. The readings of the other directions (up to 4 weighed strokes) follow its
// readings among the alternatives, by score; each says which strokes it reverses. `sketch`
// takes the directions of alternative `alternative` (the first when there is no such
// alternative), and the completion's endpoints and pairs are those of that sketch.
Completion complete_choosing_directions(PreparedSketch& sketch, const CompletionOptions& options,
                                        int alternative = 0);

// The pipeline's deadline for a run starting now: time_limit_seconds plus `cancelled`.
Deadline pipeline_deadline(const PipelineOptions& options);
// Throws LimitError when the sketch has more points or strokes than `limits` allow.
void check_sketch_limits(const Sketch& sketch, const PipelineLimits& limits);
// Throws LimitError when the prepared drawing has more open-stroke ends than `limits` allow.
void check_endpoint_limit(const PreparedSketch& prepared, const PipelineLimits& limits);

}  // namespace smoothsketch
