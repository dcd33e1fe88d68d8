// SPDX-License-Identifier: GPL-3.0-or-later
// build_panels + embed on reference completed drawings, fitted into the normalized frame.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>

#include "../tests/panels/drawings.hpp"
#include "embedding/contour_thinning.hpp"
#include "smoothsketch/embedding.hpp"
#include "smoothsketch/panels.hpp"

using namespace smoothsketch;

namespace {
using testdata::load_completed;

void panels_only(benchmark::State& state, const std::string& name) {
  const LabeledDrawing d = load_completed(name);
  for (auto _ : state) benchmark::DoNotOptimize(build_panels(d));
}

void panels_and_embedding(benchmark::State& state, const std::string& name) {
  const LabeledDrawing d = load_completed(name);
  EmbeddingOptions o;
  o.max_triangle_edge = 0.05 * 1000.0 / static_cast<double>(state.range(0));  // range: 1000 / edge
  size_t faces = 0;
  for (auto _ : state) {
    const Embedding e = embed(build_panels(d), o);
    faces = e.mesh.faces.size();
  }
  state.counters["triangles"] = static_cast<double>(faces);
}

// A pen's closed stroke (range(0) samples on a circle of radius 1) thinned for meshing at the
// pipeline's default target (0.125) and tolerance.
void contour_thinning(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  std::vector<Vec2> circle;
  for (int i = 0; i <= n; ++i)
    circle.push_back({std::cos(6.283185307179586 * i / n), std::sin(6.283185307179586 * i / n)});
  size_t kept = 0;
  for (auto _ : state) kept = embedding::thinned_contours({circle}, 0.125, 0.01 * 0.125)[0].size();
  state.counters["kept"] = static_cast<double>(kept);
}

void embedding_only(benchmark::State& state, const std::string& name) {
  const PanelComplex pc = build_panels(load_completed(name));
  for (auto _ : state) benchmark::DoNotOptimize(embed(pc));
}
}  // namespace

BENCHMARK_CAPTURE(panels_only, bean, std::string("bean"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(panels_only, torus_sphere, std::string("torus_sphere"))
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(embedding_only, bean, std::string("bean"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(embedding_only, torus_sphere, std::string("torus_sphere"))
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(panels_and_embedding, bean, std::string("bean"))
    ->Arg(1000)
    ->Arg(2000)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(panels_and_embedding, torus_sphere, std::string("torus_sphere"))
    ->Arg(1000)
    ->Arg(2000)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(contour_thinning)->Arg(1000)->Arg(100000)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(embedding_only, torus_oblique, std::string("torus_oblique"))
    ->Unit(benchmark::kMillisecond);
