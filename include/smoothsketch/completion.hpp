// Stage 2: figural completion (hidden contours, hidden cusps) and Huffman labeling.
#pragma once
#include <string>
#include <vector>

#include "smoothsketch/labeled_drawing.hpp"
#include "smoothsketch/sketch.hpp"

namespace smoothsketch {

// One hidden path from an E endpoint to an S endpoint.
struct HiddenPath {
  int from_endpoint = -1;  // E endpoint (index into PreparedSketch::endpoints)
  int to_endpoint = -1;    // S endpoint
  std::vector<Vec2> points;        // polyline, from -> to, world frame
  std::vector<int> hidden_cusps;   // indices into points
  double energy = 0;
};

// One configuration of hidden paths with its labeling.
struct CompletionAlternative {
  std::vector<HiddenPath> paths;
  double energy = 0;        // sum of pair energies (likelihood = exp(-energy))
  double score = 0;         // ranking score (energy plus topology prior); lower is better
  int genus = -1, components = -1;  // of the surface this completion implies
  LabeledDrawing labeled;   // the completed, labeled drawing
};

struct Completion {
  std::vector<CompletionAlternative> alternatives;  // ranked, best first; never empty on success
};

struct CompletionOptions {
  int keep_configurations = 10;  // greedy search beam (the paper's 10 best)
  int max_alternatives = 5;      // consistent completions kept
};

// Throws smoothsketch::Error with the reason and place when no consistent completion exists.
Completion complete_drawing(const PreparedSketch& sketch, const CompletionOptions& options = {});

}  // namespace smoothsketch
