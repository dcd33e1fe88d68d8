// SPDX-License-Identifier: GPL-3.0-or-later
#include "red_curves.hpp"

#include <algorithm>
#include <cmath>
#include <map>

namespace smoothsketch::completion {

namespace {
// The visible drawing as a planar graph: one node per prepared stroke point, a T's end merged
// into the occluder vertex it was snapped to.
struct Graph {
  std::vector<Vec2> pos;
  std::vector<std::vector<int>> out;  // half-edges leaving each node, counter-clockwise
  std::vector<int> from, to, stroke;  // per half-edge; twin of h is h ^ 1
  std::map<int, int> endpoint_at;     // node -> endpoint index (cusp tips, T nodes)
  std::vector<int> stem_neighbour;    // per endpoint: the node next to it along its own stroke
};

Graph build_graph(const PreparedSketch& s) {
  Graph g;
  std::vector<std::vector<int>> node(s.strokes.size());
  for (size_t k = 0; k < s.strokes.size(); ++k)
    for (Vec2 p : s.strokes[k].points) {
      node[k].push_back(static_cast<int>(g.pos.size()));
      g.pos.push_back(p);
    }
  std::vector<int> merged(g.pos.size());
  for (size_t i = 0; i < merged.size(); ++i) merged[i] = static_cast<int>(i);
  g.stem_neighbour.assign(s.endpoints.size(), -1);
  for (size_t i = 0; i < s.endpoints.size(); ++i) {
    const Endpoint& e = s.endpoints[i];
    if (e.stroke < 0 || static_cast<size_t>(e.stroke) >= node.size() || node[e.stroke].empty())
      continue;
    const int end = e.is_start ? node[e.stroke].front() : node[e.stroke].back();
    if (e.kind == EndpointKind::TJunction && e.occluder >= 0 &&
        static_cast<size_t>(e.occluder) < node.size() && e.occluder_point >= 0 &&
        static_cast<size_t>(e.occluder_point) < node[e.occluder].size()) {
      merged[end] = node[e.occluder][e.occluder_point];
      g.endpoint_at[merged[end]] = static_cast<int>(i);
    } else {
      g.endpoint_at[end] = static_cast<int>(i);
    }
  }
  for (size_t i = 0; i < s.endpoints.size(); ++i) {
    const Endpoint& e = s.endpoints[i];
    if (e.stroke < 0 || static_cast<size_t>(e.stroke) >= node.size() || node[e.stroke].size() < 2)
      continue;
    const auto& n = node[e.stroke];
    g.stem_neighbour[i] = merged[e.is_start ? n[1] : n[n.size() - 2]];
  }
  g.out.resize(g.pos.size());
  for (size_t k = 0; k < s.strokes.size(); ++k) {
    const auto& n = node[k];
    const size_t m = s.strokes[k].closed ? n.size() : (n.empty() ? 0 : n.size() - 1);
    for (size_t i = 0; i < m; ++i) {
      const int a = merged[n[i]], b = merged[n[(i + 1) % n.size()]];
      if (a == b) continue;
      for (auto [u, v] : {std::pair{a, b}, std::pair{b, a}}) {
        g.out[u].push_back(static_cast<int>(g.from.size()));
        g.from.push_back(u);
        g.to.push_back(v);
        g.stroke.push_back(static_cast<int>(k));
      }
    }
  }
  for (size_t v = 0; v < g.out.size(); ++v) {
    auto angle = [&](int h) {
      const Vec2 d = g.pos[g.to[h]] - g.pos[v];
      return std::atan2(d.y, d.x);
    };
    std::sort(g.out[v].begin(), g.out[v].end(), [&](int a, int b) { return angle(a) < angle(b); });
  }
  return g;
}

// The walk keeps its face on the left: after arriving at v along h, it leaves along the
// half-edge that comes next clockwise after h's twin.
int next_half_edge(const Graph& g, int h) {
  const auto& o = g.out[g.to[h]];
  const auto it = std::find(o.begin(), o.end(), h ^ 1);
  const size_t i = static_cast<size_t>(it - o.begin());
  return o[(i + o.size() - 1) % o.size()];
}
}  // namespace

std::vector<RedCurve> red_curves(const PreparedSketch& sketch) {
  const Graph g = build_graph(sketch);
  std::vector<char> used(g.from.size(), 0);
  std::vector<RedCurve> curves;
  for (size_t start = 0; start < g.from.size(); ++start) {
    if (used[start]) continue;
    RedCurve c;
    int h = static_cast<int>(start);
    for (size_t guard = 0; !used[h] && guard <= g.from.size(); ++guard) {
      used[h] = 1;
      c.edges.push_back({g.pos[g.from[h]], g.pos[g.to[h]]});
      if (c.strokes.empty() || c.strokes.back() != g.stroke[h]) c.strokes.push_back(g.stroke[h]);
      const int nh = next_half_edge(g, h);
      const int v = g.to[h];
      const auto at = g.endpoint_at.find(v);
      if (at != g.endpoint_at.end()) {
        const Endpoint& e = sketch.endpoints[at->second];
        // A cusp is passed going round its tip; a T where the walk turns between the two
        // occluder half-edges, on the side away from the stem (turning at the stem is no
        // passage). The stem may be part of the occluder's own stroke (the bean).
        const int stem = g.stem_neighbour[at->second];
        const bool passes =
            e.kind == EndpointKind::Cusp ? nh == (h ^ 1) : g.from[h] != stem && g.to[nh] != stem;
        if (passes) c.passages.push_back({at->second, e.is_start, e.kind == EndpointKind::Cusp});
      }
      h = nh;
    }
    std::sort(c.strokes.begin(), c.strokes.end());
    c.strokes.erase(std::unique(c.strokes.begin(), c.strokes.end()), c.strokes.end());
    curves.push_back(std::move(c));
  }
  return curves;
}

std::string passage_sequence(const RedCurve& curve) {
  std::string out;
  for (const Passage& p : curve.passages)
    out += std::string(p.start ? "S" : "E") + (p.cusp ? "c" : "t");
  return out;
}

std::optional<Explanation> explain_unbalanced_region(const PreparedSketch& sketch,
                                                     const OuterRegion& outer) {
  // A walk is on the outer region when most points just to its left are (a few probes may land
  // on another stroke's cells or cross a thin face).
  auto on_outer_region = [&](const RedCurve& c) {
    const double off = 4 * outer.cell();
    const size_t step = std::max<size_t>(1, c.edges.size() / 24);
    int votes = 0, total = 0;
    for (size_t i = 0; i < c.edges.size(); i += step, ++total) {
      const auto [a, b] = c.edges[i];
      votes += outer.outer(0.5 * (a + b) + off * left_normal(normalized(b - a)));
    }
    return 2 * votes > total;
  };
  for (const RedCurve& c : red_curves(sketch)) {
    if (c.passages.empty() || on_outer_region(c)) continue;
    int starts = 0;
    for (const Passage& p : c.passages) starts += p.start;
    const int ends = static_cast<int>(c.passages.size()) - starts;
    if (starts == ends) continue;
    const Endpoint& first = sketch.endpoints[c.passages.front().endpoint];
    std::string strokes;
    for (int k : c.strokes) strokes += (strokes.empty() ? "" : ", ") + std::to_string(k);
    return Explanation{
        "bounds a region (with stroke" + std::string(c.strokes.size() > 1 ? "s " : " ") + strokes +
            ") whose edge passes " + std::to_string(starts) + " stroke start" +
            (starts == 1 ? "" : "s") + " and " + std::to_string(ends) + " stroke end" +
            (ends == 1 ? "" : "s") +
            ": a hidden contour runs from an end to a start, so unless it passes under a visible "
            "contour each region needs as many of one as of the other (paper 4.1, criterion b)",
        first.stroke, first.position};
  }
  return std::nullopt;
}

}  // namespace smoothsketch::completion
