// crowdsight-diag-ceiling: where between the ceiling of people-as-sensors and the full predictor is the
// hidden-space AP lost? (issue 11)
//
//   crowdsight-diag-ceiling SCENARIO [--seeds N] [--first-seed S] [--set KEY=VALUE ...]
//
// Scores (eval/README.md section 10) the `reaction_oracle` ceiling — every entity a tracked person swerved
// from in the last window_s, drawn exactly, static obstacles remembered — and the same oracle restricted to
// the swerves of people the scenario's predictor made estimates from in that window: estimates at all
// (`Predictor::diagnostics().raw`: the trigger fired and the swerve was not explained as a recovery turn or
// a visible cause), and estimates that survived clearing, visible space and the own shadow (`kept`) — the
// latter also with the predictor's memory instead of a perfect one (a static obstacle held retention_s
// after the last such swerve, as fusion holds an obstacle after its last support, or for good with
// retain_until_cleared), and then with only the
// part of an obstacle a point prediction could claim (its cells within correct_radius of its cell nearest
// to the witness: a whole obstacle is more than any footprint covers), and that last picture translated by
// 0.1, 0.2 and 0.3 m (ReactionOracle::Def::displacement_m: what a placement error of that size costs, to set
// beside the estimates' own errors, crowdsight-diag-geometry), crisp and as the posterior of a reader that
// knows the size of its error but not its direction (Def::ring_directions). Beside
// them the batch's own `full`, `lidar_only` and `reaction_oracle` from the same seeds (eval::SeedEvaluator),
// and a check that this tool's unrestricted oracle and its own drawing of the predictor score exactly the
// batch's (exit 1 otherwise); the predictor's costmap and the memory also as scored before seed format 6,
// crediting a hidden person's cells with the obstacles their own swerve supports and with the memory's
// trail of them (eval/README.md section 10, own evidence): how much of the old AP that was; and the
// predictor's costmap without the obstacles it draws that are Incorrect at the frame (eval/README.md
// section 3, location reading): what its wrong marks cost; and without those that are Self (on a
// supporting person, in view or not). The gaps
// say what is lost at the trigger, at clearing, and in where the estimates land (fusion, corroboration,
// the costmap). A measurement tool, not part of the protocol.
#include <crowdsight/eval/baseline.hpp>
#include <crowdsight/eval/batch.hpp>
#include <crowdsight/eval/classify.hpp>
#include <crowdsight/eval/experiment.hpp>
#include <crowdsight/eval/occupancy.hpp>
#include <crowdsight/eval/reaction_oracle.hpp>
#include <crowdsight/predictor/predictor.hpp>
#include <crowdsight/sim/episode.hpp>

#include "diag_options.hpp"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cstdio>
#include <limits>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace ce = crowdsight::eval;
namespace cp = crowdsight::predictor;
namespace cs = crowdsight::sim;

namespace {

constexpr double kDisplacements[] = {0.1, 0.2, 0.3};  // m
constexpr int kDisplaced = sizeof(kDisplacements) / sizeof(kDisplacements[0]);
constexpr int kRingDirections = 16;
enum Level {
  Ceiling,
  Estimated,
  Kept,
  KeptRetention,
  KeptContact,
  kLevels = KeptContact + 1 + 2 * kDisplaced
};
constexpr const char* kLevelNames[KeptContact + 1] = {
    "ceiling: every swerve of a tracked person (reaction_oracle)",
    "... of people the predictor made estimates from (trigger, recovery, visible cause passed)",
    "... of people with estimates kept (clearing, visible space, own shadow passed)",
    "... the same, static obstacles held as the predictor holds them (retention_s after their last such "
    "swerve, or for good with retain_until_cleared)",
    "... the same, of an obstacle only the cells within correct_radius of its cell nearest to the witness"};

/// Per person id: 1 if `t` is less than window_s after their last estimate of this kind.
void mark_recent(std::vector<double>& last, const std::vector<cp::Estimate>& estimates, double time,
                 double window, std::vector<char>& out) {
  for (const auto& e : estimates) {
    if (e.source_track < 0) continue;
    const auto id = static_cast<std::size_t>(e.source_track);
    if (last.size() <= id) last.resize(id + 1, -1e300);
    last[id] = time;
  }
  out.assign(last.size(), 0);
  for (std::size_t i = 0; i < last.size(); ++i) out[i] = time - last[i] < window ? 1 : 0;
  if (out.empty()) out.push_back(0);  // an empty filter would mean "everyone"
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "Where is the hidden-space AP lost between the ceiling and the predictor? (a measurement tool, "
      "issue 11)"};
  crowdsight::diag::ScenarioOptions opt;
  crowdsight::diag::add_scenario_options(app, opt, "scenario YAML", "number of seeds");
  const auto loaded = crowdsight::diag::start(app, argc, argv, opt);
  if (const int* rc = std::get_if<int>(&loaded)) return *rc;
  const ce::Experiment& ex = std::get<ce::Experiment>(loaded);
  // Only the batch variants this tool reports, as the batch defines them (full first).
  const auto selected = crowdsight::diag::batch_variants(ex, {"full", "lidar_only", "reaction_oracle"},
                                                         "crowdsight-diag-ceiling");
  if (!selected) return 1;
  const std::vector<ce::Variant>& variants = *selected;
  const std::size_t full = 0, memory = 1, oracle = 2;
  std::vector<ce::OccupancyCounts> counts(kLevels, ce::OccupancyCounts(ce::band_count(ex.eval)));
  std::vector<ce::OccupancyCounts> batch(variants.size(), ce::OccupancyCounts(ce::band_count(ex.eval)));
  ce::OccupancyCounts own_full(ce::band_count(ex.eval)), credited(ce::band_count(ex.eval)),
      filtered(ce::band_count(ex.eval)), not_self(ce::band_count(ex.eval)),
      memory_credited(ce::band_count(ex.eval));
  std::int64_t frames = 0;
  for (int k = 0; k < opt.seeds; ++k) {
    cs::Episode episode(ex.scenario, opt.seed(k));
    const auto& obstacles = episode.world().obstacles();
    ce::SeedEvaluator ev(ex.scenario, obstacles, variants, ex.eval, opt.seed(k));
    cp::Predictor predictor(ex.predictor);  // the same definition as `full`: the same estimates
    std::vector<ce::ReactionOracle> oracles;
    ce::ReactionOracle::Def def{.window_s = ex.predictor.window_s};
    for (int l = 0; l < KeptRetention; ++l) oracles.emplace_back(obstacles, ex.eval, def);
    def.memory = ce::ReactionOracle::Memory::Window;
    // The predictor's memory: retention_s after the last support, or for good (retain_until_cleared; the
    // oracle's contacts are never seen free, as its obstacles are hidden).
    def.static_hold_s = ex.predictor.retain_until_cleared ? std::numeric_limits<double>::infinity()
                                                          : ex.predictor.retention_s;
    oracles.emplace_back(obstacles, ex.eval, def);
    def.contact_radius_m = ex.eval.correct_radius;
    oracles.emplace_back(obstacles, ex.eval, def);
    for (const int ring : {0, kRingDirections})
      for (const double d : kDisplacements) {
        def.displacement_m = d;
        def.ring_directions = ring;
        oracles.emplace_back(obstacles, ex.eval, def);
      }
    ce::HiddenGrid grid(ex.eval);
    cp::Costmap drawn;
    std::vector<cp::Prediction> right, cross;
    std::vector<ce::PersonScores> own;
    std::vector<std::uint8_t> fair;
    ce::LidarMemoryBaseline memory_map(ex.scenario.bounds, ex.scenario.lidar.range_max);
    std::vector<double> last_raw, last_kept;
    std::vector<char> raw_filter, kept_filter;
    std::vector<std::uint8_t> scores;
    cs::Frame f;
    while (episode.next(f)) {
      ++frames;
      ev.add_frame(f);
      predictor.update(f.time, f.robot, f.tracks, f.lidar.scan);
      const auto& d = predictor.diagnostics();
      mark_recent(last_raw, d.raw, f.time, ex.predictor.window_s, raw_filter);
      mark_recent(last_kept, d.kept, f.time, ex.predictor.window_s, kept_filter);
      grid.build(f, obstacles);
      for (int l = 0; l < kLevels; ++l) {
        const std::span<const char> filter = l == Ceiling     ? std::span<const char>()
                                             : l == Estimated ? std::span<const char>(raw_filter)
                                                              : std::span<const char>(kept_filter);
        oracles[static_cast<std::size_t>(l)].update(f, filter);
        oracles[static_cast<std::size_t>(l)].scores(grid.window(), f, scores);
        grid.accumulate(scores, counts[static_cast<std::size_t>(l)]);
      }
      // The predictor's costmap as the batch scores it (each hidden person's cells without the obstacles
      // their own swerve supports, eval/README.md 10), as drawn (crediting those), and the same without
      // its Incorrect and without its Self obstacles, each scored by the batch's rule.
      const cp::CostmapDef style = ce::styled_window(grid.window(), ex.costmap);
      const auto& all = predictor.candidates();  // rasterize skips unconfirmed ones unless style asks
      const auto hidden = ce::hidden_people(f, 0.0);
      auto score_fair = [&](const std::vector<cp::Prediction>& list, ce::OccupancyCounts& out) {
        cp::rasterize_into(list, style, drawn);
        ce::own_excluded_costmaps(list, style, hidden, own);
        grid.exclude_own(drawn.cells, f, own, fair);
        grid.accumulate(fair, out);
      };
      score_fair(all, own_full);
      grid.accumulate(drawn.cells, credited);  // score_fair left `all` drawn: the costmap as drawn
      right.clear();
      cross.clear();
      for (const auto& p : all) {
        const ce::PredClass cls = ce::score_prediction(f, obstacles, p, ex.eval).cls_location;
        if (cls != ce::PredClass::Incorrect) right.push_back(p);
        if (cls != ce::PredClass::Self) cross.push_back(p);
      }
      score_fair(right, filtered);
      score_fair(cross, not_self);
      // The memory as scored before seed format 6: its trail of a hidden person credited.
      memory_map.update(f.time, f.robot, f.lidar.scan);            // no hit labels: nothing is attributed
      memory_map.scores(grid.window(), f.time, scores, -1, true);  // as the batch, past returns only
      grid.accumulate(scores, memory_credited);
    }
    const ce::SeedResult r = ev.finish();
    for (std::size_t v = 0; v < variants.size(); ++v) batch[v].merge(r.stats[v].occupancy);
  }
  if (counts[Ceiling] != batch[oracle] || own_full != batch[full]) {
    std::fprintf(stderr,
                 "crowdsight-diag-ceiling: this tool's ceiling or costmap differs from the batch's "
                 "reaction_oracle or full\n");
    return 1;
  }
  auto metrics = [&](const ce::OccupancyCounts& c, ce::OccupancySplit s) {
    return ce::occupancy_metrics(c, s, -1, ex.eval.cell, frames).ap.value_or(0.0);
  };
  const double m = metrics(batch[memory], ce::OccupancySplit::All);
  const double top = metrics(counts[Ceiling], ce::OccupancySplit::All);
  std::printf("# %s, %s, %lld frames: hidden-space AP (eval/README.md 10)\n\n", ex.scenario.name.c_str(),
              opt.seed_range().c_str(), static_cast<long long>(frames));
  std::printf("| what | AP | AP static | AP people | share of the ceiling's margin over the memory |\n");
  std::printf("|---|---:|---:|---:|---:|\n");
  auto row = [&](const char* name, const ce::OccupancyCounts& c) {
    const double ap = metrics(c, ce::OccupancySplit::All);
    std::printf("| %s | %.4f | %.4f | %.4f | %.1f %% |\n", name, ap, metrics(c, ce::OccupancySplit::Static),
                metrics(c, ce::OccupancySplit::People), top > m ? 100.0 * (ap - m) / (top - m) : 0.0);
  };
  for (int l = 0; l < kLevels; ++l) {
    char name[128];
    if (l > KeptContact + kDisplaced)
      std::snprintf(name, sizeof name,
                    "... the same, displaced %.1f m, drawn as the reader's posterior (%d directions)",
                    kDisplacements[l - KeptContact - 1 - kDisplaced], kRingDirections);
    else if (l > KeptContact)
      std::snprintf(name, sizeof name, "... the same, displaced %.1f m", kDisplacements[l - KeptContact - 1]);
    row(l > KeptContact ? name : kLevelNames[l], counts[static_cast<std::size_t>(l)]);
  }
  row("the predictor's costmap (full)", batch[full]);
  row("... crediting a hidden person's cells with the obstacles their own swerve supports (before seed "
      "format 6)",
      credited);
  row("... without the obstacles it draws that are Incorrect at the frame (an oracle filter)", filtered);
  row("... without the obstacles it draws that are Self at the frame (on a supporter, in view or not)",
      not_self);
  row("the LiDAR memory (lidar_only)", batch[memory]);
  row("... crediting a hidden person's cells with its cells their own returns last hit (before seed format "
      "6)",
      memory_credited);
  return 0;
}
