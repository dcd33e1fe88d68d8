// Exporters' artefacts: strokes that double back on themselves for a few samples, and short
// fragments left lying along other strokes where pieces overlapped.
#include <algorithm>
#include <cmath>

#include "prepare_work.hpp"
#include "segment_grid.hpp"

namespace smoothsketch::sketch_detail {
namespace {

// A turn sharper than about 150 degrees over a short arm is the pen going back on itself.
bool is_spike(Vec2 a, Vec2 b, Vec2 c, double tol) {
  const Vec2 u = b - a, v = c - b;
  const double lu = norm(u), lv = norm(v);
  if (!(lu > 0 && lv > 0) || std::min(lu, lv) > 2 * tol) return false;
  return dot(u, v) < -0.87 * lu * lv;
}

}  // namespace

void remove_spikes(Polyline& p, bool closed, double tol) {
  // Where the pen turns back at b: the samples after b that retrace the path before it go (b
  // is the retrace's far end and stays); a lone sample sticking out is dropped itself.
  auto retraces = [&](const Polyline& out, Vec2 c) {
    for (std::size_t i = out.size() - 1; i > 0; --i) {
      if (point_segment_distance2(c, out[i - 1], out[i]) <= tol * tol) return true;
      if (norm(out[i - 1] - out.back()) > 2 * tol) break;
    }
    return false;
  };
  // Each pass that changes anything drops a sample, so the passes end; a spike at an open
  // stroke's last sample is kept and does not count as a change.
  for (bool changed = true; changed && p.size() > (closed ? 3u : 2u);) {
    const std::size_t before = p.size();
    Polyline out;
    out.reserve(p.size());
    const std::size_t n = p.size();
    for (std::size_t i = 0; i < n; ++i) {
      const Vec2 c = p[i];
      if (out.size() >= 2 && is_spike(out[out.size() - 2], out.back(), c, tol)) {
        if (retraces(out, c)) continue;
        const bool last = i + 1 == n;
        if (!last || closed) {
          out.back() = c;
          continue;
        }
      }
      if (out.empty() || !(out.back() == c)) out.push_back(c);
    }
    p = std::move(out);
    remove_duplicates(p, closed);
    changed = p.size() < before;
  }
}

void drop_redundant_fragments(Work& w) {
  const int n = static_cast<int>(w.strokes.size());
  std::vector<bool> kept(n, true);
  // Lies along one other stroke: every point within tol of it, and not merely near its end (a
  // bridge between two strokes, or one of a row of overlapping pieces, is not covered).
  auto along = [&](int k, int j) {
    const Polyline& o = w.strokes[j];
    const int m = segment_count(o, w.closed[j]);
    for (Vec2 q : w.strokes[k]) {
      double best = INFINITY, t = 0.5;
      int seg = -1;
      for (int i = 0; i < m; ++i) {
        double u;
        const double d = norm(closest_on_segment(q, o[i], o[(i + 1) % o.size()], &u) - q);
        if (d < best) {
          best = d;
          t = u;
          seg = i;
        }
      }
      const bool at_end = !w.closed[j] && ((seg == 0 && t <= 0) || (seg == m - 1 && t >= 1));
      if (!(best <= (at_end ? 0.2 : 1.0) * w.tol)) return false;
    }
    return true;
  };
  auto near_kept = [&](int k) {
    for (int j = 0; j < n; ++j)
      if (j != k && kept[j] && along(k, j)) return true;
    return false;
  };
  // Shortest first, each against the strokes still kept, so two overlapping fragments do not
  // remove each other.
  std::vector<int> shorts;
  for (int k = 0; k < n; ++k)
    if (!w.closed[k] && length(w.strokes[k], false) <= 3 * w.tol) shorts.push_back(k);
  std::sort(shorts.begin(), shorts.end(), [&](int a, int b) {
    return length(w.strokes[a], false) < length(w.strokes[b], false);
  });
  int dropped = 0;
  for (int k : shorts)
    if (dropped + 1 < n && near_kept(k)) {
      kept[k] = false;
      ++dropped;
    }
  if (dropped == 0) return;
  Work out;
  for (int k = 0; k < n; ++k) {
    if (!kept[k]) continue;
    out.strokes.push_back(std::move(w.strokes[k]));
    out.closed.push_back(w.closed[k]);
    out.source.push_back(w.source[k]);
    out.pieces.push_back(std::move(w.pieces[k]));
  }
  w.strokes = std::move(out.strokes);
  w.closed = std::move(out.closed);
  w.source = std::move(out.source);
  w.pieces = std::move(out.pieces);
}

}  // namespace smoothsketch::sketch_detail
