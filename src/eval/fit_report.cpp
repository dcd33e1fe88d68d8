// SPDX-License-Identifier: GPL-3.0-or-later
// The fit report: topology, self-intersections, silhouette IoU, visible-contour distances,
// quality and roundness, by the rules in docs/pipeline.md, "Fit report".
#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>
#include <unordered_map>

#include "raster.hpp"
#include "smoothsketch/error.hpp"
#include "smoothsketch/eval.hpp"
#include "smoothsketch/self_intersections.hpp"
#include "smoothsketch/tolerances.hpp"

namespace smoothsketch {

namespace {
using eval::PixelFrame;

// A face is front-facing where its unit normal's z exceeds this: one seen edge-on is not.
constexpr double kFacingZ = 1e-9;
// A contour sample is hidden only by a face nearer than the median edge plus this fraction of
// the drawing's diagonal, so the faces around the contour do not hide it.
constexpr double kOcclusionSlack = 1e-3;
// The smallest cell of the sample grids (output units): positive however fine the raster.
constexpr double kMinGridCell = 1e-12;
// A face seen edge-on (projected area below this fraction of its squared edges) hides nothing.
constexpr double kEdgeOnArea = 1e-12;
// A sample on a face's edge is not hidden by that face: only samples this far inside are.
constexpr double kStrictlyInside = 1e-9;

struct WorldStroke {
  std::vector<Vec2> p;  // world (x, -y_screen)
  bool closed = false;
};

std::vector<WorldStroke> world_strokes(const Sketch& s) {
  std::vector<WorldStroke> out;
  for (const Stroke& st : s.strokes) {
    WorldStroke w;
    for (const Vec2& q : st.points)
      if (w.p.empty() || !(w.p.back() == Vec2{q.x, -q.y})) w.p.push_back({q.x, -q.y});
    if (st.closed && w.p.size() > 2 && w.p.front() == w.p.back()) w.p.pop_back();
    if (w.p.size() < 2) continue;
    w.closed = st.closed && w.p.size() >= 3;
    out.push_back(w);
  }
  if (out.empty()) throw Error("eval: the sketch has no usable stroke");
  return out;
}

double point_segment(Vec2 p, Vec2 a, Vec2 b, Vec2* q) {
  const Vec2 d = b - a;
  const double l2 = dot(d, d);
  const double t = std::clamp(dot(p - a, d) / std::max(l2, kNonZero), 0.0, 1.0);
  *q = a + t * d;
  return norm(p - *q);
}

struct Junction {
  Vec2 p, snap;
};

// The interface rule: an open-stroke endpoint within 1% of the diagonal of another stroke,
// or of a far part (> 3 tol of arc length away) of its own, is a T-junction; else a cusp.
std::vector<Junction> classify_endpoints(const std::vector<WorldStroke>& s, double diag,
                                         int* cusps) {
  const double tol = 0.01 * diag;
  std::vector<Junction> out;
  *cusps = 0;
  for (size_t k = 0; k < s.size(); ++k) {
    if (s[k].closed) continue;
    std::vector<double> arc(s[k].p.size(), 0.0);
    for (size_t i = 1; i < arc.size(); ++i) arc[i] = arc[i - 1] + norm(s[k].p[i] - s[k].p[i - 1]);
    const double total = arc.back();
    for (int end = 0; end < 2; ++end) {
      const Vec2 p = end == 0 ? s[k].p.front() : s[k].p.back();
      double best = std::numeric_limits<double>::infinity();
      Vec2 snap{};
      for (size_t j = 0; j < s.size(); ++j) {
        const auto& q = s[j].p;
        const size_t segs = s[j].closed ? q.size() : q.size() - 1;
        double a0 = 0;
        for (size_t i = 0; i < segs; ++i) {
          const Vec2 a = q[i], b = q[(i + 1) % q.size()];
          const double a1 = a0 + norm(b - a);
          bool far = true;
          if (j == k) far = end == 0 ? a0 > 3 * tol : a1 < total - 3 * tol;
          Vec2 c;
          const double d = point_segment(p, a, b, &c);
          if (far && d < best) {
            best = d;
            snap = c;
          }
          a0 = a1;
        }
      }
      if (best <= tol)
        out.push_back({p, snap});
      else
        ++*cusps;
    }
  }
  return out;
}

std::vector<char> drawing_region(const std::vector<WorldStroke>& strokes,
                                 const std::vector<Junction>& tj, const PixelFrame& fr,
                                 bool* outer_covered) {
  const int W = fr.W, H = fr.H;
  std::vector<char> bar(static_cast<size_t>(W) * H, 0);
  auto px = [&](const std::vector<Vec2>& p) {
    std::vector<Vec2> o;
    for (const Vec2& q : p) o.push_back(fr.to_px(q));
    return o;
  };
  for (const auto& s : strokes) eval::mark_polyline(bar, W, H, px(s.p), s.closed);
  for (const Junction& j : tj) {
    Vec2 q = j.snap;
    const Vec2 d = q - j.p;
    if (norm(d) > 0) q = q + (1.0 / fr.scale / norm(d)) * d;  // overshoot by one pixel
    eval::mark_polyline(bar, W, H, px({j.p, q}), false);
  }
  int nlab = 0;
  const std::vector<int> lab = eval::label_components(bar, W, H, &nlab);
  std::vector<int> votes(nlab + 1, 0);
  const double pxw = 1.0 / fr.scale;
  for (const auto& s : strokes) {
    const std::vector<Vec2> S = eval::resample_polyline(s.p, s.closed, pxw);
    const size_t n = S.size();
    if (n < 2) continue;
    for (size_t i = 0; i < n; ++i) {
      Vec2 t;
      if (s.closed)
        t = S[(i + 1) % n] - S[(i + n - 1) % n];
      else if (i == 0)
        t = S[1] - S[0];
      else if (i + 1 == n)
        t = S[n - 1] - S[n - 2];
      else
        t = 0.5 * (S[i + 1] - S[i - 1]);
      t = (1.0 / std::max(norm(t), kNonZero)) * t;
      const Vec2 nl = left_normal(t);
      int l[3];
      for (int k = 0; k < 3; ++k) {
        const Vec2 q = fr.to_px(S[i] + ((1.5 + k) * pxw) * nl);
        const int u = std::clamp(static_cast<int>(std::floor(q.x)), 0, W - 1);
        const int v = std::clamp(static_cast<int>(std::floor(q.y)), 0, H - 1);
        l[k] = lab[static_cast<size_t>(v) * W + u];
      }
      if (l[0] == l[1] && l[1] == l[2] && l[0] > 0) votes[l[0]]++;
    }
  }
  std::vector<char> covered(nlab + 1, 0);
  for (int i = 1; i <= nlab; ++i) covered[i] = votes[i] >= 2;
  std::vector<char> region(bar.size(), 0);
  for (size_t i = 0; i < bar.size(); ++i) region[i] = covered[lab[i]];
  // Stroke pixels take the value of the nearest non-stroke pixel.
  std::vector<char> seed(bar.size());
  for (size_t i = 0; i < bar.size(); ++i) seed[i] = !bar[i];
  std::vector<double> d2;
  std::vector<int> nearest;
  eval::distance_transform(seed, W, H, d2, nearest);
  for (size_t i = 0; i < bar.size(); ++i)
    if (bar[i] && nearest[i] >= 0) region[i] = region[nearest[i]];
  *outer_covered = false;
  for (int x = 0; x < W; ++x)
    for (int y : {0, H - 1})
      *outer_covered = *outer_covered || (lab[y * W + x] > 0 && covered[lab[y * W + x]]);
  for (int y = 0; y < H; ++y)
    for (int x : {0, W - 1})
      *outer_covered = *outer_covered || (lab[y * W + x] > 0 && covered[lab[y * W + x]]);
  return region;
}

double percentile(std::vector<double> v, double q) {  // linear interpolation (numpy default)
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const double pos = q / 100.0 * (v.size() - 1);
  const size_t i = static_cast<size_t>(std::floor(pos));
  const double f = pos - i;
  return i + 1 < v.size() ? v[i] * (1 - f) + v[i + 1] * f : v[i];
}

// Nearest-sample distances through a uniform grid.
std::vector<double> nearest_distances(const std::vector<Vec2>& from, const std::vector<Vec2>& to,
                                      double cell) {
  std::vector<double> out(from.size(), std::numeric_limits<double>::infinity());
  if (to.empty()) return out;
  double x0 = to[0].x, y0 = to[0].y, x1 = x0, y1 = y0;
  for (const Vec2& p : to) {
    x0 = std::min(x0, p.x);
    y0 = std::min(y0, p.y);
    x1 = std::max(x1, p.x);
    y1 = std::max(y1, p.y);
  }
  const int gw = static_cast<int>((x1 - x0) / cell) + 1,
            gh = static_cast<int>((y1 - y0) / cell) + 1;
  std::vector<std::vector<int>> grid(static_cast<size_t>(gw) * gh);
  for (size_t i = 0; i < to.size(); ++i)
    grid[static_cast<size_t>((to[i].y - y0) / cell) * gw +
         static_cast<size_t>((to[i].x - x0) / cell)]
        .push_back(static_cast<int>(i));
  for (size_t i = 0; i < from.size(); ++i) {
    const Vec2 p = from[i];
    const int cx = static_cast<int>(std::floor((p.x - x0) / cell)),
              cy = static_cast<int>(std::floor((p.y - y0) / cell));
    double best = std::numeric_limits<double>::infinity();
    // Rings of cells around (cx, cy), until the ring is farther than the best so far.
    const int rmax =
        std::max({std::abs(cx), std::abs(cy), std::abs(gw - 1 - cx), std::abs(gh - 1 - cy)});
    auto visit = [&](int x, int y) {
      if (x < 0 || y < 0 || x >= gw || y >= gh) return;
      for (int j : grid[static_cast<size_t>(y) * gw + x]) best = std::min(best, norm(p - to[j]));
    };
    for (int r = 0; r <= rmax; ++r) {
      if (best < (r - 1) * cell) break;
      if (r == 0) {
        visit(cx, cy);
        continue;
      }
      for (int x = std::max(cx - r, 0); x <= std::min(cx + r, gw - 1); ++x) {
        visit(x, cy - r);
        visit(x, cy + r);
      }
      for (int y = std::max(cy - r + 1, 0); y <= std::min(cy + r - 1, gh - 1); ++y) {
        visit(cx - r, y);
        visit(cx + r, y);
      }
    }
    out[i] = best;
  }
  return out;
}

DistanceStats stats(const std::vector<double>& d, double diag) {
  DistanceStats s;
  if (d.empty()) return s;
  std::vector<double> n(d.size());
  double sum = 0, mx = 0;
  int within = 0;
  for (size_t i = 0; i < d.size(); ++i) {
    n[i] = d[i] / diag;
    sum += n[i];
    mx = std::max(mx, n[i]);
    within += n[i] <= 0.01;
  }
  s.mean = sum / n.size();
  s.max = mx;
  s.p95 = percentile(n, 95);
  s.within_1pct = double(within) / n.size();
  s.valid = true;
  return s;
}

// The drawing's bounding box and diagonal (1 for a drawing of one point).
struct DrawingBox {
  Vec2 lo, hi;
  double diag = 1;
};

DrawingBox drawing_box(const std::vector<WorldStroke>& strokes) {
  DrawingBox b{strokes[0].p[0], strokes[0].p[0]};
  for (const auto& s : strokes)
    for (const Vec2& p : s.p) {
      b.lo = {std::min(b.lo.x, p.x), std::min(b.lo.y, p.y)};
      b.hi = {std::max(b.hi.x, p.x), std::max(b.hi.y, p.y)};
    }
  b.diag = norm(b.hi - b.lo);
  if (b.diag <= 0) b.diag = 1;
  return b;
}

// The raster frame: the union of drawing and mesh bounding boxes, clamped to two drawing sizes
// around the drawing so a stray vertex cannot shrink the drawing to a few pixels.
PixelFrame report_frame(const DrawingBox& box, const TriMesh& mesh, int raster) {
  Vec2 lo = box.lo, hi = box.hi;
  for (const Vec3& v : mesh.vertices) {
    lo = {std::min(lo.x, v[0]), std::min(lo.y, v[1])};
    hi = {std::max(hi.x, v[0]), std::max(hi.y, v[1])};
  }
  const double size = std::max(box.hi.x - box.lo.x, box.hi.y - box.lo.y);
  lo = {std::max(lo.x, box.lo.x - 2 * size), std::max(lo.y, box.lo.y - 2 * size)};
  hi = {std::min(hi.x, box.hi.x + 2 * size), std::min(hi.y, box.hi.y + 2 * size)};
  return PixelFrame(lo.x, lo.y, hi.x, hi.y, raster);
}

// Silhouette: the drawing's region against the mesh's projection, pixel by pixel.
void measure_silhouette(const std::vector<char>& region, const TriMesh& mesh, const PixelFrame& fr,
                        FitReport& r) {
  std::vector<std::array<Vec2, 3>> t2;
  t2.reserve(mesh.faces.size());
  for (const Tri& f : mesh.faces)
    t2.push_back({fr.to_px({mesh.vertices[f[0]][0], mesh.vertices[f[0]][1]}),
                  fr.to_px({mesh.vertices[f[1]][0], mesh.vertices[f[1]][1]}),
                  fr.to_px({mesh.vertices[f[2]][0], mesh.vertices[f[2]][1]})});
  const std::vector<char> cov = eval::coverage(t2, fr.W, fr.H);
  long inter = 0, uni = 0, nreg = 0, ncov = 0, cov_out = 0, reg_unc = 0;
  for (size_t i = 0; i < cov.size(); ++i) {
    inter += region[i] && cov[i];
    uni += region[i] || cov[i];
    nreg += region[i];
    ncov += cov[i];
    cov_out += cov[i] && !region[i];
    reg_unc += region[i] && !cov[i];
  }
  r.iou = uni ? double(inter) / uni : 0.0;
  r.mesh_outside_drawing = double(cov_out) / std::max(1L, ncov);
  r.drawing_uncovered = double(reg_unc) / std::max(1L, nreg);
}

// What the report reads off the mesh's edges: every edge's length, the contour (boundary edges
// and edges between a front- and a back-facing face) and the dihedral angle of each manifold edge.
struct EdgeSurvey {
  std::vector<double> lengths;
  std::vector<std::array<int, 2>> contour;
  std::vector<double> dihedral;  // degrees
};

// Unnormalized face normals and their lengths.
struct FaceNormals {
  std::vector<Vec3> n;
  std::vector<double> len;
};

FaceNormals face_normals(const TriMesh& mesh) {
  FaceNormals fn{std::vector<Vec3>(mesh.faces.size()), std::vector<double>(mesh.faces.size())};
  for (size_t f = 0; f < mesh.faces.size(); ++f) {
    const Tri& t = mesh.faces[f];
    fn.n[f] = cross(sub(mesh.vertices[t[1]], mesh.vertices[t[0]]),
                    sub(mesh.vertices[t[2]], mesh.vertices[t[0]]));
    fn.len[f] = norm(fn.n[f]);
  }
  return fn;
}

EdgeSurvey survey_edges(const TriMesh& mesh, const FaceNormals& normals) {
  std::unordered_map<long long, std::array<int, 3>> emap;  // key -> (f0, f1, count)
  const long long nv = static_cast<long long>(mesh.vertices.size());
  for (size_t f = 0; f < mesh.faces.size(); ++f)
    for (int k = 0; k < 3; ++k) {
      int a = mesh.faces[f][k], b = mesh.faces[f][(k + 1) % 3];
      if (a > b) std::swap(a, b);
      auto [it, ins] = emap.emplace(a * nv + b, std::array<int, 3>{static_cast<int>(f), -1, 1});
      if (!ins) {
        if (it->second[2] == 1) it->second[1] = static_cast<int>(f);
        it->second[2]++;
      }
    }
  const std::vector<Vec3>& fn = normals.n;
  const std::vector<double>& fnl = normals.len;
  EdgeSurvey out;
  for (const auto& [key, e] : emap) {
    const int a = static_cast<int>(key / nv), b = static_cast<int>(key % nv);
    out.lengths.push_back(norm(sub(mesh.vertices[a], mesh.vertices[b])));
    if (e[2] == 1) {
      out.contour.push_back({a, b});
      continue;
    }
    if (e[2] != 2) continue;
    // Coherent across the edge when the two faces traverse it in opposite directions.
    auto dir = [&](int f) {
      const Tri& t = mesh.faces[f];
      for (int k = 0; k < 3; ++k)
        if (t[k] == a && t[(k + 1) % 3] == b) return 1;
      return -1;
    };
    const double sgn = dir(e[0]) != dir(e[1]) ? 1.0 : -1.0;
    const double z0 = fn[e[0]][2] / std::max(fnl[e[0]], kNonZero),
                 z1 = sgn * fn[e[1]][2] / std::max(fnl[e[1]], kNonZero);
    if ((z0 > kFacingZ) != (z1 > kFacingZ)) out.contour.push_back({a, b});
    if (fnl[e[0]] > 0 && fnl[e[1]] > 0) {
      const double c = std::clamp(
          sgn *
              (fn[e[0]][0] * fn[e[1]][0] + fn[e[0]][1] * fn[e[1]][1] + fn[e[0]][2] * fn[e[1]][2]) /
              (fnl[e[0]] * fnl[e[1]]),
          -1.0, 1.0);
      out.dihedral.push_back(std::acos(c) * 180.0 / M_PI);
    }
  }
  return out;
}

// A point on a contour edge (a, b).
struct ContourSample {
  Vec3 p;
  int a, b;
};

// Samples every `spacing` along each contour edge, at the middles of equal pieces.
std::vector<ContourSample> sample_contour(const TriMesh& mesh,
                                          const std::vector<std::array<int, 2>>& contour,
                                          double spacing) {
  std::vector<ContourSample> samples;
  for (const auto& e : contour) {
    const Vec3 &A = mesh.vertices[e[0]], &B = mesh.vertices[e[1]];
    const double L = std::hypot(B[0] - A[0], B[1] - A[1]);
    const int n = std::max(1, static_cast<int>(std::ceil(L / spacing)));
    for (int i = 0; i < n; ++i) {
      const double t = (i + 0.5) / n;
      samples.push_back(
          {{A[0] + t * (B[0] - A[0]), A[1] + t * (B[1] - A[1]), A[2] + t * (B[2] - A[2])},
           e[0],
           e[1]});
    }
  }
  return samples;
}

// The samples no face hides: hidden when a face not touching the sample's edge covers it
// strictly inside and more than `tol` nearer the viewer. Samples are bucketed in a grid of
// `cell` so each face tests only the samples under its bounding box.
std::vector<Vec2> visible_samples(const TriMesh& mesh, const std::vector<ContourSample>& samples,
                                  double cell, double tol) {
  std::vector<Vec2> visible;
  if (samples.empty()) return visible;
  double gx = samples[0].p[0], gy = samples[0].p[1], gx1 = gx, gy1 = gy;
  for (const ContourSample& s : samples) {
    gx = std::min(gx, s.p[0]);
    gy = std::min(gy, s.p[1]);
    gx1 = std::max(gx1, s.p[0]);
    gy1 = std::max(gy1, s.p[1]);
  }
  gx -= cell;
  gy -= cell;
  const int GW = static_cast<int>((gx1 - gx) / cell) + 2,
            GH = static_cast<int>((gy1 - gy) / cell) + 2;
  std::vector<std::vector<int>> cells(static_cast<size_t>(GW) * GH);
  for (size_t i = 0; i < samples.size(); ++i)
    cells[static_cast<size_t>((samples[i].p[1] - gy) / cell) * GW +
          static_cast<size_t>((samples[i].p[0] - gx) / cell)]
        .push_back(static_cast<int>(i));
  std::vector<char> hidden(samples.size(), 0);
  for (size_t f = 0; f < mesh.faces.size(); ++f) {
    const Tri& t = mesh.faces[f];
    const Vec3 &P0 = mesh.vertices[t[0]], &P1 = mesh.vertices[t[1]], &P2 = mesh.vertices[t[2]];
    const double ar = (P1[0] - P0[0]) * (P2[1] - P0[1]) - (P1[1] - P0[1]) * (P2[0] - P0[0]);
    const Vec3 u = sub(P1, P0), v = sub(P2, P0);
    const double scale =
        u[0] * u[0] + u[1] * u[1] + u[2] * u[2] + v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
    if (!(std::abs(ar) > kEdgeOnArea * scale)) continue;
    const int x0 = std::clamp(
        static_cast<int>(std::floor((std::min({P0[0], P1[0], P2[0]}) - gx) / cell)), 0, GW - 1);
    const int x1 = std::clamp(
        static_cast<int>(std::floor((std::max({P0[0], P1[0], P2[0]}) - gx) / cell)), -1, GW - 1);
    const int y0 = std::clamp(
        static_cast<int>(std::floor((std::min({P0[1], P1[1], P2[1]}) - gy) / cell)), 0, GH - 1);
    const int y1 = std::clamp(
        static_cast<int>(std::floor((std::max({P0[1], P1[1], P2[1]}) - gy) / cell)), -1, GH - 1);
    for (int cy = y0; cy <= y1; ++cy)
      for (int cx = x0; cx <= x1; ++cx)
        for (int si : cells[static_cast<size_t>(cy) * GW + cx]) {
          if (hidden[si]) continue;
          const ContourSample& s = samples[si];
          const double px = s.p[0], py = s.p[1];
          const double w0 = ((P2[0] - P1[0]) * (py - P1[1]) - (P2[1] - P1[1]) * (px - P1[0])) / ar;
          const double w1 = ((P0[0] - P2[0]) * (py - P2[1]) - (P0[1] - P2[1]) * (px - P2[0])) / ar;
          const double w2 = 1 - w0 - w1;
          if (!(w0 > kStrictlyInside && w1 > kStrictlyInside && w2 > kStrictlyInside)) continue;
          const double z = w0 * P0[2] + w1 * P1[2] + w2 * P2[2];
          if (!(z > s.p[2] + tol)) continue;
          if (t[0] == s.a || t[1] == s.a || t[2] == s.a || t[0] == s.b || t[1] == s.b ||
              t[2] == s.b)
            continue;
          hidden[si] = 1;
        }
  }
  for (size_t i = 0; i < samples.size(); ++i)
    if (!hidden[i]) visible.push_back({samples[i].p[0], samples[i].p[1]});
  return visible;
}

// Visible contours against the strokes, both ways, and the visible length over the drawn length.
void measure_contour_fit(const std::vector<WorldStroke>& strokes, const std::vector<Vec2>& visible,
                         double spacing, double diag, FitReport& r) {
  std::vector<Vec2> drawn;
  double stroke_len = 0;
  for (const auto& s : strokes) {
    const auto q = eval::resample_polyline(s.p, s.closed, spacing);
    drawn.insert(drawn.end(), q.begin(), q.end());
    for (size_t i = 1; i < s.p.size(); ++i) stroke_len += norm(s.p[i] - s.p[i - 1]);
    if (s.closed) stroke_len += norm(s.p.front() - s.p.back());
  }
  if (!visible.empty() && !drawn.empty()) {
    const double cell = std::max(8 * spacing, kMinGridCell);
    r.drawing_to_mesh = stats(nearest_distances(drawn, visible, cell), diag);
    r.mesh_to_drawing = stats(nearest_distances(visible, drawn, cell), diag);
  }
  r.visible_length_ratio = visible.size() * spacing / std::max(stroke_len, kNonZero);
}

void measure_dihedrals(const std::vector<double>& dihedral, FitReport& r) {
  if (dihedral.empty()) return;
  r.dihedral_median = percentile(dihedral, 50);
  r.dihedral_p95 = percentile(dihedral, 95);
  r.dihedral_p99 = percentile(dihedral, 99);
  r.dihedral_max = *std::max_element(dihedral.begin(), dihedral.end());
  r.dihedral_frac_gt_30 =
      double(std::count_if(dihedral.begin(), dihedral.end(), [](double d) { return d > 30; })) /
      dihedral.size();
}

// Each non-degenerate face's smallest angle (degrees); the third is 180 minus the other two.
void measure_min_angles(const TriMesh& mesh, const std::vector<double>& face_normal_len,
                        FitReport& r) {
  std::vector<double> min_angle;
  for (size_t f = 0; f < mesh.faces.size(); ++f) {
    if (!(face_normal_len[f] > 0)) continue;
    const Tri& t = mesh.faces[f];
    double a[3];
    for (int k = 0; k < 3; ++k) {
      const Vec3 u = sub(mesh.vertices[t[(k + 1) % 3]], mesh.vertices[t[k]]),
                 v = sub(mesh.vertices[t[(k + 2) % 3]], mesh.vertices[t[k]]);
      const double c =
          (u[0] * v[0] + u[1] * v[1] + u[2] * v[2]) / std::max(norm(u) * norm(v), kNonZero);
      a[k] = std::acos(std::clamp(c, -1.0, 1.0)) * 180 / M_PI;
    }
    a[2] = 180 - a[0] - a[1];
    min_angle.push_back(std::min({a[0], a[1], a[2]}));
  }
  r.min_angle_median = percentile(min_angle, 50);
  r.min_angle_p5 = percentile(min_angle, 5);
}

// Roundness: the mesh's depth over the diameter of the largest disc inside the drawing's region.
void measure_roundness(const TriMesh& mesh, const std::vector<char>& region, const PixelFrame& fr,
                       FitReport& r) {
  double zmin = std::numeric_limits<double>::infinity(), zmax = -zmin;
  for (const Vec3& v : mesh.vertices) {
    zmin = std::min(zmin, v[2]);
    zmax = std::max(zmax, v[2]);
  }
  r.z_extent = mesh.vertices.empty() ? 0 : zmax - zmin;
  std::vector<char> outside(region.size());
  for (size_t i = 0; i < region.size(); ++i) outside[i] = !region[i];
  std::vector<double> d2;
  std::vector<int> nearest;
  eval::distance_transform(outside, fr.W, fr.H, d2, nearest);
  double best = 0;
  for (size_t i = 0; i < region.size(); ++i)
    if (region[i] && std::isfinite(d2[i])) best = std::max(best, d2[i]);
  r.inscribed_radius = std::sqrt(best) / fr.scale;
  r.roundness = r.inscribed_radius > 0 ? r.z_extent / (2 * r.inscribed_radius) : 0;
}

}  // namespace

FitReport evaluate_fit(const Sketch& sketch, const TriMesh& mesh, const EvalOptions& options) {
  FitReport r;
  r.topology = mesh_topology(mesh);
  if (options.self_intersections) {
    try {
      r.self_intersections = static_cast<int>(self_intersecting_pairs(mesh).size());
    } catch (const Error&) {
      r.self_intersections = -1;
    }
  }
  const std::vector<WorldStroke> strokes = world_strokes(sketch);
  const DrawingBox box = drawing_box(strokes);
  r.diagonal = box.diag;
  int cusps = 0;
  const std::vector<Junction> tj = classify_endpoints(strokes, box.diag, &cusps);
  r.tjunctions = static_cast<int>(tj.size());
  r.cusps = cusps;

  const PixelFrame fr = report_frame(box, mesh, options.raster);
  r.raster_w = fr.W;
  r.raster_h = fr.H;
  const std::vector<char> region = drawing_region(strokes, tj, fr, &r.outer_region_covered);
  measure_silhouette(region, mesh, fr, r);

  const FaceNormals normals = face_normals(mesh);
  const EdgeSurvey edges = survey_edges(mesh, normals);
  r.contour_edges = static_cast<int>(edges.contour.size());

  // Contour samples every half pixel; the median edge in the occlusion tolerance keeps the faces
  // around a contour from hiding it.
  const double spacing = 0.5 / fr.scale;
  const double tol = percentile(edges.lengths, 50) + kOcclusionSlack * box.diag;
  const std::vector<Vec2> visible = visible_samples(
      mesh, sample_contour(mesh, edges.contour, spacing), std::max(spacing * 8, kMinGridCell), tol);
  measure_contour_fit(strokes, visible, spacing, box.diag, r);

  measure_dihedrals(edges.dihedral, r);
  measure_min_angles(mesh, normals.len, r);
  measure_roundness(mesh, region, fr, r);
  return r;
}

Sketch load_sketch_for_eval(const std::string& path) {
  if (path.size() >= 4 && path.substr(path.size() - 4) == ".svg") return read_sketch_file(path);
  std::ifstream in(path);
  if (!in) throw IoError("cannot read sketch '" + path + "'");
  nlohmann::json j;
  try {
    in >> j;
  } catch (const std::exception& e) {
    throw Error("sketch '" + path + "' is not valid JSON: " + e.what());
  }
  if (!j.is_object() || !j.contains("strokes") || !j["strokes"].is_array() || j["strokes"].empty())
    throw Error("sketch '" + path + "' needs a non-empty 'strokes' list");
  Sketch s;
  for (size_t k = 0; k < j["strokes"].size(); ++k) {
    const auto& st = j["strokes"][k];
    if (!st.is_object() || !st.contains("points") || !st["points"].is_array())
      throw Error("sketch '" + path + "': stroke " + std::to_string(k) + " has no 'points'",
                  static_cast<int>(k));
    Stroke out;
    for (const auto& p : st["points"]) {
      if (!p.is_array() || p.size() != 2 || !p[0].is_number() || !p[1].is_number())
        throw Error("sketch '" + path + "': stroke " + std::to_string(k) +
                        " has a point that is not [x, y]",
                    static_cast<int>(k));
      out.points.push_back({p[0].get<double>(), p[1].get<double>()});
    }
    out.closed = st.value("closed", false);
    s.strokes.push_back(out);
  }
  return s;
}

}  // namespace smoothsketch
