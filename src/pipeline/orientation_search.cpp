// Directions of the strokes no rule decided, chosen by the completion each set of directions
// gives: the lowest-scoring consistent completion wins.
#include <algorithm>
#include <optional>

#include "smoothsketch/error.hpp"
#include "smoothsketch/pipeline.hpp"

namespace smoothsketch {
namespace {

constexpr int kExhaustiveStrokes = 4;  // up to 2^4 completions; beyond, one stroke at a time

struct Tried {
  PreparedSketch sketch;
  Completion completion;
  double score;
};

// The completion of `sketch`, or nothing when it has none (other errors propagate).
std::optional<Tried> try_complete(PreparedSketch sketch, const CompletionOptions& options) {
  try {
    Completion c = complete_drawing(sketch, options);
    if (c.alternatives.empty()) return std::nullopt;
    const double score = c.alternatives.front().score;
    return Tried{std::move(sketch), std::move(c), score};
  } catch (const NotCompletableError&) {
    return std::nullopt;
  }
}

bool drawn_as_is(const PreparedSketch& s) {
  for (const auto& pieces : s.pieces)
    for (const PreparedSketch::Piece& p : pieces)
      if (p.reversed) return false;
  return true;
}

}  // namespace

Completion complete_choosing_directions(PreparedSketch& sketch, const CompletionOptions& options) {
  const std::vector<int> undecided = sketch.undecided;
  if (undecided.empty()) return complete_drawing(sketch, options);
  std::optional<Tried> best = try_complete(sketch, options);
  // A drawing whose directions complete as drawn keeps them.
  if (best && drawn_as_is(sketch)) return std::move(best->completion);
  auto consider = [&](const std::vector<int>& flip) {
    std::optional<Tried> t = try_complete(reverse_strokes(sketch, flip), options);
    if (t && (!best || t->score < best->score)) best = std::move(t);
  };
  const int k = static_cast<int>(undecided.size());
  if (k <= kExhaustiveStrokes) {
    for (int mask = 1; mask < (1 << k); ++mask) {
      std::vector<int> flip;
      for (int i = 0; i < k; ++i)
        if (mask >> i & 1) flip.push_back(undecided[i]);
      consider(flip);
    }
  } else {
    for (int s : undecided) {
      const PreparedSketch base = best ? best->sketch : sketch;
      std::optional<Tried> t = try_complete(reverse_strokes(base, {s}), options);
      if (t && (!best || t->score < best->score)) best = std::move(t);
    }
  }
  if (!best) return complete_drawing(sketch, options);  // throws the rules' choice's reason
  sketch = std::move(best->sketch);
  return std::move(best->completion);
}

}  // namespace smoothsketch
