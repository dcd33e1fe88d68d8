// SPDX-License-Identifier: GPL-3.0-or-later
// SVG versions of the corpus (tests/sketch/svg/): the paths render onto exactly the JSON
// coordinates, and classification is the same; basic shapes and curves prepare cleanly.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "test_util.hpp"

using namespace smoothsketch;
using sketch_test::data_path;

namespace {

std::string svg_path(const std::string& name) {
  return std::string(SMOOTHSKETCH_SOURCE_DIR) + "/tests/sketch/svg/" + name;
}

double world_area(const std::vector<Vec2>& p) {
  double a = 0;
  for (std::size_t i = 0; i < p.size(); ++i) a += cross(p[i], p[(i + 1) % p.size()]);
  return a / 2;
}

}  // namespace

TEST(SvgCorpus, PathsRenderOntoTheJsonCoordinatesAndClassifyAlike) {
  const auto index = nlohmann::json::parse(sketch_test::slurp(data_path("sketches/index.json")));
  for (const char* name :
       {"bean", "snake", "leg_front", "torus_swallowtail", "two_blobs", "torus_sphere"}) {
    SCOPED_TRACE(name);
    const Sketch j = read_sketch_file(data_path(std::string("sketches/") + name + ".json"));
    const Sketch s = read_sketch_file(svg_path(std::string(name) + ".svg"));
    ASSERT_EQ(s.strokes.size(), j.strokes.size());
    for (std::size_t k = 0; k < j.strokes.size(); ++k) {
      EXPECT_EQ(s.strokes[k].closed, j.strokes[k].closed);
      ASSERT_EQ(s.strokes[k].points.size(), j.strokes[k].points.size());
      for (std::size_t i = 0; i < j.strokes[k].points.size(); ++i) {
        EXPECT_NEAR(s.strokes[k].points[i].x, j.strokes[k].points[i].x, 1e-5);
        EXPECT_NEAR(s.strokes[k].points[i].y, j.strokes[k].points[i].y, 1e-5);
      }
    }
    int t = 0, c = 0;
    for (const Endpoint& e : prepare_sketch(s).endpoints)
      (e.kind == EndpointKind::TJunction ? t : c)++;
    for (const auto& e : index.at("sketches"))
      if (e.at("sketch") == std::string(name) + ".json") {
        EXPECT_EQ(t, e.at("tjunctions").get<int>());
        EXPECT_EQ(c, e.at("cusps").get<int>());
      }
  }
}

TEST(SvgCorpus, TorusFromBasicShapesIsOrientedByNesting) {
  const PreparedSketch p = prepare_sketch(read_sketch_file(svg_path("torus_front_shapes.svg")));
  ASSERT_EQ(p.strokes.size(), 2u);
  EXPECT_TRUE(p.endpoints.empty());
  EXPECT_GT(world_area(p.strokes[0].points), 0);  // outer counter-clockwise
  EXPECT_LT(world_area(p.strokes[1].points), 0);  // hole clockwise
  // Outer circle r = 150 px fills the frame: world radius 1.
  EXPECT_NEAR(world_area(p.strokes[0].points), M_PI, 0.01);
  EXPECT_NEAR(-world_area(p.strokes[1].points), M_PI * 0.4 * (50.0 / 150), 0.01);
}

TEST(SvgCorpus, CurvedBlobPrepares) {
  const Sketch s = read_sketch_file(svg_path("curves_blob.svg"));
  ASSERT_EQ(s.strokes.size(), 1u);
  // viewBox 200x200 into 600x400, meet: scale 2, xMin: no horizontal offset; (-100,-100) -> (0,0).
  EXPECT_NEAR(s.strokes[0].points[0].x, (80 + 100) * 2, 1e-9);
  EXPECT_NEAR(s.strokes[0].points[0].y, (0 + 100) * 2, 1e-9);
  const PreparedSketch p = prepare_sketch(s);
  EXPECT_TRUE(p.endpoints.empty());
  EXPECT_GT(world_area(p.strokes[0].points), 1.5);
}
