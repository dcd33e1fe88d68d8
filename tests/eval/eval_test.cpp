// SPDX-License-Identifier: GPL-3.0-or-later
// The fit report agrees with the independent checker (numbers stored from sketcheval.py on
// fixed meshes in tests/data/eval), and the mesh reader / renderer work.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "smoothsketch/error.hpp"
#include "smoothsketch/eval.hpp"
#include "smoothsketch/mesh_io.hpp"

namespace smoothsketch {
namespace {

const std::string kData = SMOOTHSKETCH_TEST_DATA;

nlohmann::json expected() {
  std::ifstream in(kData + "/eval/checker_expected.json");
  return nlohmann::json::parse(in)["cases"];
}

void expect_distance_close(const DistanceStats& mine, const nlohmann::json& theirs,
                           const std::string& what) {
  ASSERT_TRUE(mine.valid) << what;
  for (auto [name, value] : {std::pair{"mean", mine.mean}, {"p95", mine.p95}, {"max", mine.max}}) {
    const double t = theirs[name].get<double>();
    EXPECT_TRUE(std::abs(value - t) <= 5e-4 || std::abs(value - t) <= 0.1 * std::abs(t))
        << what << " " << name << ": ours " << value << ", checker " << t;
  }
}

TEST(FitReport, AgreesWithTheChecker) {
  const auto cases = expected();
  ASSERT_GE(cases.size(), 4u);
  for (const auto& [name, c] : cases.items()) {
    SCOPED_TRACE(name);
    const Sketch sketch = load_sketch_for_eval(kData + "/" + c["sketch"].get<std::string>());
    const TriMesh mesh = read_mesh(kData + "/" + c["mesh"].get<std::string>());
    const FitReport r = evaluate_fit(sketch, mesh);
    EXPECT_NEAR(r.iou, c["iou"].get<double>(), 0.005);
    expect_distance_close(r.drawing_to_mesh, c["drawing_to_mesh"], "drawing->mesh");
    expect_distance_close(r.mesh_to_drawing, c["mesh_to_drawing"], "mesh->drawing");
    EXPECT_NEAR(r.dihedral_p99, c["dihedral_p99"].get<double>(), 0.1);
    EXPECT_NEAR(r.roundness, c["roundness"].get<double>(), 0.02);
    EXPECT_EQ(r.self_intersections, c["selfx"].get<int>());
    EXPECT_TRUE(r.topology.closed());
  }
}

TEST(FitReport, OccludedContourDoesNotCount) {
  // Without occlusion the big sphere's contour behind the small one would be far from every
  // stroke... it is not: the hidden part is excluded, the small circle's contour is visible.
  const Sketch sketch = load_sketch_for_eval(kData + "/eval/stacked_sketch.json");
  const FitReport r = evaluate_fit(sketch, read_mesh(kData + "/eval/stacked.obj"));
  EXPECT_EQ(r.topology.components, 2);
  EXPECT_LT(r.mesh_to_drawing.max, 0.002);
  EXPECT_LT(r.drawing_to_mesh.max, 0.002);
}

TEST(FitReport, WrongMeshScoresBadly) {
  const Sketch sketch = load_sketch_for_eval(kData + "/sketches/torus_front.json");
  const FitReport r = evaluate_fit(sketch, read_mesh(kData + "/eval/circle_sphere.obj"));
  EXPECT_LT(r.iou, 0.5);
  EXPECT_GT(r.drawing_to_mesh.p95, 0.05);
  EXPECT_DOUBLE_EQ(fit_report_json(r).at("silhouette").at("iou").get<double>(), r.iou);
}

TEST(MeshReader, ObjAndBinaryPlyAgree) {
  const TriMesh obj = read_mesh(kData + "/eval/circle_sphere.obj");
  EXPECT_EQ(obj.faces.size(), 2208u);  // 48 x 24 UV sphere
  const std::string tmp = testing::TempDir() + "/rt.ply";
  write_mesh(obj, tmp);  // binary PLY
  const TriMesh ply = read_mesh(tmp);
  ASSERT_EQ(ply.faces, obj.faces);
  ASSERT_EQ(ply.vertices.size(), obj.vertices.size());
  for (size_t i = 0; i < obj.vertices.size(); ++i)
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(ply.vertices[i][c], obj.vertices[i][c], 1e-3);
  // ASCII PLY with a quad, fanned into two triangles.
  const std::string ascii = testing::TempDir() + "/quad.ply";
  std::ofstream(ascii) << "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty "
                          "float y\nproperty float z\n"
                          "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 "
                          "0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n";
  const TriMesh q = read_mesh(ascii);
  EXPECT_EQ(q.faces.size(), 2u);
  EXPECT_EQ(q.faces[1], (Tri{0, 2, 3}));
}

TEST(MeshReader, ErrorsNameTheFile) {
  EXPECT_THROW(read_mesh("/nonexistent/x.obj"), IoError);
  const std::string bad = testing::TempDir() + "/bad.obj";
  std::ofstream(bad) << "v 0 0 0\nv 1 0 0\nf 1 2 7\n";
  try {
    read_mesh(bad);
    FAIL();
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.obj"), std::string::npos);
  }
}

TEST(Render, WritesTwoViewsSideBySide) {
  const std::string out = testing::TempDir() + "/r.png";
  const Sketch sketch = load_sketch_for_eval(kData + "/sketches/circle.json");
  render_png(read_mesh(kData + "/eval/circle_sphere.obj"), &sketch, out, 128);
  std::ifstream in(out, std::ios::binary);
  std::string head(24, '\0');
  in.read(head.data(), 24);
  EXPECT_EQ(head.substr(1, 3), "PNG");
  auto be32 = [&](int at) {
    return (unsigned(uint8_t(head[at])) << 24) | (unsigned(uint8_t(head[at + 1])) << 16) |
           (unsigned(uint8_t(head[at + 2])) << 8) | unsigned(uint8_t(head[at + 3]));
  };
  EXPECT_EQ(be32(16), 256u);  // width: two 128 px views
  EXPECT_EQ(be32(20), 128u);
}

// When the checker and its Python are present, run it live on one mesh as well.
TEST(FitReport, LiveCheckerWhenAvailable) {
  const std::string checker =
      std::string(SMOOTHSKETCH_SHARED_DIR) + "/tools/sketcheval/sketcheval.py";
  if (!std::filesystem::exists(checker) || !std::filesystem::exists("/usr/bin/python3"))
    GTEST_SKIP() << "no checker";
  const std::string out = testing::TempDir() + "/live.json";
  const std::string cmd = "/usr/bin/python3 " + checker + " " + kData + "/sketches/circle.json " +
                          kData + "/eval/circle_offset.ply --no-selfx --json " + out +
                          " > /dev/null 2>&1";
  if (std::system(cmd.c_str()) != 0) GTEST_SKIP() << "checker did not run";
  std::ifstream in(out);
  const auto j = nlohmann::json::parse(in);
  const FitReport r = evaluate_fit(load_sketch_for_eval(kData + "/sketches/circle.json"),
                                   read_mesh(kData + "/eval/circle_offset.ply"));
  EXPECT_NEAR(r.iou, j["silhouette"]["iou"].get<double>(), 0.005);
  expect_distance_close(r.drawing_to_mesh, j["contours"]["drawing_to_mesh"], "drawing->mesh");
  expect_distance_close(r.mesh_to_drawing, j["contours"]["mesh_to_drawing"], "mesh->drawing");
}

}  // namespace
}  // namespace smoothsketch
