// SPDX-License-Identifier: GPL-3.0-or-later
// The bad-input corpus tests/data/bad/: each file is refused with the expected message,
// through the library and through the CLI (non-zero exit, existing output left alone).
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <unistd.h>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>

#include <nlohmann/json.hpp>

#include "test_util.hpp"

using namespace smoothsketch;
using sketch_test::data_path;

namespace {

struct BadCase {
  const char* file;
  const char* message;  // substring of Error::what()
  int stroke;           // Error::stroke()
  // Refused as drawn (--orient keep); the default infers directions and joins pieces instead.
  bool as_drawn = false;
};

// Keep in step with tests/data/bad/EXPECTED.md (checked below).
const BadCase kCases[] = {
    {"empty.json", "the file is empty", -1},
    {"whitespace_only.json", "the file is empty", -1},
    {"not_json.json", "malformed JSON: parse error at line 1, column 1", -1},
    {"truncated.json", "malformed JSON: parse error at line 2, column 1", -1},
    {"top_level_array.json", "must be a JSON object, got array", -1},
    {"missing_format.json", "missing \"format\"", -1},
    {"unknown_format.json", "unknown format \"svg-strokes\"", -1},
    {"unknown_version.json", "unsupported version 2", -1},
    {"no_strokes.json", "the sketch has no strokes", -1},
    {"strokes_not_array.json", "\"strokes\" must be an array, got object", -1},
    {"stroke_not_object.json", "stroke must be an object, got array", 0},
    {"points_missing.json", "stroke has no \"points\"", 0},
    {"points_not_array.json", "\"points\" must be an array, got string", 0},
    {"point_not_pair.json", "point 1: point must be an array [x, y] of two numbers", 0},
    {"coordinate_string.json", "point 1: coordinate must be a number, got string", 0},
    {"closed_not_bool.json", "\"closed\" must be true or false, got string", 0},
    {"nan_coordinate.json", "NaN and Infinity are not valid coordinates", -1},
    {"infinity_coordinate.json", "NaN and Infinity are not valid coordinates", -1},
    {"overflow_coordinate.json", "point 1: malformed JSON: number overflow parsing '1e999'", 0},
    {"huge_coordinate.json", "point 1: coordinate is too large", 0},
    {"single_point_stroke.json", "stroke has fewer than 2 points", 1},
    {"closed_two_points.json", "closed stroke has fewer than 3 points", 0},
    {"zero_length_stroke.json", "zero-length stroke", 1},
    {"zero_area_closed.json", "closed stroke has zero area", 0},
    {"self_crossing_closed.json", "closed stroke crosses itself at (400, 400)", 0},
    {"self_overlapping_closed.json", "closed stroke crosses itself", 0},
    {"self_crossing_open.json", "stroke crosses itself", 0},
    {"strokes_cross.json", "crosses stroke 1 without a T-junction", 0},
    {"strokes_overlap.json", "overlaps stroke 2 along a segment", 1},
    {"endpoint_touches_several.json", "its end touches several strokes (0 and 1)", 2},
    {"endpoints_touch_reversed.json",
     "its end touches the end of stroke 2, and their directions disagree", 1, true},
    {"endpoints_touch_at_corner.json", "its end touches the start of stroke 2 at a corner", 1,
     true},
    {"t_stem_on_occluders_left.json", "the stem lies on the left of stroke 0, the occluder", 1},
    {"clockwise_outer_contour.json",
     "the outermost contour runs clockwise; outer contours must run counter-clockwise", 0, true},
    {"drawing_too_small_for_its_offset.json", "too small to be represented accurately", -1},
    {"svg_malformed.svg", "malformed SVG (XML) at line 3, column 3", -1},
    {"svg_not_svg.svg", "root element is <html>, expected <svg>", -1},
    {"svg_empty.svg", "the SVG has no strokes", -1},
    {"svg_billion_laughs_text.svg", "declares XML entities", -1},
    {"svg_xxe_system_entity.svg", "declares XML entities", -1},
    {"svg_external_reference.svg", "<use> references an external resource \"other.svg#shape\"", -1},
    {"svg_linked_http_image.svg", "<image> references an external resource", -1},
    {"svg_external_css_url.svg", "references an external resource in style=", -1},
    {"svg_stylesheet_pi.svg", "processing instruction <?xml-stylesheet?> is not accepted", -1},
    {"svg_style_import.svg", "<style> references an external resource", -1},
    {"svg_unsupported_text.svg", "line 3, column 4: <text> is not supported", 1},
    {"svg_script.svg", "<script> is not supported", 0},
    {"svg_truncated_lineto.svg", "bad path data: expected a number at character 15", 0},
    {"svg_bad_transform.svg", "bad transform: wrong number of arguments to rotate", 0},
    {"svg_circle_r0.svg", "<circle> has a zero or negative radius", 0},
    {"svg_use_cycle.svg", "nests <use> references too deeply", 0},
    {"svg_clockwise_path.svg", "the outermost contour runs clockwise", 0, true},
    {"svg_crossing_paths.svg", "crosses stroke 1 without a T-junction", 0},
};

std::string expected_md() { return sketch_test::slurp(data_path("bad/EXPECTED.md")); }

}  // namespace

TEST(BadInput, EveryFileIsRefusedWithItsMessage) {
  for (const BadCase& c : kCases) {
    SCOPED_TRACE(c.file);
    try {
      PrepareOptions o;
      if (c.as_drawn) o.orient = PrepareOptions::Orient::AsDrawn;
      prepare_sketch(read_sketch_file(data_path(std::string("bad/") + c.file)), o);
      ADD_FAILURE() << "accepted";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(c.message), std::string::npos) << e.what();
      EXPECT_EQ(e.stroke(), c.stroke) << e.what();
    }
  }
}

TEST(BadInput, TableCoversTheDirectoryAndExpectedMd) {
  std::set<std::string> listed;
  for (const BadCase& c : kCases) listed.insert(c.file);
  // The directory also holds the CLI corpus of tests/cli/bad_corpus_test.cpp (expected.json).
  const auto other = nlohmann::json::parse(sketch_test::slurp(data_path("bad/expected.json")));
  for (const auto& c : other.at("cases")) listed.insert(c.at("file").get<std::string>());
  std::set<std::string> present;
  for (const auto& entry : std::filesystem::directory_iterator(data_path("bad"))) {
    const std::string name = entry.path().filename().string();
    if (name != "EXPECTED.md" && name != "expected.json") present.insert(name);
  }
  EXPECT_EQ(listed, present);
  const std::string md = expected_md();
  for (const BadCase& c : kCases) {
    EXPECT_NE(md.find(std::string("`") + c.file + "`"), std::string::npos) << c.file;
    EXPECT_NE(md.find(c.message), std::string::npos) << c.file;
  }
}

TEST(BadInput, CliExitsNonZeroAndLeavesTheOutputAlone) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("sketch_bad_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto out = dir / "out.obj";
  for (const BadCase& c : kCases) {
    SCOPED_TRACE(c.file);
    { std::ofstream(out) << "keep\n"; }
    const std::string cmd = std::string("'") + SMOOTHSKETCH_CLI + "' mesh '" +
                            data_path(std::string("bad/") + c.file) + "' -o '" + out.string() +
                            (c.as_drawn ? "' --orient keep" : "'") + " 2>'" +
                            (dir / "err.txt").string() + "'";
    const int status = std::system(cmd.c_str());
    ASSERT_TRUE(WIFEXITED(status));
    const int rc = WEXITSTATUS(status);
    EXPECT_TRUE(rc == 3 || rc == 5) << "exit " << rc;  // invalid input, or a limit
    EXPECT_EQ(sketch_test::slurp(out.string()), "keep\n");
    EXPECT_NE(sketch_test::slurp((dir / "err.txt").string()).find(c.message), std::string::npos);
  }
  std::filesystem::remove_all(dir);
}
