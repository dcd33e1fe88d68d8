// SPDX-License-Identifier: GPL-3.0-or-later
// complete_drawing: endpoint table -> scored pairs -> greedy configuration search (Nitzberg et
// al., the paper's 10 best) -> a Huffman labeling check per configuration -> ranked alternatives.
#include "smoothsketch/completion.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <set>
#include <tuple>

#include "completability.hpp"
#include "pairs.hpp"
#include "red_curves.hpp"
#include "smoothsketch/error.hpp"
#include "smoothsketch/labeling.hpp"

namespace smoothsketch {

namespace {

using completion::EndpointGeom;
using completion::PathContext;
using completion::PathOption;

// A configuration: for each E endpoint (in `order`), the chosen S endpoint and option index.
struct Config {
  std::vector<std::pair<int, int>> choice;  // (s, option) per E in search order
  double score = 0;
};

class PairCache {
 public:
  PairCache(const PathContext& ctx, const Deadline& deadline) : ctx_(ctx), deadline_(deadline) {}
  const std::vector<PathOption>& get(int e, int s) {
    auto it = cache_.find({e, s});
    if (it != cache_.end()) return it->second;
    deadline_.check("completion: scoring hidden paths");  // a pair costs ~20 path builds
    return cache_[{e, s}] = completion::path_options(e, s, ctx_);
  }
  const std::map<std::pair<int, int>, std::vector<PathOption>>& all() const { return cache_; }
  const PathContext& context() const { return ctx_; }

 private:
  const PathContext& ctx_;
  const Deadline& deadline_;
  std::map<std::pair<int, int>, std::vector<PathOption>> cache_;
};

// The closed curves of a configuration: each open stroke followed by the hidden path from its
// end to the start of the next stroke; closed strokes as they are.
LabeledDrawing assemble(const PreparedSketch& s, const std::vector<EndpointGeom>& eps,
                        const std::vector<const HiddenPath*>& path_from_stroke_end) {
  LabeledDrawing d;
  d.frame = s.frame;
  std::vector<int> start_of(s.strokes.size(), -1), end_of(s.strokes.size(), -1);
  for (const auto& g : eps) (g.info.is_end ? end_of : start_of)[g.stroke] = g.info.endpoint;
  std::vector<bool> used(s.strokes.size(), false);
  auto stroke_points = [&](int k) {
    std::vector<Vec2> P = s.strokes[k].points;
    // A T endpoint is exactly the occluder's vertex (prepare_sketch snaps it); enforce bitwise.
    for (int ep : {start_of[k], end_of[k]}) {
      if (ep < 0) continue;
      const Endpoint& e = s.endpoints[ep];
      if (e.kind == EndpointKind::TJunction && e.occluder >= 0 && e.occluder_point >= 0)
        (e.is_start ? P.front() : P.back()) = s.strokes[e.occluder].points[e.occluder_point];
    }
    return P;
  };
  for (size_t k0 = 0; k0 < s.strokes.size(); ++k0) {
    if (used[k0]) continue;
    LabeledCurve c;
    if (s.strokes[k0].closed) {
      c.points = s.strokes[k0].points;
      c.visible.assign(c.points.size(), true);
      used[k0] = true;
      d.curves.push_back(std::move(c));
      continue;
    }
    int k = static_cast<int>(k0);
    while (!used[k]) {
      used[k] = true;
      const auto P = stroke_points(k);
      if (!eps[start_of[k]].info.is_t) c.cusps.push_back(static_cast<int>(c.points.size()));
      for (size_t i = 0; i < P.size(); ++i) {
        c.points.push_back(P[i]);
        c.visible.push_back(i + 1 < P.size());
      }
      if (!eps[end_of[k]].info.is_t) c.cusps.push_back(static_cast<int>(c.points.size()) - 1);
      const HiddenPath* h = path_from_stroke_end[k];
      const int base = static_cast<int>(c.points.size()) - 1;  // path point 0 is the stroke end
      for (int hc : h->hidden_cusps) c.cusps.push_back(base + hc);
      for (size_t i = 1; i + 1 < h->points.size(); ++i) {
        c.points.push_back(h->points[i]);
        c.visible.push_back(false);
      }
      k = eps[h->to_endpoint].stroke;
    }
    c.label.assign(c.points.size(), 0);
    d.curves.push_back(std::move(c));
  }
  // Drop repeated points (a stroke end snapped onto its neighbour), keeping flags and cusps.
  for (auto& c : d.curves) {
    const int n = static_cast<int>(c.points.size());
    std::vector<int> new_index(n);
    LabeledCurve k;
    for (int i = 0; i < n; ++i) {
      if (!k.points.empty() && k.points.back() == c.points[i]) {
        new_index[i] = static_cast<int>(k.points.size()) - 1;
        k.visible.back() = c.visible[i];
        continue;
      }
      new_index[i] = static_cast<int>(k.points.size());
      k.points.push_back(c.points[i]);
      k.visible.push_back(c.visible[i]);
    }
    while (k.points.size() > 1 && k.points.back() == k.points.front()) {
      k.points.pop_back();
      k.visible.pop_back();
    }
    for (int q : c.cusps)
      k.cusps.push_back(std::min(new_index[q], static_cast<int>(k.points.size()) - 1));
    k.label.assign(k.points.size(), 0);
    c = std::move(k);
  }
  return d;
}

LabelingResult label_as_completion(const LabeledDrawing& d, const Deadline& deadline,
                                   bool face_samples) {
  LabelingOptions lo;
  lo.face_samples = face_samples;
  lo.min_crossing_degrees = 2;  // hidden paths must cross transversally
  lo.deadline = deadline;
  LabelingResult r = label_drawing(d, lo);
  if (r.consistent && r.morse_euler_characteristic != r.euler_characteristic) {
    // The two counts agree for every generic labeled drawing (docs/design.md 6.4); a mismatch means
    // a hidden cusp or crossing is not where its labels say.
    r.consistent = false;
    r.reason =
        "the completed drawing is not generic (Morse and panel Euler characteristics differ)";
  }
  return r;
}

struct Checked {
  bool ok = false;
  std::string reason;
  Vec2 where;
  CompletionAlternative alt;
};

Checked check(const PreparedSketch& s, const std::vector<EndpointGeom>& eps,
              std::vector<HiddenPath> paths, const Deadline& deadline, bool face_samples = false) {
  Checked out;
  std::vector<const HiddenPath*> from_end(s.strokes.size(), nullptr);
  for (const auto& p : paths) from_end[eps[p.from_endpoint].stroke] = &p;
  const LabeledDrawing d = assemble(s, eps, from_end);
  LabelingResult r;
  try {
    r = label_as_completion(d, deadline, face_samples);
  } catch (const LimitError&) {
    // The time limit is not a reason to try the next configuration; say it hit the completion.
    deadline.check("completion: labeling a configuration");
    throw;
  } catch (const Error& e) {
    out.reason = e.message();
    return out;
  }
  if (!r.consistent) {
    out.reason = r.reason;
    out.where = r.where;
    return out;
  }
  out.ok = true;
  CompletionAlternative& a = out.alt;
  a.labeled = std::move(r.drawing);
  a.labeled.frame = s.frame;
  a.euler_characteristic = r.morse_euler_characteristic;
  a.components = r.components;
  a.genus = (2 * r.components - r.morse_euler_characteristic) / 2;
  for (const auto& f : r.faces)
    if (!f.unbounded) a.faces.push_back({f.sample, f.sheets});
  for (const auto& p : paths) a.energy += p.energy;
  a.paths = std::move(paths);
  return out;
}

// Two configurations are the same reading of the drawing when they pair the same endpoints by
// the same kinds of path (they differ only in where a hidden cusp sits), or when they imply the
// same topology with likelihoods within a factor exp(kSameReadingScore) of each other.
constexpr double kSameReadingScore = 0.01;

bool same_reading(const CompletionAlternative& a, const CompletionAlternative& b) {
  auto pairing = [](const CompletionAlternative& x) {
    std::vector<std::tuple<int, int, PathKind>> p;
    for (const auto& h : x.paths) p.emplace_back(h.from_endpoint, h.to_endpoint, h.kind);
    std::sort(p.begin(), p.end());
    return p;
  };
  return pairing(a) == pairing(b) || same_topology_and_likelihood(a, b);
}

// Beam search over E endpoints in a fixed order (most confident first): each state extends by
// one pair (s, option) from the E's candidates; the `width` best partial configurations are kept.
std::vector<Config> beam_search(const std::vector<int>& order,
                                const std::vector<std::vector<int>>& candidates,
                                const std::vector<int>& all_s, PairCache& cache, int width,
                                size_t n_endpoints, const Deadline& deadline) {
  std::vector<std::pair<Config, std::vector<bool>>> beam{
      {Config{}, std::vector<bool>(n_endpoints, false)}};
  for (int e : order) {
    deadline.check("completion: configuration search");
    std::vector<std::pair<Config, std::vector<bool>>> next;
    for (auto& [cfg, used] : beam) {
      bool any = false;
      for (int pass = 0; pass < 2 && !any; ++pass) {
        const auto& cands = pass == 0 ? candidates[e] : all_s;  // fall back to every S
        for (int s : cands) {
          if (used[s]) continue;
          const auto& opts = cache.get(e, s);
          for (int o = 0; o < static_cast<int>(opts.size()); ++o) {
            Config c = cfg;
            c.choice.push_back({s, o});
            c.score += opts[o].score();
            auto u = used;
            u[s] = true;
            next.push_back({std::move(c), std::move(u)});
            any = true;
          }
        }
      }
    }
    std::sort(next.begin(), next.end(),
              [](auto& a, auto& b) { return a.first.score < b.first.score; });
    if (static_cast<int>(next.size()) > width) next.resize(width);
    beam = std::move(next);
    if (beam.empty()) break;
  }
  std::vector<Config> out;
  for (auto& [cfg, used] : beam) out.push_back(std::move(cfg));
  return out;
}

// Every open stroke has one start and one end endpoint; closed strokes have none.
void check_endpoint_table(const PreparedSketch& sketch, const std::vector<EndpointGeom>& eps) {
  std::vector<int> starts(sketch.strokes.size(), 0), ends(sketch.strokes.size(), 0);
  for (const auto& g : eps) {
    if (g.stroke < 0 || g.stroke >= static_cast<int>(sketch.strokes.size()))
      throw Error("an endpoint refers to a stroke that does not exist", g.stroke);
    ++(g.info.is_end ? ends : starts)[g.stroke];
  }
  for (size_t k = 0; k < sketch.strokes.size(); ++k) {
    const int want = sketch.strokes[k].closed ? 0 : 1;
    if (starts[k] != want || ends[k] != want)
      throw Error(sketch.strokes[k].closed
                      ? "a closed stroke has endpoints"
                      : "an open stroke needs exactly one start and one end endpoint",
                  static_cast<int>(k));
    if (sketch.strokes[k].points.size() < 2)
      throw Error("a stroke has fewer than 2 points", static_cast<int>(k));
  }
}

// No configuration labels: explain the drawing's first figure-3 problem when it has one (it
// says more than the last labeling failure), else that failure, `why` near `where`.
[[noreturn]] void throw_not_completable(const PreparedSketch& sketch,
                                        const completion::OuterRegion* outer_region,
                                        const std::string& why, Vec2 where) {
  if (auto ex = completion::explain_outer_region(sketch, outer_region))
    throw NotCompletableError(ex->message + " near " + sketch.frame.where(ex->where), ex->stroke);
  if (outer_region)
    if (auto ex = completion::explain_unbalanced_region(sketch, *outer_region))
      throw NotCompletableError(
          ex->message + " near " + sketch.frame.where(ex->where) +
              "; no consistent Huffman labeling was found",
          ex->stroke, -1,
          "check each stroke's direction (surface on its left) and its T-junctions");
  throw NotCompletableError(
      "no consistent Huffman labeling found: " + why +
          (std::isfinite(where.x) ? " near " + sketch.frame.where(where) : std::string()),
      -1, -1, "check each stroke's direction (surface on its left) and its T-junctions");
}

// Every S endpoint of each E, nearest first and cheapest by the single-arc energy first.
struct PartnerRanking {
  std::vector<std::vector<int>> by_distance, by_energy;
};

PartnerRanking rank_partners(const std::vector<int>& E, const std::vector<int>& S,
                             const std::vector<EndpointGeom>& eps, const PathContext& ctx) {
  PartnerRanking r{std::vector<std::vector<int>>(eps.size()),
                   std::vector<std::vector<int>>(eps.size())};
  for (int e : E) {
    r.by_distance[e] = r.by_energy[e] = S;
    std::sort(r.by_distance[e].begin(), r.by_distance[e].end(), [&](int a, int b) {
      return norm(eps[a].info.position - eps[e].info.position) <
             norm(eps[b].info.position - eps[e].info.position);
    });
    std::vector<double> estimate(eps.size(), 0);
    for (int s : S) estimate[s] = completion::arc_energy_estimate(e, s, ctx);
    std::stable_sort(r.by_energy[e].begin(), r.by_energy[e].end(),
                     [&](int a, int b) { return estimate[a] < estimate[b]; });
  }
  return r;
}

// Candidates of each E: its K nearest S endpoints and its K best by the single-arc energy (a
// long, straight hidden contour costs little however far its partner); every S endpoint when
// there are at most K.
std::vector<std::vector<int>> take_candidates(const PartnerRanking& ranking,
                                              const std::vector<int>& E, size_t n_s, int K) {
  std::vector<std::vector<int>> candidates(ranking.by_distance.size());
  for (int e : E) {
    const size_t k = std::min<size_t>(K, n_s);
    candidates[e].assign(ranking.by_distance[e].begin(), ranking.by_distance[e].begin() + k);
    for (size_t i = 0; i < k; ++i)
      if (std::find(candidates[e].begin(), candidates[e].end(), ranking.by_energy[e][i]) ==
          candidates[e].end())
        candidates[e].push_back(ranking.by_energy[e][i]);
  }
  return candidates;
}

// Most confident E endpoints first: those whose best pair is cheapest.
std::vector<int> search_order(const std::vector<int>& E,
                              const std::vector<std::vector<int>>& candidates, PairCache& cache) {
  std::vector<std::pair<double, int>> conf;
  for (int e : E) {
    double best = INFINITY;
    for (int s : candidates[e])
      for (const auto& o : cache.get(e, s)) best = std::min(best, o.score());
    conf.push_back({best, e});
  }
  std::sort(conf.begin(), conf.end());
  std::vector<int> order;
  for (auto& c : conf) order.push_back(c.second);
  return order;
}

// The configurations that label, and why the first that did not failed.
struct SearchOutcome {
  std::vector<Checked> good;
  std::string last_reason = "no hidden path could be placed";
  Vec2 last_where{NAN, NAN};
  int configurations_checked = 0;
};

// Rounds of beam search until a configuration labels, the beam four times wider and K doubled
// each round; each complete configuration is labeled once.
SearchOutcome search_configurations(const PreparedSketch& sketch,
                                    const std::vector<EndpointGeom>& eps, const std::vector<int>& E,
                                    const std::vector<int>& S, const CompletionOptions& options,
                                    PairCache& cache) {
  const Deadline& deadline = options.deadline;
  const PartnerRanking ranking = rank_partners(E, S, eps, cache.context());
  int K = std::max(1, options.candidates_per_endpoint);
  std::vector<std::vector<int>> candidates = take_candidates(ranking, E, S.size(), K);
  const std::vector<int> order = search_order(E, candidates, cache);
  SearchOutcome out;
  std::set<std::vector<std::pair<int, int>>> seen;
  bool have_reason = false;
  int width = std::max(1, options.keep_configurations);
  for (int round = 0; round < options.search_rounds && out.good.empty(); ++round, width *= 4) {
    if (round > 0) {
      K *= 2;
      candidates = take_candidates(ranking, E, S.size(), K);
    }
    for (const Config& cfg :
         beam_search(order, candidates, S, cache, width, eps.size(), deadline)) {
      if (cfg.choice.size() != order.size() || !seen.insert(cfg.choice).second) continue;
      deadline.check("completion: configuration search (labeling a configuration)");
      ++out.configurations_checked;
      std::vector<HiddenPath> paths;
      double prior = 0;
      for (size_t k = 0; k < order.size(); ++k) {
        const PathOption& o = cache.get(order[k], cfg.choice[k].first)[cfg.choice[k].second];
        paths.push_back(o.path);
        prior += o.prior;
      }
      Checked c = check(sketch, eps, std::move(paths), deadline);
      if (!c.ok) {
        if (!have_reason) {
          out.last_reason = c.reason;
          out.last_where = c.where;
          have_reason = true;
        }
        continue;
      }
      c.alt.score = c.alt.energy + prior + options.component_penalty * (c.alt.components - 1);
      out.good.push_back(std::move(c));
    }
  }
  return out;
}

// The best alternatives, one per reading, relabeled with region sample points (for the picture
// and the JSON faces) only for those kept.
std::vector<CompletionAlternative> keep_alternatives(const PreparedSketch& sketch,
                                                     const std::vector<EndpointGeom>& eps,
                                                     std::vector<Checked>& good,
                                                     const CompletionOptions& options) {
  std::stable_sort(good.begin(), good.end(),
                   [](const Checked& a, const Checked& b) { return a.alt.score < b.alt.score; });
  std::vector<CompletionAlternative> alternatives;
  std::vector<const CompletionAlternative*> kept;
  for (auto& c : good) {
    if (static_cast<int>(alternatives.size()) >= std::max(1, options.max_alternatives)) break;
    if (std::any_of(kept.begin(), kept.end(),
                    [&](const CompletionAlternative* k) { return same_reading(*k, c.alt); }))
      continue;
    kept.push_back(&c.alt);
    Checked full = check(sketch, eps, c.alt.paths, options.deadline, true);
    full.alt.score = c.alt.score;
    // A copy, not a move: `kept` still points at c.alt for the readings after it.
    alternatives.push_back(full.ok ? std::move(full.alt) : c.alt);
  }
  return alternatives;
}

// Every scored pair's best path, cheapest first.
std::vector<CandidatePair> scored_pairs(const PairCache& cache) {
  std::vector<CandidatePair> pairs;
  for (const auto& [key, opts] : cache.all())
    if (!opts.empty())
      pairs.push_back({key.first, key.second, opts[0].path.kind, opts[0].path.energy});
  std::sort(pairs.begin(), pairs.end(), [](auto& a, auto& b) { return a.energy < b.energy; });
  return pairs;
}

}  // namespace

LabelingResult label_completed_drawing(const LabeledDrawing& drawing, const Deadline& deadline) {
  return label_as_completion(drawing, deadline, false);
}

Completion complete_drawing(const PreparedSketch& sketch, const CompletionOptions& options) {
  Completion result;
  const auto eps = completion::endpoint_table(sketch);
  for (const auto& g : eps) result.endpoints.push_back(g.info);
  if (sketch.endpoints.size() > 64 * 1024)
    throw LimitError("too many stroke endpoints to complete");
  std::vector<int> E, S;
  for (const auto& g : eps) (g.info.is_end ? E : S).push_back(g.info.endpoint);
  check_endpoint_table(sketch, eps);
  if (E.size() != S.size())
    throw_not_completable(
        sketch, nullptr, "the drawing has different numbers of stroke starts and ends", {NAN, NAN});

  PathContext ctx;
  ctx.sketch = &sketch;
  ctx.endpoints = &eps;
  ctx.opening = std::clamp(options.cusp_opening_degrees, 5.0, 10.0) * std::numbers::pi / 180;
  ctx.extra_cusp_penalty = options.extra_cusp_penalty;
  const completion::OuterRegion outer(sketch);
  const completion::VisibleStrokes visible(sketch);
  ctx.strokes = &visible.grid;
  ctx.outer = &outer;
  options.deadline.check("completion: endpoint table");
  PairCache cache(ctx, options.deadline);

  SearchOutcome found = search_configurations(sketch, eps, E, S, options, cache);
  result.configurations_checked = found.configurations_checked;
  if (E.empty() && found.good.empty()) {
    // No endpoints: the drawing is its closed strokes; only the labeling check applies.
    Checked c = check(sketch, eps, {}, options.deadline);
    if (c.ok)
      found.good.push_back(std::move(c));
    else {
      found.last_reason = c.reason;
      found.last_where = c.where;
    }
  }
  if (found.good.empty())
    throw_not_completable(sketch, &outer, found.last_reason, found.last_where);
  result.alternatives = keep_alternatives(sketch, eps, found.good, options);
  result.pairs = scored_pairs(cache);
  return result;
}

bool same_topology_and_likelihood(const CompletionAlternative& a, const CompletionAlternative& b) {
  return a.genus == b.genus && a.components == b.components &&
         std::abs(a.score - b.score) < kSameReadingScore;
}

}  // namespace smoothsketch
