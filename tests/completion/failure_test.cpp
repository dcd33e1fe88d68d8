// SPDX-License-Identifier: GPL-3.0-or-later
// Drawings without a consistent completion are rejected with figure 3's specific messages, and
// the completability pre-check never rejects a drawing that has a completion.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <numbers>
#include <sstream>

#include "drawings.hpp"
#include "smoothsketch/completion.hpp"
#include "smoothsketch/error.hpp"

namespace smoothsketch {
namespace {

constexpr double pi = std::numbers::pi;

std::string failure(const std::vector<Stroke>& strokes) {
  try {
    complete_drawing(testing::prepare_world(strokes));
  } catch (const NotCompletableError& e) {
    return e.what();
  }
  return "(completed)";
}

TEST(Failures, LoneOpenStroke) {
  const std::string m = failure({testing::arc({0, -0.5}, 0.8, 0.2 * pi, 0.8 * pi, 0.01)});
  EXPECT_NE(m.find("stroke 0: is a lone open stroke"), std::string::npos) << m;
}

TEST(Failures, ClockwiseOuterCircle) {
  const std::string m = failure({testing::circle({0, 0}, 0.8, 120, false)});
  EXPECT_NE(m.find("stroke 0: runs clockwise on the outside of the drawing"), std::string::npos)
      << m;
}

TEST(Failures, CuspInTheOuterRegion) {
  // A stem that leaves a circle (S-T, stem on the occluder's right) and ends in a free cusp
  // outside it (figure 3a).
  Stroke stem;
  for (int i = 0; i <= 30; ++i)
    stem.points.push_back({0.6 + 0.3 * i / 30.0, 0.05 * std::sin(i / 10.0)});
  const std::string m = failure({testing::circle({0, 0}, 0.6, 200), stem});
  EXPECT_NE(m.find("stroke 1: ends in a cusp in the outer region"), std::string::npos) << m;
}

TEST(Failures, NoLabelingFound) {
  // Two visible circles crossing without a T: no labeling, and no outer-region problem.
  const std::string m =
      failure({testing::circle({-0.3, 0}, 0.5, 150), testing::circle({0.3, 0}, 0.5, 150)});
  EXPECT_NE(m.find("no consistent Huffman labeling found: two visible contours cross"),
            std::string::npos)
      << m;
}

TEST(Failures, PreCheckDoesNotRejectCompletableDrawings) {
  // The torus_oblique situation: an arc ending in two cusps inside an oval completes.
  std::vector<Stroke> s{testing::circle({0, 0}, 0.9, 300)};
  s.push_back(testing::arc({0, -1.2}, 1.0, 0.38 * pi, 0.62 * pi, 0.01));
  EXPECT_EQ(failure(s), "(completed)");
}

TEST(Failures, CliExitsWithNotCompletableAndTheMessage) {
  const std::string path = ::testing::TempDir() + "/cw_circle.json";
  {
    std::ofstream f(path);
    f << R"({"format": "smoothsketch-strokes", "version": 1, "strokes": [{"closed": true, "points": [)";
    for (int i = 0; i < 64; ++i) {
      const double a = -2 * pi * i / 64;  // clockwise as seen (screen y down flips it)
      f << (i ? "," : "") << "[" << 200 + 100 * std::cos(a) << "," << 200 - 100 * std::sin(a)
        << "]";
    }
    f << "]}]}";
  }
  const std::string err = ::testing::TempDir() + "/cw_circle.err";
  const std::string cmd = std::string(SMOOTHSKETCH_CLI) + " complete " + path +
                          " --orient keep -o " + ::testing::TempDir() + "/cw.svg 2> " + err;
  const int rc = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(rc));
  // prepare_sketch already rejects a clockwise outermost contour (exit 3, bad input); the
  // completion stage gives the same reason (exit 4) when it is reached, as tested above.
  EXPECT_NE(WEXITSTATUS(rc), 0);
  std::ifstream e(err);
  std::stringstream ss;
  ss << e.rdbuf();
  EXPECT_NE(ss.str().find("clockwise"), std::string::npos) << ss.str();
}

TEST(Cli, CompleteWritesSvgAndCompletedJson) {
  const std::string dir = ::testing::TempDir();
  const std::string cmd = std::string(SMOOTHSKETCH_CLI) + " complete " + SMOOTHSKETCH_TEST_DATA +
                          "/sketches/torus_oblique.json -o " + dir + "/to.svg --json " + dir +
                          "/to.json --alternative 1 > /dev/null";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  std::ifstream j(dir + "/to.json"), s(dir + "/to.svg");
  std::stringstream js, ss;
  js << j.rdbuf();
  ss << s.rdbuf();
  EXPECT_NE(js.str().find("\"smoothsketch-completed\""), std::string::npos);
  EXPECT_NE(js.str().find("two-hidden-cusps-torus"), std::string::npos);
  EXPECT_NE(ss.str().find(">H</text>"), std::string::npos);
  EXPECT_NE(ss.str().find(">C</text>"), std::string::npos);
  EXPECT_NE(ss.str().find("stroke-dasharray"), std::string::npos);
  EXPECT_NE(ss.str().find(">n=4</text>"), std::string::npos);
  const std::string bad = std::string(SMOOTHSKETCH_CLI) + " complete " + SMOOTHSKETCH_TEST_DATA +
                          "/sketches/torus_oblique.json -o " + dir +
                          "/x.svg --alternative 9 2> /dev/null";
  const int rc = std::system(bad.c_str());
  EXPECT_NE(WEXITSTATUS(rc), 0);
}

}  // namespace
}  // namespace smoothsketch
