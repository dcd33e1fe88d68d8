// SPDX-License-Identifier: GPL-3.0-or-later
// The smoothsketch-completed document as a JSON value, for the writers that add fields of
// their own (the completion report) and for write_labeled_drawing_json.
#pragma once
#include <functional>
#include <nlohmann/json.hpp>
#include <string>

#include "smoothsketch/labeled_drawing.hpp"

namespace smoothsketch::core_detail {

// `to_file` maps a curve point to the file's coordinates; `name` (if any) names the drawing.
nlohmann::json labeled_drawing_document(const LabeledDrawing& drawing, const std::string& name,
                                        const std::function<Vec2(Vec2)>& to_file);

}  // namespace smoothsketch::core_detail
