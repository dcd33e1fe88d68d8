// SPDX-License-Identifier: GPL-3.0-or-later
// Stage 2: figural completion (hidden contours, hidden cusps) and Huffman labeling.
//
// Ranking rule (docs/completion.md): an alternative's score is its energy (the sum of its pair
// energies E = E_curve + E_endpoints, paper 4.2; likelihood exp(-E)) plus a prior of
// `component_penalty` per body beyond the first (a drawing of one shape is more likely one
// body), plus `extra_cusp_penalty` per hidden cusp beyond the paper's minimum. Lower is better.
#pragma once
#include <string>
#include <vector>

#include "smoothsketch/deadline.hpp"
#include "smoothsketch/labeled_drawing.hpp"
#include "smoothsketch/sketch.hpp"

namespace smoothsketch {

// docs/design.md 3.2: one visible endpoint as the completion sees it.
struct CompletionEndpoint {
  int endpoint = -1;    // index into PreparedSketch::endpoints
  bool is_end = false;  // E (a stroke ends here) or S (a stroke starts here)
  bool is_t = false;    // T-point or cusp
  Vec2 position;
  Vec2 ray;              // from the point into the hidden curve
  Vec2 tangent;          // oriented tangent of the hidden curve at the point (paper 4.2)
  int hidden_label = 0;  // 2 at a T, 1 at a cusp
};

// The shape of a hidden path between an E and an S endpoint.
enum class PathKind {
  Arc,            // T->T or cusp->cusp: one Bezier arc (paper)
  ThroughCusp,    // T<->cusp: two arcs through one hidden cusp (paper)
  TwoCuspsU,      // T->T through two hidden cusps joined by a U (Fig. 13 "back leg", one body)
  TwoCuspsTorus,  // cusp->cusp through two hidden cusps (a torus seen nearly edge-on)
};
const char* path_kind_name(PathKind k);

// One hidden path from an E endpoint to an S endpoint.
struct HiddenPath {
  int from_endpoint = -1;  // E endpoint (index into PreparedSketch::endpoints)
  int to_endpoint = -1;    // S endpoint
  PathKind kind = PathKind::Arc;
  std::vector<Vec2> points;       // polyline, from -> to, world frame
  std::vector<int> hidden_cusps;  // indices into points
  double energy = 0;              // E_curve + E_endpoints
  double e_curve = 0, e_endpoints = 0;
};

// One configuration of hidden paths with its labeling.
struct CompletionAlternative {
  std::vector<HiddenPath> paths;
  double energy = 0;                // sum of pair energies (likelihood = exp(-energy))
  double score = 0;                 // ranking score (energy plus topology prior); lower is better
  int genus = -1, components = -1;  // of the surface this completion implies
  int euler_characteristic = 0;     // Morse chi (docs/design.md 6.4)
  LabeledDrawing labeled;           // the completed, labeled drawing
  struct Face {
    Vec2 sample;
    int sheets = 0;
  };
  std::vector<Face> faces;  // bounded faces of the completed drawing with their sheet counts
  // Prepared strokes this reading runs the other way from the first alternative's directions
  // (complete_choosing_directions lists readings of other directions too); empty for most.
  std::vector<int> reversed_strokes;
};

// Whether two readings imply the same topology with likelihoods within a factor of about 1%:
// such readings are listed once.
bool same_topology_and_likelihood(const CompletionAlternative& a, const CompletionAlternative& b);

// A candidate pairing with its best path, for reports.
struct CandidatePair {
  int from_endpoint = -1, to_endpoint = -1;
  PathKind kind = PathKind::Arc;
  double energy = 0;
};

struct Completion {
  std::vector<CompletionEndpoint> endpoints;
  std::vector<CandidatePair> pairs;                 // every scored E->S candidate, by energy
  std::vector<CompletionAlternative> alternatives;  // ranked, best first; never empty on success
  int configurations_checked = 0;
};

struct CompletionOptions {
  int keep_configurations = 10;  // greedy search beam (the paper's 10 best)
  int max_alternatives = 10;     // distinct readings kept (configurations that differ only in
                                 // where a hidden cusp sits count once)
  // The one-body prior separates legs seen behind a body (one body, by 1.38 or less in energy)
  // from separate parts seen behind each other (2.0 or more) on every drawing of those
  // families in the corpus; 1.7 is the middle of that gap (docs/completion.md).
  double component_penalty = 1.7;   // prior per component beyond the first
  double extra_cusp_penalty = 0.0;  // prior per hidden cusp beyond the paper's minimum
  int candidates_per_endpoint = 8;  // nearest S endpoints scored for each E endpoint
  int search_rounds = 3;  // beams tried while none is consistent (each 4x wider, 2x the candidates)
  double cusp_opening_degrees =
      10;             // hidden branch opening at every cusp (5-10; varied up to 1.5x)
  Deadline deadline;  // polled by the pair scoring and the configuration search (and labeling)
};

// Throws smoothsketch::NotCompletableError with the reason and place when no consistent
// completion exists. Works for drawings without endpoints too (it then only labels them).
Completion complete_drawing(const PreparedSketch& sketch, const CompletionOptions& options = {});

}  // namespace smoothsketch
