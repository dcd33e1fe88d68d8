// Endpoint classification on the bundled corpus must match the expected counts.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "test_util.hpp"

using namespace smoothsketch;
using sketch_test::data_path;

namespace {

struct Counts {
  int t = 0, c = 0;
};

Counts classify(const std::string& path) {
  const PreparedSketch p = prepare_sketch(read_sketch_file(path));
  Counts n;
  for (const Endpoint& e : p.endpoints) (e.kind == EndpointKind::TJunction ? n.t : n.c)++;
  return n;
}

void check_index(const std::string& dir, const std::string& list_key) {
  const auto index = nlohmann::json::parse(sketch_test::slurp(data_path(dir + "/index.json")));
  int checked = 0;
  for (const auto& e : index.at(list_key)) {
    std::string rel = e.at("sketch").get<std::string>();
    const std::string path = data_path(dir + "/" + rel);
    if (rel.rfind("generated/", 0) == 0) continue;  // checked from the generated index
    SCOPED_TRACE(path);
    Counts n;
    ASSERT_NO_THROW(n = classify(path));
    EXPECT_EQ(n.t, e.at("tjunctions").get<int>());
    EXPECT_EQ(n.c, e.at("cusps").get<int>());
    ++checked;
  }
  EXPECT_GT(checked, 5);
}

}  // namespace

TEST(Corpus, SketchesIndexEndpointCounts) { check_index("sketches", "sketches"); }
TEST(Corpus, GeneratedIndexEndpointCounts) { check_index("generated", "shapes"); }

TEST(Corpus, TorusObliqueHasTwoCusps) {
  const Counts n = classify(data_path("sketches/torus_oblique.json"));
  EXPECT_EQ(n.t, 0);
  EXPECT_EQ(n.c, 2);
}
