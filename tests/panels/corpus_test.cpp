// The paneling of every reference completed drawing has the design note's topology.
#include <gtest/gtest.h>

#include "panels/drawings.hpp"
#include "smoothsketch/panels.hpp"

using namespace smoothsketch;

class PanelCorpus : public ::testing::TestWithParam<testdata::CorpusCase> {};

TEST_P(PanelCorpus, TopologyMatchesTheDesignNote) {
  const auto& c = GetParam();
  const PanelComplex pc = build_panels(testdata::load_completed(c.name));
  EXPECT_EQ(pc.euler_characteristic, c.chi);
  EXPECT_EQ(pc.components, c.components);
  EXPECT_EQ(pc.genus, c.genus);
  // chi = V - E + F computed from the parts.
  int F = 0;
  for (const Panel& p : pc.panels) F += pc.faces[p.face].euler;
  EXPECT_EQ(static_cast<int>(pc.clusters.size()) - static_cast<int>(pc.sheet_edges.size()) + F, c.chi);
  // Every M-edge over an edge e: n_right(e) + 1 of them.
  std::vector<int> per_edge(pc.edges.size(), 0);
  for (const SheetEdge& se : pc.sheet_edges) ++per_edge[se.edge];
  for (size_t e = 0; e < pc.edges.size(); ++e)
    EXPECT_EQ(per_edge[e], pc.faces[pc.edges[e].right_face].sheets + 1);
}

INSTANTIATE_TEST_SUITE_P(Completed, PanelCorpus, ::testing::ValuesIn(testdata::corpus()),
                         [](const auto& info) { return info.param.name; });
