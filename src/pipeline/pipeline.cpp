#include "smoothsketch/pipeline.hpp"

#include <chrono>

#include "smoothsketch/error.hpp"

namespace smoothsketch {

namespace {
// Times one stage into the result and enforces the program's own time limit between stages.
class StageClock {
 public:
  StageClock(PipelineResult& r, const PipelineOptions& o) : result_(r), options_(o), start_(now()) {}
  template <class F>
  void run(const std::string& name, F&& f) {
    if (options_.progress) options_.progress(name);
    const auto t0 = now();
    f();
    const auto t1 = now();
    result_.stage_ms[name] = std::chrono::duration<double, std::milli>(t1 - t0).count();
    if (std::chrono::duration<double>(t1 - start_).count() > options_.time_limit_seconds)
      throw LimitError("the drawing took longer than the time limit of " +
                       std::to_string(options_.time_limit_seconds) + " s (stage " + name + ")");
  }

 private:
  static std::chrono::steady_clock::time_point now() { return std::chrono::steady_clock::now(); }
  PipelineResult& result_;
  const PipelineOptions& options_;
  std::chrono::steady_clock::time_point start_;
};

std::vector<std::vector<Vec2>> closed_strokes(const PreparedSketch& s) {
  std::vector<std::vector<Vec2>> out;
  for (const Stroke& st : s.strokes) out.push_back(st.points);
  return out;
}
}  // namespace

PipelineResult run_pipeline(const Sketch& sketch, const PipelineOptions& options) {
  PipelineResult r;
  StageClock clock(r, options);
  clock.run("prepare", [&] { r.prepared = prepare_sketch(sketch, options.prepare); });
  clock.run("complete", [&] {
    if (!r.prepared.has_endpoints()) {
      r.labeled = closed_strokes_as_labeled_drawing(closed_strokes(r.prepared));
      return;
    }
    r.completion = complete_drawing(r.prepared, options.completion);
    const int n = static_cast<int>(r.completion.alternatives.size());
    if (options.alternative >= n)
      throw Error("there are only " + std::to_string(n) + " completions; --alternative " +
                  std::to_string(options.alternative) + " does not exist");
    r.labeled = r.completion.alternatives[options.alternative].labeled;
  });
  clock.run("panels", [&] { r.panels = build_panels(r.labeled); });
  clock.run("embedding", [&] {
    EmbeddingOptions eo = options.embedding;
    eo.max_triangle_edge /= std::max(0.1, options.surface.resolution);
    r.embedding = embed(r.panels, eo);
  });
  TriMesh world = r.embedding.mesh;
  if (options.stop_after == Stage::Final)
    clock.run("surface", [&] { world = smooth_surface(r.embedding, options.surface); });
  r.mesh = world;
  for (Vec3& v : r.mesh.vertices) v = r.prepared.frame.to_output(v);
  return r;
}

}  // namespace smoothsketch
