// The occlusion benchmark's part of report.html (protocol v2, eval/README.md sections 3, 10-14):
// the paper comparison at first confirmation and per frame, the hidden-space occupancy table, CIs.
#pragma once

#include "render_data.hpp"

#include <string>

namespace crowdsight::eval {

/// HTML (tables and short explanations) from summary.json; "" when the summary predates protocol v2.
std::string occlusion_html(const data::Json& summary);

}  // namespace crowdsight::eval
