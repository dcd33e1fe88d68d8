// SPDX-License-Identifier: GPL-3.0-or-later
// The self-intersection test on pipeline output meshes: the fast test against the CGAL PMP
// reference, full and restricted to a few faces (what the surface stage runs on each mesh).
#include <benchmark/benchmark.h>

#include <map>
#include <string>

#include "intersections/vertex_stars.hpp"
#include "smoothsketch/pipeline.hpp"
#include "smoothsketch/self_intersections.hpp"
#include "smoothsketch/sketch.hpp"

namespace ss = smoothsketch;

namespace {
// `smoothsketch mesh` on a corpus drawing (default options), made once per file.
const ss::TriMesh& corpus_mesh(const std::string& file) {
  static std::map<std::string, ss::TriMesh> made;
  auto it = made.find(file);
  if (it == made.end())
    it = made.emplace(file,
                      ss::run_pipeline(ss::read_sketch_file(std::string(SMOOTHSKETCH_SOURCE_DIR) +
                                                            "/tests/data/sketches/" + file))
                          .mesh)
             .first;
  return it->second;
}

// The mesh, or null after marking the benchmark skipped.
const ss::TriMesh* mesh_or_skip(benchmark::State& state, const std::string& file) {
  try {
    return &corpus_mesh(file);
  } catch (const std::exception& err) {
    state.SkipWithError(err.what());
    return nullptr;
  }
}

template <class Test>
void run(benchmark::State& state, const std::string& file, Test test) {
  const ss::TriMesh* m = mesh_or_skip(state, file);
  if (!m) return;
  size_t pairs = 0;
  for (auto _ : state) {
    const auto p = test(*m);
    pairs = p.size();
    benchmark::DoNotOptimize(p);
  }
  state.counters["faces"] = static_cast<double>(m->faces.size());
  state.counters["pairs"] = static_cast<double>(pairs);
}

void BM_Fast(benchmark::State& state, std::string file) {
  run(state, file, [](const ss::TriMesh& m) { return ss::self_intersecting_pairs(m, 1); });
}
void BM_Reference(benchmark::State& state, std::string file) {
  run(state, file,
      [](const ss::TriMesh& m) { return ss::self_intersecting_pairs_reference(m, 1); });
}
// A tenth of the faces, spread over the mesh.
std::vector<int> some_faces(const ss::TriMesh& m) {
  std::vector<int> f;
  for (size_t k = 0; k < m.faces.size(); k += 10) f.push_back(static_cast<int>(k));
  return f;
}
// The faces within a small ball, as after mending one spot (what the surface stage asks).
std::vector<int> faces_in_a_ball(const ss::TriMesh& m) {
  std::vector<int> f;
  const ss::Vec3 c = m.vertices[m.faces[m.faces.size() / 2][0]];
  for (size_t k = 0; k < m.faces.size(); ++k)
    if (ss::norm(ss::sub(m.vertices[m.faces[k][0]], c)) < 0.05 * 300)
      f.push_back(static_cast<int>(k));
  return f;
}
void BM_TouchingLocal(benchmark::State& state, std::string file) {
  run(state, file, [](const ss::TriMesh& m) {
    return ss::self_intersecting_pairs_touching(m, faces_in_a_ball(m));
  });
}
void BM_TouchingFast(benchmark::State& state, std::string file) {
  run(state, file,
      [](const ss::TriMesh& m) { return ss::self_intersecting_pairs_touching(m, some_faces(m)); });
}
void BM_TouchingReference(benchmark::State& state, std::string file) {
  run(state, file, [](const ss::TriMesh& m) {
    return ss::self_intersecting_pairs_touching_reference(m, some_faces(m));
  });
}
// The stars alone (fans + certificates), and the share of certified vertices.
void BM_Stars(benchmark::State& state, std::string file) {
  const ss::TriMesh* m = mesh_or_skip(state, file);
  if (!m) return;
  size_t certified = 0;
  for (auto _ : state) {
    const auto s = ss::eval::vertex_stars(*m);
    certified = 0;
    for (char c : s.certified) certified += c;
    benchmark::DoNotOptimize(s);
  }
  state.counters["uncertified"] = static_cast<double>(m->vertices.size() - certified);
}

const bool registered = [] {
  for (const char* f : {"bean.json", "circle.json", "torus_front.json"}) {
    const std::string n = f;
    benchmark::RegisterBenchmark(("SelfIntersections/fast/" + n).c_str(), BM_Fast, n)
        ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("SelfIntersections/reference/" + n).c_str(), BM_Reference, n)
        ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("SelfIntersectionsTouching/fast/" + n).c_str(), BM_TouchingFast,
                                 n)
        ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("SelfIntersectionsTouching/local/" + n).c_str(), BM_TouchingLocal,
                                 n)
        ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("SelfIntersectionsTouching/reference/" + n).c_str(),
                                 BM_TouchingReference, n)
        ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("VertexStars/" + n).c_str(), BM_Stars, n)
        ->Unit(benchmark::kMillisecond);
  }
  return true;
}();
}  // namespace
