// SPDX-License-Identifier: GPL-3.0-or-later
// Valid but extreme drawings are meshed like their tame twin, or answered with a limit
// message (exit 5) - never a crash or another error. Big inputs are generated here at run time.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "cli/cli_runner.hpp"

namespace fs = std::filesystem;
using namespace smoothsketch;
using namespace smoothsketch::testing;

namespace {

const fs::path kExtreme = fs::path(SMOOTHSKETCH_TEST_DATA) / "extreme";

struct Box {
  double lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
  double size(int k) const { return hi[k] - lo[k]; }
};

struct Meshed {
  CliResult run;
  nlohmann::json report;
  Box box;
};

Meshed mesh_file(const fs::path& input, std::vector<std::string> extra = {}) {
  TempDir dir("extreme");
  std::vector<std::string> args = {"mesh",     input.string(),
                                   "-o",       (dir / "m.obj").string(),
                                   "--report", (dir / "r.json").string()};
  args.insert(args.end(), extra.begin(), extra.end());
  Meshed m;
  m.run = run_cli(args);
  if (m.run.exit_code == 0) {
    m.report = nlohmann::json::parse(slurp(dir / "r.json"));
    for (const auto& v : obj_vertices(dir / "m.obj"))
      for (int k = 0; k < 3; ++k) {
        m.box.lo[k] = std::min(m.box.lo[k], v[k]);
        m.box.hi[k] = std::max(m.box.hi[k], v[k]);
      }
  } else {
    EXPECT_TRUE(list_files(dir.path()).empty()) << "a failed run left files behind";
  }
  return m;
}

void write_circle(const fs::path& p, double c, double r, std::size_t n) {
  write_circle_json(p, c, r, n);
}

class Extreme : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { tame_ = new Meshed(mesh_file(kExtreme / "circle-tame.json")); }
  static void TearDownTestSuite() { delete tame_; }
  void SetUp() override {
    // The tame twin may itself hit the time limit while a stage is slow; the extreme inputs
    // must then still end in a result or a limit message, never a crash.
    ASSERT_TRUE(tame_->run.exit_code == 0 || tame_->run.exit_code == 5) << tame_->run.err;
  }
  // `scale`: the extreme drawing's size over the tame one's.
  static void expect_twin(const Meshed& m, double scale, const std::string& what) {
    ASSERT_EQ(m.run.signal, 0) << what << " crashed: " << m.run.err;
    if (m.run.exit_code == 5) {
      EXPECT_TRUE(contains_ci(m.run.err, "limit")) << what << ": " << m.run.err;
      return;
    }
    ASSERT_EQ(m.run.exit_code, 0) << what << " neither meshed nor hit a limit: " << m.run.err;
    EXPECT_EQ(m.report["closed"], true) << what;
    EXPECT_EQ(m.report["edge_manifold"], true) << what;
    for (int k = 0; k < 3; ++k)
      EXPECT_TRUE(std::isfinite(m.box.lo[k]) && std::isfinite(m.box.hi[k]))
          << what << " axis " << k;
    if (tame_->run.exit_code != 0) return;  // nothing to compare with
    for (const char* key : {"closed", "edge_manifold", "oriented", "genus", "components"})
      EXPECT_EQ(m.report[key], tame_->report[key]) << what << ": " << key;
    for (int k = 0; k < 3; ++k)
      EXPECT_NEAR(m.box.size(k) / scale, tame_->box.size(k), 0.02 * tame_->box.size(0))
          << what << " axis " << k;
  }
  static Meshed* tame_;
};
Meshed* Extreme::tame_ = nullptr;

TEST_F(Extreme, CoordinatesNear1e308) {
  expect_twin(mesh_file(kExtreme / "circle-near-1e308.json"), 1e305, "circle near 1e308");
}

TEST_F(Extreme, CoordinatesNear1e300Small) {
  expect_twin(mesh_file(kExtreme / "circle-near-1e-300.json"), 5e-303, "circle near 1e-300");
}

TEST_F(Extreme, ThousandTimesLargerAndSmaller) {
  TempDir dir("scaled");
  write_circle(dir / "big.json", 240e3, 200e3, 64);
  write_circle(dir / "small.json", 0.24, 0.2, 64);
  expect_twin(mesh_file(dir / "big.json"), 1000, "1000x larger");
  expect_twin(mesh_file(dir / "small.json"), 1e-3, "1000x smaller");
}

TEST_F(Extreme, DuplicatePoints) {
  expect_twin(mesh_file(kExtreme / "circle-duplicate-points.json"), 1, "every point three times");
  expect_twin(mesh_file(kExtreme / "circle-repeated-first-point.json"), 1,
              "first point repeated at the end");
}

TEST_F(Extreme, MillionPointStroke) {
  TempDir dir("million");
  write_circle(dir / "million.json", 240, 200, 1'000'000);
  expect_twin(mesh_file(dir / "million.json"), 1, "a 10^6-point stroke");
}

TEST_F(Extreme, TriangleLimit) {
  // A generous time limit: this is about the triangle limit, and sanitizer builds are slow.
  const Meshed tris =
      mesh_file(kExtreme / "circle-tame.json", {"--max-triangles", "10", "--time-limit", "120"});
  EXPECT_EQ(tris.run.exit_code, 5) << tris.run.err;
  EXPECT_TRUE(contains_ci(tris.run.err, "limit of 10")) << tris.run.err;
  EXPECT_TRUE(contains_ci(tris.run.err, "triangles")) << tris.run.err;
  // The library names its option; the command line says its own flag.
  EXPECT_TRUE(contains_ci(tris.run.err, "raise --max-triangles")) << tris.run.err;
}

// Limits are configurable and answered with exit 5 and a message naming the limit.
TEST(Limits, PointsStrokesAndFileSizeAreConfigurable) {
  const fs::path tame = kExtreme / "circle-tame.json";
  const Meshed points = mesh_file(tame, {"--max-points", "10"});
  EXPECT_EQ(points.run.exit_code, 5) << points.run.err;
  EXPECT_TRUE(contains_ci(points.run.err, "limit of 10 points")) << points.run.err;
  EXPECT_TRUE(contains_ci(points.run.err, "stroke 0")) << points.run.err;
  const Meshed strokes = mesh_file(tame, {"--max-strokes", "0"});
  EXPECT_EQ(strokes.run.exit_code, 5) << strokes.run.err;
  EXPECT_TRUE(contains_ci(strokes.run.err, "limit of 0")) << strokes.run.err;
  const Meshed bytes = mesh_file(tame, {"--max-input-mb", "0.001"});
  EXPECT_EQ(bytes.run.exit_code, 5) << bytes.run.err;
  EXPECT_TRUE(contains_ci(bytes.run.err, "MiB")) << bytes.run.err;
}

TEST(Limits, TooManyStrokesIsALimitNotACrash) {
  TempDir dir("strokes");
  {
    std::ofstream f(dir / "many.json");
    f << R"({"format":"smoothsketch-strokes","version":1,"strokes":[)";
    for (int i = 0; i < 10'001; ++i)
      f << (i ? "," : "") << R"({"closed":true,"points":[[0,0],[1,0],[1,1]]})";
    f << "]}";
  }
  const CliResult r =
      run_cli({"mesh", (dir / "many.json").string(), "-o", (dir / "m.obj").string()});
  EXPECT_EQ(r.exit_code, 5) << r.err;
  EXPECT_TRUE(contains_ci(r.err, "limit of 10000")) << r.err;
  EXPECT_FALSE(fs::exists(dir / "m.obj"));
}

}  // namespace
