// SPDX-License-Identifier: GPL-3.0-or-later
// The JSON reader: valid input round-trips; each malformed input gets a precise message.
#include <gtest/gtest.h>

#include "test_util.hpp"

using namespace smoothsketch;
using sketch_test::expect_error;
using sketch_test::sketch_json;

TEST(JsonReader, ReadsStrokesInFileOrder) {
  const Sketch s = read_sketch_json(
      sketch_json(R"({"points":[[0,0],[10,0],[10,10]],"closed":true},{"points":[[1,2],[3,4.5]]})"));
  ASSERT_EQ(s.strokes.size(), 2u);
  EXPECT_TRUE(s.strokes[0].closed);
  EXPECT_FALSE(s.strokes[1].closed);
  ASSERT_EQ(s.strokes[1].points.size(), 2u);
  EXPECT_EQ(s.strokes[1].points[1].x, 3);
  EXPECT_EQ(s.strokes[1].points[1].y, 4.5);
}

TEST(JsonReader, WriteThenReadIsIdentity) {
  Sketch s;
  s.strokes.push_back({{{0.1, 0.2}, {1.0 / 3, 1e-7}, {123456.789, -5}}, true});
  s.strokes.push_back({{{0, 0}, {1, 1}}, false});
  const Sketch r = read_sketch_json(write_sketch_json(s));
  ASSERT_EQ(r.strokes.size(), 2u);
  for (std::size_t k = 0; k < 2; ++k) {
    EXPECT_EQ(r.strokes[k].closed, s.strokes[k].closed);
    ASSERT_EQ(r.strokes[k].points.size(), s.strokes[k].points.size());
    for (std::size_t i = 0; i < s.strokes[k].points.size(); ++i)
      EXPECT_EQ(r.strokes[k].points[i], s.strokes[k].points[i]);
  }
}

struct JsonCase {
  const char* name;
  std::string text;
  const char* message;
  int stroke;
  int point;
};

class JsonErrors : public ::testing::TestWithParam<JsonCase> {};

TEST_P(JsonErrors, MessageNamesProblemAndPlace) {
  const JsonCase& c = GetParam();
  try {
    read_sketch_json(c.text);
    ADD_FAILURE() << "accepted " << c.name;
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(c.message), std::string::npos) << e.what();
    EXPECT_EQ(e.stroke(), c.stroke) << e.what();
    EXPECT_EQ(e.point(), c.point) << e.what();
  }
}

INSTANTIATE_TEST_SUITE_P(
    Cases, JsonErrors,
    ::testing::Values(
        JsonCase{"empty", "", "the file is empty", -1, -1},
        JsonCase{"syntax", "{\n  \"format\": \"smoothsketch-strokes\",\n  \"version\": 1 x\n}",
                 "line 3, column 16", -1, -1},
        JsonCase{"nan", sketch_json(R"({"points":[[0,0],[NaN,1]]})"),
                 "NaN and Infinity are not valid", -1, -1},
        JsonCase{"syntax_error_wins_over_content",
                 R"({"format": "smoothsketch-strokes", "strokes": [[1, 2)",
                 "malformed JSON: parse error", -1, -1},
        JsonCase{"not_object", "[1,2]", "must be a JSON object", -1, -1},
        JsonCase{"no_format", R"({"version":1,"strokes":[]})", "missing \"format\"", -1, -1},
        JsonCase{"bad_format", R"({"format":"other","version":1,"strokes":[]})",
                 "unknown format \"other\"", -1, -1},
        JsonCase{"bad_version", R"({"format":"smoothsketch-strokes","version":2,"strokes":[]})",
                 "unsupported version 2", -1, -1},
        // Past long long's range (a fuzzer's find: the version went through a cast that
        // overflowed).
        JsonCase{"huge_version",
                 R"({"format":"smoothsketch-strokes","version":16666666666666666666,"strokes":[]})",
                 "unsupported version 16666666666666666666", -1, -1},
        JsonCase{"negative_version",
                 R"({"format":"smoothsketch-strokes","version":-9223372036854775808,"strokes":[]})",
                 "unsupported version -9223372036854775808", -1, -1},
        JsonCase{"no_strokes", sketch_json(""), "no strokes", -1, -1},
        JsonCase{"strokes_not_array",
                 R"({"format":"smoothsketch-strokes","version":1,"strokes":{}})",
                 "\"strokes\" must be an array", -1, -1},
        JsonCase{"stroke_not_object", sketch_json(R"({"points":[[0,0],[1,1]]},3)"),
                 "stroke must be an object", 1, -1},
        JsonCase{"no_points", sketch_json(R"({"closed":false})"), "no \"points\"", 0, -1},
        JsonCase{"points_not_array", sketch_json(R"({"points":"abc"})"),
                 "\"points\" must be an array", 0, -1},
        JsonCase{"closed_not_bool", sketch_json(R"({"points":[[0,0],[1,1]],"closed":1})"),
                 "\"closed\" must be true or false", 0, -1},
        JsonCase{"point_three_numbers", sketch_json(R"({"points":[[0,0],[1,1,1]]})"),
                 "array [x, y] of two numbers", 0, 1},
        JsonCase{"coordinate_string",
                 sketch_json(R"({"points":[[0,0],[1,1]]},{"points":[[0,0],[1,"2"]]})"),
                 "coordinate must be a number", 1, 1},
        JsonCase{"overflow_inf", sketch_json(R"({"points":[[0,0],[1e999,1]]})"),
                 "the x coordinate is beyond the range of a double", 0, 1},
        JsonCase{"overflow_y",
                 sketch_json(R"({"points":[[0,0],[1,1],[2,-1e999]]},{"points":[[0,0],[1,1]]})"),
                 "number overflow parsing '-1e999' at line 1, column", 0, 2},
        JsonCase{"huge", sketch_json(R"({"points":[[0,0],[1,1],[2e300,1]]})"),
                 "coordinate is too large", 0, 2},
        JsonCase{"single_point", sketch_json(R"({"points":[[0,0],[1,1]]},{"points":[[5,5]]})"),
                 "fewer than 2 points", 1, -1},
        JsonCase{"closed_two_points", sketch_json(R"({"points":[[0,0],[1,1]],"closed":true})"),
                 "fewer than 3 points", 0, -1}),
    [](const auto& info) { return std::string(info.param.name); });
