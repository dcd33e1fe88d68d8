// SPDX-License-Identifier: GPL-3.0-or-later
// The embedding of every reference completed drawing is a closed, manifold, outward oriented,
// self-intersection-free mesh of the right topology whose folds project onto the drawing.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "panels/drawings.hpp"
#include "smoothsketch/embedding.hpp"
#include "smoothsketch/mesh_topology.hpp"
#include "smoothsketch/pipeline.hpp"
#include "smoothsketch/self_intersections.hpp"
#include "smoothsketch/sketch.hpp"

using namespace smoothsketch;

namespace {
double distance_to_segment(Vec2 p, Vec2 a, Vec2 b) {
  const Vec2 ab = b - a;
  const double t = std::clamp(dot(p - a, ab) / dot(ab, ab), 0.0, 1.0);
  return norm(a + t * ab - p);
}
double distance_to_drawing(Vec2 p, const LabeledDrawing& d) {
  double best = INFINITY;
  for (const auto& c : d.curves)
    for (size_t i = 0; i < c.points.size(); ++i)
      best =
          std::min(best, distance_to_segment(p, c.points[i], c.points[(i + 1) % c.points.size()]));
  return best;
}
}  // namespace

class EmbeddingCorpus : public ::testing::TestWithParam<testdata::CorpusCase> {};

TEST_P(EmbeddingCorpus, ClosedManifoldOutwardEmbeddingOfTheRightTopology) {
  const auto& c = GetParam();
  const LabeledDrawing drawing = testdata::load_completed(c.name);
  const PanelComplex pc = build_panels(drawing);
  const Embedding e = embed(pc);
  const MeshTopology t = mesh_topology(e.mesh);
  EXPECT_TRUE(t.closed()) << t.boundary_edges << " boundary edges";
  EXPECT_TRUE(t.edge_manifold()) << t.nonmanifold_edges << " non-manifold edges";
  EXPECT_TRUE(t.oriented()) << t.misoriented_edges << " misoriented edges";
  EXPECT_GT(t.signed_volume, 0);
  EXPECT_EQ(t.euler_characteristic, c.chi);
  EXPECT_EQ(t.euler_characteristic, pc.euler_characteristic);
  EXPECT_EQ(t.components, c.components);
  EXPECT_EQ(e.genus, c.genus);
  EXPECT_TRUE(e.spring_converged);
  EXPECT_EQ(e.stacks_resorted, 0);
  if (t.edge_manifold()) {
    EXPECT_TRUE(self_intersecting_pairs(e.mesh, 5).empty());
  }
  // Per-vertex records line up with the mesh.
  const size_t nv = e.mesh.vertices.size();
  ASSERT_EQ(e.vertex_site.size(), nv);
  ASSERT_EQ(e.vertex_on_fold.size(), nv);
  ASSERT_EQ(e.face_panel.size(), e.mesh.faces.size());
  // The panels of a stack reuse one planar triangulation: same triangles over the same sites.
  std::vector<std::vector<std::array<int, 3>>> panel_sites(pc.panels.size());
  for (size_t f = 0; f < e.mesh.faces.size(); ++f) {
    std::array<int, 3> sites;
    for (int j = 0; j < 3; ++j) sites[j] = e.vertex_site[e.mesh.faces[f][j]];
    std::sort(sites.begin(), sites.end());
    panel_sites[e.face_panel[f]].push_back(sites);
  }
  for (size_t p = 0; p < pc.panels.size(); ++p) {
    const int first = pc.face_first_panel[pc.panels[p].face];
    EXPECT_EQ(panel_sites[p], panel_sites[first]) << "panel " << p;
    EXPECT_FALSE(panel_sites[p].empty());
  }
  // Folds project onto the drawing, and every drawing point is on a fold: within the
  // tolerance the contours were thinned by (every mesh edge with both ends on the drawing runs
  // along it: the others were split).
  const double tol =
      EmbeddingOptions{}.contour_tolerance * EmbeddingOptions{}.max_triangle_edge + 1e-9;
  for (size_t v = 0; v < nv; ++v)
    if (e.vertex_on_fold[v]) {
      EXPECT_LT(distance_to_drawing({e.mesh.vertices[v][0], e.mesh.vertices[v][1]}, drawing), tol);
    }
  std::vector<std::array<Vec2, 2>> fold_edges;
  for (const Tri& f : e.mesh.faces)
    for (int j = 0; j < 3; ++j) {
      const int a = f[j], b = f[(j + 1) % 3];
      if (e.vertex_on_fold[a] && e.vertex_on_fold[b])
        fold_edges.push_back({Vec2{e.mesh.vertices[a][0], e.mesh.vertices[a][1]},
                              Vec2{e.mesh.vertices[b][0], e.mesh.vertices[b][1]}});
    }
  for (const auto& curve : drawing.curves)
    for (Vec2 p : curve.points) {
      double best = INFINITY;
      for (const auto& s : fold_edges) best = std::min(best, distance_to_segment(p, s[0], s[1]));
      EXPECT_LT(best, tol);
    }
}

// With thinning off, every drawing point is a fold vertex; with it, no more (these reference
// drawings are sparse already; see DensePenSamplesAreThinned for a drawn one).
TEST_P(EmbeddingCorpus, UnthinnedContoursKeepEveryDrawingPoint) {
  const LabeledDrawing drawing = testdata::load_completed(GetParam().name);
  const PanelComplex pc = build_panels(drawing);
  EmbeddingOptions o;
  o.contour_tolerance = 0;
  const Embedding e = embed(pc, o);
  EXPECT_TRUE(mesh_topology(e.mesh).closed());
  std::vector<Vec2> folds;
  for (size_t v = 0; v < e.mesh.vertices.size(); ++v)
    if (e.vertex_on_fold[v]) folds.push_back({e.mesh.vertices[v][0], e.mesh.vertices[v][1]});
  const Embedding thinned = embed(pc);
  const auto on_fold = [](const Embedding& x) {
    return std::count(x.vertex_on_fold.begin(), x.vertex_on_fold.end(), true);
  };
  EXPECT_LE(on_fold(thinned), on_fold(e));
  for (const auto& curve : drawing.curves)
    for (Vec2 p : curve.points) {
      double best = INFINITY;
      for (Vec2 q : folds) best = std::min(best, norm(p - q));
      EXPECT_LT(best, 1e-9);
    }
}

// A drawing as a pen gives it (bean.json: a sample every few pixels): the thinned contours
// mesh into markedly fewer triangles at the pipeline's density.
TEST(EmbeddingThinning, DensePenSamplesAreThinned) {
  const Sketch bean = read_sketch_file(std::string(SMOOTHSKETCH_TEST_DATA) + "/sketches/bean.json");
  PipelineOptions o;
  o.stop_after = Stage::Embedding;
  const size_t thinned = run_pipeline(bean, o).embedding.mesh.faces.size();
  o.embedding.contour_tolerance = 0;
  const size_t as_drawn = run_pipeline(bean, o).embedding.mesh.faces.size();
  EXPECT_LT(static_cast<double>(thinned), 0.8 * static_cast<double>(as_drawn))
      << thinned << " vs " << as_drawn;
}

INSTANTIATE_TEST_SUITE_P(Completed, EmbeddingCorpus, ::testing::ValuesIn(testdata::corpus()),
                         [](const auto& info) { return info.param.name; });
