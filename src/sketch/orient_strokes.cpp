// Stroke directions from the rules every drawing of a real shape obeys: closed strokes alternate
// by nesting, a T-junction's stem lies on its occluder's right, and a contour on the outside of
// the drawing has the surface on its left (the outside on its right). Also the reversal of a
// prepared stroke and the report of what preparation reversed and joined.
#include <algorithm>
#include <cmath>

#include "prepare_work.hpp"
#include "segment_grid.hpp"

namespace smoothsketch::sketch_detail {
namespace {

constexpr double kTVote = 8;      // one T-junction outweighs the outer-contour rule
constexpr double kOuterVote = 4;  // a stroke wholly on the outside
constexpr int kOuterSamples = 24;

// +1 when the occluder runs with the stem on its right, -1 when against.
double t_vote(const Work& w, const Endpoint& e) {
  const Polyline& s = w.strokes[e.stroke];
  const Polyline& o = w.strokes[e.occluder];
  const Vec2 out = e.is_start ? -1.0 * start_tangent(s, 2 * w.tol) : end_tangent(s, 2 * w.tol);
  const int n = static_cast<int>(o.size());
  const int v = e.occluder_point;
  const bool c = w.closed[e.occluder];
  const int prev = c ? (v + n - 1) % n : std::max(v - 1, 0);
  const int next = c ? (v + 1) % n : std::min(v + 1, n - 1);
  return cross(normalized(o[next] - o[prev]), out) > 0 ? 1 : -1;
}

// Whether the ray from p along d meets no stroke.
bool escapes(const Work& w, Vec2 p, Vec2 d) {
  for (std::size_t k = 0; k < w.strokes.size(); ++k) {
    const Polyline& P = w.strokes[k];
    for (int i = 0; i < segment_count(P, w.closed[k]); ++i)
      if (ray_hit(p, d, P[i], P[(i + 1) % P.size()]) >= 0) return false;
  }
  return true;
}

// In [-1, 1]: the share of samples whose right side is the outside, less those whose left is.
double outer_vote(const Work& w, int k) {
  const Polyline& P = w.strokes[k];
  const int m = segment_count(P, false);
  const double off = 0.25 * w.spacing;
  int votes = 0, samples = 0;
  for (int j = 0; j < kOuterSamples; ++j) {
    const int i = std::min(m - 1, (2 * j + 1) * m / (2 * kOuterSamples));
    const Vec2 a = P[i], b = P[i + 1];
    if (!(norm(b - a) > 0)) continue;
    const Vec2 mid = 0.5 * (a + b), nl = left_normal(normalized(b - a));
    const bool right_out = escapes(w, mid - off * nl, -1.0 * nl);
    const bool left_out = escapes(w, mid + off * nl, nl);
    ++samples;
    if (right_out != left_out) votes += right_out ? 1 : -1;
  }
  return samples && std::abs(votes) >= 3 ? static_cast<double>(votes) / samples : 0.0;
}

}  // namespace

void reverse_stroke(Work& w, std::vector<Endpoint>& endpoints, int k) {
  Polyline& P = w.strokes[k];
  std::reverse(P.begin(), P.end());
  auto& pieces = w.pieces[k];
  std::reverse(pieces.begin(), pieces.end());
  for (PreparedSketch::Piece& q : pieces) q.reversed = !q.reversed;
  const int n = static_cast<int>(P.size());
  for (Endpoint& e : endpoints) {
    if (e.stroke == k) e.is_start = !e.is_start;
    if (e.occluder == k) e.occluder_point = n - 1 - e.occluder_point;
  }
  std::stable_sort(endpoints.begin(), endpoints.end(), [](const Endpoint& a, const Endpoint& b) {
    return a.stroke != b.stroke ? a.stroke < b.stroke : a.is_start > b.is_start;
  });
}

namespace {
// Closed strokes inside another that end no T-junction's stem: each may be a hole or a part
// in front, and the rules cannot tell which.
std::vector<int> reversible_strokes(const Work& w, const std::vector<Endpoint>& endpoints,
                                    const std::vector<int>& depth) {
  std::vector<bool> occluder(w.strokes.size(), false);
  for (const Endpoint& e : endpoints)
    if (e.kind == EndpointKind::TJunction) occluder[e.occluder] = true;
  std::vector<int> out;
  for (std::size_t k = 0; k < w.strokes.size(); ++k)
    if (w.closed[k] && depth[k] >= 1 && !occluder[k]) out.push_back(static_cast<int>(k));
  return out;
}
}  // namespace

OpenDirections orient_strokes(Work& w, std::vector<Endpoint>& endpoints) {
  const int n = static_cast<int>(w.strokes.size());
  auto evidence = [&] {
    std::vector<double> ev(n, 0.0);
    for (const Endpoint& e : endpoints)
      if (e.kind == EndpointKind::TJunction) ev[e.occluder] += kTVote * t_vote(w, e);
    for (int k = 0; k < n; ++k)
      if (!w.closed[k]) ev[k] += kOuterVote * outer_vote(w, k);
    return ev;
  };
  std::vector<double> ev = evidence();
  // As drawn, consistent: no piece was reversed to join, every outermost closed stroke runs
  // counter-clockwise and no rule asks for a reversal. Such a drawing keeps its directions
  // (a closed stroke inside another may be a hole or a part in front: the drawing says which).
  bool consistent = true;
  for (const auto& pieces : w.pieces)
    for (const PreparedSketch::Piece& p : pieces) consistent = consistent && !p.reversed;
  const std::vector<int> depth = nesting_depths(w.strokes, w.closed);
  for (int k = 0; k < n; ++k) {
    if (w.closed[k] && depth[k] == 0 && signed_area(w.strokes[k]) < 0) consistent = false;
    if (!w.closed[k] && ev[k] < 0) consistent = false;
  }
  OpenDirections open;
  open.reversible = reversible_strokes(w, endpoints, depth);
  if (consistent) {
    for (int k = 0; k < n; ++k)
      if (!w.closed[k] && ev[k] == 0) open.undecided.push_back(k);
    return open;
  }
  // Closed strokes by nesting parity (even depth: counter-clockwise); the T-junction rule then
  // sees their final directions.
  for (int k = 0; k < n; ++k)
    if (w.closed[k] && (signed_area(w.strokes[k]) > 0) != (depth[k] % 2 == 0))
      reverse_stroke(w, endpoints, k);
  ev = evidence();
  for (int k = 0; k < n; ++k) {
    if (w.closed[k]) continue;
    if (ev[k] == 0) open.undecided.push_back(k);
    // Undecided: the surface on the side the stroke curves around (the region it and its chord
    // enclose on its left).
    if (ev[k] < 0 || (ev[k] == 0 && signed_area(w.strokes[k]) < 0)) reverse_stroke(w, endpoints, k);
  }
  return open;
}

}  // namespace smoothsketch::sketch_detail

namespace smoothsketch {

PreparedSketch reverse_strokes(const PreparedSketch& sketch, const std::vector<int>& strokes) {
  PreparedSketch out = sketch;
  sketch_detail::Work w;
  for (const Stroke& s : out.strokes) {
    w.strokes.push_back(s.points);
    w.closed.push_back(s.closed);
  }
  w.pieces = out.pieces;
  w.pieces.resize(w.strokes.size());
  for (int k : strokes) {
    sketch_detail::reverse_stroke(w, out.endpoints, k);
    for (Endpoint& e : out.endpoints)
      if (e.stroke == k) e.tangent = -1.0 * e.tangent;
  }
  for (std::size_t k = 0; k < w.strokes.size(); ++k)
    out.strokes[k].points = std::move(w.strokes[k]);
  out.pieces = std::move(w.pieces);
  return out;
}

}  // namespace smoothsketch

namespace smoothsketch {

StrokeChanges stroke_changes(const PreparedSketch& sketch) {
  StrokeChanges c;
  for (const auto& pieces : sketch.pieces) {
    for (const PreparedSketch::Piece& p : pieces)
      if (p.reversed) c.reversed.push_back(p.input_stroke);
    if (pieces.size() > 1) {
      c.joined.emplace_back();
      for (const PreparedSketch::Piece& p : pieces) c.joined.back().push_back(p.input_stroke);
    }
  }
  std::sort(c.reversed.begin(), c.reversed.end());
  return c;
}

std::vector<int> input_strokes(const PreparedSketch& sketch, const std::vector<int>& prepared) {
  std::vector<int> out;
  for (int k : prepared)
    for (const PreparedSketch::Piece& p : sketch.pieces.at(k)) out.push_back(p.input_stroke);
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace smoothsketch
