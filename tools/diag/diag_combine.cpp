// crowdsight-diag-combine: how much could any combination of the predictor's costmap and the LiDAR memory
// give? (issue 11, "`combined` is the max of two uncalibrated scores")
//
//   crowdsight-diag-combine SCENARIO [--seeds N] [--first-seed S] [--set KEY=VALUE ...]
//
// The batch's `combined` variant (eval/README.md sections 1, 10) scores a cell with max(a, b), a = `full`'s
// cost byte and b = `lidar_only`'s freshness byte: two scales nobody calibrated against each other. This tool
// runs the batch's own evaluator (eval::SeedEvaluator: the same cells, truth and own-evidence rule) twice.
// The first pass gives each source's score histogram; each source's scores are then cut into 15 levels (0,
// and 14 of equal positive mass among the nonzero scores, each level a run of whole scores). The second
// pass adds a `combined` variant whose cell value is the pair of levels, code = 15 q(a) + q(b), and ranks the
// 225 codes:
//   - by q(a) alone and by q(b) alone (what the quantisation costs each source: compare the exact APs),
//   - by each code's own precision P / (P + N) over the run: the Bayes-optimal ranking of any function of the
//     two quantised scores, fitted to the truth of the very cells it ranks. An in-sample upper bound on what
//     calibrating and combining the two sources can give, not a method.
// The batch's `full`, `lidar_only` and `combined` (exact max) are reported beside them. A measurement tool,
// not part of the protocol.
#include <crowdsight/eval/batch.hpp>
#include <crowdsight/eval/experiment.hpp>
#include <crowdsight/eval/occupancy.hpp>
#include <crowdsight/sim/episode.hpp>

#include "diag_options.hpp"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <span>
#include <string>
#include <variant>
#include <vector>

namespace ce = crowdsight::eval;
namespace cs = crowdsight::sim;

namespace {

constexpr int kLevels = 15;  // per source; 15 * 15 = 225 codes fit the 255 score levels

/// Per source (0: full, 1: lidar_only), the level of each score; set from the first pass's histograms
/// before the second pass (the Combine hook is a plain function).
std::array<std::array<std::uint8_t, ce::kScoreLevels>, 2> g_level{};

int quantise(int source, int s) {
  return g_level[static_cast<std::size_t>(source)][static_cast<std::size_t>(s)];
}

/// Level 0 is score 0; a nonzero score s gets level 1 + min(13, floor(14 C / P)), C = the positives scoring
/// 1 .. s - 1 and P those scoring 1 .. 254: runs of whole scores holding about equal positive mass (a score
/// holding more than a level's share makes later levels empty). `pos[s]`: positive cell-frames scoring s.
std::array<std::uint8_t, ce::kScoreLevels> levels_of(const std::array<double, ce::kScoreLevels>& pos) {
  std::array<std::uint8_t, ce::kScoreLevels> level{};
  double total = 0.0;
  for (int s = 1; s < ce::kScoreLevels; ++s) total += pos[static_cast<std::size_t>(s)];
  double below = 0.0;
  for (int s = 1; s < ce::kScoreLevels; ++s) {
    const int k = total > 0.0 ? static_cast<int>((kLevels - 1) * below / total) : 0;
    level[static_cast<std::size_t>(s)] = static_cast<std::uint8_t>(1 + std::min(k, kLevels - 2));
    below += pos[static_cast<std::size_t>(s)];
  }
  return level;
}

void pair_code(std::span<const std::uint8_t> a, std::span<const std::uint8_t> b,
               std::vector<std::uint8_t>& out) {
  out.resize(a.size());
  for (std::size_t i = 0; i < a.size(); ++i)
    out[i] = static_cast<std::uint8_t>(kLevels * quantise(0, a[i]) + quantise(1, b[i]));
}

/// The pair counts re-scored as `key` ranks the codes: the code with the highest key scores 254, the next
/// 253, ... (equal keys tie; 225 codes fit the 255 levels), so the protocol's own metrics rank them.
ce::OccupancyCounts ranked(const ce::OccupancyCounts& pairs, const std::function<double(int)>& key) {
  std::vector<double> keys;
  for (int c = 0; c < kLevels * kLevels; ++c) keys.push_back(key(c));
  std::vector<double> order = keys;
  std::sort(order.begin(), order.end(), std::greater<>());
  order.erase(std::unique(order.begin(), order.end()), order.end());
  ce::OccupancyCounts out(pairs.bands());
  for (int c = 0; c < kLevels * kLevels; ++c) {
    const auto rank =
        std::lower_bound(order.begin(), order.end(), keys[static_cast<std::size_t>(c)], std::greater<>()) -
        order.begin();
    const auto score = static_cast<std::size_t>(ce::kScoreLevels - 1 - rank);
    for (int b = 0; b < pairs.bands(); ++b)
      for (int t = 0; t < ce::kTruthCount; ++t)
        out.n[static_cast<std::size_t>(b)][static_cast<std::size_t>(t)][score] +=
            pairs.n[static_cast<std::size_t>(b)][static_cast<std::size_t>(t)][static_cast<std::size_t>(c)];
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "How much could any combination of the predictor's costmap and the LiDAR memory give? (a measurement "
      "tool, issue 11)"};
  crowdsight::diag::ScenarioOptions opt;
  crowdsight::diag::add_scenario_options(app, opt, "scenario YAML", "number of seeds");
  const auto loaded = crowdsight::diag::start(app, argc, argv, opt);
  if (const int* rc = std::get_if<int>(&loaded)) return *rc;
  const ce::Experiment& ex = std::get<ce::Experiment>(loaded);
  auto selected =
      crowdsight::diag::batch_variants(ex, {"full", "lidar_only", "combined"}, "crowdsight-diag-combine");
  if (!selected) return 1;
  std::vector<ce::Variant> variants = std::move(*selected);
  const int bands = ce::band_count(ex.eval);
  std::int64_t frames = 0;
  auto run = [&](const std::vector<ce::Variant>& list) {
    std::vector<ce::OccupancyCounts> out(list.size(), ce::OccupancyCounts(bands));
    frames = 0;
    for (int k = 0; k < opt.seeds; ++k) {
      cs::Episode episode(ex.scenario, opt.seed(k));
      ce::SeedEvaluator ev(ex.scenario, episode.world().obstacles(), list, ex.eval, opt.seed(k));
      cs::Frame f;
      while (episode.next(f)) ev.add_frame(f);
      const ce::SeedResult r = ev.finish();
      frames += r.frames;
      for (std::size_t v = 0; v < list.size(); ++v) out[v].merge(r.stats[v].occupancy);
    }
    return out;
  };
  // Pass 1: each source's exact scores.
  const std::vector<ce::OccupancyCounts> first = run(variants);
  for (std::size_t source = 0; source < 2; ++source) {
    std::array<double, ce::kScoreLevels> pos{};
    for (const auto& band : first[source].n)
      for (int t = 1; t < ce::kTruthCount; ++t)
        for (int sc = 0; sc < ce::kScoreLevels; ++sc)
          pos[static_cast<std::size_t>(sc)] +=
              static_cast<double>(band[static_cast<std::size_t>(t)][static_cast<std::size_t>(sc)]);
    g_level[source] = levels_of(pos);
  }
  // Pass 2: the pairs of levels.
  ce::Variant paired = variants[2];
  paired.name = "combined_pairs";
  paired.combine = &pair_code;
  variants.push_back(paired);
  const std::vector<ce::OccupancyCounts> counts = run(variants);
  if (!std::equal(first.begin(), first.end(), counts.begin())) {
    std::fprintf(stderr, "crowdsight-diag-combine: the two passes differ\n");
    return 1;
  }
  // Positives (static or person) and negatives (free) per pair code, over every band.
  std::vector<double> pos(kLevels * kLevels, 0.0), neg(kLevels * kLevels, 0.0);
  for (const auto& band : counts[3].n)
    for (int c = 0; c < kLevels * kLevels; ++c) {
      neg[static_cast<std::size_t>(c)] += static_cast<double>(band[0][static_cast<std::size_t>(c)]);
      for (int t = 1; t < ce::kTruthCount; ++t)
        pos[static_cast<std::size_t>(c)] +=
            static_cast<double>(band[static_cast<std::size_t>(t)][static_cast<std::size_t>(c)]);
    }
  auto ap = [&](const ce::OccupancyCounts& c) {
    return ce::occupancy_metrics(c, ce::OccupancySplit::All, -1, ex.eval.cell, frames).ap.value_or(0.0);
  };
  auto exact = [&](std::size_t v) { return ap(counts[v]); };
  const double a_q = ap(ranked(counts[3], [](int c) { return static_cast<double>(c / kLevels); }));
  const double b_q = ap(ranked(counts[3], [](int c) { return static_cast<double>(c % kLevels); }));
  const double bayes = ap(ranked(counts[3], [&](int c) {
    const double n = pos[static_cast<std::size_t>(c)] + neg[static_cast<std::size_t>(c)];
    return n > 0.0 ? pos[static_cast<std::size_t>(c)] / n : 0.0;
  }));
  std::printf("# %s, %s, %lld frames: hidden-space AP of combinations of full and lidar_only\n\n",
              ex.scenario.name.c_str(), opt.seed_range().c_str(), static_cast<long long>(frames));
  std::printf(
      "| full | lidar_only | combined (max) | full, %d levels | lidar_only, %d levels | best ranking of "
      "the %d level pairs (in-sample bound) |\n",
      kLevels, kLevels, kLevels * kLevels);
  std::printf("|---:|---:|---:|---:|---:|---:|\n");
  std::printf("| %.4f | %.4f | %.4f | %.4f | %.4f | %.4f |\n", exact(0), exact(1), exact(2), a_q, b_q, bayes);
  return 0;
}
