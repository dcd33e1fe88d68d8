// SPDX-License-Identifier: GPL-3.0-or-later
// The smoothsketch-strokes JSON format: a streaming (SAX) reader with precise errors, so a
// 10^6-point file is read without building a document tree; and the writer.
#include <algorithm>
#include <exception>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "input_checks.hpp"
#include "smoothsketch/error.hpp"
#include "smoothsketch/sketch.hpp"

namespace smoothsketch {
namespace {

using nlohmann::json;
using sketch_detail::check_coordinate;

// nlohmann's message without its "[json.exception...] " prefix; it names line and column.
std::string plain(const std::exception& e) {
  std::string m = e.what();
  if (const auto k = m.find("] "); m.rfind("[json.exception", 0) == 0 && k != std::string::npos)
    m.erase(0, k + 2);
  return m;
}

// NaN / Infinity are not JSON; say so instead of a bare syntax error.
bool looks_like_nonfinite_literal(const std::string& text, std::size_t byte) {
  const std::size_t from = byte > 12 ? byte - 12 : 0;
  const std::string around = text.substr(from, 24);
  return around.find("NaN") != std::string::npos || around.find("nan") != std::string::npos ||
         around.find("Infinity") != std::string::npos || around.find("inf") != std::string::npos;
}

class StrokesSax {
 public:
  StrokesSax(const std::string& text, const Deadline& deadline)
      : text_(text), deadline_(deadline) {}

  Sketch finish() {
    if (first_error_) std::rethrow_exception(first_error_);
    if (!format_)
      throw Error("missing \"format\"", -1, -1, "expected \"format\": \"smoothsketch-strokes\"");
    if (*format_ != "\"smoothsketch-strokes\"")
      throw Error("unknown format " + *format_, -1, -1,
                  "expected \"format\": \"smoothsketch-strokes\"");
    if (!version_) throw Error("missing \"version\"", -1, -1, "expected \"version\": 1");
    if (*version_ != "1")
      throw Error("unsupported version " + *version_, -1, -1, "this program reads version 1");
    if (!have_strokes_) throw Error("missing \"strokes\"", -1, -1, "expected \"strokes\": [ ... ]");
    if (sketch_.strokes.empty()) throw Error("the sketch has no strokes");
    return std::move(sketch_);
  }

  // --- SAX events. A content error is kept and parsing goes on, so that a syntax error
  // anywhere in the file is reported first (the user fixes the syntax before the content).
  bool null() {
    return guard([&] { return on_null(); });
  }
  bool boolean(bool v) {
    return guard([&] { return on_boolean(v); });
  }
  bool number_integer(json::number_integer_t v) {
    return guard([&] { return on_number_integer(v); });
  }
  bool number_unsigned(json::number_unsigned_t v) {
    return guard([&] { return on_number_unsigned(v); });
  }
  bool number_float(json::number_float_t v, const json::string_t& s) {
    return guard([&] { return on_number_float(v, s); });
  }
  bool string(json::string_t& s) {
    return guard([&] { return on_string(s); });
  }
  bool binary(json::binary_t& b) {
    return guard([&] { return on_binary(b); });
  }
  bool start_object(std::size_t n) {
    return guard([&] { return on_start_object(n); });
  }
  bool end_object() {
    return guard([&] { return on_end_object(); });
  }
  bool start_array(std::size_t n) {
    deadline_.poll(
        "reading the JSON");  // once per point; outside guard() so it stops the read at once
    return guard([&] { return on_start_array(n); });
  }
  bool end_array() {
    return guard([&] { return on_end_array(); });
  }
  bool key(json::string_t& k) {
    return guard([&] { return on_key(k); });
  }
  bool parse_error(std::size_t byte, const std::string&, const nlohmann::detail::exception& e) {
    if (text_.find_first_not_of(" \t\r\n") == std::string::npos)
      throw Error("malformed JSON: the file is empty");
    if (e.id == 406) {  // number overflow: name the point when it is a coordinate
      const bool in_point =
          !first_error_ && skip_ == 0 && !stack_.empty() && stack_.back() == Ctx::Point;
      const std::string what =
          in_point ? std::string(coords_ == 0 ? "the x" : "the y") + " coordinate" : "a number";
      throw Error("malformed JSON: " + plain(e) + " at " + line_col(number_start(byte)) + ": " +
                      what + " is beyond the range of a double",
                  in_point ? stroke_index() : -1, in_point ? point_index() : -1,
                  "every coordinate must be a finite number");
    }
    if (looks_like_nonfinite_literal(text_, byte))
      throw Error("malformed JSON: " + plain(e) + " (NaN and Infinity are not valid coordinates)",
                  -1, -1, "every coordinate must be a finite number");
    throw Error("malformed JSON: " + plain(e));
  }

 private:
  enum class Ctx { Top, Strokes, Stroke, Points, Point };

  std::string line_col(std::size_t byte) const { return sketch_detail::line_column(text_, byte); }
  // Start of the number literal that ends at `end` (nlohmann reports the offset past the token,
  // possibly one further when it had to read the next character).
  std::size_t number_start(std::size_t end) const {
    std::size_t b = std::min(end, text_.size());
    while (b > 0 && std::string_view("0123456789").find(text_[b - 1]) == std::string_view::npos)
      --b;
    while (b > 0 &&
           std::string_view("0123456789+-.eE").find(text_[b - 1]) != std::string_view::npos)
      --b;
    return b;
  }

  template <class F>
  bool guard(F&& f) {
    if (first_error_) return true;
    try {
      return f();
    } catch (const Error&) {
      first_error_ = std::current_exception();
      return true;
    }
  }

  bool on_null() { return scalar("null"); }
  bool on_boolean(bool v) { return scalar("boolean", nullptr, &v); }
  // Integers keep their own spelling: a version past long long's range must not go through a cast.
  bool on_number_integer(json::number_integer_t v) {
    return number(static_cast<double>(v), std::to_string(v), true);
  }
  bool on_number_unsigned(json::number_unsigned_t v) {
    return number(static_cast<double>(v), std::to_string(v), true);
  }
  bool on_number_float(json::number_float_t v, const json::string_t& s) {
    return number(v, s, false);
  }
  bool on_string(json::string_t& s) { return scalar("string", nullptr, nullptr, &s); }
  bool on_binary(json::binary_t&) { return scalar("binary"); }

  bool on_start_object(std::size_t) {
    if (starts_skipped_container()) return true;
    if (stack_.empty()) return enter(Ctx::Top);
    switch (stack_.back()) {
      case Ctx::Strokes:
        stack_.push_back(Ctx::Stroke);
        sketch_.strokes.push_back({});
        has_points_ = false;
        return true;
      default: wrong_type("object");
    }
  }
  bool on_end_object() {
    if (ends_skipped_container()) return true;
    const Ctx c = stack_.back();
    stack_.pop_back();
    if (c == Ctx::Stroke) {
      const int k = stroke_index();
      if (!has_points_)
        throw Error("stroke has no \"points\"", k, -1, "expected \"points\": [[x,y], ...]");
      sketch_detail::check_point_count(sketch_.strokes.back(), k);
    }
    return true;
  }
  bool on_start_array(std::size_t) {
    if (starts_skipped_container()) return true;
    if (stack_.empty()) wrong_type("array");
    switch (stack_.back()) {
      case Ctx::Top:
        if (key_ != "strokes") wrong_type("array");
        if (have_strokes_) throw Error("\"strokes\" appears twice");
        have_strokes_ = true;
        return enter(Ctx::Strokes);
      case Ctx::Stroke:
        if (key_ != "points") wrong_type("array");
        if (has_points_) throw Error("\"points\" appears twice", stroke_index());
        has_points_ = true;
        return enter(Ctx::Points);
      case Ctx::Points: coords_ = 0; return enter(Ctx::Point);
      default: wrong_type("array");
    }
  }
  bool on_end_array() {
    if (ends_skipped_container()) return true;
    const Ctx c = stack_.back();
    stack_.pop_back();
    if (c == Ctx::Point) {
      if (coords_ != 2)
        throw Error("point must be an array [x, y] of two numbers", stroke_index(), point_index());
      sketch_.strokes.back().points.push_back({xy_[0], xy_[1]});
    }
    return true;
  }
  bool on_key(json::string_t& k) {
    if (skip_ == 0) key_ = k;
    return true;
  }

  int stroke_index() const { return static_cast<int>(sketch_.strokes.size()) - 1; }
  int point_index() const { return static_cast<int>(sketch_.strokes.back().points.size()); }

  // Values of keys this reader does not know are skipped (future fields, "meta").
  bool known_key() const {
    if (stack_.back() == Ctx::Top)
      return key_ == "format" || key_ == "version" || key_ == "strokes";
    if (stack_.back() == Ctx::Stroke) return key_ == "points" || key_ == "closed";
    return true;
  }
  bool container_for_skipped_key() const { return !stack_.empty() && !known_key(); }
  // A container inside a skipped value, or the value of an unknown key, is skipped whole.
  bool starts_skipped_container() {
    if (skip_ == 0 && !container_for_skipped_key()) return false;
    ++skip_;
    return true;
  }
  bool ends_skipped_container() {
    if (skip_ == 0) return false;
    --skip_;
    return true;
  }
  bool enter(Ctx c) {
    stack_.push_back(c);
    return true;
  }

  [[noreturn]] void wrong_type(const char* got) const {
    const std::string g = std::string(", got ") + got;
    if (stack_.empty()) throw Error("the sketch must be a JSON object" + g);
    switch (stack_.back()) {
      case Ctx::Top:
        if (key_ == "strokes") throw Error("\"strokes\" must be an array" + g);
        if (key_ == "format")
          throw Error("unknown format (got " + std::string(got) + ")", -1, -1,
                      "expected \"format\": \"smoothsketch-strokes\"");
        throw Error("unsupported version (got " + std::string(got) + ")", -1, -1,
                    "expected \"version\": 1");
      case Ctx::Strokes:
        throw Error("stroke must be an object" + g, static_cast<int>(sketch_.strokes.size()));
      case Ctx::Stroke:
        if (key_ == "points") throw Error("\"points\" must be an array" + g, stroke_index());
        throw Error("\"closed\" must be true or false" + g, stroke_index());
      case Ctx::Points:
        throw Error("point must be an array [x, y] of two numbers", stroke_index(), point_index());
      case Ctx::Point:
        throw Error("coordinate must be a number" + g, stroke_index(), point_index());
    }
    throw Error("unexpected JSON value");
  }

  // `text` is the number as written (integers as their exact decimal value).
  bool number(double v, const std::string& text, bool integer) {
    if (skip_ > 0) return true;
    if (!stack_.empty() && stack_.back() == Ctx::Point) {
      if (coords_ >= 2)
        throw Error("point must be an array [x, y] of two numbers", stroke_index(), point_index());
      check_coordinate(v, stroke_index(), point_index());
      xy_[coords_++] = v;
      return true;
    }
    if (!stack_.empty() && stack_.back() == Ctx::Top && key_ == "version") {
      version_ = integer ? text : text + " (not an integer)";
      return true;
    }
    return scalar("number");
  }

  bool scalar(const char* type, const double* = nullptr, const bool* b = nullptr,
              const std::string* s = nullptr) {
    if (skip_ > 0) return true;
    if (stack_.empty()) wrong_type(type);
    const Ctx c = stack_.back();
    if (c == Ctx::Top) {
      if (key_ == "format" && s)
        format_ = json(*s).dump();
      else if (key_ == "format" || key_ == "version" || key_ == "strokes")
        wrong_type(type);
      return true;  // the format, or an unknown key's value
    }
    if (c == Ctx::Stroke) {
      if (key_ == "closed" && b)
        sketch_.strokes.back().closed = *b;
      else if (key_ == "closed" || key_ == "points")
        wrong_type(type);
      return true;
    }
    wrong_type(type);
  }

  const std::string& text_;
  const Deadline& deadline_;
  Sketch sketch_;
  std::vector<Ctx> stack_;
  std::string key_;
  int skip_ = 0;
  int coords_ = 0;
  double xy_[2] = {0, 0};
  bool has_points_ = false, have_strokes_ = false;
  std::optional<std::string> format_, version_;
  std::exception_ptr first_error_;
};

}  // namespace

Sketch read_sketch_json(const std::string& text) { return read_sketch_json(text, Deadline()); }

Sketch read_sketch_json(const std::string& text, const Deadline& deadline) {
  StrokesSax sax(text, deadline);
  json::sax_parse(text, &sax);  // throws on a syntax error
  deadline.check("reading the JSON");
  return sax.finish();
}

std::string write_sketch_json(const Sketch& sketch) {
  json strokes = json::array();
  for (const Stroke& s : sketch.strokes) {
    json pts = json::array();
    for (Vec2 p : s.points) pts.push_back({p.x, p.y});
    strokes.push_back({{"points", std::move(pts)}, {"closed", s.closed}});
  }
  json doc = {{"format", "smoothsketch-strokes"}, {"version", 1}, {"strokes", std::move(strokes)}};
  return doc.dump() + "\n";
}

}  // namespace smoothsketch
