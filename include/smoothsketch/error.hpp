// SPDX-License-Identifier: GPL-3.0-or-later
// The one error type users see: what is wrong, where (stroke / point), and a hint.
#pragma once
#include <stdexcept>
#include <string>

namespace smoothsketch {

class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& what, int stroke = -1, int point = -1, std::string hint = {})
      : std::runtime_error(compose(what, stroke, point, hint)),
        stroke_(stroke),
        point_(point),
        hint_(std::move(hint)),
        message_(what) {}
  int stroke() const { return stroke_; }  // -1 when not about one stroke
  int point() const { return point_; }    // -1 when not about one point
  const std::string& hint() const { return hint_; }
  const std::string& message() const { return message_; }  // without location and hint

 private:
  static std::string compose(const std::string& what, int stroke, int point,
                             const std::string& hint) {
    std::string s;
    if (stroke >= 0) s += "stroke " + std::to_string(stroke);
    if (point >= 0) s += (s.empty() ? "point " : ", point ") + std::to_string(point);
    if (!s.empty()) s += ": ";
    s += what;
    if (!hint.empty()) s += " (hint: " + hint + ")";
    return s;
  }
  int stroke_, point_;
  std::string hint_, message_;
};

// A valid drawing that no good surface has (paper figure 3), or one not supported.
class NotCompletableError : public Error {
 public:
  using Error::Error;
};
// A configured limit (points, strokes, triangles, time) was reached.
class LimitError : public Error {
 public:
  using Error::Error;
};
// A file could not be read or written.
class IoError : public Error {
 public:
  using Error::Error;
};

}  // namespace smoothsketch
