// Joining stroke pieces whose ends meet, whatever direction each piece was drawn in.
#include <algorithm>
#include <cmath>

#include "prepare_work.hpp"
#include "smoothsketch/error.hpp"

namespace smoothsketch::sketch_detail {
namespace {

// One end of an open stroke; tips 2k and 2k + 1 are stroke k's start and end.
struct Tip {
  int stroke;
  bool is_start;
  Vec2 p;
  Vec2 out;        // unit direction pointing away from the stroke
  double spacing;  // the pen's sampling there: the longest of the last few segments
};

Tip make_tip(const Polyline& P, int k, bool is_start, double span) {
  return {k, is_start, is_start ? P.front() : P.back(),
          is_start ? -1.0 * start_tangent(P, span) : end_tangent(P, span),
          end_sampling(P, is_start)};
}

int tip_index(int stroke, bool is_start) { return 2 * stroke + (is_start ? 0 : 1); }

double reach(const Tip& a, const Tip& b, double tol) {
  return pen_reach(tol, std::max(a.spacing, b.spacing));
}

// Pieces that overlap by more than a sample: each end lies on the other piece, behind the
// other's end, within kOverlapReach tolerances.
constexpr double kOverlapReach = 6;

double distance_to(const Polyline& p, Vec2 q) {
  double d2 = INFINITY;
  for (std::size_t i = 0; i + 1 < p.size(); ++i)
    d2 = std::min(d2, point_segment_distance2(q, p[i], p[i + 1]));
  return std::sqrt(d2);
}

bool overlapping(const Work& w, const Tip& a, const Tip& b) {
  if (a.stroke == b.stroke || norm(a.p - b.p) > kOverlapReach * w.tol) return false;
  if (dot(a.out, b.out) > -0.5 || dot(b.p - a.p, a.out) >= 0) return false;
  return distance_to(w.strokes[b.stroke], a.p) <= w.tol &&
         distance_to(w.strokes[a.stroke], b.p) <= w.tol;
}

// Pairs tips greedily, best continuation first: where three ends meet, the two that continue
// each other join and the third stays an end (a T-junction's stem on the joined occluder).
std::vector<int> pair_tips(const Work& w, const std::vector<Tip>& tips) {
  struct Link {
    int a, b;
    double score;
  };
  std::vector<int> order(tips.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
  std::sort(order.begin(), order.end(), [&](int u, int v) { return tips[u].p.x < tips[v].p.x; });
  std::vector<Link> links;
  for (std::size_t i = 0; i < order.size(); ++i)
    for (std::size_t j = i + 1;
         j < order.size() && tips[order[j]].p.x - tips[order[i]].p.x <= kOverlapReach * w.tol;
         ++j) {
      const Tip& a = tips[order[i]];
      const Tip& b = tips[order[j]];
      if (a.stroke == b.stroke && length(w.strokes[a.stroke], false) <= 3 * w.tol) continue;
      const double r = reach(a, b, w.tol);
      const double d = norm(a.p - b.p);
      if (d > r && !overlapping(w, a, b)) continue;
      const double c = dot(a.out, b.out);  // -1: the pieces continue each other
      if (c > 0.5) continue;               // a turn of more than 120 degrees is no join
      // Overlapping pieces meet with no gap: only a gap ahead and a sideways offset count, so
      // along a row of overlapping fragments each joins the next, not the one after.
      const Vec2 ab = b.p - a.p;
      const double ahead = std::max(0.0, 0.5 * (dot(ab, a.out) - dot(ab, b.out)));
      const double gap = std::hypot(ahead, std::abs(cross(ab, a.out)));
      // A straight continuation (under 18 degrees) goes before any bend: where a stem meets
      // an occluder's split obliquely, the occluder's pieces join.
      links.push_back({order[i], order[j], c + gap / r + (c > -0.95 ? 1.0 : 0.0)});
    }
  std::sort(links.begin(), links.end(),
            [](const Link& u, const Link& v) { return u.score < v.score; });
  std::vector<int> partner(tips.size(), -1);
  for (const Link& l : links)
    if (partner[l.a] < 0 && partner[l.b] < 0) {
      partner[l.a] = l.b;
      partner[l.b] = l.a;
    }
  return partner;
}

// Appends `piece` to `acc` where they meet, dropping the samples of either that run past the
// meeting point (an overshoot) within `r` of it; a gap becomes a straight segment.
void append_trimmed(Polyline& acc, const Polyline& piece, double r, double span) {
  if (acc.empty()) {
    acc = piece;
    return;
  }
  const Vec2 t = end_tangent(acc, span);
  const Vec2 meet = piece.front();
  while (acc.size() > 2 && norm(acc.back() - meet) <= r && dot(acc.back() - meet, t) > 0)
    acc.pop_back();
  std::size_t i = 0;
  while (piece.size() - i > 2 && norm(piece[i] - acc.back()) <= r &&
         dot(piece[i] - acc.back(), t) < 0)
    ++i;
  for (; i < piece.size(); ++i)
    if (!(piece[i] == acc.back())) acc.push_back(piece[i]);
}

// A closed chain: trims where its last piece overlaps its first, as append_trimmed does.
void close_trimmed(Polyline& p, double r, double span) {
  if (p.size() < 6) return;
  const Vec2 t = end_tangent(p, span);
  while (p.size() > 4 && norm(p.back() - p.front()) <= r && dot(p.back() - p.front(), t) > 0)
    p.pop_back();
  std::size_t i = 0;
  while (p.size() - i > 4 && norm(p[i] - p.back()) <= r && dot(p[i] - p.back(), t) < 0) ++i;
  p.erase(p.begin(), p.begin() + static_cast<std::ptrdiff_t>(i));
  while (p.size() > 2 && p.back() == p.front()) p.pop_back();
}

// Both tips of every stroke, indexed by tip_index.
std::vector<Tip> stroke_tips(const Work& w, double span) {
  const int n = static_cast<int>(w.strokes.size());
  std::vector<Tip> tips(2 * n);
  for (int k = 0; k < n; ++k) {
    tips[tip_index(k, true)] = make_tip(w.strokes[k], k, true, span);
    tips[tip_index(k, false)] = make_tip(w.strokes[k], k, false, span);
  }
  return tips;
}

// The tip each tip joins (-1: none); only open strokes' tips are paired.
std::vector<int> tip_partners(const Work& w, const std::vector<Tip>& tips) {
  const int n = static_cast<int>(w.strokes.size());
  std::vector<Tip> open_tips;
  std::vector<int> open_index;  // tip index of each open tip
  for (int k = 0; k < n; ++k)
    if (!w.closed[k])
      for (bool s : {true, false}) {
        open_tips.push_back(tips[tip_index(k, s)]);
        open_index.push_back(tip_index(k, s));
      }
  std::vector<int> partner(2 * n, -1);
  const std::vector<int> p = pair_tips(w, open_tips);
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p[i] >= 0) partner[open_index[i]] = open_index[p[i]];
  return partner;
}

// A chain of strokes: (stroke, reversed) in order.
using Chain = std::vector<std::pair<int, bool>>;

// Walks a chain from tip `first` (the chain's start), marking its strokes used.
Chain walk_chain(int first, const std::vector<int>& partner, std::vector<bool>& used) {
  Chain chain;
  for (int t = first; t >= 0;) {
    const int k = t / 2;
    if (used[k]) break;
    used[k] = true;
    chain.push_back({k, t % 2 == 1});  // entered at its end: runs reversed
    t = partner[t ^ 1];
  }
  return chain;
}

// The free tip reached walking back from stroke k's start, or -1 when k lies on a cycle.
int free_tip_before(int k, const std::vector<int>& partner) {
  for (int t = tip_index(k, true);;) {
    if (partner[t] < 0) return t;
    const int next = partner[t] ^ 1;
    if (next / 2 == k) return -1;
    t = next;
  }
}

// An open chain runs the way most of its length was drawn.
Chain along_most_drawn(const Work& w, Chain chain) {
  auto drawn_length = [&](bool reversed) {
    double L = 0;
    for (auto [k, r] : chain)
      if (r == reversed) L += length(w.strokes[k], false);
    return L;
  };
  Chain flipped(chain.rbegin(), chain.rend());
  for (auto& [s, r] : flipped) r = !r;
  if (drawn_length(true) > drawn_length(false)) chain = flipped;
  return chain;
}

// The joined strokes, in the Work's parallel lists.
struct JoinedStrokes {
  std::vector<Polyline> strokes;
  std::vector<bool> closed;
  std::vector<int> source;
  std::vector<std::vector<PreparedSketch::Piece>> pieces;
};

// One stroke from a chain: the pieces trimmed where they overlap at the joins (and at the
// closing join of a cycle of open strokes), with the input pieces it came from.
void emit_chain(const Work& w, const std::vector<Tip>& tips, double span, const Chain& chain,
                bool is_closed, JoinedStrokes& out) {
  Polyline p;
  std::vector<PreparedSketch::Piece> made;
  for (std::size_t i = 0; i < chain.size(); ++i) {
    auto [k, r] = chain[i];
    Polyline piece = w.strokes[k];
    if (r) std::reverse(piece.begin(), piece.end());
    double rr = w.tol;
    if (i > 0) {
      const Tip& a = tips[tip_index(chain[i - 1].first, chain[i - 1].second)];
      const Tip& b = tips[tip_index(k, !r)];
      rr = std::max(reach(a, b, w.tol), norm(a.p - b.p) + w.tol);  // covers an overlap
    }
    append_trimmed(p, piece, rr, span);
    for (PreparedSketch::Piece q : w.pieces[k]) made.push_back({q.input_stroke, q.reversed != r});
    if (r) std::reverse(made.end() - static_cast<std::ptrdiff_t>(w.pieces[k].size()), made.end());
  }
  if (is_closed) {
    if (!w.closed[chain[0].first])
      close_trimmed(p, std::max(3 * w.tol, norm(p.back() - p.front()) + w.tol), span);
    if (p.size() < 3 || unsigned_area(p) < kMinClosedArea)
      throw Error("closed stroke has zero area", w.source[chain[0].first]);
  }
  out.strokes.push_back(std::move(p));
  out.closed.push_back(is_closed);
  out.source.push_back(w.source[chain[0].first]);
  out.pieces.push_back(std::move(made));
}

}  // namespace

double end_sampling(const Polyline& p, bool at_start) {
  const int n = static_cast<int>(p.size());
  double h = 0;
  for (int i = 0; i < std::min(3, n - 1); ++i)
    h = std::max(h, at_start ? norm(p[i + 1] - p[i]) : norm(p[n - 1 - i] - p[n - 2 - i]));
  return h;
}

double pen_reach(double tol, double sampling) {
  return std::min(3 * tol, std::max(tol, 1.5 * sampling));
}

void join_chains(Work& w) {
  const int n = static_cast<int>(w.strokes.size());
  const double span = 2 * w.tol;
  const std::vector<Tip> tips = stroke_tips(w, span);
  const std::vector<int> partner = tip_partners(w, tips);
  // In input order of each chain's first-listed stroke; a cycle starts at its lowest index.
  std::vector<bool> used(n, false);
  JoinedStrokes out;
  for (int k = 0; k < n; ++k) {
    if (used[k]) continue;
    if (w.closed[k]) {
      used[k] = true;
      emit_chain(w, tips, span, {{k, false}}, true, out);
      continue;
    }
    const int free_tip = free_tip_before(k, partner);
    if (free_tip < 0)
      emit_chain(w, tips, span, walk_chain(tip_index(k, true), partner, used), true, out);
    else
      emit_chain(w, tips, span, along_most_drawn(w, walk_chain(free_tip, partner, used)), false,
                 out);
  }
  w.strokes = std::move(out.strokes);
  w.closed = std::move(out.closed);
  w.source = std::move(out.source);
  w.pieces = std::move(out.pieces);
}

}  // namespace smoothsketch::sketch_detail
