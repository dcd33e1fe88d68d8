// Placeholder until figural completion lands.
#include "smoothsketch/completion.hpp"
#include "smoothsketch/error.hpp"

namespace smoothsketch {
Completion complete_drawing(const PreparedSketch&, const CompletionOptions&) {
  throw NotCompletableError("drawings with cusps or T-junctions are not supported yet");
}
}  // namespace smoothsketch
