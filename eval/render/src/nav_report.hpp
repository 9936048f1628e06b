// The report's navigation section (issue 12): the table of summary.json -> navigation, a bar chart of the
// main metrics with their 95 % CIs and per-variant trajectory overlays (plots/navigation*.png).
#pragma once

#include "render_data.hpp"

#include <crowdsight/sim/scenario.hpp>

#include <filesystem>
#include <functional>
#include <string>

namespace crowdsight::eval {

/// HTML of the section ("" when the batch has no navigation). `img` turns PNG bytes + alt into an <img>.
std::string navigation_html(const std::filesystem::path& dir, const data::Json& summary,
                            const sim::Scenario* scenario,
                            const std::function<std::string(const std::string&, const std::string&)>& img);

}  // namespace crowdsight::eval
