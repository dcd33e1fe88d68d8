// SPDX-License-Identifier: GPL-3.0-or-later
// segment_contact, the test every pair of nearby stroke segments goes through (the sketch's
// crossing check, endpoint snapping, the completion's visibility test): on a mix of pairs that
// miss, cross, share an endpoint (neighbours along a stroke) or touch in a T.
#include <benchmark/benchmark.h>

#include <array>
#include <random>
#include <vector>

#include "core/segment_grid.hpp"

using namespace smoothsketch;
using core_detail::Contact;
using core_detail::segment_contact;

namespace {
struct SegmentPair {
  Vec2 a0, a1, b0, b1;
};

// Integer coordinates, so a touch is exactly on its segment as it is on a drawing's grid.
std::vector<SegmentPair> mixed_pairs(int n) {
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> coord(-64, 64);
  auto point = [&] { return Vec2{double(coord(rng)), double(coord(rng))}; };
  std::vector<SegmentPair> out;
  for (int i = 0; i < n; ++i) {
    SegmentPair p{point(), point(), point(), point()};
    switch (i % 4) {
      case 0: break;  // random: mostly apart, some crossing
      case 1: {       // neighbours: one end shared, at any of the four ends
        const std::array<Vec2*, 2> mine{&p.a0, &p.a1}, theirs{&p.b0, &p.b1};
        *theirs[(i / 4) % 2] = *mine[(i / 8) % 2];
        break;
      }
      case 2: {  // a T: one segment's end at the other's midpoint (even coordinates)
        p.a1 = p.a0 + Vec2{2.0 * coord(rng), 2.0 * coord(rng)};
        const Vec2 mid = 0.5 * (p.a0 + p.a1);
        if ((i / 4) % 2) {
          p.b0 = mid;
        } else {
          p.b1 = mid;
        }
        if ((i / 8) % 2) {  // the T's stem first
          std::swap(p.a0, p.b0);
          std::swap(p.a1, p.b1);
        }
        break;
      }
      case 3:  // crossing: the diagonals of a box
        p.b0 = {p.a0.x, p.a1.y};
        p.b1 = {p.a1.x, p.a0.y};
        break;
    }
    out.push_back(p);
  }
  return out;
}

void BM_SegmentContact(benchmark::State& state) {
  const std::vector<SegmentPair> pairs = mixed_pairs(4096);
  std::array<long, 4> kinds{};
  for (auto _ : state) {
    for (const SegmentPair& p : pairs) {
      Vec2 x;
      const Contact c = segment_contact(p.a0, p.a1, p.b0, p.b1, &x);
      ++kinds[static_cast<int>(c)];
      benchmark::DoNotOptimize(x);
    }
  }
  state.SetItemsProcessed(state.iterations() * static_cast<long>(pairs.size()));
  state.counters["touch_share"] =
      static_cast<double>(kinds[static_cast<int>(Contact::Touch)]) /
      static_cast<double>(state.iterations() * static_cast<long>(pairs.size()));
}
BENCHMARK(BM_SegmentContact);
}  // namespace
