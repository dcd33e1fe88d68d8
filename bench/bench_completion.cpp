// SPDX-License-Identifier: GPL-3.0-or-later
// Completion of drawings with 20 and 100 endpoints (chains of circles, each partly behind its
// neighbour: every pair of T-points is a candidate for the search). Target: 100 endpoints < 1 s.
#include <benchmark/benchmark.h>

#include "../tests/completion/drawings.hpp"
#include "smoothsketch/completion.hpp"

namespace {

smoothsketch::PreparedSketch drawing(int rows, int per_row) {
  return smoothsketch::testing::prepare_world(
      smoothsketch::testing::chains(rows, per_row, 0.11, 0.01));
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

namespace {

// 25 copies of torus_swallowtail (2 T-points and 2 cusps each: T<->cusp pairs through hidden
// cusps) on a 5 x 5 grid: 100 endpoints of mixed kinds.
void BM_CompleteSwallowtailGrid(benchmark::State& state) {
  using namespace smoothsketch;
  const PreparedSketch one = prepare_sketch(read_sketch_file(
      std::string(SMOOTHSKETCH_SOURCE_DIR) + "/tests/data/sketches/torus_swallowtail.json"));
  const int n = static_cast<int>(state.range(0));
  // Copies prepared once, then placed side by side and scaled back into [-1,1]^2.
  PreparedSketch ps;
  const double scale = 1.0 / n;
  auto place = [&](Vec2 p, int i, int j) {
    return scale * (p + Vec2{2.2 * i - 1.1 * (n - 1), 2.2 * j - 1.1 * (n - 1)});
  };
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const int base = static_cast<int>(ps.strokes.size());
      for (Stroke s : one.strokes) {
        for (Vec2& p : s.points) p = place(p, i, j);
        ps.strokes.push_back(s);
      }
      for (Endpoint e : one.endpoints) {
        e.stroke += base;
        if (e.occluder >= 0) e.occluder += base;
        e.position = place(e.position, i, j);
        ps.endpoints.push_back(e);
      }
    }
  for (auto _ : state) {
    auto c = complete_drawing(ps);
    benchmark::DoNotOptimize(c);
  }
  state.counters["endpoints"] = static_cast<double>(ps.endpoints.size());
}
BENCHMARK(BM_CompleteSwallowtailGrid)
    ->Arg(2)
    ->Arg(3)
    ->Arg(4)
    ->Arg(5)
    ->Unit(benchmark::kMillisecond);

}  // namespace

namespace {

// The drawn bean (a cusp and a T-junction), as `mesh` completes it. Target: under 5 ms.
void BM_CompleteBean(benchmark::State& state) {
  using namespace smoothsketch;
  const PreparedSketch ps = prepare_sketch(read_sketch_file(
      std::string(SMOOTHSKETCH_SOURCE_DIR) + "/tests/data/sketches/bean.json"));
  for (auto _ : state) {
    auto c = complete_drawing(ps);
    benchmark::DoNotOptimize(c);
  }
}
BENCHMARK(BM_CompleteBean)->Unit(benchmark::kMillisecond);

}  // namespace
