// SPDX-License-Identifier: GPL-3.0-or-later
// Small raster tools for the fit report and the renderer.
#pragma once
#include <cmath>
#include <vector>

#include "smoothsketch/geometry.hpp"

namespace smoothsketch::eval {

// A projected triangle whose doubled area (px²) is below this covers no pixel centre: skipped
// rather than divided by.
inline constexpr double kDegenerateArea = 1e-12;
// A pixel centre this near a triangle's edge (in barycentric terms) is inside it, so the two
// triangles sharing the edge leave no pinhole between them.
inline constexpr double kEdgeSlack = 1e-9;

// World (x, y up) -> pixel (u, v down), uniform scale, content centred with a 4% margin.
struct PixelFrame {
  double x0 = 0, y1 = 0, scale = 1;
  int W = 1, H = 1;
  PixelFrame() = default;
  PixelFrame(double xmin, double ymin, double xmax, double ymax, int long_side,
             double margin = 0.04);
  Vec2 to_px(Vec2 p) const { return {(p.x - x0) * scale, (y1 - p.y) * scale}; }
};

// Pixel centres covered by the triangles (pixel coordinates), degenerate ones skipped.
std::vector<char> coverage(const std::vector<std::array<Vec2, 3>>& tris, int W, int H);
// Marks every pixel a polyline (pixel coordinates) touches.
void mark_polyline(std::vector<char>& img, int W, int H, const std::vector<Vec2>& px, bool closed);
// 4-connected labels of pixels where img == 0 (labels from 1; 0 = not labelled).
std::vector<int> label_components(const std::vector<char>& img, int W, int H, int* count);
// Exact Euclidean distance transform: for every pixel the squared distance to the nearest
// pixel with seed != 0, and that pixel's index.
void distance_transform(const std::vector<char>& seed, int W, int H, std::vector<double>& d2,
                        std::vector<int>& nearest);
// Arc-length resampling (closed: the last point is dropped).
std::vector<Vec2> resample_polyline(const std::vector<Vec2>& points, bool closed, double spacing);

}  // namespace smoothsketch::eval
