// SPDX-License-Identifier: GPL-3.0-or-later
// Test inputs for the paneling and embedding tests: the corpus' completed drawings fitted into
// the normalized frame, and small hand-built drawings.
#pragma once
#include <algorithm>
#include <cmath>
#include <fstream>
#include <numbers>
#include <ostream>
#include <sstream>
#include <string>
#include <vector>

#include "smoothsketch/labeled_drawing.hpp"

namespace testdata {

struct CorpusCase {
  std::string name;
  int chi, components, genus;
};

inline void PrintTo(const CorpusCase& c, std::ostream* os) { *os << c.name; }

// The table of docs/design.md section 8.
inline const std::vector<CorpusCase>& corpus() {
  static const std::vector<CorpusCase> c = {{"circle", 2, 1, 0},
                                            {"torus_front", 0, 1, 1},
                                            {"bean", 2, 1, 0},
                                            {"snake", 2, 1, 0},
                                            {"leg_front", 2, 1, 0},
                                            {"torus_oblique", 0, 1, 1},
                                            {"torus_swallowtail", 0, 1, 1},
                                            {"two_blobs", 4, 2, 0},
                                            {"torus_sphere", 2, 2, 1}};
  return c;
}

// Fits the drawing into [-1, 1]^2 (the pipeline's normalized frame), keeping the aspect ratio.
inline smoothsketch::LabeledDrawing normalized(smoothsketch::LabeledDrawing d) {
  double lo_x = INFINITY, lo_y = INFINITY, hi_x = -INFINITY, hi_y = -INFINITY;
  for (const auto& c : d.curves)
    for (auto p : c.points) {
      lo_x = std::min(lo_x, p.x);
      hi_x = std::max(hi_x, p.x);
      lo_y = std::min(lo_y, p.y);
      hi_y = std::max(hi_y, p.y);
    }
  const double s = 2.0 / std::max(hi_x - lo_x, hi_y - lo_y);
  const double cx = 0.5 * (lo_x + hi_x), cy = 0.5 * (lo_y + hi_y);
  for (auto& c : d.curves)
    for (auto& p : c.points) p = {(p.x - cx) * s, (p.y - cy) * s};
  return d;
}

inline smoothsketch::LabeledDrawing load_completed(const std::string& name) {
  std::ifstream in(std::string(SMOOTHSKETCH_TEST_DATA) + "/completed/" + name + ".json");
  std::stringstream ss;
  ss << in.rdbuf();
  return normalized(smoothsketch::read_labeled_drawing_json(ss.str()));
}

// A closed polyline circle, counter-clockwise unless cw.
inline std::vector<smoothsketch::Vec2> circle(double cx, double cy, double r, int n = 48,
                                              bool cw = false) {
  std::vector<smoothsketch::Vec2> p;
  for (int i = 0; i < n; ++i) {
    const double t = 2 * std::numbers::pi * i / n * (cw ? -1 : 1);
    p.push_back({cx + r * std::cos(t), cy + r * std::sin(t)});
  }
  return p;
}

}  // namespace testdata
