// Placeholder until the paneling lands.
#include "smoothsketch/error.hpp"
#include "smoothsketch/panels.hpp"

namespace smoothsketch {
PanelComplex build_panels(const LabeledDrawing&, const PanelOptions&) { throw Error("paneling is not built yet"); }
}  // namespace smoothsketch
