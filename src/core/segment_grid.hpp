// SPDX-License-Identifier: GPL-3.0-or-later
// A uniform grid over the segments of a set of polylines, for near-point queries and
// for finding crossings in O(n log n) on resampled strokes (sketch, completion, embedding).
#pragma once
#include <cstdint>
#include <functional>
#include <vector>

#include "smoothsketch/geometry.hpp"

namespace smoothsketch::core_detail {

using Polyline = std::vector<Vec2>;

struct SegmentRef {
  int stroke = -1, index = -1;  // segment index: from point index to index+1 (wrapping if closed)
};

class SegmentGrid {
 public:
  SegmentGrid(const std::vector<Polyline>& strokes, const std::vector<bool>& closed, double cell);

  // Calls f for every segment whose cell range meets the square of half-size r around p
  // (a segment may be reported more than once).
  void visit_near(Vec2 p, double r, const std::function<void(SegmentRef)>& f) const;

  // Every pair of segments that share a cell, each pair once.
  void visit_pairs(const std::function<void(SegmentRef, SegmentRef)>& f) const;

  Vec2 a(SegmentRef s) const { return (*strokes_)[s.stroke][s.index]; }
  Vec2 b(SegmentRef s) const {
    const Polyline& p = (*strokes_)[s.stroke];
    return p[(s.index + 1) % p.size()];
  }

 private:
  std::int64_t key(std::int64_t ix, std::int64_t iy) const { return ix * 2000003 + iy; }
  std::int64_t cell_of(double v) const;
  const std::vector<Polyline>* strokes_;
  double cell_;
  struct Entry {
    std::int64_t key;
    SegmentRef seg;
  };
  std::vector<Entry> entries_;  // sorted by key
};

// Closest point on segment [a,b] to p.
Vec2 closest_on_segment(Vec2 p, Vec2 a, Vec2 b, double* t = nullptr);

// How two segments meet.
enum class Contact { None, Cross, Touch, Overlap };
// `point` is one contact point (for Overlap: a point of the overlap).
Contact segment_contact(Vec2 a0, Vec2 a1, Vec2 b0, Vec2 b1, Vec2* point);

// Intersection parameter along ray p + s*d (|d| = 1) with segment [a,b]; returns s or -1.
double ray_hit(Vec2 p, Vec2 d, Vec2 a, Vec2 b);

}  // namespace smoothsketch::core_detail
