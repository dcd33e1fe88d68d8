// SPDX-License-Identifier: GPL-3.0-or-later
// Adaptive isotropic remeshing onto the smooth lift (see adaptive_remesh.hpp).
#include "adaptive_remesh.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "halfedge_mesh.hpp"
#include "smoothsketch/error.hpp"

namespace smoothsketch::surface {

namespace {
double dist3(const Vec3& a, const Vec3& b) { return norm(sub(a, b)); }
// Squared: the length tests of the sweeps compare squares (no root per edge looked at).
double dist3_sq(const Vec3& a, const Vec3& b) {
  const Vec3 d = sub(a, b);
  return dot(d, d);
}
Vec3 tri_normal(const Vec3& a, const Vec3& b, const Vec3& c) { return cross(sub(b, a), sub(c, a)); }
// 4 sqrt(3) area / (sum of squared edges): 1 for an equilateral triangle, 0 for a flat one.
// n is the triangle's tri_normal.
double quality(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& n) {
  const double s =
      dot(sub(b, a), sub(b, a)) + dot(sub(c, b), sub(c, b)) + dot(sub(a, c), sub(a, c));
  return s > 0 ? 2 * std::sqrt(3.0) * std::sqrt(dot(n, n)) / s : 0.0;
}
double quality(const Vec3& a, const Vec3& b, const Vec3& c) {
  return quality(a, b, c, tri_normal(a, b, c));
}
// Whether quality(a, b, c, n) >= kMinQuality for sure (squared, with a margin far above
// rounding): most faces, settled without a root and a division.
bool clearly_fine(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& n);
// Split above 4/3 of the target, collapse below 4/5 (Botsch & Kobbelt 2004).
constexpr double kSplitRatio = 4.0 / 3.0;
constexpr double kCollapseRatio = 4.0 / 5.0;
// A face's normal must be within 60 degrees of the lift's (summed over its corners).
constexpr double kMinNormalCos = 0.5;
// A new position this much farther than the straight way is on another layer of the patch.
constexpr double kMaxDetour = 1.5;
// A split point closer than this (times the edge) to an opposite corner: flip instead.
constexpr double kMinSplitClearance = 0.1;
// A move may not leave a face of worse quality than this (unless it was worse before).
constexpr double kMinQuality = 0.1;
// Split sweeps per remeshing round (each halves the longest edges once more).
constexpr int kMaxSplitSweeps = 12;
// Edges split together at most around one vertex (see split_fan).
constexpr int kMaxFanSplits = 12;
// A fold vertex goes only where the fold turns by less than this there (cos of ~8 degrees).
constexpr double kFoldCollapseCos = 0.99;
constexpr double kPi = 3.14159265358979323846;
// An edge flips only where its two opposite angles sum past pi by this fraction: a near-tie
// (four points almost on a circle) does not flip back and forth.
constexpr double kFlipSlack = 1e-3;
// The square of the sin(alpha + beta) above which an edge is Delaunay for sure, far above
// rounding (squared: the test compares squares): most edges, settled without the two atan2.
constexpr double kClearlyDelaunaySine2 = 1e-18;
// clearly_fine's relative margin over the quality bound, far above rounding.
constexpr double kQualityMargin = 1e-9;
// A corner whose barycentric weight at a point is above this is one the point lies at or near.
constexpr double kMinCornerWeight = 1e-9;
// agrees' relative margin over the squared normal-cosine bound, far above rounding.
constexpr double kNormalCosMargin = 1e-12;

// Whether the angles at c (in a, b, c) and at d (in b, a, d) sum past pi (1 + kFlipSlack).
// Most edges are clearly Delaunay: a clearly positive sin(alpha + beta) settles them.
bool angles_past_pi(const Vec3& c, const Vec3& a, const Vec3& b, const Vec3& d) {
  const Vec3 u1 = sub(a, c), v1 = sub(b, c), u2 = sub(b, d), v2 = sub(a, d);
  const double c1 = dot(u1, v1), c2 = dot(u2, v2);
  if (c1 >= 0 && c2 >= 0) return false;  // two angles of at most pi / 2
  const Vec3 w1 = cross(u1, v1), w2 = cross(u2, v2);
  const double s1 = std::sqrt(dot(w1, w1)), s2 = std::sqrt(dot(w2, w2));
  const double sin_sum = s1 * c2 + c1 * s2;  // times |u1| |v1| |u2| |v2|
  if (sin_sum > 0 &&
      sin_sum * sin_sum > kClearlyDelaunaySine2 * (s1 * s1 + c1 * c1) * (s2 * s2 + c2 * c2))
    return false;
  return std::atan2(s1, c1) + std::atan2(s2, c2) > kPi * (1 + kFlipSlack);
}

bool clearly_fine(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& n) {
  const double s =
      dot(sub(b, a), sub(b, a)) + dot(sub(c, b), sub(c, b)) + dot(sub(a, c), sub(a, c));
  return s > 0 && 12 * dot(n, n) > kMinQuality * kMinQuality * s * s * (1 + kQualityMargin);
}

class Remesher {
 public:
  Remesher(const TriMesh& lifted, const LiftSurface& s, const Patches& pt, const EdgeTable& edges,
           std::vector<double> field, const AdaptiveRemeshOptions& o)
      : s_(s),
        m_(lifted.faces, static_cast<int>(lifted.vertices.size()),
           halfedge_flags(lifted, pt, edges)),
        field_(std::move(field)),
        o_(o),
        fpatch_(pt.face_patch),
        lifted_(lifted),
        edges_(edges) {
    const size_t nv = lifted.vertices.size();
    pos_ = lifted.vertices;
    loc_.assign(nv, {});
    fold_.assign(nv, 0);
    for (size_t v = 0; v < nv; ++v) fold_[v] = pt.vertex_on_fold[v] ? 1 : 0;
    for (size_t f = 0; f < lifted.faces.size(); ++f)
      for (int i = 0; i < 3; ++i) {
        const int v = lifted.faces[f][i];
        if (loc_[v].face < 0) loc_[v] = s.at_corner(static_cast<int>(f), i);
      }
    // A vertex in no face is dead in the half-edge mesh and never touched again.
    normal_.assign(nv, {0, 0, 1});
    for (size_t v = 0; v < nv; ++v)
      if (loc_[v].face >= 0) {
        normal_[v] = s_.normal(loc_[v]);
        ++live_vertices_;
      }
    grade_field();
    target_ = field_;
    for (size_t v = 0; v < nv; ++v)
      if (loc_[v].face >= 0) target_[v] = s_.interpolate(field_, loc_[v]);
  }

  void run(AdaptiveRemeshStats& st) {
    for (int it = 0; it < o_.iterations; ++it) {
      split_long_edges(st);
      st.collapses += collapse_short_edges();
      st.flips += flip_for_valence();
      relax();
      o_.deadline.check("the surface stage's remeshing");
    }
  }

  RemeshResult result() const {
    RemeshResult r;
    std::vector<int> id(m_.vertex_count(), -1);
    for (int v = 0; v < m_.vertex_count(); ++v)
      if (m_.vertex_alive(v)) {
        id[v] = static_cast<int>(r.mesh.vertices.size());
        r.mesh.vertices.push_back(pos_[v]);
        r.vertex_on_fold.push_back(fold_[v] != 0);
      }
    for (int f = 0; f < m_.face_count(); ++f) {
      if (!m_.face_alive(f)) continue;
      const Tri& t = m_.corners(f);
      r.mesh.faces.push_back({id[t[0]], id[t[1]], id[t[2]]});
      r.face_patch.push_back(fpatch_[f]);
    }
    return r;
  }

 private:
  static std::vector<char> halfedge_flags(const TriMesh& m, const Patches& pt,
                                          const EdgeTable& edges) {
    std::vector<char> flags(3 * m.faces.size(), 0);
    for (size_t f = 0; f < m.faces.size(); ++f)
      for (int i = 0; i < 3; ++i)
        flags[3 * f + i] = pt.edge_is_fold[edges.face_edges[f][i]] ? 1 : 0;
    return flags;
  }

  double length_sq(int h) const { return dist3_sq(pos_[m_.origin(h)], pos_[m_.target(h)]); }
  double edge_target(int h) const { return std::min(target_[m_.origin(h)], target_[m_.target(h)]); }
  Vec3 face_normal(int f) const {
    const Tri& t = m_.corners(f);
    return tri_normal(pos_[t[0]], pos_[t[1]], pos_[t[2]]);
  }

  // A triangle of `patch` to start a walk from at vertex v (fold vertices sit on two patches).
  int start_face(int v, int patch) const {
    const SurfacePoint& p = loc_[v];
    if (s_.patch(p.face) == patch) return p.face;
    for (int i = 0; i < 3; ++i)
      if (p.bary[i] > kMinCornerWeight) {
        const int f = s_.face_at_vertex(s_.mesh().faces[p.face][i], patch);
        if (f >= 0) return f;
      }
    return -1;
  }

  // An edge's ends and opposite corners: what a split attempt depends on.
  using Quad = std::array<int, 4>;
  Quad quad(int h) const {
    return {m_.origin(h), m_.target(h), m_.origin(HalfedgeMesh::prev(h)),
            m_.origin(HalfedgeMesh::prev(m_.opposite(h)))};
  }

  enum class Step { None, Split, Flip };
  Step split(int h) {
    const int a = m_.origin(h), b = m_.target(h);
    const Vec2 mid{0.5 * (pos_[a][0] + pos_[b][0]), 0.5 * (pos_[a][1] + pos_[b][1])};
    SurfacePoint p;
    Vec3 q, nq;
    bool on_fold = m_.flagged(h);
    if (on_fold) {
      // Both ends lie on one straight fold segment of the embedding (fold vertices are never
      // moved or removed), where h = 0 and z = base varies linearly: the chord's midpoint.
      bool inside = false;
      p = s_.locate(loc_[a], mid, &inside);
      if (!inside) p = s_.locate(loc_[b], mid, &inside);
      if (!inside) return Step::None;  // the walk went round the wrong side of a corner
      q = {mid.x, mid.y, 0.5 * (pos_[a][2] + pos_[b][2])};
      nq = s_.normal(p);
    } else {
      SplitPoint sp;
      if (!sheet_split_point(h, sp)) return Step::None;
      p = sp.at;
      q = sp.position;
      nq = sp.normal;
      // The lift over the segment may pass through an opposite corner (a triangle flat in
      // 3D): that edge is flipped instead of split, when the flip is valid.
      const int c = m_.origin(HalfedgeMesh::prev(h)),
                d = m_.origin(HalfedgeMesh::prev(m_.opposite(h)));
      if (!clear_of_corners(h, q)) {
        if (!(fold_[c] && fold_[d]) && agrees(a, d, c) && agrees(d, b, c)) {
          if (m_.flip_ok(h)) {
            m_.flip(h);
            return Step::Flip;
          }
          lasting_refusal_ = false;  // flip_ok depends on valences, which later splits change
        }
        return Step::None;
      }
      if (!agrees(pos_[a], q, pos_[c], normal_[a], nq, normal_[c]) ||
          !agrees(q, pos_[b], pos_[c], nq, normal_[b], normal_[c]) ||
          !agrees(q, pos_[a], pos_[d], nq, normal_[a], normal_[d]) ||
          !agrees(pos_[b], q, pos_[d], normal_[b], nq, normal_[d]))
        return split_fan(h, {p, q, nq}) ? Step::Split : Step::None;
    }
    commit_split(h, {p, q, nq}, on_fold);
    return Step::Split;
  }

  // A split point: where on the lift, its position and the lift's normal there.
  struct SplitPoint {
    SurfacePoint at;
    Vec3 position, normal;
  };
  void commit_split(int h, const SplitPoint& s, bool on_fold) {
    const int f0 = HalfedgeMesh::face(h), f1 = HalfedgeMesh::face(m_.opposite(h));
    m_.split(h);
    const SurfacePoint& p = s.at;
    const Vec3 &q = s.position, &nq = s.normal;
    ++live_vertices_;
    pos_.push_back(q);
    loc_.push_back(p);
    fold_.push_back(on_fold ? 1 : 0);
    normal_.push_back(nq);
    target_.push_back(s_.interpolate(field_, p));
    fpatch_.push_back(fpatch_[f0]);
    fpatch_.push_back(fpatch_[f1]);
    refused_.resize(3 * static_cast<size_t>(m_.face_count()), Quad{-1, -1, -1, -1});
    for (int f : {f0, f1, m_.face_count() - 2, m_.face_count() - 1}) split_faces_.push_back(f);
  }

  // The lift's point for splitting the non-fold edge h (false when there is none): nearest the
  // edge's 3D midpoint, where the lift is steep (next to a fold) the point above the planar
  // midpoint would leave one half nearly as long as the whole.
  bool sheet_split_point(int h, SplitPoint& out) const {
    const int a = m_.origin(h), b = m_.target(h);
    const int patch = fpatch_[HalfedgeMesh::face(h)];
    const int f = !fold_[a] ? loc_[a].face : !fold_[b] ? loc_[b].face : start_face(a, patch);
    if (f < 0) return false;
    const Vec3 mid3{0.5 * (pos_[a][0] + pos_[b][0]), 0.5 * (pos_[a][1] + pos_[b][1]),
                    0.5 * (pos_[a][2] + pos_[b][2])};
    bool inside = false;
    LiftSurface::Sample smp;
    out.at = s_.project({f, {1.0 / 3, 1.0 / 3, 1.0 / 3}}, mid3, &inside, &smp);
    if (!inside) return false;  // a chord leaving its patch
    out.position = smp.position;
    out.normal = smp.normal;
    // A patch can wind around a cusp more than once over the plane: a walk that went round
    // the other way lands on another layer, far from the edge in 3D.
    const double ab = dist3(pos_[a], pos_[b]);
    return dist3(out.position, pos_[a]) + dist3(out.position, pos_[b]) <= kMaxDetour * ab;
  }
  // Whether q is clear of h's opposite corners (else the halves would be flat).
  bool clear_of_corners(int h, const Vec3& q) const {
    const int c = m_.origin(HalfedgeMesh::prev(h)),
              d = m_.origin(HalfedgeMesh::prev(m_.opposite(h)));
    const double ab = dist3(pos_[m_.origin(h)], pos_[m_.target(h)]);
    return std::min(dist3(q, pos_[c]), dist3(q, pos_[d])) >= kMinSplitClearance * ab;
  }

  // A fan's faces as corners; new vertices are -1 - (their index in `pts`).
  struct FanFaces {
    std::vector<Tri> faces;
    std::vector<double> cut_from;  // the agreement of the mesh face each was cut from
    std::vector<SplitPoint> pts;
    const Vec3& pos(const std::vector<Vec3>& p, int v) const {
      return v >= 0 ? p[v] : pts[-1 - v].position;
    }
    // Splits every face with both x and y at the new point id.
    void split(int x, int y, int id) {
      const size_t n = faces.size();
      for (size_t i = 0; i < n; ++i) {
        Tri& t = faces[i];
        const auto ix = std::find(t.begin(), t.end(), x), iy = std::find(t.begin(), t.end(), y);
        if (ix == t.end() || iy == t.end()) continue;
        Tri u = t;
        u[iy - t.begin()] = id;
        *ix = id;
        faces.push_back(u);
        cut_from.push_back(cut_from[i]);
      }
    }
  };

  void fan_corners(const FanFaces& vs, const Tri& t, const Vec3* p[3], const Vec3* n[3]) const {
    for (int k = 0; k < 3; ++k) {
      p[k] = &vs.pos(pos_, t[k]);
      n[k] = t[k] >= 0 ? &normal_[t[k]] : &vs.pts[-1 - t[k]].normal;
    }
  }
  bool fan_face_agrees(const FanFaces& vs, const Tri& t) const {
    const Vec3 *p[3], *n[3];
    fan_corners(vs, t, p, n);
    return agrees(*p[0], *p[1], *p[2], *n[0], *n[1], *n[2]);
  }
  double fan_face_agreement(const FanFaces& vs, const Tri& t) const {
    const Vec3 *p[3], *n[3];
    fan_corners(vs, t, p, n);
    return agreement(tri_normal(*p[0], *p[1], *p[2]), *n[0], *n[1], *n[2]);
  }
  void add_fan_face(FanFaces& vs, const Tri& t) const {
    vs.faces.push_back(t);
    vs.cut_from.push_back(fan_face_agreement(vs, t));
  }

  // A disagreeing face must be the hub's, with an edge from it still whole: that edge's far
  // end is next (-1: every face agrees). Any other disagreement sets `other`: the fan is no
  // remedy.
  int next_fan_end(const FanFaces& vs, int hub, bool& other) const {
    int next = -1;
    for (size_t i = 0; i < vs.faces.size(); ++i) {
      const Tri t = vs.faces[i];
      if (fan_face_agrees(vs, t)) continue;
      const auto ih = std::find(t.begin(), t.end(), hub);
      if (ih == t.end() && fan_face_agreement(vs, t) >= vs.cut_from[i]) continue;
      if (ih == t.end()) {
        other = true;
        break;
      }
      for (int k = 0; k < 3 && next < 0; ++k)
        if (t[k] >= 0 && t[k] != hub) next = t[k];
    }
    return next;
  }

  // Adds the split of (hub, next) to the fan; false when that edge cannot be split.
  bool extend_fan(int hub, int next, FanFaces& vs, std::vector<int>& used,
                  std::vector<int>& chain) {
    const int g = m_.find_halfedge(hub, next);
    if (g < 0 || m_.flagged(g) || live_vertices_ + chain.size() >= o_.max_vertices) return false;
    const double split_at = kSplitRatio * edge_target(g);
    if (length_sq(g) <= split_at * split_at) return false;
    SplitPoint sp;
    if (!sheet_split_point(g, sp) || !clear_of_corners(g, sp.position)) return false;
    for (int f : {HalfedgeMesh::face(g), HalfedgeMesh::face(m_.opposite(g))})
      if (std::find(used.begin(), used.end(), f) == used.end()) {
        used.push_back(f);
        add_fan_face(vs, m_.corners(f));
      }
    vs.pts.push_back(sp);
    chain.push_back(next);
    vs.split(hub, next, -static_cast<int>(vs.pts.size()));
    return true;
  }

  // Splits the fan's edges (hub, chain[i]) at their points, in order.
  bool commit_fan(int hub, const std::vector<int>& chain, const FanFaces& vs) {
    for (int i = 0; i < static_cast<int>(chain.size()); ++i) {
      const int g = m_.find_halfedge(hub, chain[i]);
      if (g < 0) return false;
      commit_split(g, vs.pts[i], false);
    }
    return true;
  }

  // A fan of needles from one vertex (the hub): to a finely sampled fold (a coarse embedding
  // triangle across a thin tube), or down a steep sheet, where earlier splits left a column of
  // vertices almost on one long edge in 3D. Splitting one needle alone leaves a half standing
  // across the surface (the split point bulges out of the needle by more than the needle is
  // wide, or the next needle of the column lies along it). Splitting the fan's edges around the
  // hub together, each at its own point, leaves rows across the needles that agree with the
  // lift. Done only when every face it makes agrees, or, off the hub, agrees at least as well
  // as the face it is cut from: a face of the column's vertices lying along each other is flat
  // whatever the splits, and would refuse every fan across it.
  bool split_fan(int h, const SplitPoint& first) {
    FanFaces vs;
    const int a = m_.origin(h), b = m_.target(h);
    std::vector<int> chain{b};  // far ends, split in this order
    std::vector<int> used{HalfedgeMesh::face(h), HalfedgeMesh::face(m_.opposite(h))};
    // A hub on a fold too (the column's needles may meet at its top): the fan never splits
    // a fold edge (extend_fan), so it stays on the sheet of h.
    for (int hub : {a, b}) {
      vs.faces.clear();
      vs.cut_from.clear();
      used.resize(2);
      for (int f : used) add_fan_face(vs, m_.corners(f));
      vs.pts.assign(1, first);
      chain.assign(1, hub == a ? b : a);
      vs.split(a, b, -1);
      for (int step = 0; step < kMaxFanSplits; ++step) {
        bool other = false;
        const int next = next_fan_end(vs, hub, other);
        if (other) break;
        if (next < 0) return commit_fan(hub, chain, vs);
        if (!extend_fan(hub, next, vs, used, chain)) break;
      }
    }
    return false;
  }

  // Longest-edge bisection (Rivara): each face splits its longest edge when that is long,
  // sweep after sweep. Splitting whichever long edge comes first instead grows fans of
  // slivers where the lift is steep (next to folds).
  void split_long_edges(AdaptiveRemeshStats& st) {
    refused_.assign(3 * static_cast<size_t>(m_.face_count()), Quad{-1, -1, -1, -1});
    // Splits move no vertex: a face that did nothing stays idle until it or a neighbour (its
    // edges' opposite corners) changes, so a sweep looks only at the faces marked since.
    dirty_.assign(m_.face_count(), 1);
    for (int sweep = 0; sweep < kMaxSplitSweeps; ++sweep) {
      int in_sweep = 0;
      for (int f = 0; f < m_.face_count(); ++f) {
        if (!dirty_[f]) continue;
        dirty_[f] = 0;
        o_.deadline.poll("the surface stage's remeshing");
        if (!m_.face_alive(f)) continue;
        int h = 3 * f;
        double longest = length_sq(h);
        for (int i = 1; i < 3; ++i)
          if (const double l = length_sq(3 * f + i); l > longest) {
            h = 3 * f + i;
            longest = l;
          }
        const double split_at = kSplitRatio * edge_target(h);
        if (longest <= split_at * split_at) continue;
        if (live_vertices_ >= o_.max_vertices) return;
        // A refused split stays refused while the edge keeps its four corners: the walk, the
        // projection and the face tests would all repeat.
        const Quad corners = quad(h);
        if (refused_[h] == corners) continue;
        lasting_refusal_ = true;
        const int f0 = HalfedgeMesh::face(h), f1 = HalfedgeMesh::face(m_.opposite(h));
        split_faces_.clear();
        const Step done = split(h);
        if (done == Step::None) {
          if (lasting_refusal_)
            refused_[h] = corners;
          else
            dirty_[f] = 1;
          continue;
        }
        mark_around(f0);
        mark_around(f1);
        for (int g : split_faces_) mark_around(g);
        ++in_sweep;
        if (done == Step::Split)
          st.splits += static_cast<int>(split_faces_.size() / 4);
        else
          ++st.flips;
      }
      if (in_sweep == 0) break;
    }
  }
  // Face f and the faces across its edges need another look.
  void mark_around(int f) {
    if (dirty_.size() < static_cast<size_t>(m_.face_count())) dirty_.resize(m_.face_count(), 1);
    dirty_[f] = 1;
    for (int i = 0; i < 3; ++i) dirty_[HalfedgeMesh::face(m_.opposite(3 * f + i))] = 1;
  }

  // A fold vertex may go into its neighbour along the fold where the fold runs nearly
  // straight through it: the outline keeps its shape (the fold polygon loses a vertex whose
  // chord error is tiny) and the fold is no longer finer than the faces beside it (a fine
  // fold under coarse faces leaves fans of slivers at the rim that smoothing folds over).
  // Returns the fold's other neighbour of a, or -1 when a must stay.
  int fold_collapse_partner(int h) const {
    if (!m_.flagged(h) || pinned(m_.origin(h))) return -1;
    const int a = m_.origin(h), b = m_.target(h);
    int other = -1, folds = 0;
    const int h0 = m_.outgoing(a);
    int g = h0;
    do {
      if (m_.flagged(g)) {
        ++folds;
        if (m_.target(g) != b) other = m_.target(g);
      }
      g = m_.rotate(g);
    } while (g != h0);
    if (folds != 2 || other < 0) return -1;
    const Vec3 u = sub(pos_[a], pos_[b]), w = sub(pos_[other], pos_[a]);
    const double nu = norm(u), nw = norm(w);
    if (!(nu > 0 && nw > 0) || dot(u, w) < kFoldCollapseCos * nu * nw) return -1;
    return other;
  }
  bool pinned(int v) const { return static_cast<size_t>(v) < o_.pinned.size() && o_.pinned[v]; }

  bool collapse(int h) {
    const int a = m_.origin(h), b = m_.target(h);
    const int along = fold_[a] ? fold_collapse_partner(h) : -1;
    if (fold_[a] && along < 0) return false;
    const int fa = HalfedgeMesh::face(h), fb = HalfedgeMesh::face(m_.opposite(h));
    const int c = m_.origin(HalfedgeMesh::prev(h)),
              d = m_.origin(HalfedgeMesh::prev(m_.opposite(h)));
    // The cheap tests first (all must hold; their order does not change the answer).
    for (int g = m_.rotate(h); g != h; g = m_.rotate(g)) {
      const int x = m_.target(g);
      const double longest = kSplitRatio * std::min(target_[b], target_[x]);
      if (x != b && dist3_sq(pos_[b], pos_[x]) > longest * longest) return false;
      // No new chord between two fold vertices (see flip); the fold itself continues.
      if (fold_[b] && fold_[x] && x != c && x != d && x != along) return false;
    }
    if (!m_.collapse_ok(h)) return false;
    for (int g = m_.rotate(h); g != h; g = m_.rotate(g)) {
      const int f = HalfedgeMesh::face(g);
      if (f == fa || f == fb) continue;
      Tri t = m_.corners(f);
      t[g % 3] = b;
      if (!agrees(t[0], t[1], t[2])) return false;
    }
    m_.collapse(h);
    --live_vertices_;
    return true;
  }
  int collapse_short_edges() {
    int n = 0;
    for (int f = 0; f < m_.face_count(); ++f) {
      o_.deadline.poll("the surface stage's remeshing");
      for (int i = 0; i < 3 && m_.face_alive(f); ++i) {
        const int h = 3 * f + i;
        const double shortest = kCollapseRatio * edge_target(h);
        if (length_sq(h) >= shortest * shortest) continue;
        if (collapse(h) || collapse(m_.opposite(h))) {
          ++n;
          break;
        }
      }
    }
    return n;
  }

  bool flip(int h) {
    if (m_.flagged(h)) return false;
    const int o = m_.opposite(h);
    if (fpatch_[HalfedgeMesh::face(h)] != fpatch_[HalfedgeMesh::face(o)]) return false;
    const int a = m_.origin(h), b = m_.target(h), c = m_.origin(HalfedgeMesh::prev(h)),
              d = m_.origin(HalfedgeMesh::prev(o));
    // A chord between two fold vertices lies at the fold's depth over the patch: the other
    // sheet's chord over the same spot would meet it (the two sheets touch along the fold).
    if (fold_[c] && fold_[d]) return false;
    const int va = m_.valence(a), vb = m_.valence(b), vc = m_.valence(c), vd = m_.valence(d);
    auto dev = [](int x) { return (x - 6) * (x - 6); };
    const bool valence_gain = dev(va - 1) + dev(vb - 1) + dev(vc + 1) + dev(vd + 1) <
                              dev(va) + dev(vb) + dev(vc) + dev(vd);
    // Also flip edges opposite two angles summing past pi (not Delaunay): the slivers the
    // steep parts of the lift produce, which valence alone leaves in place.
    const bool delaunay_gain = angles_past_pi(pos_[c], pos_[a], pos_[b], pos_[d]);
    if (!valence_gain && !delaunay_gain) return false;
    if (!m_.flip_ok(h)) return false;
    const double q_old =
        std::min(quality(pos_[a], pos_[b], pos_[c]), quality(pos_[b], pos_[a], pos_[d]));
    const double q_new =
        std::min(quality(pos_[a], pos_[d], pos_[c]), quality(pos_[d], pos_[b], pos_[c]));
    if (!delaunay_gain && q_new < std::min(q_old, kMinQuality)) return false;
    if (delaunay_gain && q_new < q_old) return false;
    if (!agrees(a, d, c) || !agrees(d, b, c)) return false;
    m_.flip(h);
    return true;
  }

  int flip_for_valence() {
    int n = 0;
    for (int f = 0; f < m_.face_count(); ++f) {
      if (!m_.face_alive(f)) continue;
      for (int i = 0; i < 3; ++i) {
        const int h = 3 * f + i;
        if (h < m_.opposite(h) && flip(h)) ++n;
      }
    }
    return n;
  }

  // Tangential relaxation: each free vertex toward the area-weighted centroid of its faces,
  // within its tangent plane, then back onto the lift over the new (x, y).
  void relax() {
    for (int v = 0; v < m_.vertex_count(); ++v) {
      o_.deadline.poll("the surface stage's remeshing");
      if (!m_.vertex_alive(v) || fold_[v]) continue;
      Vec3 c{0, 0, 0}, n{0, 0, 0};
      double area = 0;
      const int h0 = m_.outgoing(v);
      int h = h0;
      do {
        const Tri& t = m_.corners(HalfedgeMesh::face(h));
        const Vec3 fn = tri_normal(pos_[t[0]], pos_[t[1]], pos_[t[2]]);
        const double w = std::sqrt(dot(fn, fn));
        for (int k = 0; k < 3; ++k) {
          n[k] += fn[k];
          c[k] += w * (pos_[t[0]][k] + pos_[t[1]][k] + pos_[t[2]][k]) / 3;
        }
        area += w;
        h = m_.rotate(h);
      } while (h != h0);
      const double nl = std::sqrt(dot(n, n));
      if (!(area > 0) || !(nl > 0)) continue;
      for (int k = 0; k < 3; ++k) {
        c[k] /= area;
        n[k] /= nl;
      }
      const double off = dot(n, sub(pos_[v], c));
      Vec3 goal{c[0] + off * n[0], c[1] + off * n[1], c[2] + off * n[2]};
      for (int attempt = 0; attempt < 3; ++attempt) {
        bool inside = false;
        LiftSurface::Sample smp{pos_[v], normal_[v]};
        const SurfacePoint p = s_.project(loc_[v], goal, &inside, &smp);
        const Vec3 &q = smp.position, &nq = smp.normal;
        // Off the goal by more than the move itself: the walk changed layer (see split).
        if (inside && dist3(q, goal) <= kMaxDetour * dist3(goal, pos_[v]) &&
            move_keeps_faces(v, q, nq)) {
          pos_[v] = q;
          normal_[v] = nq;
          loc_[v] = p;
          target_[v] = s_.interpolate(field_, p);
          break;
        }
        for (int k = 0; k < 3; ++k) goal[k] = 0.5 * (goal[k] + pos_[v][k]);
      }
    }
  }

  // A face agrees with the lift when its normal is within 60 degrees of the lift's normals at
  // its corners: the test that catches a fold-over anywhere, including the steep parts next
  // to folds where a face's shadow on the plane is nearly a line.
  static bool agrees(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& na, const Vec3& nb,
                     const Vec3& nc) {
    return agrees(tri_normal(a, b, c), na, nb, nc);
  }
  // The cosine between a face of tri_normal n and its corners' summed normals (-1 when either
  // is zero): how well it agrees.
  static double agreement(const Vec3& n, const Vec3& na, const Vec3& nb, const Vec3& nc) {
    const Vec3 m{na[0] + nb[0] + nc[0], na[1] + nb[1] + nc[1], na[2] + nb[2] + nc[2]};
    const double l = std::sqrt(dot(n, n) * dot(m, m));
    return l > 0 ? dot(n, m) / l : -1.0;
  }
  // The same for a face of tri_normal n.
  static bool agrees(const Vec3& n, const Vec3& na, const Vec3& nb, const Vec3& nc) {
    const Vec3 m{na[0] + nb[0] + nc[0], na[1] + nb[1] + nc[1], na[2] + nb[2] + nc[2]};
    const double nm = dot(n, m);
    if (!(nm > 0)) return false;
    // Squared, off the boundary by far more than rounding: the same answer without the root.
    const double nn_mm = dot(n, n) * dot(m, m), nm2 = nm * nm,
                 bound = kMinNormalCos * kMinNormalCos * nn_mm;
    if (nm2 > bound * (1 + kNormalCosMargin)) return nn_mm > 0;
    if (nm2 < bound * (1 - kNormalCosMargin)) return false;
    const double l = std::sqrt(nn_mm);
    return l > 0 && nm > kMinNormalCos * l;
  }
  bool agrees(int a, int b, int c) const {
    return agrees(pos_[a], pos_[b], pos_[c], normal_[a], normal_[b], normal_[c]);
  }

  bool move_keeps_faces(int v, const Vec3& q, const Vec3& nq) const {
    const int h0 = m_.outgoing(v);
    int h = h0;
    do {
      const Tri t = m_.corners(HalfedgeMesh::face(h));
      const Vec3* p[3] = {&pos_[t[0]], &pos_[t[1]], &pos_[t[2]]};
      const Vec3* n[3] = {&normal_[t[0]], &normal_[t[1]], &normal_[t[2]]};
      p[h % 3] = &q;
      n[h % 3] = &nq;
      const Vec3 fn = tri_normal(*p[0], *p[1], *p[2]);
      if (!agrees(fn, *n[0], *n[1], *n[2])) return false;
      if (!clearly_fine(*p[0], *p[1], *p[2], fn)) {
        const double qa = quality(*p[0], *p[1], *p[2], fn);
        if (qa < kMinQuality && qa < quality(pos_[t[0]], pos_[t[1]], pos_[t[2]])) return false;
      }
      h = m_.rotate(h);
    } while (h != h0);
    return true;
  }

  // The target may grow by at most `grading` per unit of distance (along the lift's edges).
  void grade_field() {
    std::vector<double> step(edges_.edges.size());
    for (size_t i = 0; i < step.size(); ++i)
      step[i] = o_.grading *
                dist3(lifted_.vertices[edges_.edges[i][0]], lifted_.vertices[edges_.edges[i][1]]);
    for (int pass = 0; pass < 64; ++pass) {
      bool changed = false;
      for (size_t i = 0; i < step.size(); ++i) {
        const auto& e = edges_.edges[i];
        const double l = step[i];
        double &a = field_[e[0]], &b = field_[e[1]];
        if (a > b + l) {
          a = b + l;
          changed = true;
        }
        if (b > a + l) {
          b = a + l;
          changed = true;
        }
      }
      if (!changed) break;
    }
    for (double& x : field_) x = std::max(x, o_.min_target);
  }

  const LiftSurface& s_;
  HalfedgeMesh m_;
  std::vector<double> field_;
  AdaptiveRemeshOptions o_;
  std::vector<int> fpatch_;
  const TriMesh& lifted_;
  const EdgeTable& edges_;
  std::vector<Vec3> pos_;
  std::vector<SurfacePoint> loc_;
  std::vector<char> fold_;
  std::vector<double> target_;
  std::vector<Vec3> normal_;  // the lift's normal at each vertex
  size_t live_vertices_ = 0;
  std::vector<Quad> refused_;  // per half-edge: the corners of its last lasting split refusal
  bool lasting_refusal_ = true;
  std::vector<char> dirty_;       // per face, during the split sweeps
  std::vector<int> split_faces_;  // faces the last split step changed or made
};
}  // namespace

RemeshResult adaptive_remesh(const TriMesh& lifted, const LiftSurface& surface,
                             const Patches& patches, const EdgeTable& edges,
                             std::vector<double> vertex_target,
                             const AdaptiveRemeshOptions& options, AdaptiveRemeshStats* stats) {
  if (vertex_target.size() != lifted.vertices.size())
    throw Error("remeshing: one target per vertex is needed");
  for (double t : vertex_target)
    if (!(t > 0)) throw Error("surface: remeshing needs a positive target edge length");
  AdaptiveRemeshStats local;
  Remesher r(lifted, surface, patches, edges, std::move(vertex_target), options);
  r.run(stats ? *stats : local);
  RemeshResult out = r.result();
  return out;
}

}  // namespace smoothsketch::surface
