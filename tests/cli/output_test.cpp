// SPDX-License-Identifier: GPL-3.0-or-later
// Outputs are written atomically: a failed write leaves neither a partial file nor a temporary,
// and an existing file is replaced only by a complete new one.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "cli/cli_runner.hpp"
#include "smoothsketch/error.hpp"
#include "smoothsketch/mesh_io.hpp"

namespace fs = std::filesystem;
using namespace smoothsketch;
using namespace smoothsketch::testing;

namespace {

TEST(AtomicWrite, ReplacesAnExistingFileWhole) {
  TempDir dir("atomic");
  std::ofstream(dir / "a.txt") << "old";
  write_file_atomically((dir / "a.txt").string(), "new content");
  EXPECT_EQ(slurp(dir / "a.txt"), "new content");
  EXPECT_EQ(list_files(dir.path()), std::vector<std::string>{"a.txt"});
}

TEST(AtomicWrite, FailureLeavesNoTemporaryAndTheTargetUntouched) {
  TempDir dir("atomic");
  fs::create_directories(dir / "target.obj" / "inside");  // a directory where the file should go
  EXPECT_THROW(write_file_atomically((dir / "target.obj").string(), "bytes"), IoError);
  EXPECT_TRUE(fs::is_directory(dir / "target.obj" / "inside"));
  EXPECT_EQ(list_files(dir.path()), std::vector<std::string>{});  // no stray .tmp file
  EXPECT_THROW(write_file_atomically((dir / "missing-dir" / "m.obj").string(), "bytes"), IoError);
}

TEST(AtomicWrite, MeshWriterGoesThroughIt) {
  TempDir dir("atomic");
  std::ofstream(dir / "m.obj") << "previous";
  TriMesh tri;
  tri.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  tri.faces = {{0, 1, 2}};
  EXPECT_THROW(write_mesh(tri, (dir / "m.xyz").string()), Error);
  EXPECT_EQ(slurp(dir / "m.obj"), "previous");
  write_mesh(tri, (dir / "m.obj").string());
  EXPECT_EQ(obj_vertices(dir / "m.obj").size(), 3u);
  EXPECT_EQ(list_files(dir.path()), std::vector<std::string>{"m.obj"});
}

TEST(CliOutput, UnsupportedExtensionAndMissingInputWriteNothing) {
  TempDir dir("cliout");
  const fs::path circle = fs::path(SMOOTHSKETCH_TEST_DATA) / "sketches/circle.json";
  const CliResult ext = run_cli({"mesh", circle.string(), "-o", (dir / "m.xyz").string()});
  EXPECT_EQ(ext.exit_code, 3) << ext.err;
  EXPECT_TRUE(contains_ci(ext.err, "unsupported output extension")) << ext.err;
  const CliResult missing =
      run_cli({"mesh", (dir / "nope.json").string(), "-o", (dir / "m.obj").string()});
  EXPECT_EQ(missing.exit_code, 6) << missing.err;
  EXPECT_TRUE(contains_ci(missing.err, "nope.json")) << missing.err;
  const CliResult usage = run_cli({"mesh", circle.string()});
  EXPECT_EQ(usage.exit_code, 2) << usage.err;
  EXPECT_TRUE(list_files(dir.path()).empty());
}

// `serve` hands its arguments to smoothsketch-serve as they are: its own help, its own errors.
TEST(CliServe, RunsTheServerExecutableWithTheSameArguments) {
  const CliResult help = run_cli({"serve", "--help"});
  EXPECT_EQ(help.exit_code, 0) << help.err;
  EXPECT_TRUE(contains_ci(help.out, "--port")) << help.out;
  EXPECT_TRUE(contains_ci(help.out, "--max-concurrent")) << help.out;
  const CliResult bad = run_cli({"serve", "--port", "70000"});
  EXPECT_EQ(bad.exit_code, 2) << bad.err;
  EXPECT_TRUE(contains_ci(bad.out + bad.err, "--port")) << bad.out << bad.err;
}

}  // namespace
