// `crowdsight walkers DATASET SCENARIO...`: simulated walkers against recorded people
// (eval/README.md "Walkers against recorded people"). Writes DIR/table.md and DIR/summary.json;
// the overlay plots are drawn by eval/render (motion_plots.hpp).
#pragma once

#include <crowdsight/eval/motion_stats.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace crowdsight::eval {

struct WalkerCheckOptions {
  std::string dataset;                 ///< ewap directory or tracks CSV (recorded people)
  std::vector<std::string> scenarios;  ///< scenario YAML files (simulated people)
  std::vector<std::string> models;  ///< walker models to run each scenario with; empty = the scenario's own
  int seeds = 80;
  std::uint64_t first_seed = 0;
  int jobs = 0;  ///< threads (0 = all cores); results do not depend on it
  std::string out_dir;
  std::string command_line;
  MotionDef motion;
};

/// One scenario run with one walker model over every seed.
struct WalkerCheckRow {
  std::string scenario, model;
  MotionSamples samples;
  std::int64_t stuck_events = 0, goals_reached = 0;
  double max_stuck_s = 0.0;  ///< s, the worst over every seed
};

struct WalkerCheckResult {
  std::string dataset_name;
  MotionSamples real;
  std::vector<WalkerCheckRow> rows;
};

/// The four metrics, in table order: {key, label, unit}.
struct MetricInfo {
  const char* key;
  const char* label;
  const char* unit;
};
const std::vector<MetricInfo>& motion_metrics();
/// The samples of metric `index` (motion_metrics() order).
const std::vector<double>& metric_samples(const MotionSamples& s, std::size_t index);

/// Simulate and sample. Throws sim::InputError for bad scenarios or datasets.
WalkerCheckResult run_walker_check(const WalkerCheckOptions& options);
/// DIR/table.md and DIR/summary.json (atomic). Returns table.md's text.
std::string write_walker_check(const WalkerCheckResult& result, const WalkerCheckOptions& options);

}  // namespace crowdsight::eval
