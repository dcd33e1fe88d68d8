// SPDX-License-Identifier: GPL-3.0-or-later
#include "huffman.hpp"

#include <algorithm>
#include <map>
#include <numeric>

namespace smoothsketch::labeling {

namespace {

// Visibility class of a strand through a node: V (visible on both sides), H (hidden on both),
// T (changes there).
char strand_class(const PlanarArrangement& A, std::pair<int, int> strand) {
  const bool a = A.edges[strand.first].visible, b = A.edges[strand.second].visible;
  return a && b ? 'V' : (!a && !b ? 'H' : 'T');
}

int side_delta(Vec2 front_dir, Vec2 occluded_dir) {
  return cross(front_dir, occluded_dir) > 0 ? +2 : -2;
}

struct Step {
  int run;
  bool last_of_curve;
  int curve;
};

class Solver {
 public:
  Solver(const PlanarArrangement& A, int curves, long max_steps, const Deadline& deadline)
      : A_(A), max_steps_(max_steps), deadline_(deadline), curve_edges_(curves) {
    label_.assign(A.edges.size(), -1);
    front_.assign(A.vertices.size(), -1);
    max_sheets_ = 0;
    for (const PlanarFace& f : A.faces) max_sheets_ = std::max(max_sheets_, f.sheets);
    for (int e = 0; e < static_cast<int>(A.edges.size()); ++e)
      curve_edges_[A.edges[e].curve].push_back(e);
  }

  bool solve_group(const std::vector<int>& curves) {
    seq_.clear();
    start_label_options_.clear();
    for (int c : curves) {
      const auto& runs = curve_edges_[c];
      int s = -1;
      for (size_t k = 0; k < runs.size(); ++k)
        if (A_.edges[runs[k]].visible) {
          s = static_cast<int>(k);
          break;
        }
      std::vector<int> starts;
      if (s < 0) {
        s = 0;
        for (int l = 1; l <= std::max(1, max_sheets_); ++l) starts.push_back(l);
      } else {
        starts.push_back(0);
      }
      curve_start_pos_.push_back(static_cast<int>(seq_.size()));
      for (size_t t = 0; t < runs.size(); ++t)
        seq_.push_back({runs[(s + t) % runs.size()], t + 1 == runs.size(), c});
      start_label_options_.push_back(starts);
    }
    curve_index_in_group_.clear();
    for (size_t g = 0; g < curves.size(); ++g)
      curve_index_in_group_[curves[g]] = static_cast<int>(g);
    best_depth_ = -1;
    group_curves_ = curves;
    for (int s : start_label_options_[0])
      if (go(0, s, s)) return true;
    return false;
  }

  std::vector<int> labels() const { return label_; }
  std::string reason() const { return reason_; }
  Vec2 where() const { return where_; }
  bool exhausted() const { return steps_ > max_steps_; }

 private:
  // Keeps the deepest failure; returns false, so a failing branch is `return fail(...)`.
  bool fail(size_t k, const std::string& why, Vec2 p) {
    if (static_cast<long>(k) > best_depth_) {
      best_depth_ = static_cast<long>(k);
      reason_ = why;
      where_ = p;
    }
    return false;
  }

  Vec2 run_mid(int r) const {
    const auto& pts = A_.edges[r].polyline;
    return pts[pts.size() / 2];
  }

  // k: position in seq_; label: the label of run seq_[k]; start: the curve's start label.
  bool go(size_t k, int label, int start) {
    if (++steps_ > max_steps_) return false;
    deadline_.poll("labeling: Huffman label search");
    if (!label_fits(k, label)) return false;
    const int r = seq_[k].run;
    label_[r] = label;
    switch (A_.vertices[A_.edges[r].to].kind) {
      case PlanarVertex::Kind::Artificial: return continue_with(k, label, start);
      case PlanarVertex::Kind::Cusp: return at_cusp(k, label, start);
      case PlanarVertex::Kind::Crossing: return at_crossing(k, label, start);
      case PlanarVertex::Kind::Regular:
      case PlanarVertex::Kind::Extra: break;  // the floating-point builder makes neither
    }
    return false;
  }

  // A visible run has label 0, a hidden one at least 1, and none more than the sheets on its
  // right; records why not.
  bool label_fits(size_t k, int label) {
    const int r = seq_[k].run;
    const PlanarEdge& run = A_.edges[r];
    const int n_right = A_.faces[run.right_face].sheets;
    if (run.visible && label != 0)
      return fail(k, "a visible contour would need label " + std::to_string(label), run_mid(r));
    if (!run.visible && label < 1)
      return fail(
          k,
          "a hidden contour would need label " + std::to_string(label) + " (it would be visible)",
          run_mid(r));
    if (label > n_right)
      return fail(k,
                  "label " + std::to_string(label) + " exceeds the " + std::to_string(n_right) +
                      " sheets on the right of the contour",
                  run_mid(r));
    return true;
  }

  // The search after run seq_[k] with next_label: on along the curve; after its last run the
  // labels must close up, then the group's next curve from each of its start labels.
  bool continue_with(size_t k, int next_label, int start) {
    const PlanarVertex& node = A_.vertices[A_.edges[seq_[k].run].to];
    if (!seq_[k].last_of_curve) return go(k + 1, next_label, start);
    if (next_label != start) {
      return fail(k, "labels do not close up around a curve", node.position);
    }
    if (k + 1 == seq_.size()) return true;
    const int g = curve_index_in_group_.at(seq_[k + 1].curve);
    for (int s : start_label_options_[g])
      if (go(k + 1, s, s)) return true;
    return false;
  }

  // Past a cusp the label steps by one: up onto a hidden branch, down off one, either way
  // between two hidden ones.
  bool at_cusp(size_t k, int label, int start) {
    const PlanarEdge& run = A_.edges[seq_[k].run];
    const PlanarVertex& node = A_.vertices[run.to];
    const auto& strands = A_.strands[run.to];
    const bool a = run.visible, b = A_.edges[strands[0].second].visible;
    if (a && b)
      return fail(
          k, "a cusp at " + A_.frame.where(node.position) + " has visible contour on both branches",
          node.position);
    if (a != b) return continue_with(k, label + (a ? +1 : -1), start);
    return continue_with(k, label + 1, start) || continue_with(k, label - 1, start);
  }

  // Past a crossing the label steps by 2 where the run passes behind the other strand; which
  // of two hidden strands is in front is searched once per crossing.
  bool at_crossing(size_t k, int label, int start) {
    const int r = seq_[k].run;
    const PlanarEdge& run = A_.edges[r];
    const PlanarVertex& node = A_.vertices[run.to];
    const auto& strands = A_.strands[run.to];
    int mine = 0;
    for (size_t q = 0; q < strands.size(); ++q)
      if (strands[q].first == r) mine = static_cast<int>(q);
    const auto me = strands[mine], other = strands[1 - mine];
    const Vec2 me_dir = strand_direction(A_, me), other_dir = strand_direction(A_, other);
    const char cm = strand_class(A_, me), co = strand_class(A_, other);
    if (cm == 'V' && co == 'V')
      return fail(k,
                  "two visible contours cross at " + A_.frame.where(node.position) +
                      " (one must end in a T there)",
                  node.position);
    if ((cm == 'T' && co != 'V') || (co == 'T' && cm != 'V'))
      return fail(k,
                  "a contour changes visibility at " + A_.frame.where(node.position) +
                      " but the contour there is not visible",
                  node.position);
    if (co == 'V') return continue_with(k, label + side_delta(other_dir, me_dir), start);
    if (cm == 'V') return continue_with(k, label, start);
    // hidden/hidden: which strand is in front is unknown until one of them decides it.
    const int nid = run.to;
    if (front_[nid] >= 0) {
      const bool i_front = front_[nid] == mine;
      const int delta = i_front ? 0 : side_delta(other_dir, me_dir);
      const int front_label = i_front ? label : label_[other.first];
      const int occluded_min = i_front ? std::min(label_[other.first], label_[other.second])
                                       : std::min(label, label + delta);
      if (occluded_min < front_label)
        return fail(k,
                    "at the hidden crossing " + A_.frame.where(node.position) +
                        " the contour behind would be in front",
                    node.position);
      return continue_with(k, label + delta, start);
    }
    for (int choice : {mine, 1 - mine}) {
      front_[nid] = choice;
      const int delta = choice == mine ? 0 : side_delta(other_dir, me_dir);
      if (continue_with(k, label + delta, start)) return true;
    }
    front_[nid] = -1;
    return false;
  }

  const PlanarArrangement& A_;
  long max_steps_;
  const Deadline& deadline_;
  long steps_ = 0;
  int max_sheets_;
  std::vector<int> label_, front_;
  std::vector<std::vector<int>> curve_edges_;  // per curve, in its direction
  std::vector<Step> seq_;
  std::vector<int> curve_start_pos_;
  std::vector<std::vector<int>> start_label_options_;
  std::map<int, int> curve_index_in_group_;
  std::vector<int> group_curves_;
  long best_depth_ = -1;
  std::string reason_;
  Vec2 where_;
};

int find(std::vector<int>& p, int x) { return p[x] == x ? x : p[x] = find(p, p[x]); }

}  // namespace

HuffmanResult solve_labels(const PlanarArrangement& A, int curves, long max_steps,
                           const Deadline& deadline) {
  HuffmanResult res;
  // R0 first: a negative sheet count has no labeling at all.
  for (const PlanarEdge& run : A.edges)
    for (int f : {run.left_face, run.right_face})
      if (A.faces[f].sheets < 0) {
        res.reason = "a region has " + std::to_string(A.faces[f].sheets) +
                     " sheets: an outermost contour runs clockwise (the surface must be on each "
                     "stroke's left)";
        res.where = run.polyline[run.polyline.size() / 2];
        return res;
      }
  const int nc = curves;
  std::vector<int> parent(nc);
  std::iota(parent.begin(), parent.end(), 0);
  for (size_t v = 0; v < A.vertices.size(); ++v) {
    if (A.vertices[v].kind != PlanarVertex::Kind::Crossing) continue;
    const auto& s = A.strands[v];
    const bool h0 = !A.edges[s[0].first].visible && !A.edges[s[0].second].visible;
    const bool h1 = !A.edges[s[1].first].visible && !A.edges[s[1].second].visible;
    if (h0 && h1)
      parent[find(parent, A.edges[s[0].first].curve)] = find(parent, A.edges[s[1].first].curve);
  }
  std::map<int, std::vector<int>> groups;
  for (int c = 0; c < nc; ++c) groups[find(parent, c)].push_back(c);
  Solver solver(A, curves, max_steps, deadline);
  for (auto& [root, curves] : groups) {
    if (!solver.solve_group(curves)) {
      res.reason = solver.exhausted() ? "the labeling search exceeded its budget" : solver.reason();
      res.where = solver.where();
      return res;
    }
  }
  res.ok = true;
  res.run_label = solver.labels();
  return res;
}

}  // namespace smoothsketch::labeling
