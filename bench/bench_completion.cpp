// Completion of drawings with 20 and 100 endpoints (chains of circles, each partly behind its
// neighbour: every pair of T-points is a candidate for the search). Target: 100 endpoints < 1 s.
#include <benchmark/benchmark.h>

#include "../tests/completion/drawings.hpp"
#include "smoothsketch/completion.hpp"

namespace {

smoothsketch::PreparedSketch drawing(int rows, int per_row) {
  return smoothsketch::testing::prepare_world(smoothsketch::testing::chains(rows, per_row, 0.11, 0.01));
}

void BM_Complete(benchmark::State& state) {
  const auto ps = drawing(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  for (auto _ : state) {
    auto c = smoothsketch::complete_drawing(ps);
    benchmark::DoNotOptimize(c);
  }
  state.counters["endpoints"] = static_cast<double>(ps.endpoints.size());
}
BENCHMARK(BM_Complete)->Args({2, 6})->Args({5, 11})->Unit(benchmark::kMillisecond);

}  // namespace
