// The corpus drawings with endpoints complete to the topology tests/data/*/index.json expects.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>

#include "smoothsketch/completion.hpp"
#include "smoothsketch/completion_report.hpp"
#include "test_prepare.hpp"

namespace smoothsketch {
namespace {

struct Case {
  const char* file;
  int genus, components;  // components -1: any
};

Completion run(const std::string& rel, PreparedSketch* prepared = nullptr) {
  const auto sk = testing::load_sketch_json_file(std::string(SMOOTHSKETCH_TEST_DATA) + "/" + rel);
  PreparedSketch ps = testing::prepare_for_test(sk);
  Completion c = complete_drawing(ps);
  if (const char* dir = std::getenv("SMOOTHSKETCH_DUMP_DIR")) {
    std::string name = rel;
    std::replace(name.begin(), name.end(), '/', '_');
    for (size_t k = 0; k < c.alternatives.size(); ++k) {
      std::ofstream(std::string(dir) + "/" + name + "." + std::to_string(k) + ".svg") << completion_svg(ps, c, int(k));
      std::ofstream(std::string(dir) + "/" + name + "." + std::to_string(k) + ".json") << completion_json(ps, c, int(k), name);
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
                         ::testing::Values(Case{"sketches/bean.json", 0, 1}, Case{"sketches/snake.json", 0, 1},
                                           Case{"sketches/leg_front.json", 0, 1},
                                           Case{"sketches/torus_swallowtail.json", 1, 1},
                                           Case{"sketches/two_blobs.json", 0, 2},
                                           Case{"sketches/torus_sphere.json", 1, 2},
                                           Case{"generated/bean.json", 0, 1},
                                           Case{"generated/dumbbell_endon.json", 0, -1}));

TEST(Corpus, TorusObliqueHasAGenusOneAlternative) {
  const Completion c = run("sketches/torus_oblique.json");
  bool torus = false;
  for (const auto& a : c.alternatives) torus |= a.genus == 1 && a.components == 1 && a.euler_characteristic == 0;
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

}  // namespace
}  // namespace smoothsketch
