// SPDX-License-Identifier: GPL-3.0-or-later
// A small software rasterizer: the mesh shaded from the viewer (strokes overlaid) and from an
// oblique viewpoint, side by side, written as PNG through libpng (SMOOTHSKETCH_PNG=OFF builds
// the library without it; render_png then throws).
#ifndef SMOOTHSKETCH_NO_PNG
#include <png.h>
#endif

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "raster.hpp"
#include "smoothsketch/error.hpp"
#include "smoothsketch/eval.hpp"

namespace smoothsketch {

namespace {
struct Image {
  int w, h;
  std::vector<unsigned char> rgb;
  Image(int w_, int h_) : w(w_), h(h_), rgb(static_cast<size_t>(w_) * h_ * 3, 255) {}
  void set(int x, int y, double r, double g, double b) {
    if (x < 0 || y < 0 || x >= w || y >= h) return;
    unsigned char* p = &rgb[(static_cast<size_t>(y) * w + x) * 3];
    p[0] = static_cast<unsigned char>(std::clamp(r, 0.0, 1.0) * 255);
    p[1] = static_cast<unsigned char>(std::clamp(g, 0.0, 1.0) * 255);
    p[2] = static_cast<unsigned char>(std::clamp(b, 0.0, 1.0) * 255);
  }
};

using M3 = std::array<std::array<double, 3>, 3>;
Vec3 mul(const M3& m, const Vec3& v) {
  return {m[0][0] * v[0] + m[0][1] * v[1] + m[0][2] * v[2],
          m[1][0] * v[0] + m[1][1] * v[1] + m[1][2] * v[2],
          m[2][0] * v[0] + m[2][1] * v[1] + m[2][2] * v[2]};
}
M3 rotation(double yaw_deg, double pitch_deg) {
  const double a = yaw_deg * M_PI / 180, b = pitch_deg * M_PI / 180;
  const M3 ry{{{std::cos(a), 0, std::sin(a)}, {0, 1, 0}, {-std::sin(a), 0, std::cos(a)}}};
  const M3 rx{{{1, 0, 0}, {0, std::cos(b), -std::sin(b)}, {0, std::sin(b), std::cos(b)}}};
  M3 r{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) r[i][j] += rx[i][k] * ry[k][j];
  return r;
}

// View coordinates to image pixels, for the view at x offset `ox` of side `size`.
struct ViewMap {
  double cx, cy, s;
  int ox, size;
  Vec2 px(double x, double y) const {
    return {ox + size / 2.0 + (x - cx) * s, size / 2.0 - (y - cy) * s};
  }
};

// The mapping that fits the rotated vertices `v` (and the drawing's strokes, y down) in the
// view's square.
ViewMap fit_view(const std::vector<Vec3>& v, const Sketch* sketch, int ox, int size) {
  double x0 = std::numeric_limits<double>::infinity(), y0 = x0, x1 = -x0, y1 = -x0;
  for (const Vec3& p : v) {
    x0 = std::min(x0, p[0]);
    x1 = std::max(x1, p[0]);
    y0 = std::min(y0, p[1]);
    y1 = std::max(y1, p[1]);
  }
  if (sketch)
    for (const Stroke& s : sketch->strokes)
      for (const Vec2& q : s.points) {
        x0 = std::min(x0, q.x);
        x1 = std::max(x1, q.x);
        y0 = std::min(y0, -q.y);
        y1 = std::max(y1, -q.y);
      }
  if (!(x1 > x0)) {
    x0 = -1;
    x1 = 1;
  }
  if (!(y1 > y0)) {
    y0 = -1;
    y1 = 1;
  }
  return {(x0 + x1) / 2, (y0 + y1) / 2, 0.9 * size / std::max(x1 - x0, y1 - y0), ox, size};
}

struct Normals {
  std::vector<Vec3> face;    // unnormalized (twice the area)
  std::vector<Vec3> vertex;  // unit, area weighted
};

// Smooth vertex normals (area weighted) for Gouraud lighting.
Normals normals(const TriMesh& mesh, const std::vector<Vec3>& v) {
  std::vector<Vec3> vn(v.size(), {0, 0, 0});
  std::vector<Vec3> fn(mesh.faces.size());
  for (size_t f = 0; f < mesh.faces.size(); ++f) {
    const Tri& t = mesh.faces[f];
    const Vec3 a = v[t[0]], b = v[t[1]], c = v[t[2]];
    const Vec3 u{b[0] - a[0], b[1] - a[1], b[2] - a[2]}, w{c[0] - a[0], c[1] - a[1], c[2] - a[2]};
    fn[f] = {u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]};
    for (int k : t)
      for (int c2 = 0; c2 < 3; ++c2) vn[k][c2] += fn[f][c2];
  }
  for (Vec3& n : vn) {
    const double l = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    if (l > 0) n = {n[0] / l, n[1] / l, n[2] / l};
  }
  return {std::move(fn), std::move(vn)};
}

// Z-buffered Gouraud shading of the rotated mesh; faces seen from behind (an open or
// inside-out mesh) in red.
void rasterize(Image& img, const TriMesh& mesh, const std::vector<Vec3>& v, const Normals& nm,
               const ViewMap& m) {
  const std::vector<Vec3>& fn = nm.face;
  const std::vector<Vec3>& vn = nm.vertex;
  const int ox = m.ox, size = m.size;
  const Vec3 light{-0.35, 0.5, 0.79};
  std::vector<double> zb(static_cast<size_t>(size) * size,
                         -std::numeric_limits<double>::infinity());
  for (size_t f = 0; f < mesh.faces.size(); ++f) {
    const Tri& t = mesh.faces[f];
    Vec2 p[3];
    for (int k = 0; k < 3; ++k) p[k] = m.px(v[t[k]][0], v[t[k]][1]);
    const double area = cross(p[1] - p[0], p[2] - p[0]);
    if (std::abs(area) < eval::kDegenerateArea) continue;
    const bool back = fn[f][2] < 0;  // seen from behind: an open or inside-out mesh
    const int xa = std::max(ox, static_cast<int>(std::floor(std::min({p[0].x, p[1].x, p[2].x}))));
    const int xb =
        std::min(ox + size - 1, static_cast<int>(std::ceil(std::max({p[0].x, p[1].x, p[2].x}))));
    const int ya = std::max(0, static_cast<int>(std::floor(std::min({p[0].y, p[1].y, p[2].y}))));
    const int yb =
        std::min(size - 1, static_cast<int>(std::ceil(std::max({p[0].y, p[1].y, p[2].y}))));
    for (int y = ya; y <= yb; ++y)
      for (int x = xa; x <= xb; ++x) {
        const Vec2 c{x + 0.5, y + 0.5};
        const double w0 = cross(p[2] - p[1], c - p[1]) / area,
                     w1 = cross(p[0] - p[2], c - p[2]) / area, w2 = 1 - w0 - w1;
        if (w0 < 0 || w1 < 0 || w2 < 0) continue;
        const double z = w0 * v[t[0]][2] + w1 * v[t[1]][2] + w2 * v[t[2]][2];
        double& zz = zb[static_cast<size_t>(y) * size + (x - ox)];
        if (z <= zz) continue;
        zz = z;
        Vec3 n{};
        for (int c2 = 0; c2 < 3; ++c2)
          n[c2] = w0 * vn[t[0]][c2] + w1 * vn[t[1]][c2] + w2 * vn[t[2]][c2];
        const double nl = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
        double d = nl > 0 ? (n[0] * light[0] + n[1] * light[1] + n[2] * light[2]) / nl : 0;
        if (back) d = -d;
        const double shade = 0.18 + 0.72 * std::max(d, 0.0) + 0.1 * std::pow(std::max(d, 0.0), 20);
        if (back)
          img.set(x, y, 0.9 * shade + 0.1, 0.25 * shade, 0.25 * shade);
        else
          img.set(x, y, 0.75 * shade + 0.05, 0.8 * shade + 0.05, 0.9 * shade + 0.08);
      }
  }
}

// Draws one view into the image at x offset `ox`; returns the mapping used (for strokes).
ViewMap draw_view(Image& img, const TriMesh& mesh, const M3& rot, int ox, int size,
                  const Sketch* sketch) {
  std::vector<Vec3> v(mesh.vertices.size());
  for (size_t i = 0; i < v.size(); ++i) v[i] = mul(rot, mesh.vertices[i]);
  const ViewMap m = fit_view(v, sketch, ox, size);
  rasterize(img, mesh, v, normals(mesh, v), m);
  return m;
}

void draw_line(Image& img, Vec2 a, Vec2 b, int x_lo, int x_hi) {
  const int n = std::max(1, static_cast<int>(std::ceil(norm(b - a) * 2)));
  for (int i = 0; i <= n; ++i) {
    const Vec2 q = a + (static_cast<double>(i) / n) * (b - a);
    for (int dy = 0; dy < 2; ++dy)
      for (int dx = 0; dx < 2; ++dx) {
        const int x = static_cast<int>(q.x) + dx;
        if (x >= x_lo && x < x_hi) img.set(x, static_cast<int>(q.y) + dy, 0.85, 0.1, 0.1);
      }
  }
}

#ifdef SMOOTHSKETCH_NO_PNG
void write_png(const Image&, const std::string& path) {
  throw IoError("cannot write '" + path + "': this build of smoothsketch has no PNG support");
}
#else
void write_png(const Image& img, const std::string& path) {
  const std::string tmp = path + ".tmp";
  FILE* fp = std::fopen(tmp.c_str(), "wb");
  if (!fp) throw IoError("cannot write '" + path + "'");
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!png || !info || setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    std::fclose(fp);
    std::remove(tmp.c_str());
    throw IoError("cannot encode PNG '" + path + "'");
  }
  png_init_io(png, fp);
  png_set_IHDR(png, info, img.w, img.h, 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  for (int y = 0; y < img.h; ++y)
    png_write_row(png, const_cast<png_bytep>(&img.rgb[static_cast<size_t>(y) * img.w * 3]));
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  if (std::fclose(fp) != 0 || std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::remove(tmp.c_str());
    throw IoError("cannot write '" + path + "'");
  }
}
#endif
}  // namespace

void render_png(const TriMesh& mesh, const Sketch* sketch, const std::string& path, int panel) {
  Image img(2 * panel, panel);
  const ViewMap front = draw_view(img, mesh, rotation(0, 0), 0, panel, sketch);
  if (sketch)
    for (const Stroke& s : sketch->strokes)
      for (size_t i = 0; i + 1 < s.points.size() + (s.closed ? 1 : 0); ++i) {
        const Vec2 a = s.points[i], b = s.points[(i + 1) % s.points.size()];
        draw_line(img, front.px(a.x, -a.y), front.px(b.x, -b.y), 0, panel);
      }
  draw_view(img, mesh, rotation(50, 25), panel, panel, nullptr);
  for (int y = 0; y < panel; ++y) img.set(panel, y, 0.6, 0.6, 0.6);
  write_png(img, path);
}

}  // namespace smoothsketch
