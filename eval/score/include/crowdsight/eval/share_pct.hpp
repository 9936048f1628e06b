// Shares from counts, as every report prints them (eval/README.md section 7: a share is 100 * count / n,
// computed from the counts and rounded once). summary.json has both the counts and the rounded shares;
// readers (the HTML report, the suite's comparison) take the counts and fall back to the rounded share
// only for summaries written before the counts were.
#pragma once

#include <optional>
#include <span>

namespace crowdsight::eval {

/// 100 * k / n when both are known and n > 0; nullopt otherwise.
inline std::optional<double> share_pct(std::optional<double> k, std::optional<double> n) {
  if (!k || !n || !(*n > 0)) return std::nullopt;
  return 100.0 * *k / *n;
}

/// One distance band of a table object (`paper_table`, `per_frame`): its prediction count and the count of
/// one class in it. A band without predictions may leave the class count out.
struct BandCounts {
  std::optional<double> count, k;
};

/// 100 * sum(k) / sum(count) over the bands when every band has its counts and some band has a prediction;
/// nullopt otherwise (no bands, or a summary with rounded shares only).
inline std::optional<double> share_of_bands(std::span<const BandCounts> bands) {
  double n = 0, k = 0;
  for (const auto& b : bands) {
    if (!b.count || (!b.k && *b.count != 0)) return std::nullopt;
    n += *b.count;
    k += b.k.value_or(0);
  }
  return share_pct(k, n);
}

}  // namespace crowdsight::eval
