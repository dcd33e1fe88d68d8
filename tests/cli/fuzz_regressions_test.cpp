// SPDX-License-Identifier: GPL-3.0-or-later
// Replays every input in tests/data/fuzz-regressions/<target>/ through the same target body
// the libFuzzer harness runs (fuzz/fuzz_targets.hpp): each must end normally or with a
// smoothsketch::Error; a crash or sanitizer report fails (and the ASan CI build catches more).
#include <gtest/gtest.h>

#include <filesystem>

#include "../../fuzz/fuzz_targets.hpp"
#include "cli/cli_runner.hpp"

namespace fs = std::filesystem;
using namespace smoothsketch::testing;

namespace {

const fs::path kDir = fs::path(SMOOTHSKETCH_TEST_DATA) / "fuzz-regressions";

void replay(const std::string& target, void (*body)(const std::uint8_t*, std::size_t)) {
  int replayed = 0;
  for (const std::string& name : list_files(kDir / target)) {
    if (name == "README.md") continue;
    const std::string bytes = slurp(kDir / target / name);
    SCOPED_TRACE(target + "/" + name);
    EXPECT_NO_THROW(body(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()));
    ++replayed;
  }
  // An empty or missing folder means the regressions were lost, not that they all pass.
  EXPECT_GT(replayed, 0) << "no inputs in " << (kDir / target);
  ::testing::Test::RecordProperty("replayed", replayed);
}

TEST(FuzzRegressions, JsonReader) { replay("json_reader", smoothsketch::fuzz::json_reader); }
TEST(FuzzRegressions, SvgReader) { replay("svg_reader", smoothsketch::fuzz::svg_reader); }
TEST(FuzzRegressions, Pipeline) { replay("pipeline", smoothsketch::fuzz::pipeline); }

// The bad-input corpus doubles as fuzz seeds; replaying it here keeps the targets honest.
TEST(FuzzRegressions, BadCorpusThroughTheTargets) {
  for (const std::string& name : list_files(fs::path(SMOOTHSKETCH_TEST_DATA) / "bad")) {
    const std::string bytes = slurp(fs::path(SMOOTHSKETCH_TEST_DATA) / "bad" / name);
    const auto* data = reinterpret_cast<const std::uint8_t*>(bytes.data());
    SCOPED_TRACE(name);
    EXPECT_NO_THROW(smoothsketch::fuzz::json_reader(data, bytes.size()));
    EXPECT_NO_THROW(smoothsketch::fuzz::svg_reader(data, bytes.size()));
    EXPECT_NO_THROW(smoothsketch::fuzz::pipeline(data, bytes.size()));
  }
}

}  // namespace
