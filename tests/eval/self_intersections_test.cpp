// SPDX-License-Identifier: GPL-3.0-or-later
// The fast self-intersection test returns exactly the CGAL PMP reference's pairs (as unordered
// pairs) on pipeline meshes and on meshes built to intersect in every way CGAL distinguishes:
// faces sharing nothing, a vertex or an edge, coplanar folds, collinear faces.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <random>
#include <set>
#include <string>

#include "intersections/vertex_stars.hpp"
#include "smoothsketch/error.hpp"
#include "smoothsketch/pipeline.hpp"
#include "smoothsketch/self_intersections.hpp"
#include "smoothsketch/sketch.hpp"

namespace smoothsketch {
namespace {

using Pairs = std::vector<std::pair<int, int>>;

// Unordered pairs, sorted; repeats kept (so a pair reported twice shows).
Pairs normalized(Pairs p) {
  for (auto& [a, b] : p)
    if (a > b) std::swap(a, b);
  std::sort(p.begin(), p.end());
  return p;
}

void append(TriMesh& m, const TriMesh& b) {
  const int n = static_cast<int>(m.vertices.size());
  m.vertices.insert(m.vertices.end(), b.vertices.begin(), b.vertices.end());
  for (Tri f : b.faces) m.faces.push_back({f[0] + n, f[1] + n, f[2] + n});
}

// Icosahedron subdivided `levels` times onto the sphere, outward faces.
TriMesh icosphere(int levels, Vec3 centre = {0, 0, 0}, double radius = 1) {
  const double t = (1 + std::sqrt(5.0)) / 2;
  TriMesh m;
  m.vertices = {{-1, t, 0},  {1, t, 0},  {-1, -t, 0}, {1, -t, 0}, {0, -1, t},  {0, 1, t},
                {0, -1, -t}, {0, 1, -t}, {t, 0, -1},  {t, 0, 1},  {-t, 0, -1}, {-t, 0, 1}};
  m.faces = {{0, 11, 5},  {0, 5, 1},  {0, 1, 7},  {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
             {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
             {3, 8, 9},   {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
  for (int l = 0; l < levels; ++l) {
    std::map<std::pair<int, int>, int> mid;
    auto midpoint = [&](int a, int b) {
      const auto key = std::minmax(a, b);
      auto it = mid.find(key);
      if (it != mid.end()) return it->second;
      const Vec3 &p = m.vertices[a], &q = m.vertices[b];
      m.vertices.push_back({(p[0] + q[0]) / 2, (p[1] + q[1]) / 2, (p[2] + q[2]) / 2});
      return mid[key] = static_cast<int>(m.vertices.size()) - 1;
    };
    std::vector<Tri> faces;
    for (const Tri& f : m.faces) {
      const int a = midpoint(f[0], f[1]), b = midpoint(f[1], f[2]), c = midpoint(f[2], f[0]);
      faces.insert(faces.end(), {Tri{f[0], a, c}, Tri{f[1], b, a}, Tri{f[2], c, b}, Tri{a, b, c}});
    }
    m.faces = faces;
  }
  for (Vec3& p : m.vertices) {
    const double n = norm(p);
    for (int k = 0; k < 3; ++k) p[k] = centre[k] + radius * p[k] / n;
  }
  return m;
}

// The surface of the cube [0, 2n]^3 as a grid of 2 x 2 squares, two triangles each, outward:
// exact (even integer) coordinates, so coplanar and collinear cases are exact.
TriMesh cube_grid(int n) {
  TriMesh m;
  std::map<std::array<int, 3>, int> index;
  auto vertex = [&](std::array<int, 3> p) {
    auto it = index.find(p);
    if (it != index.end()) return it->second;
    m.vertices.push_back({double(p[0]), double(p[1]), double(p[2])});
    return index[p] = static_cast<int>(m.vertices.size()) - 1;
  };
  for (int axis = 0; axis < 3; ++axis)
    for (int side = 0; side < 2; ++side) {
      const int u = (axis + 1) % 3, w = (axis + 2) % 3;
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
          auto at = [&](int a, int b) {
            std::array<int, 3> p{};
            p[axis] = side * 2 * n;
            p[u] = 2 * a;
            p[w] = 2 * b;
            return vertex(p);
          };
          const int p00 = at(i, j), p10 = at(i + 1, j), p11 = at(i + 1, j + 1), p01 = at(i, j + 1);
          if (side == 1) {
            m.faces.push_back({p00, p10, p11});
            m.faces.push_back({p00, p11, p01});
          } else {
            m.faces.push_back({p00, p11, p10});
            m.faces.push_back({p00, p01, p11});
          }
        }
    }
  return m;
}

int find_vertex(const TriMesh& m, Vec3 p) {
  for (size_t v = 0; v < m.vertices.size(); ++v)
    if (m.vertices[v] == p) return static_cast<int>(v);
  ADD_FAILURE() << "no vertex at " << p[0] << " " << p[1] << " " << p[2];
  return 0;
}

// How many of the pairs share 0, 1, 2 vertices; [3]: degenerate faces (f, f).
std::array<int, 4> kinds(const TriMesh& m, const Pairs& pairs) {
  std::array<int, 4> n{};
  for (auto [a, b] : pairs) {
    if (a == b) {
      ++n[3];
      continue;
    }
    int shared = 0;
    for (int x : m.faces[a]) shared += std::count(m.faces[b].begin(), m.faces[b].end(), x) > 0;
    ++n[shared];
  }
  return n;
}

// The fast test's pairs are the reference's, and the restricted tests agree with both.
// Returns the pairs' kinds (see kinds()).
std::array<int, 4> expect_same_pairs(const TriMesh& m, const std::string& what,
                                     size_t at_least = 0) {
  SCOPED_TRACE(what);
  const Pairs ref = normalized(self_intersecting_pairs_reference(m));
  const Pairs fast = normalized(self_intersecting_pairs(m));
  EXPECT_EQ(fast, ref);
  EXPECT_GE(ref.size(), at_least);
  // Restricted to a few faces: the reference's pairs holding one of them.
  std::mt19937 rng(7);
  double extent = 0;
  for (const Vec3& p : m.vertices)
    extent = std::max({extent, std::abs(p[0]), std::abs(p[1]), std::abs(p[2])});
  for (int round = 0; round < 5; ++round) {
    std::vector<int> chosen;
    std::vector<char> is(m.faces.size(), 0);
    if (round < 3) {
      for (size_t f = 0; f < m.faces.size(); ++f)
        if (rng() % 7 == 0) {
          chosen.push_back(static_cast<int>(f));
          is[f] = 1;
        }
    } else {
      // A small ball of faces (what mending moves back), around a pair's face or any face:
      // the test then runs on the mesh cut down around them.
      const int at =
          !ref.empty() && round == 3 ? ref[0].first : static_cast<int>(rng() % m.faces.size());
      const Vec3 c = m.vertices[m.faces[at][0]];
      for (size_t f = 0; f < m.faces.size(); ++f)
        if (norm(sub(m.vertices[m.faces[f][0]], c)) < 0.2 * extent) {
          chosen.push_back(static_cast<int>(f));
          is[f] = 1;
        }
    }
    if (round == 0)
      for (auto [a, b] : ref) {  // every face of a pair's one side
        chosen.push_back(a);
        is[a] = 1;
      }
    Pairs expected;
    for (auto [a, b] : ref)
      if (is[a] || is[b]) expected.push_back({a, b});
    EXPECT_EQ(normalized(self_intersecting_pairs_touching(m, chosen)), expected)
        << "round " << round;
    EXPECT_EQ(normalized(self_intersecting_pairs_touching_reference(m, chosen)), expected)
        << "round " << round;
  }
  return kinds(m, ref);
}

TEST(FastSelfIntersections, AgreesOnCleanClosedMeshes) {
  expect_same_pairs(icosphere(3), "icosphere");
  expect_same_pairs(cube_grid(4), "cube");
  EXPECT_TRUE(self_intersecting_pairs(icosphere(4)).empty());
  // Nearly every star of a smooth mesh is certified (else the test is no faster than CGAL's).
  const eval::VertexStars s = eval::vertex_stars(icosphere(3));
  ASSERT_TRUE(s.manifold);
  EXPECT_EQ(std::count(s.certified.begin(), s.certified.end(), 1),
            static_cast<long>(s.certified.size()));
}

TEST(FastSelfIntersections, AgreesOnOverlappingSpheres) {
  TriMesh m = icosphere(3);
  append(m, icosphere(3, {0.7, 0.2, 0.1}, 0.8));
  expect_same_pairs(m, "two spheres", 50);
  TriMesh touching = icosphere(2);  // a sphere inside another, then one poking through
  append(touching, icosphere(2, {0.5, 0, 0}, 0.5));
  expect_same_pairs(touching, "internally tangent spheres");
}

TEST(FastSelfIntersections, AgreesOnAVertexPushedThroughTheFarSide) {
  TriMesh m = icosphere(3);
  m.vertices[0] = {-1.3 * m.vertices[0][0], -1.3 * m.vertices[0][1], -1.3 * m.vertices[0][2]};
  expect_same_pairs(m, "pushed through", 5);
  TriMesh in = icosphere(3);  // pushed in just past its neighbours: adjacent faces cross
  in.vertices[5] = {0.2 * in.vertices[5][0], 0.2 * in.vertices[5][1], 0.2 * in.vertices[5][2]};
  expect_same_pairs(in, "pushed in");
}

TEST(FastSelfIntersections, AgreesOnFoldsSharingAnEdgeOrAVertex) {
  // A vertex of the cube's top moved within the top plane past its neighbour: exactly coplanar
  // faces overlapping across shared edges and at shared vertices.
  TriMesh flat = cube_grid(4);
  flat.vertices[find_vertex(flat, {4, 4, 8})] = {7, 5, 8};
  const auto in_plane = expect_same_pairs(flat, "in-plane fold");
  EXPECT_GT(in_plane[1], 0);
  EXPECT_GT(in_plane[2], 0);
  // A sphere's vertex moved along the surface past a neighbour, twice its distance: faces
  // around it fold over curved ones, crossing (not coplanar) faces they share a vertex with.
  TriMesh slid = icosphere(3);
  const Vec3 a = slid.vertices[0], b = slid.vertices[slid.faces[0][1]];
  slid.vertices[0] = {3 * b[0] - 2 * a[0], 3 * b[1] - 2 * a[1], 3 * b[2] - 2 * a[2]};
  const auto over = expect_same_pairs(slid, "slid fold");
  EXPECT_GT(over[1], 0);
  // One triangle folded flat onto its neighbour across their shared edge (its far corner moved
  // onto the neighbour's): exactly coplanar, on the same side.
  TriMesh folded = cube_grid(4);
  const Tri f = folded.faces[40];
  int across = -1;  // the face sharing f's edge f[0] f[1], and its far corner
  for (size_t g = 0; g < folded.faces.size(); ++g)
    for (int k = 0; k < 3; ++k)
      if (folded.faces[g][k] == f[1] && folded.faces[g][(k + 1) % 3] == f[0])
        across = folded.faces[g][(k + 2) % 3];
  ASSERT_GE(across, 0);
  folded.vertices[across] = folded.vertices[f[2]];
  EXPECT_GT(expect_same_pairs(folded, "folded flat")[2], 0);
  // A corner pulled in so that faces around it meet others only at shared vertices or nowhere.
  TriMesh corner = cube_grid(3);
  corner.vertices[find_vertex(corner, {0, 0, 0})] = {3, 3, 3};
  expect_same_pairs(corner, "corner pulled in");
}

// A vertex whose ring winds twice around it: seen from above every face of its star turns
// counter-clockwise, yet faces half a turn apart cross. Its star must not be certified.
TEST(FastSelfIntersections, AgreesOnAStarWindingTwice) {
  constexpr int kRing = 10;
  TriMesh m;
  m.vertices = {{0, 0, 0}, {0, 0, -10}};  // v, and a far apex closing the surface
  for (int j = 0; j < kRing; ++j) {
    const double t = 4 * M_PI * j / kRing;
    m.vertices.push_back({std::cos(t), std::sin(t), 0.5 * std::sin(t / 2 + 0.3)});
  }
  for (int j = 0; j < kRing; ++j) {
    const int a = 2 + j, b = 2 + (j + 1) % kRing;
    m.faces.push_back({0, a, b});
    m.faces.push_back({1, b, a});
  }
  const eval::VertexStars s = eval::vertex_stars(m);
  ASSERT_TRUE(s.manifold);
  EXPECT_FALSE(s.certified[0]);
  EXPECT_GT(expect_same_pairs(m, "winding twice")[1], 0);
}

TEST(FastSelfIntersections, AgreesOnDegenerateFaces) {
  // A vertex of the top moved onto the midpoint of a neighbouring edge: collinear corners, which
  // CGAL reports as (f, f), and faces overlapping their neighbours.
  TriMesh m = cube_grid(4);
  m.vertices[find_vertex(m, {4, 4, 8})] = {6, 5, 8};
  EXPECT_EQ(expect_same_pairs(m, "collinear")[3], 1);
  const Pairs p = self_intersecting_pairs(m);
  EXPECT_TRUE(std::any_of(p.begin(), p.end(), [](auto q) { return q.first == q.second; }));
}

TEST(FastSelfIntersections, AgreesOnRandomlyPerturbedSpheres) {
  for (unsigned seed : {1u, 2u, 3u, 4u}) {
    TriMesh m = icosphere(3);
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> d(-1, 1);
    const double amount = 0.01 * seed * seed;  // edges ~0.08: from a few pairs to a tangle
    for (Vec3& p : m.vertices)
      for (double& x : p) x += amount * d(rng);
    const auto k = expect_same_pairs(m, "seed " + std::to_string(seed), seed >= 3 ? 10 : 0);
    if (seed == 4) {
      EXPECT_GT(k[1], 100);
    }
  }
}

TEST(FastSelfIntersections, AgreesOnOpenMeshesAndAnyFaceOrder) {
  // An open mesh (the cube without its top) with a fold, faces shuffled: boundary vertices are
  // never certified, and the order faces come in changes nothing.
  TriMesh m = cube_grid(4);
  std::erase_if(m.faces, [&](const Tri& f) {
    return m.vertices[f[0]][2] == 8 && m.vertices[f[1]][2] == 8 && m.vertices[f[2]][2] == 8;
  });
  m.vertices[find_vertex(m, {0, 4, 4})] = {9, 4, 4};  // through the opposite wall
  m.vertices[find_vertex(m, {4, 4, 0})] = {7, 5, 0};  // an in-plane fold
  std::mt19937 rng(11);
  std::shuffle(m.faces.begin(), m.faces.end(), rng);
  const auto k = expect_same_pairs(m, "open, shuffled");
  EXPECT_GT(k[0], 0);
  EXPECT_GT(k[2], 0);
}

TEST(FastSelfIntersections, AgreesOnPipelineMeshes) {
  for (const char* file : {"circle.json", "torus_front.json", "two_blobs.json"}) {
    const TriMesh m =
        run_pipeline(read_sketch_file(std::string(SMOOTHSKETCH_TEST_DATA) + "/sketches/" + file))
            .mesh;
    ASSERT_GT(m.faces.size(), 1000u);
    expect_same_pairs(m, file);
    // Smoothing that went too far: every vertex moved by up to a few edge lengths.
    TriMesh wild = m;
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> d(-1, 1);
    double edge = 0;
    for (const Tri& f : m.faces) edge += norm(sub(m.vertices[f[0]], m.vertices[f[1]]));
    edge /= m.faces.size();
    for (Vec3& p : wild.vertices)
      for (double& x : p) x += 0.4 * edge * d(rng);
    expect_same_pairs(wild, std::string(file) + " shaken", 10);
  }
}

TEST(FastSelfIntersections, StopsAtMaxPairsWithTruePairs) {
  TriMesh m = icosphere(3);
  append(m, icosphere(3, {0.7, 0.2, 0.1}, 0.8));
  m.vertices[0] = {0, 0, 0};  // adjacent pairs too
  const Pairs all = normalized(self_intersecting_pairs_reference(m));
  ASSERT_GT(all.size(), 40u);
  const std::set<std::pair<int, int>> truth(all.begin(), all.end());
  for (size_t k : {size_t{1}, size_t{2}, size_t{7}, all.size() - 1, all.size(), all.size() + 5}) {
    const Pairs some = normalized(self_intersecting_pairs(m, k));
    EXPECT_EQ(some.size(), std::min(k, all.size())) << k;
    EXPECT_EQ(std::adjacent_find(some.begin(), some.end()), some.end()) << k;  // no repeats
    for (auto p : some) EXPECT_TRUE(truth.count(p)) << k << ": " << p.first << " " << p.second;
    const Pairs touching =
        normalized(self_intersecting_pairs_touching(m, {0, 1, 2, 3, 4, 5, 6}, k));
    EXPECT_LE(touching.size(), k);
    for (auto [a, b] : touching) EXPECT_TRUE(truth.count({a, b}) && (a <= 6 || b <= 6));
  }
}

TEST(FastSelfIntersections, RefusesWhatCgalRefuses) {
  auto message = [](const TriMesh& m) {
    try {
      self_intersecting_pairs(m);
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  TriMesh out_of_range = icosphere(1);
  out_of_range.faces[3][1] = static_cast<int>(out_of_range.vertices.size());
  EXPECT_NE(message(out_of_range).find("a face refers to a vertex that does not exist"),
            std::string::npos);
  TriMesh flipped = icosphere(1);
  std::swap(flipped.faces[3][0], flipped.faces[3][1]);
  EXPECT_NE(message(flipped).find("needs a manifold, consistently oriented mesh"),
            std::string::npos);
  TriMesh fin = icosphere(1);  // a third face on an edge
  fin.vertices.push_back({3, 3, 3});
  fin.faces.push_back(
      {fin.faces[0][0], fin.faces[0][1], static_cast<int>(fin.vertices.size()) - 1});
  EXPECT_NE(message(fin).find("needs a manifold"), std::string::npos);
  TriMesh pinched = icosphere(1);  // two spheres sharing one vertex: not what CGAL builds
  TriMesh second = icosphere(1, {2, 0, 0});
  append(pinched, second);
  const int a = find_vertex(pinched, pinched.vertices[0]),
            b = static_cast<int>(icosphere(1).vertices.size());
  for (Tri& f : pinched.faces)
    for (int& v : f) v = v == b ? a : v;
  EXPECT_EQ(message(pinched), [&] {
    try {
      self_intersecting_pairs_reference(pinched);
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  }());
  // Two triangles meeting at one vertex (an open bowtie): CGAL builds it; the answers agree.
  TriMesh bowtie;
  bowtie.vertices = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {-1, 0, 0}, {-1, -1, 0}};
  bowtie.faces = {{0, 1, 2}, {0, 3, 4}};
  EXPECT_EQ(normalized(self_intersecting_pairs(bowtie)),
            normalized(self_intersecting_pairs_reference(bowtie)));
}

}  // namespace
}  // namespace smoothsketch
