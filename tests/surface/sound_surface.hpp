// SPDX-License-Identifier: GPL-3.0-or-later
// Test helper: a pipeline's mesh is a closed, oriented, manifold surface of the expected
// topology, got without falling back or undoing its smoothing anywhere.
#pragma once
#include <gtest/gtest.h>

#include "smoothsketch/mesh_topology.hpp"
#include "smoothsketch/pipeline.hpp"

namespace smoothsketch::fixtures {

inline void expect_sound_surface(const PipelineResult& r, int genus, int components) {
  const MeshTopology t = mesh_topology(r.mesh);
  ASSERT_TRUE(t.closed() && t.edge_manifold() && t.oriented());
  EXPECT_EQ(t.genus, genus);
  EXPECT_EQ(t.components, components);
  EXPECT_FALSE(r.surface.fell_back);
  EXPECT_EQ(r.surface.reverted_vertices, 0);
}

}  // namespace smoothsketch::fixtures
