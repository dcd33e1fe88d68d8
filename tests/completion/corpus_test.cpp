// SPDX-License-Identifier: GPL-3.0-or-later
// The corpus drawings with endpoints complete to the topology tests/data/*/index.json expects.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>

#include "smoothsketch/completion.hpp"
#include "smoothsketch/completion_report.hpp"
#include "smoothsketch/panels.hpp"
#include "test_prepare.hpp"

namespace smoothsketch {
namespace {

struct Case {
  const char* file;
  int genus, components;  // components -1: any
};

Completion run(const std::string& rel, PreparedSketch* prepared = nullptr) {
  // The real sketch stage (reading, resampling, smoothing, snapping), as the CLI runs it.
  PreparedSketch ps =
      prepare_sketch(read_sketch_file(std::string(SMOOTHSKETCH_TEST_DATA) + "/" + rel));
  Completion c = complete_drawing(ps);
  if (const char* dir = std::getenv("SMOOTHSKETCH_DUMP_DIR")) {
    std::string name = rel;
    std::replace(name.begin(), name.end(), '/', '_');
    for (size_t k = 0; k < c.alternatives.size(); ++k) {
      std::ofstream(std::string(dir) + "/" + name + "." + std::to_string(k) + ".svg")
          << completion_svg(ps, c, int(k));
      std::ofstream(std::string(dir) + "/" + name + "." + std::to_string(k) + ".json")
          << completion_json(ps, c, int(k), name);
    }
  }
  if (prepared) *prepared = ps;
  return c;
}

class CorpusTest : public ::testing::TestWithParam<Case> {};

TEST_P(CorpusTest, DefaultCompletionHasTheExpectedTopology) {
  const Case k = GetParam();
  const Completion c = run(k.file);
  ASSERT_FALSE(c.alternatives.empty());
  const auto& a = c.alternatives[0];
  EXPECT_EQ(a.genus, k.genus) << k.file;
  if (k.components >= 0) {
    EXPECT_EQ(a.components, k.components) << k.file;
  }
}

INSTANTIATE_TEST_SUITE_P(Corpus, CorpusTest,
                         ::testing::Values(Case{"sketches/bean.json", 0, 1},
                                           Case{"sketches/snake.json", 0, 1},
                                           Case{"sketches/leg_front.json", 0, 1},
                                           Case{"sketches/torus_swallowtail.json", 1, 1},
                                           Case{"sketches/two_blobs.json", 0, 2},
                                           Case{"sketches/torus_sphere.json", 1, 2},
                                           Case{"generated/bean.json", 0, 1},
                                           Case{"generated/dumbbell_endon.json", 0, -1}));

TEST(Corpus, TorusObliqueHasAGenusOneAlternative) {
  const Completion c = run("sketches/torus_oblique.json");
  bool torus = false;
  for (const auto& a : c.alternatives)
    torus |= a.genus == 1 && a.components == 1 && a.euler_characteristic == 0;
  EXPECT_TRUE(torus);
  EXPECT_EQ(c.alternatives[0].genus, 0);  // the paper's single cusp-cusp arc ranks first
}

TEST(Corpus, TwoBlobsAlsoOffersTheOneBodyCompletion) {
  const Completion c = run("sketches/two_blobs.json");
  ASSERT_GE(c.alternatives.size(), 2u);
  EXPECT_EQ(c.alternatives[0].components, 2);
  bool one = false;
  for (const auto& a : c.alternatives)
    for (const auto& p : a.paths) one |= p.kind == PathKind::TwoCuspsU && a.components == 1;
  EXPECT_TRUE(one);
}

// docs/design.md section 8: the labels on each curve and the sheet counts of the regions.
struct Trace {
  const char* file;
  std::vector<std::vector<int>> labels_per_curve;  // distinct labels of each curve, sorted
  std::vector<int> sheets;                         // bounded regions with sheets, sorted
};

std::vector<int> distinct(const std::vector<int>& v) {
  std::vector<int> d = v;
  std::sort(d.begin(), d.end());
  d.erase(std::unique(d.begin(), d.end()), d.end());
  return d;
}

class Section8 : public ::testing::TestWithParam<Trace> {};

TEST_P(Section8, LabelsAndSheetsMatchTheDesignNote) {
  const Trace t = GetParam();
  const Completion c = run(t.file);
  const auto& a = c.alternatives[0];
  std::vector<std::vector<int>> labels;
  for (const auto& curve : a.labeled.curves) labels.push_back(distinct(curve.label));
  std::sort(labels.begin(), labels.end());
  auto want = t.labels_per_curve;
  std::sort(want.begin(), want.end());
  EXPECT_EQ(labels, want);
  std::vector<int> sheets;
  for (const auto& f : a.faces)
    if (f.sheets > 0) sheets.push_back(f.sheets);
  std::sort(sheets.begin(), sheets.end());
  EXPECT_EQ(sheets, t.sheets);
}

INSTANTIATE_TEST_SUITE_P(
    HandMade, Section8,
    ::testing::Values(Trace{"sketches/bean.json", {{0, 1, 2}}, {2, 4}},
                      Trace{"sketches/snake.json", {{0, 2}}, {2, 2, 2, 4}},
                      Trace{"sketches/leg_front.json", {{0, 2}, {0, 1}}, {2, 2, 4}},
                      Trace{"sketches/torus_swallowtail.json", {{0}, {0, 1, 2}}, {2, 4, 4}},
                      Trace{"sketches/two_blobs.json", {{0}, {0, 2}}, {2, 2, 4}}));

}  // namespace
}  // namespace smoothsketch

namespace smoothsketch {
namespace {

// The paneling stage (build_panels, its own exact arrangement) agrees with the completion's
// Morse chi and component count on every alternative of every corpus drawing.
TEST(Corpus, PanelingAgreesWithTheCompletionsTopology) {
  for (const char* f :
       {"sketches/bean.json", "sketches/snake.json", "sketches/leg_front.json",
        "sketches/torus_oblique.json", "sketches/torus_swallowtail.json", "sketches/two_blobs.json",
        "sketches/torus_sphere.json", "generated/bean.json", "generated/dumbbell_endon.json"}) {
    PreparedSketch ps;
    const Completion c = run(f, &ps);
    for (size_t k = 0; k < c.alternatives.size(); ++k) {
      const auto& a = c.alternatives[k];
      // Generic placement: no hidden path passes through another endpoint.
      for (const auto& p : a.paths)
        for (size_t e = 0; e < ps.endpoints.size(); ++e) {
          if (static_cast<int>(e) == p.from_endpoint || static_cast<int>(e) == p.to_endpoint)
            continue;
          double d = 1e300;
          for (Vec2 q : p.points) d = std::min(d, norm(q - ps.endpoints[e].position));
          EXPECT_GT(d, 0.003) << f << " alternative " << k << " endpoint " << e;
        }
      const PanelComplex pc = build_panels(a.labeled);
      EXPECT_EQ(pc.euler_characteristic, a.euler_characteristic) << f << " alternative " << k;
      EXPECT_EQ(pc.components, a.components) << f << " alternative " << k;
    }
  }
}

}  // namespace
}  // namespace smoothsketch

namespace smoothsketch {
namespace {

// Fig. 9 / docs/design.md 7.3: a cusp-cusp arc lies on the side its cusps' hidden branches leave
// to (each stroke's left). torus_oblique: above its visible arc; leg_front: the leg's arc hangs
// down between the leg's sides, above the body's hidden arc (section 8).
TEST(Corpus, CuspCuspArcsLieOnTheStrokesLeft) {
  PreparedSketch ps;
  const Completion c = run("sketches/torus_oblique.json", &ps);
  const auto& path = c.alternatives[0].paths[0];
  ASSERT_EQ(path.kind, PathKind::Arc);
  const auto& arc = ps.strokes[ps.endpoints[path.from_endpoint].stroke].points;
  EXPECT_GT(path.points[path.points.size() / 2].y, arc[arc.size() / 2].y);

  PreparedSketch leg;
  const Completion l = run("sketches/leg_front.json", &leg);
  const HiddenPath *cc = nullptr, *tt = nullptr;
  for (const auto& p : l.alternatives[0].paths)
    (leg.endpoints[p.from_endpoint].kind == EndpointKind::Cusp ? cc : tt) = &p;
  ASSERT_TRUE(cc && tt);
  const double cusp_y = leg.endpoints[cc->from_endpoint].position.y;
  const double low = cc->points[cc->points.size() / 2].y;
  EXPECT_LT(low, cusp_y);                               // hangs down from the cusps
  EXPECT_GT(low, tt->points[tt->points.size() / 2].y);  // and stays above the body's arc
}

}  // namespace
}  // namespace smoothsketch
