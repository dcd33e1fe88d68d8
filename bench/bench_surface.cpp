// SPDX-License-Identifier: GPL-3.0-or-later
// Surface stage timings per example and per step: lift, reference + remesh, smoothing, Loop
// subdivision, the self-intersection check, the whole stage; plus `mesh` end to end on corpus
// drawings when the earlier stages can build them.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>

#include "../tests/surface/embedding_fixtures.hpp"
#include "smoothsketch/pipeline.hpp"
#include "smoothsketch/self_intersections.hpp"
#include "smoothsketch/sketch.hpp"
#include "smoothsketch/surface.hpp"
#include "surface/adaptive_remesh.hpp"
#include "surface/surface_steps.hpp"

namespace ss = smoothsketch;

namespace {
struct Example {
  std::string name;
  std::function<ss::Embedding()> make;
};

ss::Embedding from_corpus(const std::string& file) {
  ss::PipelineOptions o;
  o.stop_after = ss::Stage::Embedding;
  return ss::run_pipeline(ss::read_sketch_file(std::string(SMOOTHSKETCH_SOURCE_DIR) +
                                               "/tests/data/sketches/" + file),
                          o)
      .embedding;
}

std::vector<Example> examples() {
  return {{"sphere", [] { return ss::fixtures::sphere(0.9, 0.05); }},
          {"torus", [] { return ss::fixtures::front_torus(0.35, 0.9, 0.05); }},
          {"stacked", [] { return ss::fixtures::stacked_spheres(0.4, 0.9, 0.05); }},
          {"circle.json", [] { return from_corpus("circle.json"); }},
          {"torus_front.json", [] { return from_corpus("torus_front.json"); }},
          {"bean.json", [] { return from_corpus("bean.json"); }}};
}

bool get(const Example& ex, ss::Embedding& e, benchmark::State& state) {
  try {
    e = ex.make();
    return true;
  } catch (const std::exception& err) {
    state.SkipWithError(err.what());
    return false;
  }
}

void BM_Lift(benchmark::State& state, Example ex) {
  ss::Embedding e;
  if (!get(ex, e, state)) return;
  for (auto _ : state) {
    const auto edges = ss::surface::edge_table(e.mesh);
    const auto patches = ss::surface::fold_patches(e, edges);
    benchmark::DoNotOptimize(ss::surface::lift_embedding(e, edges, patches));
  }
}

// The lift of an example, what both remeshers start from.
struct Lifted {
  ss::surface::EdgeTable edges;
  ss::surface::Patches patches;
  ss::surface::LiftResult lift;
  explicit Lifted(const ss::Embedding& e)
      : edges(ss::surface::edge_table(e.mesh)),
        patches(ss::surface::fold_patches(e, edges)),
        lift(ss::surface::lift_embedding(e, edges, patches)) {}
};

void BM_Remesh(benchmark::State& state, Example ex) {
  ss::Embedding e;
  if (!get(ex, e, state)) return;
  const Lifted l(e);
  for (auto _ : state) {
    const auto ref = ss::surface::fold_refined_reference(l.lift.mesh, l.lift, l.patches, 1.0, 4);
    benchmark::DoNotOptimize(ss::surface::isotropic_remesh(
        l.lift.mesh, l.patches.face_patch, l.patches.edge_is_fold, l.edges, 0.05, 3, &ref));
  }
}

// The same target with the adaptive remesher onto the analytic lift (no reference to build).
void BM_AdaptiveRemesh(benchmark::State& state, Example ex) {
  ss::Embedding e;
  if (!get(ex, e, state)) return;
  const Lifted l(e);
  for (auto _ : state) {
    const ss::surface::LiftSurface ls(l.lift.mesh, l.lift, l.patches, l.edges, 1.0);
    benchmark::DoNotOptimize(
        ss::surface::adaptive_remesh(l.lift.mesh, ls, l.patches, l.edges,
                                     std::vector<double>(l.lift.mesh.vertices.size(), 0.05)));
  }
}

// One level of Loop subdivision of the adaptive remesh at 0.05 (what follows smoothing).
void BM_LoopSubdivide(benchmark::State& state, Example ex) {
  ss::Embedding e;
  if (!get(ex, e, state)) return;
  const Lifted l(e);
  const ss::surface::LiftSurface ls(l.lift.mesh, l.lift, l.patches, l.edges, 1.0);
  const auto r = ss::surface::adaptive_remesh(
      l.lift.mesh, ls, l.patches, l.edges, std::vector<double>(l.lift.mesh.vertices.size(), 0.05));
  for (auto _ : state) benchmark::DoNotOptimize(ss::surface::loop_subdivide(r.mesh, r.face_patch));
  state.counters["faces_out"] = static_cast<double>(4 * r.mesh.faces.size());
}

// The stacked drawings' depth order from the embedding: the inflation-only lift once, then
// the base relaxation, umbrella steps (range 0) or the thin-plate solve (range 1), timed.
void BM_EmbeddingOrder(benchmark::State& state, Example ex) {
  ss::Embedding e;
  if (!get(ex, e, state)) return;
  const auto edges = ss::surface::edge_table(e.mesh);
  const auto patches = ss::surface::fold_patches(e, edges);
  ss::surface::LiftOptions li;
  li.inflation_only = true;
  const auto u = ss::surface::lift_embedding(e, edges, patches, li);
  double umax = 0;
  for (double h : u.height) umax = std::max(umax, std::abs(h));
  ss::surface::EmbeddingOrderOptions o;
  o.thin_plate = state.range(0) == 1;
  o.smoothing_iterations = o.thin_plate ? 0 : 100;
  o.thin_plate_rounds = 30;
  for (auto _ : state)
    benchmark::DoNotOptimize(
        ss::surface::lift_by_embedding_order(e, edges, u, umax, 0.2 * umax, o));
  state.counters["vertices"] = static_cast<double>(e.mesh.vertices.size());
}

void BM_Taubin(benchmark::State& state, Example ex) {
  ss::Embedding e;
  if (!get(ex, e, state)) return;
  const auto edges = ss::surface::edge_table(e.mesh);
  const auto lifted = ss::surface::lift_embedding(e, edges, ss::surface::fold_patches(e, edges));
  for (auto _ : state) {
    ss::TriMesh m = lifted.mesh;
    ss::surface::taubin_smooth(m, ss::surface::MoveMask::all(m.vertices.size()), 10);
    benchmark::DoNotOptimize(m);
  }
}

void BM_SelfIntersections(benchmark::State& state, Example ex) {
  ss::Embedding e;
  if (!get(ex, e, state)) return;
  const ss::TriMesh m = ss::smooth_surface(e);
  for (auto _ : state) benchmark::DoNotOptimize(ss::self_intersecting_pairs(m, 1000));
}

void BM_SmoothSurface(benchmark::State& state, Example ex) {
  ss::Embedding e;
  if (!get(ex, e, state)) return;
  ss::SurfaceReport rep;
  for (auto _ : state) benchmark::DoNotOptimize(ss::smooth_surface(e, {}, &rep));
  for (const auto& [k, v] : rep.stage_ms) state.counters[k + "_ms"] = v;
}

// The whole stage with the adaptive remesher at a resolution (what `mesh --remesher adaptive
// --resolution R` runs); remesh_ms is the remesh step alone, averaged over the iterations.
void BM_SmoothSurfaceAdaptive(benchmark::State& state, std::string file, double resolution) {
  ss::SurfaceOptions o;
  o.remesher = ss::Remesher::Adaptive;
  o.resolution = resolution;
  // The embedding's density follows the resolution too (as in the pipeline).
  const auto make = [&] {
    ss::PipelineOptions po;
    po.stop_after = ss::Stage::Embedding;
    po.surface = o;
    return ss::run_pipeline(ss::read_sketch_file(std::string(SMOOTHSKETCH_SOURCE_DIR) +
                                                 "/tests/data/sketches/" + file),
                            po)
        .embedding;
  };
  ss::Embedding e;
  if (!get({file, make}, e, state)) return;
  double remesh_ms = 0;
  size_t faces = 0;
  for (auto _ : state) {
    ss::SurfaceReport rep;
    const ss::TriMesh m = ss::smooth_surface(e, o, &rep);
    remesh_ms += rep.stage_ms["remesh"];
    faces = m.faces.size();
    benchmark::DoNotOptimize(m);
  }
  state.counters["remesh_ms"] = benchmark::Counter(remesh_ms, benchmark::Counter::kAvgIterations);
  state.counters["faces"] = static_cast<double>(faces);
}

void BM_MeshEndToEnd(benchmark::State& state, std::string file) {
  ss::Sketch s;
  try {
    s = ss::read_sketch_file(std::string(SMOOTHSKETCH_SOURCE_DIR) + "/tests/data/sketches/" + file);
    ss::run_pipeline(s);
  } catch (const std::exception& err) {
    state.SkipWithError(err.what());
    return;
  }
  for (auto _ : state) benchmark::DoNotOptimize(ss::run_pipeline(s));
}

const bool registered = [] {
  for (const Example& ex : examples()) {
    benchmark::RegisterBenchmark(("Lift/" + ex.name).c_str(), BM_Lift, ex)
        ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("Remesh/" + ex.name).c_str(), BM_Remesh, ex)
        ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("AdaptiveRemesh/" + ex.name).c_str(), BM_AdaptiveRemesh, ex)
        ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("Taubin/" + ex.name).c_str(), BM_Taubin, ex)
        ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("LoopSubdivide/" + ex.name).c_str(), BM_LoopSubdivide, ex)
        ->Unit(benchmark::kMillisecond);
    if (ex.name == "stacked" || ex.name == "bean.json")
      benchmark::RegisterBenchmark(("EmbeddingOrder/" + ex.name).c_str(), BM_EmbeddingOrder, ex)
          ->Arg(0)
          ->Arg(1)
          ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("SelfIntersections/" + ex.name).c_str(), BM_SelfIntersections, ex)
        ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("SmoothSurface/" + ex.name).c_str(), BM_SmoothSurface, ex)
        ->Unit(benchmark::kMillisecond);
  }
  for (const char* f : {"circle.json", "torus_front.json", "bean.json"})
    for (double r : {0.4, 1.0})
      benchmark::RegisterBenchmark(
          (std::string("SmoothSurfaceAdaptive/") + f + "@" + std::to_string(r).substr(0, 3))
              .c_str(),
          BM_SmoothSurfaceAdaptive, std::string(f), r)
          ->Unit(benchmark::kMillisecond);
  for (const char* f : {"circle.json", "torus_front.json", "bean.json"})
    benchmark::RegisterBenchmark((std::string("MeshEndToEnd/") + f).c_str(), BM_MeshEndToEnd,
                                 std::string(f))
        ->Unit(benchmark::kMillisecond);
  return true;
}();
}  // namespace
