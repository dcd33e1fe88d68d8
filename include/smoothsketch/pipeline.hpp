// The one entry point the apps use: drawing in, mesh and report out.
#pragma once
#include <functional>
#include <map>
#include <optional>
#include <string>

#include "smoothsketch/completion.hpp"
#include "smoothsketch/embedding.hpp"
#include "smoothsketch/panels.hpp"
#include "smoothsketch/sketch.hpp"
#include "smoothsketch/surface.hpp"

namespace smoothsketch {

enum class Stage { Embedding, Final };

struct PipelineOptions {
  PrepareOptions prepare;
  CompletionOptions completion;
  EmbeddingOptions embedding;
  SurfaceOptions surface;
  Stage stop_after = Stage::Final;
  int alternative = 0;            // which ranked completion to use
  double time_limit_seconds = 5;  // the program's own limit on one drawing
  std::function<void(const std::string&)> progress;  // optional status callback
};

struct PipelineResult {
  PreparedSketch prepared;
  Completion completion;          // empty alternatives for closed-stroke drawings
  LabeledDrawing labeled;
  PanelComplex panels;
  Embedding embedding;
  TriMesh mesh;                   // output frame: drawing units, (x, -y_screen, z)
  std::map<std::string, double> stage_ms;
};

PipelineResult run_pipeline(const Sketch& sketch, const PipelineOptions& options = {});

}  // namespace smoothsketch
