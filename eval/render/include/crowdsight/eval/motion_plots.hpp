// Overlay plots of `crowdsight walkers` (eval/score motion_report.hpp): one PNG per distribution,
// the recorded people's histogram in black over each simulated row's, and DIR/report.html.
#pragma once

#include <crowdsight/eval/motion_report.hpp>

#include <string>
#include <vector>

namespace crowdsight::eval {

/// Write DIR/plots/walkers_<metric>.png and DIR/report.html (table + plots). Returns the PNG paths.
std::vector<std::string> write_walker_plots(const std::string& dir, const WalkerCheckResult& result,
                                            const std::string& table_md);

}  // namespace crowdsight::eval
