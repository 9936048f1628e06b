#include <crowdsight/eval/bootstrap.hpp>
#include <crowdsight/eval/metrics.hpp>
#include <crowdsight/sim/random.hpp>

#include <vector>

namespace crowdsight::eval {

std::optional<std::array<double, 2>> bootstrap_ci(
    std::size_t seeds, const std::function<std::optional<double>(std::span<const int>)>& metric,
    const BootstrapDef& def) {
  if (seeds == 0 || def.replicates <= 0) return std::nullopt;
  sim::Rng rng(def.seed);
  std::vector<int> w(seeds);
  std::vector<double> values;
  values.reserve(static_cast<std::size_t>(def.replicates));
  for (int r = 0; r < def.replicates; ++r) {
    std::fill(w.begin(), w.end(), 0);
    for (std::size_t i = 0; i < seeds; ++i)
      ++w[static_cast<std::size_t>(rng.uniform_int(0, static_cast<std::int64_t>(seeds) - 1))];
    if (const auto v = metric(w)) values.push_back(*v);
  }
  if (values.size() * 2 < static_cast<std::size_t>(def.replicates)) return std::nullopt;
  const double a = (1.0 - def.level) / 2.0;
  return std::array<double, 2>{*quantile(values, a), *quantile(values, 1.0 - a)};
}

}  // namespace crowdsight::eval
