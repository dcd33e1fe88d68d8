// SPDX-License-Identifier: GPL-3.0-or-later
#include "polyline.hpp"

#include <algorithm>
#include <cmath>

namespace smoothsketch::sketch_detail {

double length(const Polyline& p, bool closed) {
  double L = 0;
  const int n = static_cast<int>(p.size());
  for (int i = 0; i + 1 < n; ++i) L += norm(p[i + 1] - p[i]);
  if (closed && n > 1) L += norm(p[0] - p[n - 1]);
  return L;
}

std::vector<int> remove_duplicates(Polyline& p, bool closed) {
  std::vector<int> kept;
  Polyline out;
  for (int i = 0; i < static_cast<int>(p.size()); ++i) {
    if (!out.empty() && out.back() == p[i]) continue;
    out.push_back(p[i]);
    kept.push_back(i);
  }
  if (closed) {
    while (out.size() > 1 && out.back() == out.front()) {
      out.pop_back();
      kept.pop_back();
    }
  }
  p = std::move(out);
  return kept;
}

Polyline resample(const Polyline& p, bool closed, double spacing, int min_points) {
  const int n = static_cast<int>(p.size());
  if (n < 2) return p;
  const double L = length(p, closed);
  // Number of segments of the result; a length a whole number of spacings up to rounding gets
  // no extra segment.
  constexpr double kRoundingSlack = 1e-9;
  int segs = std::max(1, static_cast<int>(std::ceil(L / spacing - kRoundingSlack)));
  segs = std::max(segs, closed ? min_points : min_points - 1);
  const double h = L / segs;
  Polyline out;
  out.reserve(segs + 1);
  out.push_back(p[0]);
  const int m = closed ? n : n - 1;  // input segments
  double seg_start = 0;              // arc length at the start of input segment i
  int i = 0;
  for (int k = 1; k < segs; ++k) {
    const double s = k * h;
    while (i < m) {
      const Vec2 a = p[i], b = p[(i + 1) % n];
      const double l = norm(b - a);
      if (seg_start + l >= s || i == m - 1) {
        const double t = l > 0 ? std::clamp((s - seg_start) / l, 0.0, 1.0) : 0.0;
        out.push_back(a + t * (b - a));
        break;
      }
      seg_start += l;
      ++i;
    }
  }
  if (!closed) out.push_back(p[n - 1]);
  return out;
}

void smooth(Polyline& p, bool closed, int passes) {
  const int n = static_cast<int>(p.size());
  if (n < 3) return;
  Polyline q(p.size());
  auto step = [&](double w) {
    for (int i = 0; i < n; ++i) {
      if (!closed && (i == 0 || i == n - 1)) {
        q[i] = p[i];
        continue;
      }
      const Vec2 a = p[(i + n - 1) % n], b = p[(i + 1) % n];
      q[i] = p[i] + w * (0.5 * (a + b) - p[i]);
    }
    p.swap(q);
  };
  for (int k = 0; k < passes; ++k) {
    step(0.33);
    step(-0.34);
  }
}

double signed_area(const Polyline& p) {
  const int n = static_cast<int>(p.size());
  double a = 0;
  for (int i = 0; i < n; ++i) a += cross(p[i], p[(i + 1) % n]);
  return 0.5 * a;
}

double unsigned_area(const Polyline& p) {
  double a = 0;
  for (std::size_t i = 1; i + 1 < p.size(); ++i)
    a += std::fabs(cross(p[i] - p[0], p[i + 1] - p[0]));
  return 0.5 * a;
}

bool inside(const Polyline& polygon, Vec2 q) {
  bool in = false;
  const int n = static_cast<int>(polygon.size());
  for (int i = 0, j = n - 1; i < n; j = i++) {
    const Vec2 a = polygon[i], b = polygon[j];
    if ((a.y > q.y) != (b.y > q.y)) {
      const double x = a.x + (q.y - a.y) / (b.y - a.y) * (b.x - a.x);
      if (q.x < x) in = !in;
    }
  }
  return in;
}

Vec2 point_at(const Polyline& p, double s) {
  for (int i = 0; i + 1 < static_cast<int>(p.size()); ++i) {
    const double l = norm(p[i + 1] - p[i]);
    if (l >= s) return p[i] + (l > 0 ? s / l : 0.0) * (p[i + 1] - p[i]);
    s -= l;
  }
  return p.back();
}

Vec2 point_from_end(const Polyline& p, double s) {
  for (int i = static_cast<int>(p.size()) - 1; i > 0; --i) {
    const double l = norm(p[i - 1] - p[i]);
    if (l >= s) return p[i] + (l > 0 ? s / l : 0.0) * (p[i - 1] - p[i]);
    s -= l;
  }
  return p.front();
}

Vec2 start_tangent(const Polyline& p, double span) {
  return normalized(point_at(p, span) - p.front());
}

Vec2 end_tangent(const Polyline& p, double span) {
  return normalized(p.back() - point_from_end(p, span));
}

}  // namespace smoothsketch::sketch_detail
