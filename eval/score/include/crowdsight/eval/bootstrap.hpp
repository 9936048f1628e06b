// Percentile bootstrap over seeds (eval/README.md section 13).
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <vector>

namespace crowdsight::eval {

struct BootstrapDef {
  int replicates = 1000;
  std::uint64_t seed = 20261216;  ///< xoshiro256** seed: the interval is reproducible
  double level = 0.95;
};

/// `metric(weights)` recomputes a number from the seeds drawn with multiplicities `weights`
/// (weights.size() == seeds; a ratio of weighted sums, like the point estimate). Returns the
/// [ (1-level)/2, (1+level)/2 ] quantiles of the replicates whose metric is defined; nullopt when
/// there are fewer than two seeds (one seed has no spread to resample) or fewer than half the
/// replicates are defined.
std::optional<std::array<double, 2>> bootstrap_ci(
    std::size_t seeds, const std::function<std::optional<double>(std::span<const int>)>& metric,
    const BootstrapDef& def = {});

/// Several metrics from the same resampled seed sets: `metrics(weights)` returns one value per metric
/// (`count` of them); one interval per metric, as bootstrap_ci would give it.
std::vector<std::optional<std::array<double, 2>>> bootstrap_cis(
    std::size_t seeds, std::size_t count,
    const std::function<std::vector<std::optional<double>>(std::span<const int>)>& metrics,
    const BootstrapDef& def = {});

}  // namespace crowdsight::eval
