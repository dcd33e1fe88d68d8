#include "smoothsketch/error.hpp"
#include "smoothsketch/sketch.hpp"

namespace smoothsketch {
Sketch read_sketch_svg(const std::string&) { throw Error("SVG sketches are not supported yet"); }
}  // namespace smoothsketch
