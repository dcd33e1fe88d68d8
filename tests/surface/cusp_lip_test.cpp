// SPDX-License-Identifier: GPL-3.0-or-later
// The thin lip next to a cusp: its folds keep their own sign in the lift, stand apart in depth
// as the cusp's model has them, and the torus whose hole ends in cusps and T-junctions close
// together smooths without a vertex undone.
#include <gtest/gtest.h>

#include <string>

#include "smoothsketch/pipeline.hpp"
#include "smoothsketch/sketch.hpp"
#include "surface/lift_cusp_lips.hpp"
#include "surface/surface_steps.hpp"

namespace smoothsketch {
namespace {

Embedding embedding_of(const std::string& file) {
  PipelineOptions o;
  o.stop_after = Stage::Embedding;
  o.time_limit_seconds = 300;
  return run_pipeline(read_sketch_file(std::string(SMOOTHSKETCH_TEST_DATA) + "/" + file), o)
      .embedding;
}

// Every fold corner off the planar vertices carries its fold's sign for its face's patch:
// +1 on the fold's front sheet, -1 on its back one (the lip's sheet is the back sheet of the
// visible fold and the front sheet of the hidden one, so both signs meet in its patch).
TEST(CuspLip, FoldCornersCarryTheirFoldsSign) {
  const Embedding e = embedding_of("sketches/bean.json");
  const surface::EdgeTable t = surface::edge_table(e.mesh);
  const surface::Patches p = surface::fold_patches(e, t);
  surface::LiftOptions lo;
  lo.inflation_only = true;
  const surface::LiftResult lift = surface::lift_embedding(e, t, p, lo);
  ASSERT_EQ(lift.fold_sigma.size(), e.mesh.faces.size());
  int checked = 0;
  for (size_t i = 0; i < t.edges.size(); ++i) {
    if (!p.edge_is_fold[i]) continue;
    const auto [f, g] = t.edge_faces[i];
    const bool f_front = e.panels[e.face_panel[f]].sheet < e.panels[e.face_panel[g]].sheet;
    for (int face : {f, g})
      for (int k = 0; k < 3; ++k) {
        const int v = e.mesh.faces[face][k];
        if ((v != t.edges[i][0] && v != t.edges[i][1]) || e.vertex_cluster[v] >= 0) continue;
        EXPECT_EQ(lift.fold_sigma[face][k], (face == f) == f_front ? 1.0 : -1.0) << v;
        ++checked;
      }
  }
  EXPECT_GT(checked, 100);
}

// Along the bean's lip the visible fold is paired with the hidden one beside it, and the depth
// asked of the pair grows with the lip's width like its cube root.
TEST(CuspLip, BeanLipPairsVisibleWithHiddenFold) {
  const Embedding e = embedding_of("sketches/bean.json");
  const surface::EdgeTable t = surface::edge_table(e.mesh);
  const surface::Patches p = surface::fold_patches(e, t);
  surface::CuspLipOptions o;
  o.scale = 0.5;
  const std::vector<surface::PairBound> bounds = surface::cusp_lip_bounds(e, t, p, o);
  ASSERT_GE(bounds.size(), 5u);  // a handful of embedding vertices along a lip ~0.4 long
  const std::vector<bool> hidden =
      surface::hidden_fold_vertices(e, t, p, e.mesh, e.mesh, p.vertex_on_fold);
  for (const surface::PairBound& b : bounds) {
    ASSERT_TRUE(p.vertex_on_fold[b.front] && p.vertex_on_fold[b.back]);
    EXPECT_FALSE(hidden[b.front]);
    EXPECT_TRUE(hidden[b.back]);
    const double w = std::hypot(e.mesh.vertices[b.front][0] - e.mesh.vertices[b.back][0],
                                e.mesh.vertices[b.front][1] - e.mesh.vertices[b.back][1]);
    EXPECT_LE(w, o.max_width * o.scale);
    EXPECT_NEAR(b.min_diff, o.depth_factor * std::cbrt(o.scale * o.scale * 2 * w), 1e-12);
  }
}

// random_torus_02: a cusp and a T-junction a few percent of the drawing apart at each end of
// the hole. With the lip's folds at the neighbours' mean sign (near 0 or reversed there) its
// sheet lay flat against the one in front, and smoothing then subdividing crossed them: 105
// vertices were put back to their remeshed positions.
TEST(CuspLip, TorusHoleEndsSmoothWithoutRevertedVertices) {
  PipelineOptions o;
  o.time_limit_seconds = 300;
  const PipelineResult r = run_pipeline(
      read_sketch_file(std::string(SMOOTHSKETCH_TEST_DATA) + "/real/torus_02.json"), o);
  EXPECT_FALSE(r.surface.fell_back);
  EXPECT_FALSE(r.surface.remesh_failed);
  EXPECT_EQ(r.surface.reverted_vertices, 0);
}

}  // namespace
}  // namespace smoothsketch
