// SPDX-License-Identifier: GPL-3.0-or-later
#include "smoothsketch/sketch.hpp"

namespace smoothsketch {

Sketch drawing_as_used(const PreparedSketch& prepared) {
  Sketch s;
  for (const Stroke& st : prepared.strokes) {
    Stroke out{{}, st.closed};
    out.points.reserve(st.points.size());
    for (Vec2 p : st.points) out.points.push_back(prepared.frame.to_screen(p));
    s.strokes.push_back(std::move(out));
  }
  return s;
}

}  // namespace smoothsketch
