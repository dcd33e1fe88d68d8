// Preparation and completion of the 100-endpoint drawing of bench_completion (chains of circles,
// each partly behind its neighbour) with every stroke drawn reversed: the directions are
// inferred (T-junction sides, outer contours, the completion for the rest). Target: < 1 s.
#include <benchmark/benchmark.h>

#include <algorithm>

#include "../tests/completion/drawings.hpp"
#include "smoothsketch/pipeline.hpp"

namespace {

// The drawing in screen coordinates (y down), every stroke reversed.
smoothsketch::Sketch reversed_chains(int rows, int per_row) {
  smoothsketch::Sketch s;
  for (smoothsketch::Stroke st : smoothsketch::testing::chains(rows, per_row, 0.11, 0.01)) {
    for (smoothsketch::Vec2& p : st.points) p = {400 * p.x, -400 * p.y};
    std::reverse(st.points.begin(), st.points.end());
    s.strokes.push_back(st);
  }
  return s;
}

void BM_PrepareReversed(benchmark::State& state) {
  const auto sketch =
      reversed_chains(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  std::size_t endpoints = 0;
  for (auto _ : state) {
    auto p = smoothsketch::prepare_sketch(sketch);
    endpoints = p.endpoints.size();
    benchmark::DoNotOptimize(p);
  }
  state.counters["endpoints"] = static_cast<double>(endpoints);
}
BENCHMARK(BM_PrepareReversed)->Args({2, 6})->Args({5, 11})->Unit(benchmark::kMillisecond);

void BM_PrepareAndCompleteReversed(benchmark::State& state) {
  const auto sketch =
      reversed_chains(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  std::size_t endpoints = 0, undecided = 0, reversed = 0;
  for (auto _ : state) {
    auto p = smoothsketch::prepare_sketch(sketch);
    endpoints = p.endpoints.size();
    undecided = p.undecided.size();
    reversed = smoothsketch::stroke_changes(p).reversed.size();
    auto c = smoothsketch::complete_choosing_directions(p, {});
    benchmark::DoNotOptimize(c);
  }
  state.counters["endpoints"] = static_cast<double>(endpoints);
  state.counters["undecided"] = static_cast<double>(undecided);
  state.counters["reversed"] = static_cast<double>(reversed);  // of sketch.strokes.size()
  state.counters["strokes"] = static_cast<double>(sketch.strokes.size());
}
BENCHMARK(BM_PrepareAndCompleteReversed)
    ->Args({2, 6})
    ->Args({5, 11})
    ->Unit(benchmark::kMillisecond);

}  // namespace
