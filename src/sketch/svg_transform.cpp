// SPDX-License-Identifier: GPL-3.0-or-later
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <stdexcept>

#include "svg_geometry.hpp"

namespace smoothsketch::svg {

double Affine::max_scale() const {
  // Largest singular value of [[a c][b d]].
  const double s1 = a * a + b * b + c * c + d * d;
  const double s2 = std::sqrt(std::max(0.0, s1 * s1 - 4 * det() * det()));
  return std::sqrt(0.5 * (s1 + s2));
}

namespace {

struct Scanner {
  const std::string& s;
  std::size_t i = 0;
  void skip_ws() {
    while (i < s.size() && (std::isspace(static_cast<unsigned char>(s[i])) || s[i] == ',')) ++i;
  }
  bool number(double* out) {
    skip_ws();
    if (i >= s.size()) return false;
    const char* begin = s.c_str() + i;
    char* end = nullptr;
    const double v = std::strtod(begin, &end);
    if (end == begin) return false;
    // strtod accepts "inf", "nan" and hex; SVG does not.
    for (const char* q = begin; q < end; ++q)
      if (!(std::isdigit(static_cast<unsigned char>(*q)) || *q == '.' || *q == '-' || *q == '+' ||
            *q == 'e' || *q == 'E'))
        return false;
    i += static_cast<std::size_t>(end - begin);
    *out = v;
    return true;
  }
};

constexpr double kPi = 3.14159265358979323846;

}  // namespace

std::vector<double> parse_number_list(const std::string& text) {
  Scanner sc{text};
  std::vector<double> v;
  double x;
  while (sc.number(&x)) v.push_back(x);
  sc.skip_ws();
  if (sc.i != text.size())
    throw std::runtime_error("expected a number at character " + std::to_string(sc.i));
  return v;
}

Affine parse_transform(const std::string& text) {
  Scanner sc{text};
  Affine m;
  for (;;) {
    sc.skip_ws();
    if (sc.i >= text.size()) break;
    std::size_t j = sc.i;
    while (j < text.size() && std::isalpha(static_cast<unsigned char>(text[j]))) ++j;
    const std::string name = text.substr(sc.i, j - sc.i);
    sc.i = j;
    sc.skip_ws();
    if (sc.i >= text.size() || text[sc.i] != '(')
      throw std::runtime_error("expected '(' after \"" + name + "\"");
    ++sc.i;
    std::vector<double> a;
    double x;
    while (sc.number(&x)) a.push_back(x);
    sc.skip_ws();
    if (sc.i >= text.size() || text[sc.i] != ')')
      throw std::runtime_error("expected ')' in \"" + name + "(...)\"");
    ++sc.i;
    const std::size_t n = a.size();
    Affine t;
    auto bad = [&] { return std::runtime_error("wrong number of arguments to " + name); };
    if (name == "matrix") {
      if (n != 6) throw bad();
      t = {a[0], a[1], a[2], a[3], a[4], a[5]};
    } else if (name == "translate") {
      if (n != 1 && n != 2) throw bad();
      t.e = a[0];
      t.f = n == 2 ? a[1] : 0;
    } else if (name == "scale") {
      if (n != 1 && n != 2) throw bad();
      t.a = a[0];
      t.d = n == 2 ? a[1] : a[0];
    } else if (name == "rotate") {
      if (n != 1 && n != 3) throw bad();
      const double r = a[0] * kPi / 180, c = std::cos(r), s = std::sin(r);
      t = {c, s, -s, c, 0, 0};
      if (n == 3) {
        const Affine to{1, 0, 0, 1, a[1], a[2]}, from{1, 0, 0, 1, -a[1], -a[2]};
        t = to.then_after(t).then_after(from);
      }
    } else if (name == "skewX") {
      if (n != 1) throw bad();
      t.c = std::tan(a[0] * kPi / 180);
    } else if (name == "skewY") {
      if (n != 1) throw bad();
      t.b = std::tan(a[0] * kPi / 180);
    } else {
      throw std::runtime_error("unknown transform \"" + name + "\"");
    }
    m = m.then_after(t);
  }
  return m;
}

}  // namespace smoothsketch::svg
