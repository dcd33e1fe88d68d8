// SPDX-License-Identifier: GPL-3.0-or-later
// Every file in tests/data/bad/ is answered as tests/data/bad/expected.json says: the exit
// code, a message naming the problem (and where), no output file, and an existing output file
// left untouched.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>

#include "cli/cli_runner.hpp"

namespace fs = std::filesystem;
using namespace smoothsketch::testing;

namespace {

const fs::path kBad = fs::path(SMOOTHSKETCH_TEST_DATA) / "bad";

struct BadCase {
  std::string file;
  int exit_code = 0;
  std::vector<std::string> messages;  // all must appear (case-insensitive)
  std::vector<std::string> extra_args;
};

// gtest prints a parameter with this; the file name is what matters.
void PrintTo(const BadCase& c, std::ostream* os) { *os << c.file; }

std::vector<BadCase> load_cases() {
  std::vector<BadCase> cases;
  std::ifstream f(kBad / "expected.json");
  if (!f) return cases;
  const nlohmann::json j = nlohmann::json::parse(f);
  for (const auto& c : j.at("cases")) {
    BadCase b;
    b.file = c.at("file").get<std::string>();
    b.exit_code = c.at("exit").get<int>();
    const auto& m = c.at("message");
    if (m.is_string())
      b.messages.push_back(m.get<std::string>());
    else
      b.messages = m.get<std::vector<std::string>>();
    if (c.contains("args")) b.extra_args = c.at("args").get<std::vector<std::string>>();
    cases.push_back(b);
  }
  return cases;
}

std::string case_name(const ::testing::TestParamInfo<BadCase>& info) {
  // Injective: "a-b.json" and "a_b.json" both live in the folder.
  std::string n;
  for (char c : info.param.file)
    n += std::isalnum(static_cast<unsigned char>(c)) ? std::string(1, c)
         : c == '_'                                  ? std::string("__")
                                                     : std::string("_");
  return n;
}

class BadInput : public ::testing::TestWithParam<BadCase> {};

TEST_P(BadInput, AnsweredWithMessageExitCodeAndNoOutput) {
  const BadCase& c = GetParam();
  ASSERT_TRUE(fs::exists(kBad / c.file)) << c.file << " is listed in expected.json but missing";
  TempDir dir("bad");
  // 1. No output file appears (nor a stray temporary).
  std::vector<std::string> args = {"mesh",     (kBad / c.file).string(),
                                   "-o",       (dir / "out.obj").string(),
                                   "--report", (dir / "report.json").string()};
  args.insert(args.end(), c.extra_args.begin(), c.extra_args.end());
  const CliResult r = run_cli(args);
  EXPECT_EQ(r.exit_code, c.exit_code) << "stderr: " << r.err << " signal " << r.signal;
  for (const std::string& m : c.messages)
    EXPECT_TRUE(contains_ci(r.err, m)) << "missing '" << m << "' in: " << r.err;
  EXPECT_TRUE(list_files(dir.path()).empty()) << "files were written for a bad input";
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1)
      << "expected one message line: " << r.err;
  // 2. An existing output file is left untouched.
  const std::string before = "previous content\n";
  std::ofstream(dir / "out.obj") << before;
  const CliResult again = run_cli(args);
  EXPECT_EQ(again.exit_code, r.exit_code);
  EXPECT_EQ(slurp(dir / "out.obj"), before);
  EXPECT_EQ(list_files(dir.path()), std::vector<std::string>{"out.obj"});
}

INSTANTIATE_TEST_SUITE_P(Corpus, BadInput, ::testing::ValuesIn(load_cases()), case_name);

// The table covers every file in the folder exactly once, and nothing else.
TEST(BadCorpus, ExpectedTableCoversEveryFileOnce) {
  std::map<std::string, int> listed;
  for (const BadCase& c : load_cases()) ++listed[c.file];
  ASSERT_FALSE(listed.empty()) << "tests/data/bad/expected.json is missing or empty";
  for (const std::string& f : list_files(kBad)) {
    if (f == "expected.json" || f == "EXPECTED.md") continue;
    EXPECT_EQ(listed[f], 1) << f << " must be listed exactly once in expected.json";
  }
  for (const auto& [f, n] : listed) EXPECT_TRUE(fs::exists(kBad / f)) << f;
}

TEST(BadCorpus, EveryExitCodeIsAnErrorCode) {
  for (const BadCase& c : load_cases()) {
    EXPECT_GE(c.exit_code, 3) << c.file;
    EXPECT_LE(c.exit_code, 6) << c.file;
    EXPECT_FALSE(c.messages.empty()) << c.file;
  }
}

}  // namespace
