// SPDX-License-Identifier: GPL-3.0-or-later
// Mutated inputs never crash the readers or prepare_sketch: every outcome is a sketch or a
// smoothsketch::Error (a small in-test fuzzer; the libFuzzer harnesses go further).
#include <gtest/gtest.h>

#include <random>

#include "test_util.hpp"

using namespace smoothsketch;
using sketch_test::data_path;
using sketch_test::slurp;

namespace {

std::string mutate(std::string s, std::mt19937& rng) {
  static const std::string alphabet = "0123456789.-+eE,[]{}\":MLHVCSQTAZmlhvcsqtaz <>/=#";
  std::uniform_int_distribution<int> op(0, 4);
  const int edits = 1 + static_cast<int>(rng() % 4);
  for (int e = 0; e < edits && !s.empty(); ++e) {
    const std::size_t at = rng() % s.size();
    switch (op(rng)) {
      case 0: s[at] = alphabet[rng() % alphabet.size()]; break;
      case 1: s.erase(at, 1 + rng() % 8); break;
      case 2: s.insert(at, 1, alphabet[rng() % alphabet.size()]); break;
      case 3: s.insert(at, s.substr(rng() % s.size(), 1 + rng() % 16)); break;
      default: s.resize(at); break;
    }
  }
  return s;
}

template <class Reader>
void fuzz(const std::string& seed, Reader read, int runs, unsigned salt) {
  std::mt19937 rng(12345u + salt);
  int accepted = 0, refused = 0;
  for (int i = 0; i < runs; ++i) {
    const std::string input = mutate(seed, rng);
    try {
      prepare_sketch(read(input));
      ++accepted;
    } catch (const Error&) {
      ++refused;
    } catch (const std::exception& e) {
      ADD_FAILURE() << "non-smoothsketch exception " << e.what() << " for input:\n" << input;
      return;
    }
  }
  EXPECT_EQ(accepted + refused, runs);
  EXPECT_GT(refused, 0);
}

}  // namespace

TEST(Robustness, MutatedJsonSketches) {
  for (const char* f :
       {"sketches/bean.json", "sketches/two_blobs.json", "sketches/torus_front.json"})
    fuzz(
        slurp(data_path(f)), [](const std::string& s) { return read_sketch_json(s); }, 1000, 1);
}

TEST(Robustness, MutatedSvgSketches) {
  const std::string seed =
      R"~(<svg xmlns="http://www.w3.org/2000/svg" width="200" height="200" viewBox="0 0 100 100">)~"
      R"~(<g transform="translate(5 5) rotate(10)"><circle cx="50" cy="50" r="40"/><rect x="30" y="30" width="20" height="10" rx="2"/>)~"
      R"~(<path d="M20 80 C 30 90 60 90 70 80 Q 75 70 72 60 A 5 5 0 0 1 60 60 z"/></g></svg>)~";
  fuzz(
      seed, [](const std::string& s) { return read_sketch_svg(s); }, 3000, 2);
}
