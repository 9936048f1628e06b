// One comparison over several scenarios: every variant and baseline of each scenario's batch on
// hidden-space AP, per-frame incorrect and recall at a matched false-alarm budget, with CIs.
// Reads the batches' summary.json files; writes comparison.md and comparison.json.
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

namespace crowdsight::eval {

/// `dirs[i]` holds a finished batch (summary.json). Writes <out>/comparison.md and
/// <out>/comparison.json (atomically) and returns the markdown. Throws sim::InputError when a
/// summary.json is missing or malformed.
std::string write_suite_comparison(const std::vector<std::string>& dirs, const std::string& out);

/// One batch of a suite run with `--walker-models`: its directory and the walker model the scenario
/// was run with (`walker.model` set on the command line; "" = the file's own).
struct SuiteEntry {
  std::string dir;
  std::string walker_model;
};

/// As above; when any entry has a walker model, comparison.md starts with the walker-model
/// comparison (eval/README.md section 15: one table per headline metric, rows scenario x model,
/// columns full / paper / lidar_only / prior) and comparison.json has the same under "walker_models".
std::string write_suite_comparison(const std::vector<SuiteEntry>& entries, const std::string& out);

}  // namespace crowdsight::eval
