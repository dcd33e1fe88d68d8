// SPDX-License-Identifier: GPL-3.0-or-later
// Helpers for the sketch tests: file loading and error-message expectations.
#pragma once
#include <gtest/gtest.h>

#include <fstream>
#include <functional>
#include <sstream>
#include <string>

#include "smoothsketch/error.hpp"
#include "smoothsketch/sketch.hpp"

namespace sketch_test {

inline std::string data_path(const std::string& rel) {
  return std::string(SMOOTHSKETCH_TEST_DATA) + "/" + rel;
}

inline std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Runs f; expects a smoothsketch::Error whose text contains `needle` and whose stroke is
// `stroke` (when >= -1 ... pass -2 to skip the stroke check).
inline void expect_error(const std::function<void()>& f, const std::string& needle,
                         int stroke = -2) {
  try {
    f();
    ADD_FAILURE() << "expected an error containing \"" << needle << "\"";
  } catch (const smoothsketch::Error& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << "message: " << e.what();
    if (stroke != -2) {
      EXPECT_EQ(e.stroke(), stroke) << "message: " << e.what();
    }
  }
}

// A JSON sketch from strokes given as (closed, points).
inline std::string sketch_json(const std::string& strokes) {
  return R"({"format":"smoothsketch-strokes","version":1,"strokes":[)" + strokes + "]}";
}

}  // namespace sketch_test
