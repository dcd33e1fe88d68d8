// Which folds are the drawing and which are guessed: on the bean, a fold vertex is hidden
// exactly where another sheet of the embedding lies in front of it.
#include <gtest/gtest.h>

#include <map>
#include <string>

#include "smoothsketch/pipeline.hpp"
#include "smoothsketch/sketch.hpp"
#include "surface/surface_steps.hpp"

namespace smoothsketch {
namespace {

TEST(FoldVisibility, BeanHiddenFoldsAreThoseWithASheetInFront) {
  PipelineOptions o;
  o.stop_after = Stage::Embedding;
  o.time_limit_seconds = 300;
  const Embedding e =
      run_pipeline(read_sketch_file(std::string(SMOOTHSKETCH_TEST_DATA) + "/sketches/bean.json"), o)
          .embedding;
  const surface::EdgeTable t = surface::edge_table(e.mesh);
  const surface::Patches p = surface::fold_patches(e, t);
  const std::vector<bool> hidden =
      surface::hidden_fold_vertices(e, t, p, e.mesh, e.mesh, p.vertex_on_fold);
  std::map<int, double> front_z;  // per site: the front-most embedding depth
  for (size_t v = 0; v < e.mesh.vertices.size(); ++v) {
    auto [it, fresh] = front_z.emplace(e.vertex_site[v], e.mesh.vertices[v][2]);
    if (!fresh) it->second = std::max(it->second, e.mesh.vertices[v][2]);
  }
  int n_hidden = 0, n_visible = 0;
  for (size_t v = 0; v < e.mesh.vertices.size(); ++v) {
    if (!p.vertex_on_fold[v] || e.vertex_cluster[v] >= 0) continue;  // cusps, T: both kinds
    const bool covered = front_z[e.vertex_site[v]] > e.mesh.vertices[v][2] + 1e-9;
    EXPECT_EQ(hidden[v], covered) << v;
    (hidden[v] ? n_hidden : n_visible)++;
  }
  EXPECT_GT(n_hidden, 10);  // from the cusp behind the front lobe to the T-junction
  EXPECT_GT(n_visible, 2 * n_hidden);
  // Only the visible ones are held to the drawing.
  const surface::MoveMask mask = surface::folds_z_only(p.vertex_on_fold, hidden);
  for (size_t v = 0; v < e.mesh.vertices.size(); ++v)
    if (p.vertex_on_fold[v]) {
      EXPECT_EQ(mask.free[v][0], hidden[v]);
      EXPECT_TRUE(mask.free[v][2]);
    }
}

}  // namespace
}  // namespace smoothsketch
