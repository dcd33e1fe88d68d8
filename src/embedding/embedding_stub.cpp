// Placeholder until the embedding lands.
#include "smoothsketch/embedding.hpp"
#include "smoothsketch/error.hpp"

namespace smoothsketch {
Embedding embed(const PanelComplex&, const EmbeddingOptions&) { throw Error("embedding is not built yet"); }
}  // namespace smoothsketch
