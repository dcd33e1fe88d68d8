// SPDX-License-Identifier: GPL-3.0-or-later
#include "raster.hpp"

#include <algorithm>
#include <limits>

namespace smoothsketch::eval {

PixelFrame::PixelFrame(double xmin, double ymin, double xmax, double ymax, int long_side,
                       double margin) {
  const double w = xmax - xmin, h = ymax - ymin;
  // A positive size for a drawing that is a point, so the scale stays finite.
  constexpr double kSmallestSize = 1e-12;
  const double size = std::max({w, h, kSmallestSize});
  const double pad = margin * size;
  x0 = xmin - pad;
  y1 = ymax + pad;
  const double ww = w + 2 * pad, hh = h + 2 * pad;
  scale = long_side / std::max(ww, hh);
  W = std::max(1, static_cast<int>(std::ceil(ww * scale)));
  H = std::max(1, static_cast<int>(std::ceil(hh * scale)));
  x0 -= (W / scale - ww) / 2;
  y1 += (H / scale - hh) / 2;
}

std::vector<char> coverage(const std::vector<std::array<Vec2, 3>>& tris, int W, int H) {
  std::vector<char> m(static_cast<size_t>(W) * H, 0);
  for (const auto& t : tris) {
    const double area = cross(t[1] - t[0], t[2] - t[0]);
    if (std::abs(area) < kDegenerateArea) continue;
    const double mnx = std::min({t[0].x, t[1].x, t[2].x}), mxx = std::max({t[0].x, t[1].x, t[2].x});
    const double mny = std::min({t[0].y, t[1].y, t[2].y}), mxy = std::max({t[0].y, t[1].y, t[2].y});
    const int ix0 = std::clamp(static_cast<int>(std::ceil(mnx - 0.5)), 0, W),
              ix1 = std::clamp(static_cast<int>(std::floor(mxx - 0.5)), -1, W - 1);
    const int iy0 = std::clamp(static_cast<int>(std::ceil(mny - 0.5)), 0, H),
              iy1 = std::clamp(static_cast<int>(std::floor(mxy - 0.5)), -1, H - 1);
    for (int y = iy0; y <= iy1; ++y)
      for (int x = ix0; x <= ix1; ++x) {
        const Vec2 c{x + 0.5, y + 0.5};
        const double w0 = cross(t[2] - t[1], c - t[1]) / area,
                     w1 = cross(t[0] - t[2], c - t[2]) / area;
        const double w2 = 1 - w0 - w1;
        if (w0 >= -kEdgeSlack && w1 >= -kEdgeSlack && w2 >= -kEdgeSlack)
          m[static_cast<size_t>(y) * W + x] = 1;
      }
  }
  return m;
}

void mark_polyline(std::vector<char>& img, int W, int H, const std::vector<Vec2>& px, bool closed) {
  const size_t n = px.size();
  const size_t segs = closed ? n : (n ? n - 1 : 0);
  for (size_t i = 0; i < segs; ++i) {
    const Vec2 a = px[i], b = px[(i + 1) % n];
    const int k = std::max(1, static_cast<int>(std::ceil(norm(b - a) / 0.2))) + 1;
    for (int j = 0; j < k; ++j) {
      const Vec2 q = a + (static_cast<double>(j) / (k - 1)) * (b - a);
      const int u = static_cast<int>(std::floor(q.x)), v = static_cast<int>(std::floor(q.y));
      if (u >= 0 && u < W && v >= 0 && v < H) img[static_cast<size_t>(v) * W + u] = 1;
    }
  }
}

std::vector<int> label_components(const std::vector<char>& img, int W, int H, int* count) {
  std::vector<int> lab(img.size(), 0);
  int next = 0;
  std::vector<int> stack;
  for (size_t s = 0; s < img.size(); ++s) {
    if (img[s] || lab[s]) continue;
    lab[s] = ++next;
    stack.push_back(static_cast<int>(s));
    while (!stack.empty()) {
      const int p = stack.back();
      stack.pop_back();
      const int x = p % W, y = p / W;
      const int nb[4][2] = {{x - 1, y}, {x + 1, y}, {x, y - 1}, {x, y + 1}};
      for (const auto& q : nb) {
        if (q[0] < 0 || q[0] >= W || q[1] < 0 || q[1] >= H) continue;
        const int qi = q[1] * W + q[0];
        if (!img[qi] && !lab[qi]) {
          lab[qi] = next;
          stack.push_back(qi);
        }
      }
    }
  }
  if (count) *count = next;
  return lab;
}

namespace {
// Felzenszwalb & Huttenlocher 1D squared distance transform with arg-min tracking.
void dt1d(const std::vector<double>& f, const std::vector<int>& fi, int n, std::vector<double>& d,
          std::vector<int>& di) {
  std::vector<int> v(n);
  std::vector<double> z(n + 1);
  int k = 0;
  int first = -1;
  for (int q = 0; q < n; ++q)
    if (f[q] < std::numeric_limits<double>::infinity()) {
      first = q;
      break;
    }
  d.assign(n, std::numeric_limits<double>::infinity());
  di.assign(n, -1);
  if (first < 0) return;
  v[0] = first;
  z[0] = -std::numeric_limits<double>::infinity();
  z[1] = std::numeric_limits<double>::infinity();
  for (int q = first + 1; q < n; ++q) {
    if (!(f[q] < std::numeric_limits<double>::infinity())) continue;
    double s;
    while (true) {
      s = ((f[q] + double(q) * q) - (f[v[k]] + double(v[k]) * v[k])) / (2.0 * q - 2.0 * v[k]);
      if (s <= z[k] && k > 0)
        --k;
      else
        break;
    }
    if (s <= z[k]) {  // k == 0 and the new parabola dominates
      v[0] = q;
      z[1] = std::numeric_limits<double>::infinity();
      continue;
    }
    ++k;
    v[k] = q;
    z[k] = s;
    z[k + 1] = std::numeric_limits<double>::infinity();
  }
  k = 0;
  for (int q = 0; q < n; ++q) {
    while (z[k + 1] < q) ++k;
    d[q] = double(q - v[k]) * (q - v[k]) + f[v[k]];
    di[q] = fi[v[k]];
  }
}
}  // namespace

void distance_transform(const std::vector<char>& seed, int W, int H, std::vector<double>& d2,
                        std::vector<int>& nearest) {
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> col(static_cast<size_t>(W) * H, inf);
  std::vector<int> coli(static_cast<size_t>(W) * H, -1);
  std::vector<double> f, d;
  std::vector<int> fi, di;
  for (int x = 0; x < W; ++x) {
    f.assign(H, inf);
    fi.assign(H, -1);
    for (int y = 0; y < H; ++y)
      if (seed[static_cast<size_t>(y) * W + x]) {
        f[y] = 0;
        fi[y] = y * W + x;
      }
    dt1d(f, fi, H, d, di);
    for (int y = 0; y < H; ++y) {
      col[static_cast<size_t>(y) * W + x] = d[y];
      coli[static_cast<size_t>(y) * W + x] = di[y];
    }
  }
  d2.assign(col.size(), inf);
  nearest.assign(col.size(), -1);
  for (int y = 0; y < H; ++y) {
    f.assign(col.begin() + static_cast<long>(y) * W, col.begin() + static_cast<long>(y + 1) * W);
    fi.assign(coli.begin() + static_cast<long>(y) * W, coli.begin() + static_cast<long>(y + 1) * W);
    dt1d(f, fi, W, d, di);
    for (int x = 0; x < W; ++x) {
      d2[static_cast<size_t>(y) * W + x] = d[x];
      nearest[static_cast<size_t>(y) * W + x] = di[x];
    }
  }
}

std::vector<Vec2> resample_polyline(const std::vector<Vec2>& points, bool closed, double spacing) {
  std::vector<Vec2> p = points;
  if (closed && !p.empty()) p.push_back(p.front());
  std::vector<double> s(p.size(), 0.0);
  for (size_t i = 1; i < p.size(); ++i) s[i] = s[i - 1] + norm(p[i] - p[i - 1]);
  if (p.empty()) return {};
  const double L = s.back();
  if (L <= 0) return {p.front()};
  const int n = std::max(2, static_cast<int>(std::ceil(L / spacing)) + 1);
  std::vector<Vec2> out;
  size_t j = 0;
  for (int i = 0; i < n - (closed ? 1 : 0); ++i) {
    const double t = L * i / (n - 1);
    while (j + 2 < p.size() && s[j + 1] < t) ++j;
    const double seg = s[j + 1] - s[j];
    const double a = seg > 0 ? std::clamp((t - s[j]) / seg, 0.0, 1.0) : 0.0;
    out.push_back(p[j] + a * (p[j + 1] - p[j]));
  }
  return out;
}

}  // namespace smoothsketch::eval
