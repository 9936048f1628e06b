// A coloured PNG preview of a predictor costmap (for people; robots read the map_server PGM + YAML).
#pragma once

#include <crowdsight/eval/render_frame.hpp>
#include <crowdsight/predictor/costmap.hpp>

#include <string>

namespace crowdsight::eval {

/// The costmap drawn with north (highest y) up, each cell an integer-scaled square so the shorter side
/// is at least `min_side_px`, coloured by cost: free white, then OpenCV's inferno map reversed (pale
/// yellow for low cost to black for lethal, so high cost is dark as in the PGM), unknown mid grey;
/// below it a legend bar "free ... lethal | unknown".
Image costmap_preview(const predictor::Costmap& map, int min_side_px = 400);

/// costmap_preview encoded as PNG and written atomically to `png_path`.
void write_costmap_preview(const predictor::Costmap& map, const std::string& png_path, int min_side_px = 400);

}  // namespace crowdsight::eval
