// SPDX-License-Identifier: GPL-3.0-or-later
// Endpoint classification on the bundled corpus must match the expected counts.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "test_util.hpp"

using namespace smoothsketch;
using sketch_test::data_path;

namespace {

struct Counts {
  int t = 0, c = 0;
};

// Classifies, and checks the interface every later stage relies on: T points exactly on an
// occluder vertex and at most tol from where the stroke ended; unit tangents.
Counts classify(const std::string& path) {
  const Sketch s = read_sketch_file(path);
  const PreparedSketch p = prepare_sketch(s);
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
  for (const Stroke& st : s.strokes)
    for (Vec2 v : st.points) {
      const Vec2 w = p.frame.to_world(v);
      x0 = std::min(x0, w.x);
      x1 = std::max(x1, w.x);
      y0 = std::min(y0, w.y);
      y1 = std::max(y1, w.y);
    }
  const double tol = 0.01 * std::hypot(x1 - x0, y1 - y0);
  EXPECT_EQ(p.source_stroke.size(), p.strokes.size());
  Counts n;
  for (const Endpoint& e : p.endpoints) {
    (e.kind == EndpointKind::TJunction ? n.t : n.c)++;
    EXPECT_NEAR(norm(e.tangent), 1.0, 1e-9);
    const auto& stem = p.strokes[e.stroke].points;
    EXPECT_EQ(e.position, e.is_start ? stem.front() : stem.back());
    const auto& input = s.strokes[p.source_stroke[e.stroke]].points;
    const Vec2 drawn = p.frame.to_world(e.is_start ? input.front() : input.back());
    if (e.kind == EndpointKind::TJunction) {
      EXPECT_GE(e.occluder, 0);
      EXPECT_GE(e.occluder_point, 0);
      if (e.occluder < 0 || e.occluder_point < 0) continue;
      EXPECT_EQ(p.strokes[e.occluder].points.at(e.occluder_point), e.position);
      EXPECT_LE(norm(drawn - e.position), tol * 1.001);
    } else {
      EXPECT_EQ(e.occluder, -1);
      EXPECT_LT(norm(drawn - e.position), 1e-9);  // cusps do not move
    }
  }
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
