// SPDX-License-Identifier: GPL-3.0-or-later
// The program enforces its own time limit: the CLI's watchdog exits with the limit code and
// its message, and the pipeline's cooperative deadline stops with a LimitError.
#include <gtest/gtest.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <thread>

#include "../../apps/cli/watchdog.hpp"
#include "cli/cli_runner.hpp"
#include "smoothsketch/deadline.hpp"
#include "smoothsketch/pipeline.hpp"

namespace fs = std::filesystem;
using namespace smoothsketch;
using namespace smoothsketch::testing;

namespace {

TEST(Watchdog, ReturnsTheResultInTime) {
  std::atomic<bool> cancel{false};
  EXPECT_EQ(cli::run_with_watchdog(5.0, cancel, [] { return 42; }), 42);
  EXPECT_FALSE(cancel);
}

TEST(Watchdog, RethrowsTheWorkersError) {
  std::atomic<bool> cancel{false};
  EXPECT_THROW(cli::run_with_watchdog(5.0, cancel, []() -> int { throw Error("bad stroke", 3); }),
               Error);
}

TEST(WatchdogDeathTest, ExitsWithTheLimitCodeWhenWorkOverruns) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_EXIT(
      {
        std::atomic<bool> cancel{false};
        cli::run_with_watchdog(0.2, cancel, [] {
          std::this_thread::sleep_for(std::chrono::seconds(30));
          return 0;
        });
      },
      ::testing::ExitedWithCode(cli::kLimit), "time limit of 0.2 s");
}

TEST(Deadline, ExpiresAndNamesWhere) {
  const Deadline never;
  EXPECT_NO_THROW(never.check("x"));
  const Deadline past(0.0);
  try {
    past.check("the embedding solver");
    FAIL() << "no LimitError";
  } catch (const LimitError& e) {
    EXPECT_NE(std::string(e.what()).find("the embedding solver"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("time limit of 0 s"), std::string::npos) << e.what();
  }
  bool flag = false;
  const Deadline cancellable(100.0, [&flag] { return flag; });
  EXPECT_FALSE(cancellable.expired());
  flag = true;
  EXPECT_TRUE(cancellable.expired());
  EXPECT_THROW(cancellable.check("loop"), LimitError);
}

TEST(Deadline, PipelineStopsWhenCancelled) {
  Sketch s;
  s.strokes.push_back({{{0, 0}, {1, 0}, {1, 1}}, true});
  PipelineOptions opt;
  opt.cancelled = [] { return true; };
  EXPECT_THROW(run_pipeline(s, opt), LimitError);
}

// End to end: a 10^6-point drawing cannot be read and prepared in 0.1 s, so the CLI answers
// with the limit code, the time-limit message, and writes nothing.
TEST(Watchdog, CliEnforcesTimeLimitWithoutWritingOutput) {
  TempDir dir("watchdog");
  write_circle_json(dir / "big.json", 240, 200, 1'000'000);
  fs::create_directories(dir / "out");
  const CliResult r =
      run_cli({"mesh", (dir / "big.json").string(), "-o", (dir / "out/m.obj").string(),
               "--time-limit", "0.1", "--max-points", "100000000"});
  EXPECT_EQ(r.exit_code, 5) << r.err;
  EXPECT_TRUE(contains_ci(r.err, "time limit of 0.1 s")) << r.err;
  EXPECT_TRUE(list_files(dir / "out").empty());
}

}  // namespace
