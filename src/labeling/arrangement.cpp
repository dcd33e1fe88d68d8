// SPDX-License-Identifier: GPL-3.0-or-later
#include "arrangement.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <deque>
#include <map>
#include <unordered_map>

#include "smoothsketch/error.hpp"

namespace smoothsketch::labeling {

namespace {

struct SegRef {
  int curve, seg;
};

}  // namespace

bool point_in_polygon(const std::vector<Vec2>& poly, Vec2 p) {
  bool in = false;
  const size_t n = poly.size();
  for (size_t i = 0, j = n - 1; i < n; j = i++) {
    const Vec2 a = poly[i], b = poly[j];
    if ((a.y > p.y) != (b.y > p.y) && p.x < (b.x - a.x) * (p.y - a.y) / (b.y - a.y) + a.x) in = !in;
  }
  return in;
}

int winding_number(const std::vector<Vec2>& poly, Vec2 p) {
  int w = 0;
  const size_t n = poly.size();
  for (size_t i = 0; i < n; ++i) {
    const Vec2 a = poly[i], b = poly[(i + 1) % n];
    if (a.y <= p.y) {
      if (b.y > p.y && cross(b - a, p - a) > 0) ++w;
    } else if (b.y <= p.y && cross(b - a, p - a) < 0) {
      --w;
    }
  }
  return w;
}

std::vector<SegmentCrossing> find_crossings(const std::vector<std::vector<Vec2>>& curves,
                                            const Frame& frame, double min_sine) {
  std::vector<SegRef> segs;
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
  for (int c = 0; c < static_cast<int>(curves.size()); ++c)
    for (int i = 0; i < static_cast<int>(curves[c].size()); ++i) {
      segs.push_back({c, i});
      const Vec2 p = curves[c][i];
      x0 = std::min(x0, p.x), y0 = std::min(y0, p.y), x1 = std::max(x1, p.x),
      y1 = std::max(y1, p.y);
    }
  std::vector<SegmentCrossing> out;
  if (segs.empty()) return out;
  const double extent = std::max({x1 - x0, y1 - y0, 1e-9});
  const int dim =
      std::clamp(static_cast<int>(std::sqrt(static_cast<double>(segs.size()))), 1, 1024);
  const double h = extent / dim * (1 + 1e-9);
  auto cell_of = [&](double v, double o) {
    return std::clamp(static_cast<int>((v - o) / h), 0, dim - 1);
  };
  std::vector<std::vector<int>> cells(static_cast<size_t>(dim) * dim);
  auto seg_pts = [&](int s) {
    const auto& P = curves[segs[s].curve];
    return std::pair<Vec2, Vec2>{P[segs[s].seg], P[(segs[s].seg + 1) % P.size()]};
  };
  for (int s = 0; s < static_cast<int>(segs.size()); ++s) {
    auto [a, b] = seg_pts(s);
    const int cx0 = cell_of(std::min(a.x, b.x), x0), cx1 = cell_of(std::max(a.x, b.x), x0);
    const int cy0 = cell_of(std::min(a.y, b.y), y0), cy1 = cell_of(std::max(a.y, b.y), y0);
    for (int cy = cy0; cy <= cy1; ++cy)
      for (int cx = cx0; cx <= cx1; ++cx) cells[static_cast<size_t>(cy) * dim + cx].push_back(s);
  }
  for (int cy = 0; cy < dim; ++cy)
    for (int cx = 0; cx < dim; ++cx) {
      const auto& list = cells[static_cast<size_t>(cy) * dim + cx];
      for (size_t u = 0; u < list.size(); ++u)
        for (size_t v = u + 1; v < list.size(); ++v) {
          const int i = std::min(list[u], list[v]), j = std::max(list[u], list[v]);
          auto [p, p2] = seg_pts(i);
          auto [q, q2] = seg_pts(j);
          if (p == q || p == q2 || p2 == q || p2 == q2) continue;  // share a vertex
          const Vec2 r = p2 - p, s = q2 - q;
          const double den = cross(r, s);
          if (den * den <= 1e-28 * dot(r, r) * dot(s, s)) {
            // parallel: only an overlap matters, and it is not generic
            if (std::abs(cross(q - p, r)) <= 1e-12 * norm(r) * (norm(q - p) + 1e-300)) {
              const double rr = dot(r, r);
              const double a = dot(q - p, r) / rr, b = dot(q2 - p, r) / rr;
              if (std::max(a, b) > 0 && std::min(a, b) < 1)
                throw Error("two contours overlap near " + frame.where(p) +
                            " (the completed drawing is not generic)");
            }
            continue;
          }
          const double t = cross(q - p, s) / den, w = cross(q - p, r) / den;
          if (t < -1e-12 || t > 1 + 1e-12 || w < -1e-12 || w > 1 + 1e-12) continue;
          const Vec2 x = p + t * r;
          if (cell_of(x.x, x0) != cx || cell_of(x.y, y0) != cy)
            continue;  // counted in its own cell
          if (t < 1e-9 || t > 1 - 1e-9 || w < 1e-9 || w > 1 - 1e-9)
            throw Error("a contour touches another one at " + frame.where(x) +
                        " without crossing it (not generic)");
          if (den * den < min_sine * min_sine * dot(r, r) * dot(s, s))
            throw Error("two contours cross at a grazing angle at " + frame.where(x) +
                        " (not transverse)");
          out.push_back({segs[i].curve, segs[i].seg, segs[j].curve, segs[j].seg, t, w, x});
        }
    }
  return out;
}

std::vector<Vec2> Arrangement::run_points(int r) const {
  const Run& run = runs[r];
  const auto& P = drawing.curves[run.curve].points;
  const int n = static_cast<int>(P.size());
  std::vector<Vec2> out;
  int i = run.begin;
  out.push_back(P[i]);
  do {
    i = (i + 1) % n;
    out.push_back(P[i]);
  } while (i != run.end);
  return out;
}

Arrangement build_arrangement(const LabeledDrawing& in, double min_sine) {
  Arrangement A;
  const int nc = static_cast<int>(in.curves.size());
  std::vector<std::vector<Vec2>> pts(nc);
  for (int c = 0; c < nc; ++c) {
    pts[c] = in.curves[c].points;
    const size_t n = pts[c].size();
    if (n < 3) throw Error("a completed curve has fewer than 3 points", c);
    if (in.curves[c].visible.size() != n)
      throw Error("a completed curve needs one visible flag per segment", c);
    for (size_t i = 0; i < n; ++i)
      if (pts[c][i] == pts[c][(i + 1) % n])
        throw Error("a completed curve has a zero-length segment", c, static_cast<int>(i));
  }
  // 1. Insert crossings into both curves.
  const auto xs = find_crossings(pts, in.frame, min_sine);
  std::vector<std::vector<std::vector<std::pair<double, Vec2>>>> cuts(nc);
  for (int c = 0; c < nc; ++c) cuts[c].resize(pts[c].size());
  for (const auto& x : xs) {
    cuts[x.ca][x.sa].push_back({x.ta, x.p});
    cuts[x.cb][x.sb].push_back({x.tb, x.p});
  }
  A.drawing.frame = in.frame;
  A.drawing.curves.resize(nc);
  for (int c = 0; c < nc; ++c) {
    const LabeledCurve& src = in.curves[c];
    LabeledCurve& dst = A.drawing.curves[c];
    std::vector<int> new_index(pts[c].size());
    for (size_t i = 0; i < pts[c].size(); ++i) {
      new_index[i] = static_cast<int>(dst.points.size());
      dst.points.push_back(pts[c][i]);
      dst.visible.push_back(src.visible[i]);
      auto& cs = cuts[c][i];
      std::sort(cs.begin(), cs.end(), [](auto& a, auto& b) { return a.first < b.first; });
      for (auto& [t, p] : cs) {
        if (p == dst.points.back())
          throw Error("two crossings coincide at " + in.frame.where(p) + " (not generic)");
        dst.points.push_back(p);
        dst.visible.push_back(src.visible[i]);
      }
    }
    for (int k : src.cusps) dst.cusps.push_back(new_index.at(k));
    dst.label.assign(dst.points.size(), 0);
  }
  // 2. Nodes: vertices shared by two strands are crossings (T-points and inserted crossings).
  A.curve_offset.resize(nc + 1, 0);
  for (int c = 0; c < nc; ++c)
    A.curve_offset[c + 1] = A.curve_offset[c] + static_cast<int>(A.drawing.curves[c].points.size());
  A.node_of_point_flat.assign(A.curve_offset[nc], -1);
  struct KeyHash {
    size_t operator()(const std::pair<double, double>& k) const {
      uint64_t a, b;
      std::memcpy(&a, &k.first, 8), std::memcpy(&b, &k.second, 8);
      return std::hash<uint64_t>()(a * 0x9E3779B97F4A7C15ull ^ b);
    }
  };
  std::unordered_map<std::pair<double, double>, std::vector<std::pair<int, int>>, KeyHash> where;
  for (int c = 0; c < nc; ++c) {
    const auto& P = A.drawing.curves[c].points;
    for (int i = 0; i < static_cast<int>(P.size()); ++i) where[{P[i].x, P[i].y}].push_back({c, i});
  }
  for (auto& [key, list] : where) {
    if (list.size() < 2) continue;
    const Vec2 p{key.first, key.second};
    if (list.size() > 2)
      throw Error("three contour strands meet at " + in.frame.where(p) +
                  " (a triple point is not generic)");
    Node node;
    node.p = p;
    node.kind = Node::Kind::Crossing;
    for (auto [c, i] : list) node.passes.push_back({c, i, {}, -1, -1});
    const int id = static_cast<int>(A.nodes.size());
    for (auto [c, i] : list) A.node_of_point_flat[A.curve_offset[c] + i] = id;
    A.nodes.push_back(node);
  }
  // Deterministic node order (the hash map's order is not).
  {
    std::vector<int> order(A.nodes.size());
    for (size_t k = 0; k < order.size(); ++k) order[k] = static_cast<int>(k);
    std::sort(order.begin(), order.end(), [&](int a, int b) {
      const auto& pa = A.nodes[a].passes[0];
      const auto& pb = A.nodes[b].passes[0];
      return std::pair(pa.curve, pa.index) < std::pair(pb.curve, pb.index);
    });
    std::vector<Node> sorted;
    std::vector<int> remap(order.size());
    for (size_t k = 0; k < order.size(); ++k)
      sorted.push_back(A.nodes[order[k]]), remap[order[k]] = static_cast<int>(k);
    A.nodes = std::move(sorted);
    for (int& v : A.node_of_point_flat)
      if (v >= 0) v = remap[v];
  }
  for (int c = 0; c < nc; ++c)
    for (int k : A.drawing.curves[c].cusps) {
      int& v = A.node_of_point_flat[A.curve_offset[c] + k];
      if (v >= 0)
        throw Error("a cusp lies on a crossing at " +
                    in.frame.where(A.drawing.curves[c].points[k]) + " (not generic)");
      v = static_cast<int>(A.nodes.size());
      A.nodes.push_back({A.drawing.curves[c].points[k], Node::Kind::Cusp, {{c, k, {}, -1, -1}}});
    }
  for (int c = 0; c < nc; ++c) {
    auto& curve = A.drawing.curves[c];
    for (int i = 0; i < static_cast<int>(curve.points.size()); ++i) {
      const int v = A.node_at(c, i);
      if (v >= 0 && A.nodes[v].kind == Node::Kind::Crossing) curve.crossings.push_back(i);
    }
  }
  // 3. Runs between consecutive nodes of each curve.
  A.curve_runs.resize(nc);
  for (int c = 0; c < nc; ++c) {
    const auto& curve = A.drawing.curves[c];
    const int n = static_cast<int>(curve.points.size());
    std::vector<int> ev;
    for (int i = 0; i < n; ++i)
      if (A.node_at(c, i) >= 0) ev.push_back(i);
    if (ev.empty()) {
      A.node_of_point_flat[A.curve_offset[c]] = static_cast<int>(A.nodes.size());
      A.nodes.push_back({curve.points[0], Node::Kind::Artificial, {{c, 0, {}, -1, -1}}});
      ev.push_back(0);
    }
    for (size_t k = 0; k < ev.size(); ++k) {
      Run run;
      run.curve = c;
      run.begin = ev[k];
      run.end = ev[(k + 1) % ev.size()];
      run.from_node = A.node_at(c, run.begin);
      run.to_node = A.node_at(c, run.end);
      run.visible = curve.visible[run.begin];
      for (int i = run.begin;; i = (i + 1) % n) {
        if (curve.visible[i] != run.visible)
          throw Error("a contour changes visibility at " + in.frame.where(curve.points[i]) +
                          ", which is neither a cusp nor a crossing",
                      c, i);
        if ((i + 1) % n == run.end) break;
      }
      A.curve_runs[c].push_back(static_cast<int>(A.runs.size()));
      A.runs.push_back(run);
    }
  }
  for (int r = 0; r < static_cast<int>(A.runs.size()); ++r) {
    const Run& run = A.runs[r];
    for (Pass& p : A.nodes[run.from_node].passes)
      if (p.curve == run.curve && p.index == run.begin) p.run_out = r;
    for (Pass& p : A.nodes[run.to_node].passes)
      if (p.curve == run.curve && p.index == run.end) p.run_in = r;
  }
  for (Node& node : A.nodes)
    for (Pass& p : node.passes) {
      const auto& P = A.drawing.curves[p.curve].points;
      const int n = static_cast<int>(P.size());
      p.dir = normalized(P[(p.index + 1) % n] - P[(p.index + n - 1) % n]);
    }
  // 4. Half-edges, next pointers (face on the left), walks.
  const int nh = 2 * static_cast<int>(A.runs.size());
  std::vector<int> origin(nh), head(nh);
  std::vector<double> angle(nh);
  for (int r = 0; r < static_cast<int>(A.runs.size()); ++r) {
    const Run& run = A.runs[r];
    const auto& P = A.drawing.curves[run.curve].points;
    const int n = static_cast<int>(P.size());
    origin[2 * r] = run.from_node, head[2 * r] = run.to_node;
    origin[2 * r + 1] = run.to_node, head[2 * r + 1] = run.from_node;
    const Vec2 d0 = P[(run.begin + 1) % n] - P[run.begin];
    const Vec2 d1 = P[(run.end + n - 1) % n] - P[run.end];
    angle[2 * r] = std::atan2(d0.y, d0.x);
    angle[2 * r + 1] = std::atan2(d1.y, d1.x);
  }
  std::vector<std::vector<int>> out(A.nodes.size());
  for (int h = 0; h < nh; ++h) out[origin[h]].push_back(h);
  std::vector<int> pos(nh);
  for (auto& list : out) {
    std::sort(list.begin(), list.end(), [&](int a, int b) { return angle[a] < angle[b]; });
    for (size_t k = 0; k < list.size(); ++k) pos[list[k]] = static_cast<int>(k);
  }
  std::vector<int> next(nh);
  for (int h = 0; h < nh; ++h) {
    const auto& list = out[head[h]];
    const int tw = h ^ 1;
    const int k = pos[tw];
    next[h] = list[(k + list.size() - 1) % list.size()];  // clockwise neighbour of the twin
  }
  std::vector<int> walk_of(nh, -1);
  std::vector<double> area;
  std::vector<std::vector<Vec2>> polys;
  for (int h0 = 0; h0 < nh; ++h0) {
    if (walk_of[h0] >= 0) continue;
    std::vector<int> walk;
    std::vector<Vec2> poly;
    for (int h = h0; walk_of[h] < 0; h = next[h]) {
      walk_of[h] = static_cast<int>(A.walks.size());
      walk.push_back(h);
      auto rp = A.run_points(h / 2);
      if (h & 1) std::reverse(rp.begin(), rp.end());
      poly.insert(poly.end(), rp.begin(), rp.end() - 1);
    }
    double a = 0;
    for (size_t i = 0; i < poly.size(); ++i) a += cross(poly[i], poly[(i + 1) % poly.size()]);
    area.push_back(a / 2);
    polys.push_back(std::move(poly));
    A.walks.push_back(std::move(walk));
  }
  // 5. Faces: each positive walk bounds one face; the others are holes of the smallest
  // positive walk around them, or belong to the unbounded face.
  const int nw = static_cast<int>(A.walks.size());
  A.walk_face.assign(nw, -1);
  for (int w = 0; w < nw; ++w)
    if (area[w] > 0) {
      A.walk_face[w] = static_cast<int>(A.faces.size());
      A.faces.push_back({{w}, 0, false});
    }
  A.unbounded_face = static_cast<int>(A.faces.size());
  A.faces.push_back({{}, 0, true});
  for (int w = 0; w < nw; ++w) {
    if (area[w] > 0) continue;
    const int h = A.walks[w][0];
    auto rp = A.run_points(h / 2);
    if (h & 1) std::reverse(rp.begin(), rp.end());
    const Vec2 a = rp[0], b = rp[1];
    const Vec2 test = 0.5 * (a + b) + 1e-4 * norm(b - a) * left_normal(normalized(b - a));
    int best = -1;
    for (int v = 0; v < nw; ++v)
      if (area[v] > 0 && (best < 0 || area[v] < area[best]) && point_in_polygon(polys[v], test))
        best = v;
    const int f = best < 0 ? A.unbounded_face : A.walk_face[best];
    A.walk_face[w] = f;
    A.faces[f].walks.push_back(w);
  }
  for (int r = 0; r < static_cast<int>(A.runs.size()); ++r) {
    A.runs[r].left_face = A.walk_face[walk_of[2 * r]];
    A.runs[r].right_face = A.walk_face[walk_of[2 * r + 1]];
  }
  // 6. Sheet counts: crossing a contour from its right to its left adds 2.
  std::vector<std::vector<std::pair<int, int>>> adj(A.faces.size());
  for (const Run& run : A.runs) {
    adj[run.right_face].push_back({run.left_face, +2});
    adj[run.left_face].push_back({run.right_face, -2});
  }
  std::vector<bool> seen(A.faces.size(), false);
  std::deque<int> queue{A.unbounded_face};
  seen[A.unbounded_face] = true;
  while (!queue.empty()) {
    const int f = queue.front();
    queue.pop_front();
    for (auto [g, d] : adj[f]) {
      if (!seen[g]) {
        seen[g] = true;
        A.faces[g].sheets = A.faces[f].sheets + d;
        queue.push_back(g);
      } else if (A.faces[g].sheets != A.faces[f].sheets + d) {
        throw Error(
            "sheet counts of the completed drawing are inconsistent (the curves are not closed or "
            "not generic)");
      }
    }
  }
  return A;
}

}  // namespace smoothsketch::labeling
