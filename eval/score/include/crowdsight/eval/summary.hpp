// Aggregating seed files into the batch's numbers, and summary.json (written with nlohmann-json).
#pragma once

#include <crowdsight/eval/batch.hpp>
#include <crowdsight/eval/benchmark.hpp>

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace crowdsight::eval {

struct NavResults;  // navigation.hpp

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

  std::vector<SeedCompact> per_seed;  ///< what the bootstrap resamples, in seed order

  void add_seed(const SeedResult& r, const EvalDef& def);
  /// The occlusion benchmark's numbers (computed once, on first use, after the last add_seed).
  const Benchmark& benchmark(const EvalDef& def) const;

 private:
  mutable std::optional<Benchmark> benchmark_;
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
  std::vector<std::string> set;  ///< the --set KEY=VALUE overrides applied to the scenario file, in order
  std::int64_t seeds_run = 0, seeds_reused = 0;
  const NavResults* navigation = nullptr;  ///< the closed-loop results (nullptr = no robot goal: left out)
};

/// summary.json's text: fields in a fixed order, 2-space indentation, numbers rounded to the
/// decimals of eval/README.md section 7 and printed as the shortest decimal that reads back the same.
std::string summary_json(const Aggregate& a, const RunInfo& info);

}  // namespace crowdsight::eval
