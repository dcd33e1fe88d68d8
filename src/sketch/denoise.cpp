// SPDX-License-Identifier: GPL-3.0-or-later
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "prepare_work.hpp"

namespace smoothsketch::sketch_detail {

namespace {

// The smoothing scale and the noise that calls for it, as fractions of the snap tolerance. A
// stroke's noise is the median distance of its points from the smoothing: at most 0.005 tol on
// clean drawings (a fitted quadratic follows a drawn curve), 0.01-0.05 for a mouse's whole
// pixels, 0.05-0.13 for harsh pen jitter (docs/pipeline.md).
constexpr double kSmoothing = 0.6;
constexpr double kNoisy = 0.01;
// Noise is only measured where the pen sampled densely enough to show it: a quadratic fitted to
// fewer samples than this follows them.
constexpr int kMinSamples = 6;
// A fit whose normal equations are worse conditioned than this (samples nearly coincident in
// arc length) is not used.
constexpr double kMinConditioning = 1e-9;
// Bounds the work on a stroke sampled far more densely than the smoothing needs.
constexpr int kMaxSamplesEachWay = 64;
constexpr int kMeasured = 4096;

struct Smoothed {
  Polyline p;
  std::vector<int> samples;  // samples the fit at each point used
};

// Every `stride`-th point replaced by a local quadratic in arc length fitted with Gaussian weights
// (cut off at 3 sigma): it averages noise away but, unlike a weighted mean, keeps the stroke's
// curvature.
Smoothed local_quadratic(const Polyline& p, bool closed, double sigma, int stride,
                         const Deadline& deadline) {
  const int n = static_cast<int>(p.size());
  std::vector<double> s(n, 0.0);
  for (int i = 1; i < n; ++i) s[i] = s[i - 1] + norm(p[i] - p[i - 1]);
  const double L = s[n - 1] + (closed ? norm(p[0] - p[n - 1]) : 0.0);
  Smoothed out{p, std::vector<int>(n, 0)};
  const double reach = 3 * sigma;
  for (int i = 0; i < n; i += stride) {
    deadline.poll("preparing the drawing: removing pen noise", 256);
    Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
    Eigen::Matrix<double, 3, 2> B = Eigen::Matrix<double, 3, 2>::Zero();
    auto add = [&](int j, double t) {
      const double u = t / sigma, wt = std::exp(-0.5 * u * u);
      const Eigen::Vector3d b(1.0, u, u * u);
      A += wt * b * b.transpose();
      B += wt * b * Eigen::RowVector2d(p[j].x, p[j].y);
      ++out.samples[i];
    };
    add(i, 0.0);
    // Walk each way until the arc length exceeds the reach (or the stroke ends / wraps home).
    for (int k = 1; k < n && k <= kMaxSamplesEachWay; ++k) {
      const int j = closed ? (i + k) % n : i + k;
      if (j >= n || (closed && 2 * k > n)) break;
      const double t = closed ? std::fmod(s[j] - s[i] + L, L) : s[j] - s[i];
      if (t > reach) break;
      add(j, t);
    }
    for (int k = 1; k < n && k <= kMaxSamplesEachWay; ++k) {
      const int j = closed ? (i - k + n) % n : i - k;
      if (j < 0 || (closed && 2 * k >= n)) break;
      const double t = closed ? std::fmod(s[i] - s[j] + L, L) : s[i] - s[j];
      if (t > reach) break;
      add(j, -t);
    }
    if (out.samples[i] < kMinSamples) continue;
    const auto ldlt = A.ldlt();
    if (ldlt.info() != Eigen::Success || !(ldlt.rcond() > kMinConditioning)) {
      out.samples[i] = 0;
      continue;
    }
    const Eigen::Matrix<double, 3, 2> c = ldlt.solve(B);
    out.p[i] = {c(0, 0), c(0, 1)};
  }
  return out;
}

}  // namespace

bool denoise(Polyline& p, bool closed, double tol, const Deadline& deadline) {
  if (p.size() < 8 || !(tol > 0)) return false;
  // The noise is measured on at most about kMeasured points, the smoothing done only if needed.
  const int n = static_cast<int>(p.size());
  const int stride = std::max(1, n / kMeasured);
  const Smoothed probe = local_quadratic(p, closed, kSmoothing * tol, stride, deadline);
  std::vector<double> off;
  int probed = 0;
  for (int i = 0; i < n; i += stride, ++probed)
    if (probe.samples[i] >= kMinSamples) off.push_back(norm(p[i] - probe.p[i]));
  if (2 * static_cast<int>(off.size()) < probed) return false;
  std::nth_element(off.begin(), off.begin() + off.size() / 2, off.end());
  if (!(off[off.size() / 2] > kNoisy * tol)) return false;
  // Ends too: a quadratic fitted from one side stays on the curve, and a drawn end kept among
  // smoothed neighbours would bend the stroke's last stretch (its tangent, at a cusp).
  p = stride == 1 ? probe.p : local_quadratic(p, closed, kSmoothing * tol, 1, deadline).p;
  return true;
}

}  // namespace smoothsketch::sketch_detail
