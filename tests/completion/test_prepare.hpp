// SPDX-License-Identifier: GPL-3.0-or-later
// A minimal stand-in for prepare_sketch used by the completion tests: normalizes a screen-frame
// drawing into [-1,1]^2, classifies endpoints with the 1 % rule (docs/design.md 3.1), snaps each T
// onto its occluder and inserts it there as a vertex. It keeps the tests independent of the
// sketch stage's resampling and smoothing.
#pragma once
#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "smoothsketch/sketch.hpp"

namespace smoothsketch::testing {

inline Sketch load_sketch_json_file(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  const auto j = nlohmann::json::parse(ss.str());
  Sketch s;
  for (const auto& st : j.at("strokes")) {
    Stroke k;
    for (const auto& p : st.at("points")) {
      const Vec2 q{p.at(0).get<double>(), p.at(1).get<double>()};
      if (k.points.empty() || !(k.points.back() == q)) k.points.push_back(q);
    }
    k.closed = st.value("closed", false);
    if (k.closed && k.points.size() > 1 && k.points.front() == k.points.back()) k.points.pop_back();
    s.strokes.push_back(k);
  }
  return s;
}

// `strokes` in the world frame already (y up); classification as in docs/design.md 3.1.
inline PreparedSketch prepare_world(std::vector<Stroke> strokes, Frame frame = {}) {
  PreparedSketch ps;
  ps.frame = frame;
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
  for (const auto& st : strokes)
    for (Vec2 p : st.points) {
      x0 = std::min(x0, p.x);
      y0 = std::min(y0, p.y);
      x1 = std::max(x1, p.x);
      y1 = std::max(y1, p.y);
    }
  const double tol = 0.01 * std::hypot(x1 - x0, y1 - y0);
  struct Hit {
    int stroke, seg;
    Vec2 q;
    double d;
  };
  std::vector<Endpoint> eps;
  std::vector<std::vector<std::pair<int, Vec2>>> inserts(strokes.size());
  for (int k = 0; k < static_cast<int>(strokes.size()); ++k) {
    if (strokes[k].closed) continue;
    const auto& P = strokes[k].points;
    std::vector<double> s(P.size(), 0);
    for (size_t i = 1; i < P.size(); ++i) s[i] = s[i - 1] + norm(P[i] - P[i - 1]);
    for (int end = 0; end < 2; ++end) {
      const Vec2 p = end == 0 ? P.front() : P.back();
      Hit best{-1, -1, {}, 1e300};
      for (int j = 0; j < static_cast<int>(strokes.size()); ++j) {
        const auto& Q = strokes[j].points;
        const size_t m = strokes[j].closed ? Q.size() : Q.size() - 1;
        for (size_t i = 0; i < m; ++i) {
          if (j == k) {
            const bool far = end == 0 ? s[i] > 3 * tol : s[i + 1] < s.back() - 3 * tol;
            if (!far) continue;
          }
          const Vec2 a = Q[i], b = Q[(i + 1) % Q.size()];
          const double t = std::clamp(dot(p - a, b - a) / dot(b - a, b - a), 0.0, 1.0);
          const Vec2 q = a + t * (b - a);
          if (norm(q - p) < best.d) best = {j, static_cast<int>(i), q, norm(q - p)};
        }
      }
      // tangent over ~2 tol of arc length
      Vec2 t;
      if (end == 1) {
        size_t i = P.size() - 1;
        while (i > 0 && s.back() - s[i] < 2 * tol) --i;
        t = normalized(P.back() - P[i]);
      } else {
        size_t i = 0;
        while (i + 1 < P.size() && s[i] < 2 * tol) ++i;
        t = normalized(P[i] - P.front());
      }
      Endpoint e;
      e.stroke = k;
      e.is_start = end == 0;
      e.tangent = t;
      e.position = p;
      if (best.d <= tol) {
        e.kind = EndpointKind::TJunction;
        e.occluder = best.stroke;
        e.position = best.q;
        inserts[best.stroke].push_back({best.seg, best.q});
      }
      eps.push_back(e);
    }
  }
  // Insert the T points into their occluders (from the back so indices stay valid).
  for (size_t j = 0; j < strokes.size(); ++j) {
    auto& Q = strokes[j].points;
    auto list = inserts[j];
    std::sort(list.begin(), list.end(), [&](auto& a, auto& b) {
      if (a.first != b.first) return a.first > b.first;
      return norm(a.second - Q[a.first]) > norm(b.second - Q[b.first]);
    });
    for (auto& [seg, q] : list)
      if (!(q == Q[seg]) && !(q == Q[(seg + 1) % Q.size()])) Q.insert(Q.begin() + seg + 1, q);
  }
  for (auto& e : eps) {
    auto& P = strokes[e.stroke].points;
    if (e.kind == EndpointKind::TJunction) {
      const auto& Q = strokes[e.occluder].points;
      for (size_t i = 0; i < Q.size(); ++i)
        if (Q[i] == e.position) e.occluder_point = static_cast<int>(i);
      (e.is_start ? P.front() : P.back()) = e.position;
    }
  }
  ps.strokes = std::move(strokes);
  ps.endpoints = std::move(eps);
  return ps;
}

inline PreparedSketch prepare_for_test(const Sketch& sk) {
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
  for (const auto& st : sk.strokes)
    for (Vec2 p : st.points) {
      x0 = std::min(x0, p.x);
      y0 = std::min(y0, p.y);
      x1 = std::max(x1, p.x);
      y1 = std::max(y1, p.y);
    }
  Frame f;
  f.cx = 0.5 * (x0 + x1);
  f.cy = 0.5 * (y0 + y1);
  f.scale = 2.0 / std::max({x1 - x0, y1 - y0, 1e-9});
  std::vector<Stroke> w = sk.strokes;
  for (auto& st : w)
    for (Vec2& p : st.points) p = f.to_world(p);
  return prepare_world(std::move(w), f);
}

}  // namespace smoothsketch::testing
