// SPDX-License-Identifier: GPL-3.0-or-later
// SVG path data: every command (M L H V C S Q T A Z, absolute and relative), flattened
// adaptively in viewport coordinates.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <stdexcept>

#include "svg_geometry.hpp"

namespace smoothsketch::svg {
namespace {

constexpr double kPi = 3.14159265358979323846;

class PathScanner {
 public:
  explicit PathScanner(const std::string& s) : s_(s) {}
  void skip_ws() {
    while (i_ < s_.size() && (std::isspace(static_cast<unsigned char>(s_[i_])) || s_[i_] == ','))
      ++i_;
  }
  bool at_end() {
    skip_ws();
    return i_ >= s_.size();
  }
  bool at_command() {
    skip_ws();
    return i_ < s_.size() && std::isalpha(static_cast<unsigned char>(s_[i_])) && s_[i_] != 'e' &&
           s_[i_] != 'E';
  }
  bool at_number() {
    skip_ws();
    if (i_ >= s_.size()) return false;
    const char c = s_[i_];
    return std::isdigit(static_cast<unsigned char>(c)) || c == '-' || c == '+' || c == '.';
  }
  char command() { return s_[i_++]; }
  double number() {
    skip_ws();
    // SVG number: sign? digits? ('.' digits)? exponent?
    const std::size_t start = i_;
    std::size_t j = i_;
    if (j < s_.size() && (s_[j] == '+' || s_[j] == '-')) ++j;
    bool digits = false;
    while (j < s_.size() && std::isdigit(static_cast<unsigned char>(s_[j]))) {
      ++j;
      digits = true;
    }
    if (j < s_.size() && s_[j] == '.') {
      ++j;
      while (j < s_.size() && std::isdigit(static_cast<unsigned char>(s_[j]))) {
        ++j;
        digits = true;
      }
    }
    if (!digits) fail("expected a number");
    if (j < s_.size() && (s_[j] == 'e' || s_[j] == 'E')) {
      std::size_t k = j + 1;
      if (k < s_.size() && (s_[k] == '+' || s_[k] == '-')) ++k;
      if (k < s_.size() && std::isdigit(static_cast<unsigned char>(s_[k]))) {
        while (k < s_.size() && std::isdigit(static_cast<unsigned char>(s_[k]))) ++k;
        j = k;
      }
    }
    i_ = j;
    const double v = std::strtod(s_.substr(start, j - start).c_str(), nullptr);
    if (!std::isfinite(v)) fail("number out of range");
    return v;
  }
  bool flag() {
    skip_ws();
    if (i_ < s_.size() && (s_[i_] == '0' || s_[i_] == '1')) return s_[i_++] == '1';
    fail("expected an arc flag (0 or 1)");
    return false;
  }
  [[noreturn]] void fail(const std::string& what) const {
    throw std::runtime_error(what + " at character " + std::to_string(i_) + " of the path data");
  }

 private:
  const std::string& s_;
  std::size_t i_ = 0;
};

constexpr int kMaxCubicDepth = 13;

struct Flattener {
  const Affine& m;
  double tol;
  std::size_t max_points;
  std::size_t count = 0;
  std::vector<Subpath> out;

  void add(Vec2 viewport_point) {
    if (++count > max_points) throw std::length_error("too many points");
    out.back().points.push_back(viewport_point);
  }

  // Cubic Bézier given in viewport coordinates (affine maps commute with Béziers).
  void cubic(Vec2 p0, Vec2 p1, Vec2 p2, Vec2 p3, int depth) {
    const Vec2 d = p3 - p0;
    const double l = norm(d);
    double dev;
    if (l > 0) {
      dev = std::max(std::fabs(cross(p1 - p0, d)), std::fabs(cross(p2 - p0, d))) / l;
    } else {
      dev = std::max(norm(p1 - p0), norm(p2 - p0));
    }
    // Not finite (control points near 1e308 overflow): no amount of splitting helps, and
    // each level doubles the points; such points are refused later with the stroke and point.
    // 2^13 segments per curve at most, as arcs (far more than a tolerance ever asks for).
    if (!(dev > tol) || depth >= kMaxCubicDepth) {
      add(p3);
      return;
    }
    const Vec2 a = 0.5 * (p0 + p1), b = 0.5 * (p1 + p2), c = 0.5 * (p2 + p3);
    const Vec2 ab = 0.5 * (a + b), bc = 0.5 * (b + c), mid = 0.5 * (ab + bc);
    cubic(p0, a, ab, mid, depth + 1);
    cubic(mid, bc, c, p3, depth + 1);
  }
};

// SVG arc (endpoint parameterization, F.6.5 of SVG 1.1) to centre form, then flattened.
void arc(Flattener& f, Vec2 p0, double rx, double ry, double angle_deg, bool large, bool sweep,
         Vec2 p1) {
  if (p0 == p1) return;
  rx = std::fabs(rx);
  ry = std::fabs(ry);
  if (rx == 0 || ry == 0) {
    f.add(f.m.apply(p1));
    return;
  }
  const double phi = angle_deg * kPi / 180, c = std::cos(phi), s = std::sin(phi);
  const Vec2 h = 0.5 * (p0 - p1);
  const Vec2 q{c * h.x + s * h.y, -s * h.x + c * h.y};
  const double lambda = (q.x * q.x) / (rx * rx) + (q.y * q.y) / (ry * ry);
  if (lambda > 1) {
    rx *= std::sqrt(lambda);
    ry *= std::sqrt(lambda);
  }
  const double num = rx * rx * ry * ry - rx * rx * q.y * q.y - ry * ry * q.x * q.x;
  const double den = rx * rx * q.y * q.y + ry * ry * q.x * q.x;
  double k = den > 0 ? std::sqrt(std::max(0.0, num / den)) : 0;
  if (large == sweep) k = -k;
  const Vec2 cq{k * rx * q.y / ry, -k * ry * q.x / rx};
  const Vec2 mid = 0.5 * (p0 + p1);
  const Vec2 center{c * cq.x - s * cq.y + mid.x, s * cq.x + c * cq.y + mid.y};
  auto ang = [](Vec2 u, Vec2 v) { return std::atan2(cross(u, v), dot(u, v)); };
  const Vec2 u{(q.x - cq.x) / rx, (q.y - cq.y) / ry};
  const Vec2 v{(-q.x - cq.x) / rx, (-q.y - cq.y) / ry};
  const double t0 = std::atan2(u.y, u.x);
  double dt = ang(u, v);
  if (!sweep && dt > 0) dt -= 2 * kPi;
  if (sweep && dt < 0) dt += 2 * kPi;
  std::vector<Vec2> pts;
  flatten_ellipse_arc(pts, center, rx, ry, phi, t0, dt, f.m, f.tol, false);
  if (!pts.empty()) pts.back() = f.m.apply(p1);  // end exactly where the path says
  for (Vec2 p : pts) f.add(p);
}

char upper(char c) { return static_cast<char>(std::toupper(static_cast<unsigned char>(c))); }

// The command the scanner's next arguments belong to: a new command letter, or the current
// command repeated (coordinate pairs after M are line-tos).
char next_command(PathScanner& sc, char cmd) {
  if (sc.at_command()) {
    cmd = sc.command();
  } else if (cmd == 0) {
    sc.fail("expected a command");
  } else if (cmd == 'M') {
    cmd = 'L';  // extra coordinate pairs after M are line-tos
  } else if (cmd == 'm') {
    cmd = 'l';
  } else if (cmd == 'Z' || cmd == 'z') {
    sc.fail("unexpected number after Z");
  }
  return cmd;
}

// The pen the path's commands move: where it is, where its subpath began, and the previous
// command and its last control point (S and T reflect it).
struct PathPen {
  PathScanner& sc;
  Flattener& f;
  const Affine& m;
  Vec2 cur{0, 0}, start{0, 0}, last_ctrl{0, 0};
  char prev = 0;
  bool open_subpath = false;
  bool rel = false;  // the current command is relative, to `base`
  Vec2 base{0, 0};

  void begin_subpath(Vec2 p) {
    f.out.push_back({});
    f.add(m.apply(p));
    start = p;
    open_subpath = true;
  }
  void ensure_subpath() {
    if (!open_subpath) begin_subpath(cur);
  }
  // The first control point of S and T: the previous curve's last one (when the previous
  // command is of the same kind, `a` or `b`) reflected about the current point.
  Vec2 reflected_control(char a, char b) const {
    const char p = upper(prev);
    return (p == a || p == b) ? 2.0 * cur - last_ctrl : cur;
  }
  Vec2 pt() {
    const double x = sc.number();
    const double y = sc.number();
    return base + Vec2{x, y};
  }

  // C and S.
  void cubic_to(char cmd) {
    ensure_subpath();
    const Vec2 c1 = upper(cmd) == 'C' ? pt() : reflected_control('C', 'S');
    const Vec2 c2 = pt(), e = pt();
    f.cubic(m.apply(cur), m.apply(c1), m.apply(c2), m.apply(e), 0);
    last_ctrl = c2;
    cur = e;
  }
  // Q and T.
  void quadratic_to(char cmd) {
    ensure_subpath();
    const Vec2 c = upper(cmd) == 'Q' ? pt() : reflected_control('Q', 'T');
    const Vec2 e = pt();
    // A quadratic is the cubic with control points 2/3 of the way to c.
    f.cubic(m.apply(cur), m.apply(cur + (2.0 / 3) * (c - cur)), m.apply(e + (2.0 / 3) * (c - e)),
            m.apply(e), 0);
    last_ctrl = c;
    cur = e;
  }
  void arc_to() {
    ensure_subpath();
    const double rx = sc.number(), ry = sc.number(), angle = sc.number();
    const bool large = sc.flag(), sweep = sc.flag();
    const Vec2 e = pt();
    arc(f, cur, rx, ry, angle, large, sweep, e);
    cur = e;
  }
  void close() {
    if (open_subpath) {
      f.out.back().closed = true;
      open_subpath = false;
    }
    cur = start;
  }

  // Reads one command's arguments and draws it.
  void draw(char cmd) {
    rel = std::islower(static_cast<unsigned char>(cmd));
    base = rel ? cur : Vec2{0, 0};
    switch (upper(cmd)) {
      case 'M': {
        cur = pt();
        begin_subpath(cur);
        break;
      }
      case 'L': {
        ensure_subpath();
        cur = pt();
        f.add(m.apply(cur));
        break;
      }
      case 'H': {
        ensure_subpath();
        cur.x = sc.number() + (rel ? cur.x : 0);
        f.add(m.apply(cur));
        break;
      }
      case 'V': {
        ensure_subpath();
        cur.y = sc.number() + (rel ? cur.y : 0);
        f.add(m.apply(cur));
        break;
      }
      case 'C':
      case 'S': cubic_to(cmd); break;
      case 'Q':
      case 'T': quadratic_to(cmd); break;
      case 'A': arc_to(); break;
      case 'Z': close(); break;
      default: sc.fail(std::string("unknown path command '") + cmd + "'");
    }
    prev = cmd;
  }
};

}  // namespace

void flatten_ellipse_arc(std::vector<Vec2>& out, Vec2 center, double rx, double ry, double phi,
                         double t0, double dt, const Affine& m, double tolerance,
                         bool include_first) {
  const double r = std::max(rx, ry) * m.max_scale();
  // Chord error of a segment spanning angle a on a circle of radius r: r (1 - cos(a/2)).
  double step = r > tolerance ? 2 * std::acos(std::max(-1.0, 1 - tolerance / r)) : kPi / 2;
  step = std::clamp(step, 2 * kPi / 4096, kPi / 4);
  // A degenerate arc (endpoints near 1e308) gives a NaN angle: casting it to int is UB, so
  // take one segment; its non-finite points are refused later with the stroke and point.
  const double segments = std::ceil(std::fabs(dt) / step);
  const int n = segments >= 1 ? static_cast<int>(std::min(segments, 8192.0)) : 1;
  const double c = std::cos(phi), s = std::sin(phi);
  for (int i = include_first ? 0 : 1; i <= n; ++i) {
    const double t = t0 + dt * i / n;
    const Vec2 e{rx * std::cos(t), ry * std::sin(t)};
    out.push_back(m.apply({center.x + c * e.x - s * e.y, center.y + s * e.x + c * e.y}));
  }
}

std::vector<Subpath> flatten_path(const std::string& d, const Affine& m, double tolerance,
                                  std::size_t max_points) {
  PathScanner sc(d);
  Flattener f{m, tolerance, max_points, 0, {}};
  PathPen pen{sc, f, m};
  char cmd = 0;
  if (!sc.at_end() && !sc.at_command()) sc.fail("path data must start with a command");
  while (!sc.at_end()) {
    cmd = next_command(sc, cmd);
    pen.draw(cmd);
  }
  return std::move(f.out);
}

}  // namespace smoothsketch::svg
