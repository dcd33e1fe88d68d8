// SPDX-License-Identifier: GPL-3.0-or-later
// Cluster depths keep every stack's order; closed-stroke drawings embed; panel special cases.
#include <gtest/gtest.h>

#include <map>

#include "common/closed_surface.hpp"
#include "panels/drawings.hpp"
#include "smoothsketch/embedding.hpp"
#include "smoothsketch/mesh_topology.hpp"
#include "smoothsketch/self_intersections.hpp"

using namespace smoothsketch;

TEST(ClusterDepths, EveryStackStrictlyOrderedFrontToBack) {
  for (const auto& c : testdata::corpus()) {
    const PanelComplex pc = build_panels(testdata::load_completed(c.name));
    const Embedding e = embed(pc);
    ASSERT_EQ(e.cluster_depth.size(), pc.clusters.size());
    std::map<std::pair<int, int>, double> z;  // (vertex, rank) -> depth
    for (size_t k = 0; k < pc.clusters.size(); ++k)
      z[{pc.clusters[k].vertex, pc.clusters[k].depth_rank}] = e.cluster_depth[k];
    for (const auto& [key, depth] : z) {
      auto behind = z.find({key.first, key.second + 1});
      if (behind != z.end()) {
        // C = 10 x k: the ordering springs win, gaps stay at about their rest length 1.
        EXPECT_GT(depth, behind->second + 0.9) << c.name;
      }
    }
    // Mesh vertices over a cluster carry its depth.
    for (size_t v = 0; v < e.mesh.vertices.size(); ++v)
      if (e.vertex_cluster[v] >= 0) {
        EXPECT_DOUBLE_EQ(e.mesh.vertices[v][2], e.cluster_depth[e.vertex_cluster[v]]);
      }
  }
}

TEST(ClusterDepths, SpringsPullStacksTogetherAndWeakOrderingIsRepaired) {
  const PanelComplex pc = build_panels(testdata::load_completed("torus_sphere"));
  auto link_energy = [&](const std::vector<double>& z) {
    double e = 0;
    for (const SheetEdge& se : pc.sheet_edges)
      e += (z[se.from_cluster] - z[se.to_cluster]) * (z[se.from_cluster] - z[se.to_cluster]);
    return e;
  };
  std::vector<double> ranks(pc.clusters.size());
  for (size_t c = 0; c < pc.clusters.size(); ++c) ranks[c] = -pc.clusters[c].depth_rank;
  const Embedding strong = embed(pc);
  EXPECT_LT(link_energy(strong.cluster_depth), 0.5 * link_energy(ranks));
  // With ordering springs far weaker than the paper's inter-stack ones, the relaxed depths
  // break some stack orders; they are re-sorted, and the embedding is still valid.
  EmbeddingOptions weak;
  weak.ordering_spring = 0.01;
  weak.max_triangle_edge = 0.1;
  const Embedding e = embed(pc, weak);
  EXPECT_GT(e.stacks_resorted, 0);
  std::map<std::pair<int, int>, double> z;
  for (size_t k = 0; k < pc.clusters.size(); ++k)
    z[{pc.clusters[k].vertex, pc.clusters[k].depth_rank}] = e.cluster_depth[k];
  for (const auto& [key, depth] : z) {
    auto behind = z.find({key.first, key.second + 1});
    if (behind != z.end()) {
      EXPECT_GE(depth, behind->second + 0.05);
    }
  }
  const MeshTopology t = mesh_topology(e.mesh);
  EXPECT_TRUE(t.closed() && t.edge_manifold() && t.oriented());
  EXPECT_TRUE(self_intersecting_pairs(e.mesh, 1).empty());
}

TEST(Sphere, TwoPanelsWithIdenticalBoundariesSeparate) {
  const PanelComplex pc =
      build_panels(closed_strokes_as_labeled_drawing({testdata::circle(0, 0, 0.9)}));
  ASSERT_EQ(pc.panels.size(), 2u);
  const Embedding e = embed(pc);
  // Every interior site: the front panel's copy is nearer than the back one's.
  std::map<int, std::array<double, 2>> by_site;
  for (size_t v = 0; v < e.mesh.vertices.size(); ++v)
    if (e.vertex_panel[v] >= 0)
      by_site[e.vertex_site[v]][pc.panels[e.vertex_panel[v]].sheet] = e.mesh.vertices[v][2];
  ASSERT_FALSE(by_site.empty());
  double thickest = 0;
  for (const auto& [site, z] : by_site) {
    EXPECT_GT(z[0], z[1]);
    thickest = std::max(thickest, z[0] - z[1]);
  }
  EXPECT_GT(thickest, 0.5);  // a lens, not a pancake: about the radius
  EXPECT_TRUE(self_intersecting_pairs(e.mesh, 1).empty());
}

namespace {
void expect_good_embedding(const std::vector<std::vector<Vec2>>& strokes, int chi, int components) {
  const PanelComplex pc = build_panels(closed_strokes_as_labeled_drawing(strokes));
  EmbeddingOptions o;
  o.max_triangle_edge = 0.08;
  const Embedding e = embed(pc, o);
  EXPECT_TRUE(
      test_common::is_closed_surface(e.mesh, test_common::euler_characteristic(chi, components)));
  if (mesh_topology(e.mesh).edge_manifold()) {
    EXPECT_TRUE(self_intersecting_pairs(e.mesh, 1).empty());
  }
  // Every point on a stroke carries exactly one fold vertex (the silhouette's); the others
  // over it are sheets passing behind.
  std::map<int, int> folds_at_site;
  for (size_t v = 0; v < e.mesh.vertices.size(); ++v)
    if (e.vertex_edge[v] >= 0 || e.vertex_cluster[v] >= 0)
      folds_at_site[e.vertex_site[v]] += e.vertex_on_fold[v];
  for (const auto& [site, n] : folds_at_site) EXPECT_EQ(n, 1) << "site " << site;
}
}  // namespace

TEST(ClosedStrokeEmbedding, Circle) { expect_good_embedding({testdata::circle(0, 0, 0.9)}, 2, 1); }
TEST(ClosedStrokeEmbedding, FrontTorus) {
  expect_good_embedding({testdata::circle(0, 0, 0.9), testdata::circle(0, 0, 0.4, 32, true)}, 0, 1);
}
TEST(ClosedStrokeEmbedding, TwoDisjointCircles) {
  expect_good_embedding({testdata::circle(-0.5, 0, 0.4), testdata::circle(0.5, 0, 0.4)}, 4, 2);
}
TEST(ClosedStrokeEmbedding, SmallCircleInFrontOfABigOne) {
  expect_good_embedding({testdata::circle(0, 0, 0.9), testdata::circle(0.1, 0, 0.3, 32)}, 4, 2);
}
TEST(ClosedStrokeEmbedding, RingInsideARing) {
  using testdata::circle;
  expect_good_embedding({circle(0, 0, 0.95), circle(0, 0, 0.7, 48, true), circle(0, 0, 0.5),
                         circle(0, 0, 0.25, 32, true)},
                        0, 2);
}

TEST(EmbeddingOptions, FinerResolutionMakesMoreTriangles) {
  const PanelComplex pc =
      build_panels(closed_strokes_as_labeled_drawing({testdata::circle(0, 0, 0.9)}));
  EmbeddingOptions coarse, fine;
  coarse.max_triangle_edge = 0.1;
  fine.max_triangle_edge = 0.03;
  EXPECT_GT(embed(pc, fine).mesh.faces.size(), 3 * embed(pc, coarse).mesh.faces.size());
}
