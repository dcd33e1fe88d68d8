// SPDX-License-Identifier: GPL-3.0-or-later
// Directions of the strokes no rule decided, chosen by the completion each set of directions
// gives: the lowest-scoring consistent completion wins, and the readings other directions give
// are listed among the alternatives.
#include <algorithm>
#include <iterator>

#include "smoothsketch/error.hpp"
#include "smoothsketch/pipeline.hpp"

namespace smoothsketch {
namespace {

constexpr int kExhaustiveStrokes = 4;  // up to 2^4 completions; beyond, one stroke at a time

// One set of reversals (sorted prepared-stroke indices) and what it completes to.
struct Tried {
  std::vector<int> flips;
  PreparedSketch sketch;
  Completion completion;
  double score;
};

std::vector<int> toggled(std::vector<int> set, const std::vector<int>& strokes) {
  for (int s : strokes) {
    const auto it = std::find(set.begin(), set.end(), s);
    if (it == set.end())
      set.push_back(s);
    else
      set.erase(it);
  }
  std::sort(set.begin(), set.end());
  return set;
}

// The completions of `base` under sets of reversals, each tried once per beam width.
class DirectionTrials {
 public:
  explicit DirectionTrials(const PreparedSketch& base) : base_(base) {}

  // Index of the trial of `flips`, or -1 when those directions have no completion within
  // `options.search_rounds` beams (other errors propagate). A completion found once is kept
  // whatever the beams asked for later.
  int attempt(std::vector<int> flips, const CompletionOptions& options) {
    std::sort(flips.begin(), flips.end());
    for (std::size_t i = 0; i < tried_.size(); ++i)
      if (tried_[i].flips == flips) return static_cast<int>(i);
    const auto failed = std::find_if(failed_.begin(), failed_.end(),
                                     [&](const Failed& f) { return f.flips == flips; });
    if (failed != failed_.end() && failed->rounds >= options.search_rounds) return -1;
    PreparedSketch sketch = flips.empty() ? base_ : reverse_strokes(base_, flips);
    try {
      Completion c = complete_drawing(sketch, options);
      if (!c.alternatives.empty()) {
        const double score = c.alternatives.front().score;
        tried_.push_back({std::move(flips), std::move(sketch), std::move(c), score});
        return static_cast<int>(tried_.size()) - 1;
      }
    } catch (const NotCompletableError&) {
    }
    if (failed != failed_.end())
      failed->rounds = options.search_rounds;
    else
      failed_.push_back({std::move(flips), options.search_rounds});
    return -1;
  }
  // The better of two trials (-1: none).
  int better(int a, int b) const {
    if (a < 0) return b;
    if (b < 0) return a;
    return tried_[b].score < tried_[a].score ? b : a;
  }
  std::vector<Tried>& all() { return tried_; }

 private:
  struct Failed {
    std::vector<int> flips;
    int rounds;  // the beams it was tried with
  };
  const PreparedSketch& base_;
  std::vector<Tried> tried_;
  std::vector<Failed> failed_;
};

bool drawn_as_is(const PreparedSketch& s) {
  for (const auto& pieces : s.pieces)
    for (const PreparedSketch::Piece& p : pieces)
      if (p.reversed) return false;
  return true;
}

// Every subset of `strokes` (at most kExhaustiveStrokes of them), as reversals of `from`.
std::vector<std::vector<int>> subsets(const std::vector<int>& from,
                                      const std::vector<int>& strokes) {
  std::vector<std::vector<int>> out;
  const int k = static_cast<int>(strokes.size());
  for (int mask = 1; mask < (1 << k); ++mask) {
    std::vector<int> pick;
    for (int i = 0; i < k; ++i)
      if (mask >> i & 1) pick.push_back(strokes[i]);
    out.push_back(toggled(from, pick));
  }
  return out;
}

// The strokes whose directions the completions weigh: the undecided open strokes, and the
// reversible closed ones where labeling is all a reading costs, in drawings of closed strokes
// only (with endpoints, each reading is a full completion search).
std::vector<int> weighed_strokes(const PreparedSketch& sketch) {
  std::vector<int> out = sketch.undecided;
  if (!sketch.has_endpoints())
    out.insert(out.end(), sketch.reversible.begin(), sketch.reversible.end());
  return out;
}

// A reading that needs a widened beam to be consistent at all is no likely one: one beam.
CompletionOptions one_beam(const CompletionOptions& options) {
  CompletionOptions o = options;
  o.search_rounds = std::min(1, options.search_rounds);
  return o;
}

// The trial the rules and the energy choose: the drawing as drawn when it completes so and
// leaves only open strokes undecided, else the lowest score over the weighed strokes'
// reversals (a circle inside a circle is a hole or a part in front, whichever is likelier,
// however it was drawn). Directions consistent with one beam win over those that need wider
// beams, which are searched only when no direction set is.
int choose(DirectionTrials& trials, const PreparedSketch& sketch,
           const CompletionOptions& options) {
  const std::vector<int> weighed = weighed_strokes(sketch);
  const bool weighs_closed = weighed.size() > sketch.undecided.size();
  if (drawn_as_is(sketch) && !weighs_closed) {
    const int as_drawn = trials.attempt({}, options);
    if (as_drawn >= 0) return as_drawn;
  }
  auto search = [&](const CompletionOptions& o) {
    int chosen = trials.attempt({}, o);
    if (static_cast<int>(weighed.size()) <= kExhaustiveStrokes) {
      for (const std::vector<int>& flips : subsets({}, weighed))
        chosen = trials.better(chosen, trials.attempt(flips, o));
      return chosen;
    }
    for (int s : weighed) {
      const std::vector<int> from = chosen >= 0 ? trials.all()[chosen].flips : std::vector<int>{};
      chosen = trials.better(chosen, trials.attempt(toggled(from, {s}), o));
    }
    return chosen;
  };
  const int chosen = search(one_beam(options));
  return chosen >= 0 ? chosen : search(options);
}

// The chosen trial's readings first (the directions drawn or chosen are the likelier), then
// those of the other directions tried, by score; readings of the same topology and likelihood
// are listed once. `source` gets each alternative's trial.
std::vector<CompletionAlternative> merged_alternatives(std::vector<Tried>& tried, int chosen,
                                                       int max_alternatives,
                                                       std::vector<int>& source) {
  struct Entry {
    CompletionAlternative alt;
    int trial;
  };
  std::vector<Entry> rest;
  for (int j = 0; j < static_cast<int>(tried.size()); ++j) {
    if (j == chosen) continue;
    for (CompletionAlternative& a : tried[j].completion.alternatives) {
      a.reversed_strokes = toggled(tried[chosen].flips, tried[j].flips);
      rest.push_back({std::move(a), j});
    }
  }
  std::stable_sort(rest.begin(), rest.end(),
                   [](const Entry& a, const Entry& b) { return a.alt.score < b.alt.score; });
  std::vector<CompletionAlternative> out = std::move(tried[chosen].completion.alternatives);
  source.assign(out.size(), chosen);
  for (Entry& e : rest) {
    if (static_cast<int>(out.size()) >= max_alternatives) break;
    const bool listed = std::any_of(out.begin(), out.end(), [&](const CompletionAlternative& b) {
      return same_topology_and_likelihood(e.alt, b);
    });
    if (listed) continue;
    out.push_back(std::move(e.alt));
    source.push_back(e.trial);
  }
  return out;
}

}  // namespace

Completion complete_choosing_directions(PreparedSketch& sketch, const CompletionOptions& options,
                                        int alternative, DirectionReadings readings) {
  if (sketch.undecided.empty() && sketch.reversible.empty())
    return complete_drawing(sketch, options);
  DirectionTrials trials(sketch);
  const int chosen = choose(trials, sketch, options);
  if (chosen < 0) return complete_drawing(sketch, options);  // throws the rules' choice's reason
  std::vector<Tried>& tried = trials.all();
  const int own = static_cast<int>(tried[chosen].completion.alternatives.size());
  if (readings == DirectionReadings::AsNeeded && alternative < own) {
    Completion out = std::move(tried[chosen].completion);
    sketch = std::move(tried[chosen].sketch);
    return out;
  }
  // The other readings: every direction of the weighed strokes, when few.
  const std::vector<int> open = weighed_strokes(sketch);
  if (static_cast<int>(open.size()) <= kExhaustiveStrokes)
    for (const std::vector<int>& flips : subsets(tried[chosen].flips, open))
      trials.attempt(flips, one_beam(options));

  std::vector<int> source;
  std::vector<CompletionAlternative> alternatives =
      merged_alternatives(tried, chosen, std::max(1, options.max_alternatives), source);
  const int n = static_cast<int>(alternatives.size());
  const int used = source[alternative >= 0 && alternative < n ? alternative : 0];
  Completion out = std::move(tried[used].completion);
  out.alternatives = std::move(alternatives);
  sketch = std::move(tried[used].sketch);
  return out;
}

}  // namespace smoothsketch
