// The occlusion benchmark's numbers (eval/README.md sections 10-14): occupancy of the hidden space per
// variant and for the constant prior, recall at a matched false-alarm budget, lead time against the
// LiDAR's memory, and bootstrap confidence intervals over seeds. Computed from an Aggregate.
#pragma once

#include <crowdsight/eval/bootstrap.hpp>
#include <crowdsight/eval/metrics.hpp>

#include <array>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace crowdsight::eval {

/// What one seed contributes to the resampled numbers (kept per seed for the bootstrap).
struct SeedCompact {
  struct Variant {
    /// In-range class totals [reading][sampling][class].
    std::array<std::array<std::array<std::int64_t, kClassCount>, 2>, 2> classes{};
    /// Occupancy counts over all bands [truth][score].
    std::array<std::array<std::int64_t, kScoreLevels>, kTruthCount> occupancy{};
    std::int64_t eligible = 0, recalled = 0, eligible_obstacles = 0, recalled_obstacles = 0;
    std::vector<std::uint8_t> peaks;  ///< per eligible interval
    std::vector<char> peak_obstacle;  ///< ... a never-seen static obstacle
  };
  std::int64_t frames = 0;
  std::vector<Variant> variants;
  static SeedCompact of(const SeedResult& r);
};

struct VariantOccupancy {
  std::string variant;
  OccupancyMetrics all, statics, people;
  std::vector<OccupancyMetrics> bands;  ///< All split per distance band
  int matched_threshold = kScoreLevels;
  double matched_mix = 0.0;  ///< probability of also marking score matched_threshold - 1 (README 11)
  std::optional<double> recall_matched, recall_matched_obstacles;
};

struct Quantiles {
  std::int64_t count = 0;
  std::optional<double> p10, p25, median, p75, p90, mean;
  static Quantiles of(const std::vector<double>& v);
};

struct Benchmark {
  std::vector<VariantOccupancy> occupancy;  ///< every variant, then "prior"
  double budget_m2 = 0.0;                   ///< B = FA_full(kOccupancyThreshold)
  Quantiles interval_s;                     ///< sighted eligible intervals: duration
  std::map<std::string, Quantiles> lead_vs_lidar_only, lead_vs_lidar_only_obstacles;  ///< per variant
  /// Per variant: how many of lead_vs_lidar_only's intervals neither the memory covered nor the LiDAR
  /// ever sighted, so that their number runs to the interval's last hidden frame (section 12).
  std::map<std::string, std::int64_t> lead_vs_lidar_only_open;
  std::vector<std::pair<std::string, std::optional<std::array<double, 2>>>> ci95;
  const VariantOccupancy* find(const std::string& name) const;
};

/// `per_seed` in seed order (Aggregate::per_seed), `merged` the summed stats per variant.
Benchmark compute_benchmark(const std::vector<std::string>& variants, const std::vector<VariantStats>& merged,
                            const std::vector<SeedCompact>& per_seed, std::int64_t frames, const EvalDef& def,
                            const BootstrapDef& boot = {});

/// The paper-comparison percentages of in-range class totals (Self excluded): nullopt when empty.
std::optional<double> paper_pct(const std::array<std::int64_t, kClassCount>& classes, PredClass c);

}  // namespace crowdsight::eval
