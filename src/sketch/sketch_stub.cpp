// Placeholder until the sketch readers land: replaced by the sketch stage.
#include "smoothsketch/error.hpp"
#include "smoothsketch/sketch.hpp"

namespace smoothsketch {
Sketch read_sketch_json(const std::string&) { throw Error("JSON sketches are not supported yet"); }
Sketch read_sketch_svg(const std::string&) { throw Error("SVG sketches are not supported yet"); }
Sketch read_sketch_file(const std::string&) { throw Error("reading sketches is not supported yet"); }
std::string write_sketch_json(const Sketch&) { return {}; }
PreparedSketch prepare_sketch(const Sketch&, const PrepareOptions&) { throw Error("not supported yet"); }
}  // namespace smoothsketch
