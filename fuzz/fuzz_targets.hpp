// SPDX-License-Identifier: GPL-3.0-or-later
// The fuzz targets' bodies, shared by the libFuzzer harnesses (fuzz/*.cpp) and the test that
// replays tests/data/fuzz-regressions/ (tests/cli). A smoothsketch::Error is a correct answer
// to a bad input; any other exception, a crash, a sanitizer report or a hang is a bug.
#pragma once
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>

#include "smoothsketch/error.hpp"
#include "smoothsketch/pipeline.hpp"
#include "smoothsketch/sketch.hpp"

namespace smoothsketch::fuzz {

inline void json_reader(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const Sketch s = read_sketch_json(text);
    // What we read we must be able to write and read back.
    const Sketch again = read_sketch_json(write_sketch_json(s));
    if (again.strokes.size() != s.strokes.size()) __builtin_trap();
  } catch (const Error&) {
  }
}

inline void svg_reader(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    (void)read_sketch_svg(text);
  } catch (const Error&) {
  }
}

// Structure-aware decoding for the pipeline: a JSON sketch if the bytes are one, otherwise
// strokes built from the raw bytes (1 byte header per stroke, then int8 x/y steps), so the
// fuzzer explores geometry rather than JSON syntax.
inline Sketch decode_sketch(const std::uint8_t* data, std::size_t size) {
  if (size > 0 && data[0] == '{') {
    try {
      return read_sketch_json(std::string(reinterpret_cast<const char*>(data), size));
    } catch (const Error&) {
    }
  }
  Sketch sketch;
  std::size_t i = 0;
  while (i < size && sketch.strokes.size() < 8) {
    const std::uint8_t head = data[i++];
    Stroke st;
    st.closed = head & 1;
    if (size - i < 2) break;
    double x = data[i], y = data[i + 1];  // absolute start in a 256 x 256 box
    i += 2;
    st.points.push_back({x, y});
    const std::size_t n = std::min<std::size_t>(1 + (head >> 1), (size - i) / 2);
    for (std::size_t k = 0; k < n; ++k, i += 2) {
      x += static_cast<std::int8_t>(data[i]);
      y += static_cast<std::int8_t>(data[i + 1]);
      st.points.push_back({x, y});
    }
    sketch.strokes.push_back(std::move(st));
  }
  return sketch;
}

// The whole pipeline at reduced resolution; small drawings only, so each run is quick.
inline void pipeline(const std::uint8_t* data, std::size_t size) {
  if (size > 32768) return;
  const Sketch sketch = decode_sketch(data, size);
  std::size_t points = 0;
  for (const Stroke& s : sketch.strokes) points += s.points.size();
  if (sketch.strokes.size() > 16 || points > 2000) return;
  PipelineOptions opt;
  opt.surface.resolution = 0.1;  // the lowest resolution: the surface stage dominates a run
  opt.time_limit_seconds = 5;
  try {
    (void)run_pipeline(sketch, opt);
  } catch (const Error&) {
  }
}

}  // namespace smoothsketch::fuzz
