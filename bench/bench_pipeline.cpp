// SPDX-License-Identifier: GPL-3.0-or-later
// End-to-end time of `mesh` per example, with each stage's (and each surface step's) time as
// counters: `bench_pipeline --benchmark_filter=bean` shows where the bean's time goes.
#include <benchmark/benchmark.h>

#include <map>
#include <string>

#include "smoothsketch/pipeline.hpp"
#include "smoothsketch/run_report.hpp"
#include "smoothsketch/sketch.hpp"

using namespace smoothsketch;

namespace {
void run(benchmark::State& state, const char* file) {
  const Sketch sketch = read_sketch_file(std::string(SMOOTHSKETCH_SOURCE_DIR) + "/" + file);
  PipelineOptions options;
  options.surface.resolution = state.range(0) / 100.0;
  options.time_limit_seconds = 600;  // measure, do not give up
  std::map<std::string, double> total;
  double faces = 0;
  for (auto _ : state) {
    const PipelineResult r = run_pipeline(sketch, options);
    for (const auto& [stage, ms] : r.stage_ms) total[stage + "_ms"] += ms;
    for (const auto& [step, ms] : r.surface.stage_ms) total["surface." + step + "_ms"] += ms;
    faces = static_cast<double>(r.mesh.faces.size());
  }
  for (const auto& [name, ms] : total)
    state.counters[name] = ms / static_cast<double>(state.iterations());
  state.counters["faces"] = faces;
}
// The run report the Python package returns with every mesh (and `mesh --report` writes):
// what the package's call costs beyond run_pipeline, besides the arrays it wraps without copying.
void report(benchmark::State& state, const char* file) {
  const Sketch sketch = read_sketch_file(std::string(SMOOTHSKETCH_SOURCE_DIR) + "/" + file);
  const PipelineOptions options;
  const PipelineResult r = run_pipeline(sketch, options);
  for (auto _ : state) benchmark::DoNotOptimize(run_report_json(r, options).dump());
}
}  // namespace

BENCHMARK_CAPTURE(report, bean, "tests/data/sketches/bean.json")->Unit(benchmark::kMillisecond);

#define SMOOTHSKETCH_EXAMPLE(name, file) \
  BENCHMARK_CAPTURE(run, name, file)     \
      ->Arg(100)                         \
      ->Unit(benchmark::kMillisecond)    \
      ->MeasureProcessCPUTime()          \
      ->UseRealTime()

SMOOTHSKETCH_EXAMPLE(circle, "tests/data/sketches/circle.json");
SMOOTHSKETCH_EXAMPLE(torus_front, "tests/data/sketches/torus_front.json");
SMOOTHSKETCH_EXAMPLE(bean, "tests/data/sketches/bean.json")->Arg(50)->Arg(25);
SMOOTHSKETCH_EXAMPLE(snake, "tests/data/sketches/snake.json");
SMOOTHSKETCH_EXAMPLE(leg_front, "tests/data/sketches/leg_front.json");
SMOOTHSKETCH_EXAMPLE(torus_swallowtail, "tests/data/sketches/torus_swallowtail.json");
SMOOTHSKETCH_EXAMPLE(two_blobs, "tests/data/sketches/two_blobs.json");
SMOOTHSKETCH_EXAMPLE(torus_sphere, "tests/data/sketches/torus_sphere.json");
SMOOTHSKETCH_EXAMPLE(genus2_front, "tests/data/generated/genus2_front.json");
