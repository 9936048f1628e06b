// Aggregating seed files into the batch's numbers, and summary.json (hand-written JSON).
#pragma once

#include <crowdsight/eval/batch.hpp>

#include <array>
#include <string>
#include <vector>

namespace crowdsight::eval {

inline constexpr int kCostBins = 10;

/// Everything the outputs are made of, accumulated over seed files in seed order.
struct Aggregate {
  std::vector<std::string> variants;
  std::vector<VariantStats> stats;
  std::int64_t frames = 0;
  std::int64_t seeds = 0;
  std::string result_hash;
  /// [sampling][class][bin] count and error sum of variants[0], in-range predictions.
  std::array<std::array<std::array<std::int64_t, kCostBins>, kClassCount>, 2> bin_count{};
  std::array<std::array<std::array<double, kCostBins>, kClassCount>, 2> bin_error{};

  void add_seed(const SeedResult& r, const EvalDef& def);
};

/// Cost bin of a cost in [0, 1] (the last bin includes 1).
int cost_bin(double cost);

/// Describes the run for the outputs (the `run` object is the only part that differs between runs).
struct RunInfo {
  std::string scenario_path, scenario_name, config_hash;
  std::uint64_t first_seed = 0;
  std::int64_t seeds = 0;
  int shard_k = 0, shard_n = 1;
  EvalDef eval;
  double wall_s = 0.0;
  int jobs = 0;
  std::string command_line;
  std::int64_t seeds_run = 0, seeds_reused = 0;
  std::string navigation_json;  ///< the `navigation` object (a JSON value; "" = no robot goal, left out)
};

std::string summary_json(const Aggregate& a, const RunInfo& info);

/// JSON string literal with escapes.
std::string json_string(const std::string& s);

}  // namespace crowdsight::eval
