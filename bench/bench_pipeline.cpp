// End-to-end time of `mesh` (all stages) on bundled drawings at two resolutions.
#include <benchmark/benchmark.h>

#include <string>

#include "smoothsketch/pipeline.hpp"
#include "smoothsketch/sketch.hpp"

using namespace smoothsketch;

namespace {
void run(benchmark::State& state, const char* file) {
  const Sketch sketch = read_sketch_file(std::string(SMOOTHSKETCH_SOURCE_DIR) + "/" + file);
  PipelineOptions options;
  options.surface.resolution = state.range(0) / 100.0;
  for (auto _ : state) benchmark::DoNotOptimize(run_pipeline(sketch, options).mesh.faces.size());
}
}  // namespace

BENCHMARK_CAPTURE(run, circle, "examples/circle.json")->Arg(100)->Arg(200)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(run, torus_front, "examples/torus_front.json")->Arg(100)->Arg(200)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(run, bean, "examples/bean.json")->Arg(100)->Arg(200)->Unit(benchmark::kMillisecond);
