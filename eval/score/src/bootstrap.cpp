#include <crowdsight/eval/bootstrap.hpp>
#include <crowdsight/eval/metrics.hpp>
#include <crowdsight/sim/random.hpp>

#include <vector>

namespace crowdsight::eval {

std::vector<std::optional<std::array<double, 2>>> bootstrap_cis(
    std::size_t seeds, std::size_t count,
    const std::function<std::vector<std::optional<double>>(std::span<const int>)>& metrics,
    const BootstrapDef& def) {
  std::vector<std::optional<std::array<double, 2>>> out(count);
  if (seeds < 2 || def.replicates <= 0) return out;  // one seed: every replicate is that seed, no interval
  sim::Rng rng(def.seed);
  std::vector<int> w(seeds);
  std::vector<std::vector<double>> values(count);
  for (int r = 0; r < def.replicates; ++r) {
    std::fill(w.begin(), w.end(), 0);
    for (std::size_t i = 0; i < seeds; ++i)
      ++w[static_cast<std::size_t>(rng.uniform_int(0, static_cast<std::int64_t>(seeds) - 1))];
    const auto v = metrics(w);
    for (std::size_t k = 0; k < count && k < v.size(); ++k)
      if (v[k]) values[k].push_back(*v[k]);
  }
  const double a = (1.0 - def.level) / 2.0;
  for (std::size_t k = 0; k < count; ++k)
    if (values[k].size() * 2 >= static_cast<std::size_t>(def.replicates))
      out[k] = std::array<double, 2>{*quantile(values[k], a), *quantile(values[k], 1.0 - a)};
  return out;
}

std::optional<std::array<double, 2>> bootstrap_ci(
    std::size_t seeds, const std::function<std::optional<double>(std::span<const int>)>& metric,
    const BootstrapDef& def) {
  return bootstrap_cis(
      seeds, 1, [&](std::span<const int> w) { return std::vector<std::optional<double>>{metric(w)}; },
      def)[0];
}

}  // namespace crowdsight::eval
