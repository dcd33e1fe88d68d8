// SPDX-License-Identifier: GPL-3.0-or-later
// Test helpers for the stacked drawings' depth order: the inflation-only lift of the stacked
// spheres fixture, and the check that a lifted mesh keeps the embedding's order at every site.
#pragma once
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <vector>

#include "surface/embedding_fixtures.hpp"
#include "surface/surface_steps.hpp"

namespace smoothsketch::fixtures {

// A small sphere in front of a big one, lifted by the inflation term alone (no order yet).
struct StackedLift {
  Embedding e = stacked_spheres();
  surface::EdgeTable edges = surface::edge_table(e.mesh);
  surface::Patches patches = surface::fold_patches(e, edges);
  surface::LiftResult u = inflation_only(e, edges, patches);

  static surface::LiftResult inflation_only(const Embedding& e, const surface::EdgeTable& edges,
                                            const surface::Patches& patches) {
    surface::LiftOptions li;
    li.inflation_only = true;
    return surface::lift_embedding(e, edges, patches, li);
  }
};

// Every site's vertices keep the embedding's front-to-back order on the lifted surface;
// returns how many ordered pairs were checked.
inline int expect_embedding_order(const Embedding& e, const TriMesh& lifted) {
  std::map<int, std::vector<int>> by_site;
  for (size_t v = 0; v < e.mesh.vertices.size(); ++v)
    by_site[e.vertex_site[v]].push_back(static_cast<int>(v));
  int pairs = 0;
  for (auto& [site, vs] : by_site) {
    std::sort(vs.begin(), vs.end(),
              [&](int a, int b) { return e.mesh.vertices[a][2] > e.mesh.vertices[b][2]; });
    for (size_t i = 0; i + 1 < vs.size(); ++i)
      if (e.mesh.vertices[vs[i]][2] > e.mesh.vertices[vs[i + 1]][2]) {
        ++pairs;
        EXPECT_GT(lifted.vertices[vs[i]][2], lifted.vertices[vs[i + 1]][2]) << "site " << site;
      }
  }
  return pairs;
}

}  // namespace smoothsketch::fixtures
