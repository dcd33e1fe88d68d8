// SPDX-License-Identifier: GPL-3.0-or-later
// The two builders of the planar arrangement on the pipeline's completed drawings: the
// floating-point one the labeling runs for every candidate completion, and the exact (CGAL) one
// the paneling runs once (docs/design.md 9 says why there are two).
#include <benchmark/benchmark.h>

#include <string>

#include "smoothsketch/arrangement.hpp"
#include "smoothsketch/pipeline.hpp"
#include "smoothsketch/sketch.hpp"

using namespace smoothsketch;

namespace {
LabeledDrawing completed(const char* file) {
  PipelineOptions options;
  options.stop_after = Stage::Embedding;
  return run_pipeline(read_sketch_file(std::string(SMOOTHSKETCH_SOURCE_DIR) + "/" + file), options)
      .labeled;
}

void inserting_crossings(benchmark::State& state, const char* file) {
  const LabeledDrawing d = completed(file);
  for (auto _ : state) benchmark::DoNotOptimize(arrange_inserting_crossings(d));
}

void exactly(benchmark::State& state, const char* file) {
  const LabeledDrawing d = completed(file);
  for (auto _ : state) benchmark::DoNotOptimize(arrange_exactly(d));
}
}  // namespace

BENCHMARK_CAPTURE(inserting_crossings, bean, "tests/data/sketches/bean.json")
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(exactly, bean, "tests/data/sketches/bean.json")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(inserting_crossings, torus_sphere, "tests/data/sketches/torus_sphere.json")
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(exactly, torus_sphere, "tests/data/sketches/torus_sphere.json")
    ->Unit(benchmark::kMillisecond);
