// SPDX-License-Identifier: GPL-3.0-or-later
#include "smoothsketch/pipeline.hpp"

#include "smoothsketch/error.hpp"
#include "stage_clock.hpp"

namespace smoothsketch {

using pipeline_detail::StageClock;

namespace {
std::vector<std::vector<Vec2>> closed_strokes(const PreparedSketch& s) {
  std::vector<std::vector<Vec2>> out;
  for (const Stroke& st : s.strokes) out.push_back(st.points);
  return out;
}

void check_triangles(std::size_t n, const PipelineLimits& limits, const std::string& what) {
  if (n > limits.max_triangles)
    throw LimitError(what + " has " + std::to_string(n) + " triangles, more than the limit of " +
                         std::to_string(limits.max_triangles),
                     -1, -1,
                     "lower SurfaceOptions::resolution or raise PipelineLimits::max_triangles");
}
}  // namespace

Deadline pipeline_deadline(const PipelineOptions& options) {
  return Deadline(options.time_limit_seconds, options.cancelled);
}

void check_sketch_limits(const Sketch& sketch, const PipelineLimits& limits) {
  if (sketch.strokes.size() > limits.max_strokes)
    throw LimitError("the drawing has " + std::to_string(sketch.strokes.size()) +
                         " strokes, more than the limit of " + std::to_string(limits.max_strokes),
                     -1, -1, "raise PipelineLimits::max_strokes");
  std::size_t points = 0;
  for (std::size_t i = 0; i < sketch.strokes.size(); ++i) {
    points += sketch.strokes[i].points.size();
    if (points > limits.max_points)
      throw LimitError("the drawing has more than the limit of " +
                           std::to_string(limits.max_points) + " points (reached in this stroke)",
                       static_cast<int>(i), -1,
                       "raise PipelineLimits::max_points or simplify the strokes");
  }
}

void check_endpoint_limit(const PreparedSketch& prepared, const PipelineLimits& limits) {
  if (prepared.endpoints.size() > limits.max_endpoints)
    throw LimitError("the drawing has " + std::to_string(prepared.endpoints.size()) +
                         " open-stroke ends, more than the limit of " +
                         std::to_string(limits.max_endpoints),
                     -1, -1, "raise PipelineLimits::max_endpoints or close some strokes");
}

PipelineResult run_pipeline(const Sketch& sketch, const PipelineOptions& options) {
  PipelineResult r;
  StageClock clock(r, options);
  check_sketch_limits(sketch, options.limits);
  // Every stage polls the run's one deadline from inside its long loops.
  const Deadline& deadline = clock.deadline();
  clock.run("prepare", [&] {
    PrepareOptions po = options.prepare;
    po.deadline = deadline;
    r.prepared = prepare_sketch(sketch, po);
  });
  check_endpoint_limit(r.prepared, options.limits);
  clock.run("complete", [&] {
    if (!r.prepared.has_endpoints() && r.prepared.reversible.empty()) {
      r.labeled = closed_strokes_as_labeled_drawing(closed_strokes(r.prepared));
      r.labeled.frame = r.prepared.frame;
      return;
    }
    CompletionOptions co = options.completion;
    co.deadline = deadline;
    // The mesh needs only the reading it uses; `complete` and the API list the others.
    r.completion = complete_choosing_directions(r.prepared, co, options.alternative,
                                                DirectionReadings::AsNeeded);
    const int n = static_cast<int>(r.completion.alternatives.size());
    if (options.alternative >= n)
      throw Error("there are only " + std::to_string(n) + " completions; there is no completion " +
                  std::to_string(options.alternative) +
                  " (PipelineOptions::alternative counts from 0)");
    r.labeled = r.completion.alternatives[options.alternative].labeled;
  });
  pipeline_detail::mesh_labeled_drawing(r, clock, options);
  return r;
}

namespace pipeline_detail {
void mesh_labeled_drawing(PipelineResult& r, StageClock& clock, const PipelineOptions& options) {
  const Deadline& deadline = clock.deadline();
  clock.run("panels", [&] {
    PanelOptions po;
    po.deadline = deadline;
    r.panels = build_panels(r.labeled, po);
  });
  clock.run("embedding", [&] {
    EmbeddingOptions eo = options.embedding;
    eo.max_triangle_edge /= lift_density(options.surface);
    eo.deadline = deadline;
    r.embedding = embed(r.panels, eo);
  });
  check_triangles(r.embedding.mesh.faces.size(), options.limits, "the embedding");
  TriMesh world = r.embedding.mesh;
  if (options.stop_after == Stage::Final)
    clock.run("surface", [&] {
      SurfaceOptions so = options.surface;
      so.deadline = clock.deadline();
      world = smooth_surface(r.embedding, so, &r.surface);
    });
  check_triangles(world.faces.size(), options.limits, "the mesh");
  r.mesh = world;
  for (Vec3& v : r.mesh.vertices) v = r.prepared.frame.to_output(v);
}
}  // namespace pipeline_detail

}  // namespace smoothsketch
