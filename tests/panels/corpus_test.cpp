// SPDX-License-Identifier: GPL-3.0-or-later
// The paneling of every reference completed drawing has the topology docs/design.md derives.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "panels/drawings.hpp"
#include "smoothsketch/panels.hpp"

using namespace smoothsketch;

namespace {
// Independent check (docs/design.md 6.4): chi(M) is the signed count of the points where a generic
// direction g is normal to the contour, +1 where it turns left, -1 where it turns right; no labels.
int morse_euler(const LabeledDrawing& d) {
  const Vec2 g{std::cos(0.3217), std::sin(0.3217)};
  int chi = 0;
  for (const auto& c : d.curves) {
    const size_t n = c.points.size();
    for (size_t k = 0; k < n; ++k) {
      if (std::find(c.cusps.begin(), c.cusps.end(), static_cast<int>(k)) != c.cusps.end()) continue;
      const Vec2 in = c.points[k] - c.points[(k + n - 1) % n],
                 out = c.points[(k + 1) % n] - c.points[k];
      if (dot(in, g) * dot(out, g) < 0) chi += cross(in, out) > 0 ? 1 : -1;
    }
  }
  return chi;
}
}  // namespace

class PanelCorpus : public ::testing::TestWithParam<testdata::CorpusCase> {};

TEST_P(PanelCorpus, TopologyMatchesTheDesignNote) {
  const auto& c = GetParam();
  const PanelComplex pc = build_panels(testdata::load_completed(c.name));
  EXPECT_EQ(pc.euler_characteristic, c.chi);
  EXPECT_EQ(pc.components, c.components);
  EXPECT_EQ(pc.genus, c.genus);
  EXPECT_EQ(morse_euler(testdata::load_completed(c.name)), pc.euler_characteristic);
  int genus = 0, chi = 0;
  for (const ComponentTopology& t : pc.component_topology) {
    genus += t.genus;
    chi += t.euler_characteristic;
  }
  EXPECT_EQ(genus, c.genus);
  EXPECT_EQ(chi, c.chi);
  // chi = V - E + F computed from the parts.
  int F = 0;
  for (const Panel& p : pc.panels) F += pc.faces[p.face].euler;
  EXPECT_EQ(static_cast<int>(pc.clusters.size()) - static_cast<int>(pc.sheet_edges.size()) + F,
            c.chi);
  // Every M-edge over an edge e: n_right(e) + 1 of them.
  std::vector<int> per_edge(pc.edges.size(), 0);
  for (const SheetEdge& se : pc.sheet_edges) ++per_edge[se.edge];
  for (size_t e = 0; e < pc.edges.size(); ++e)
    EXPECT_EQ(per_edge[e], pc.faces[pc.edges[e].right_face].sheets + 1);
}

INSTANTIATE_TEST_SUITE_P(Completed, PanelCorpus, ::testing::ValuesIn(testdata::corpus()),
                         [](const auto& info) { return info.param.name; });
