#include <crowdsight/eval/summary.hpp>

#include <crowdsight/eval/baseline.hpp>

#include "navigation_json.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

namespace crowdsight::eval {

int cost_bin(double cost) {
  if (!(cost >= 0.0)) return 0;
  return std::clamp(static_cast<int>(std::floor(cost * kCostBins)), 0, kCostBins - 1);
}

void Aggregate::add_seed(const SeedResult& r, const EvalDef& def) {
  if (variants.empty()) {
    variants = r.variants;
    for (std::size_t i = 0; i < r.variants.size(); ++i) stats.emplace_back(band_count(def));
  }
  for (std::size_t v = 0; v < stats.size() && v < r.stats.size(); ++v) stats[v].merge(r.stats[v]);
  frames += r.frames;
  ++seeds;
  per_seed.push_back(SeedCompact::of(r));
  benchmark_.reset();
  for (const auto& x : r.records) {
    if (x.band >= band_count(def)) continue;
    const auto m = static_cast<std::size_t>(x.sampling), c = static_cast<std::size_t>(x.cls);
    const auto b = static_cast<std::size_t>(cost_bin(x.cost));
    ++bin_count[m][c][b];
    bin_error[m][c][b] += x.error;
  }
}

const Benchmark& Aggregate::benchmark(const EvalDef& def) const {
  if (!benchmark_) benchmark_ = compute_benchmark(variants, stats, per_seed, frames, def);
  return *benchmark_;
}

namespace {

using Json = nlohmann::ordered_json;

/// A number as the summary prints it: rounded to `digits` decimals (the text a reader sees is the
/// shortest decimal that round-trips, i.e. "12.5", "3.0", "0.715"), null when not finite.
Json num(double v, int digits = 4) {
  if (!std::isfinite(v)) return nullptr;
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  const double r = std::strtod(buf, nullptr);
  return r == 0.0 ? 0.0 : r;  // no "-0.0"
}
Json num(std::optional<double> v, int digits = 4) {
  return v ? num(*v, digits) : Json(nullptr);
}
Json num(std::int64_t v) {
  return v;
}

Json bands_json(const TableCounts& t, const EvalDef& def) {
  Json a = Json::array();
  for (int b = 0; b < t.bands(); ++b) {
    Json o{{"min_m", num(b * def.band_width, 2)},
           {"max_m", num(std::min((b + 1) * def.band_width, def.max_range), 2)},
           {"count", num(t.band_total(b))}};
    for (int c = 0; c < kClassCount; ++c)
      o[std::string(kClassNames[c]) + "_pct"] = num(t.pct(b, static_cast<PredClass>(c)), 2);
    for (int c = 0; c < kClassCount; ++c)
      o[std::string(kClassNames[c])] = num(t.counts[static_cast<std::size_t>(b)][c]);
    a.push_back(std::move(o));
  }
  return a;
}

Json mean_errors_json(const TableCounts& t) {
  return Json{{"agent", num(t.mean_error(PredClass::Agent))},
              {"obstacle", num(t.mean_error(PredClass::Obstacle))},
              {"unseen", num(t.mean_error(PredClass::Unseen))},
              {"incorrect", num(t.mean_error(PredClass::Incorrect))}};
}

Json table_json(const TableCounts& t, const EvalDef& def, std::int64_t frames) {
  Json o{{"predictions", num(t.in_range())},
         {"beyond_range", num(t.beyond())},
         {"obstacle_self", num(t.self())}};
  if (frames > 0) o["per_frame"] = num(static_cast<double>(t.in_range()) / static_cast<double>(frames), 4);
  o["incorrect_pct"] = num(t.overall_pct(PredClass::Incorrect), 2);
  o["unseen_pct"] = num(t.overall_pct(PredClass::Unseen), 2);
  o["mean_error_m"] = mean_errors_json(t);
  o["bands"] = bands_json(t, def);
  return o;
}

Json lead_json(const RecallStats& r) {
  const auto& l = r.lead_times;
  Json o{{"count", num(static_cast<std::int64_t>(l.size()))}, {"censored", num(r.censored)}};
  double mean = 0.0;
  for (double v : l) mean += v;
  o["mean"] = l.empty() ? Json(nullptr) : num(mean / static_cast<double>(l.size()), 3);
  for (auto [name, q] : {std::pair{"p10", 0.1}, {"p25", 0.25}, {"median", 0.5}, {"p75", 0.75}, {"p90", 0.9}})
    o[name] = num(quantile(l, q), 3);
  // histogram in 0.5 s bins up to the largest lead time
  double mx = 0.0;
  for (double v : l) mx = std::max(mx, v);
  const int nbins = l.empty() ? 0 : static_cast<int>(std::floor(mx / 0.5)) + 1;
  std::vector<std::int64_t> h(static_cast<std::size_t>(nbins), 0);
  for (double v : l)
    ++h[static_cast<std::size_t>(std::clamp(static_cast<int>(std::floor(v / 0.5)), 0, nbins - 1))];
  Json hist = Json::array();
  for (int i = 0; i < nbins; ++i)
    hist.push_back(Json{{"min_s", num(i * 0.5, 1)},
                        {"max_s", num((i + 1) * 0.5, 1)},
                        {"count", num(h[static_cast<std::size_t>(i)])}});
  o["histogram"] = std::move(hist);
  return o;
}

Json opt(const std::optional<std::array<double, 2>>& ci, int digits) {
  if (!ci) return nullptr;
  return Json::array({num((*ci)[0], digits), num((*ci)[1], digits)});
}

Json occupancy_json(const OccupancyMetrics& m) {
  return Json{{"ap", num(m.ap)},
              {"auroc", num(m.auroc)},
              {"brier", num(m.brier, 6)},
              {"precision", num(m.precision)},
              {"recall", num(m.recall)},
              {"false_alarm_m2", num(m.false_alarm_m2, 5)},
              {"positives", num(m.positives)},
              {"negatives", num(m.negatives)}};
}

Json quantiles_json(const Quantiles& q) {
  return Json{{"count", num(q.count)}, {"mean", num(q.mean, 3)},     {"p10", num(q.p10, 3)},
              {"p25", num(q.p25, 3)},  {"median", num(q.median, 3)}, {"p75", num(q.p75, 3)},
              {"p90", num(q.p90, 3)}};
}

/// The paper comparison of one table (Self excluded, headline reading), plus the strict Unseen.
Json paper_json(const TableCounts& t, const TableCounts& strict, const EvalDef& def) {
  Json o{{"predictions", num(t.in_range_paper())},
         {"self", num(t.self())},
         {"incorrect_pct", num(t.overall_pct_paper(PredClass::Incorrect), 2)},
         {"unseen_pct", num(t.overall_pct_paper(PredClass::Unseen), 2)},
         {"unseen_strict_pct", num(strict.overall_pct_paper(PredClass::Unseen), 2)},
         {"reading", std::string(kReadingNames[static_cast<int>(kHeadlineReading)])}};
  Json bands = Json::array();
  for (int b = 0; b < t.bands(); ++b) {
    Json x{{"min_m", num(b * def.band_width, 2)},
           {"max_m", num(std::min((b + 1) * def.band_width, def.max_range), 2)},
           {"count", num(t.band_total_paper(b))},
           {"self", num(t.counts[static_cast<std::size_t>(b)][static_cast<std::size_t>(PredClass::Self)])}};
    for (auto c : {PredClass::Agent, PredClass::Obstacle, PredClass::Incorrect, PredClass::Unseen}) {
      x[std::string(kClassNames[static_cast<int>(c)]) + "_pct"] = num(t.pct_paper(b, c), 2);
      x[std::string(kClassNames[static_cast<int>(c)])] =  // counts: exact shares for a reader (the report)
          num(t.counts[static_cast<std::size_t>(b)][static_cast<std::size_t>(c)]);
    }
    x["unseen_strict_pct"] = num(strict.pct_paper(b, PredClass::Unseen), 2);
    bands.push_back(std::move(x));
  }
  o["bands"] = std::move(bands);
  return o;
}

void add_benchmark(Json& s, const Aggregate& a, const EvalDef& def) {
  if (a.stats.empty()) return;
  const auto& full = a.stats[0];
  const Benchmark& b = a.benchmark(def);
  s["self_predictions"] = num(full.table_location[0].self());
  s["paper_table"] = paper_json(full.table_location[0], full.table[0], def);
  s["per_frame"] = paper_json(full.table_location[1], full.table[1], def);
  Json occ = Json::object();
  for (const auto& o : b.occupancy) {
    Json x = occupancy_json(o.all);
    x["static"] = occupancy_json(o.statics);
    x["people"] = occupancy_json(o.people);
    Json bands = Json::array();
    for (const auto& m : o.bands) bands.push_back(occupancy_json(m));
    x["bands"] = std::move(bands);
    occ[o.variant] = std::move(x);
  }
  s["occupancy"] = std::move(occ);
  s["occupancy_def"] = Json{{"cell_m", num(def.cell)},
                            {"threshold_cost", kOccupancyThreshold},
                            {"lidar_only_forget_s", num(LidarMemoryDef{}.forget_s)},
                            {"budget_m2", num(b.budget_m2, 5)}};
  Json rm = Json::object(), rmo = Json::object(), th = Json::object(), mx = Json::object();
  for (const auto& o : b.occupancy) {
    rm[o.variant] = num(o.recall_matched);
    rmo[o.variant] = num(o.recall_matched_obstacles);
    th[o.variant] = o.matched_threshold;
    mx[o.variant] = num(o.matched_mix);
  }
  s["hidden_recall_matched"] = std::move(rm);
  s["hidden_recall_matched_obstacles"] = std::move(rmo);
  s["matched_threshold"] = std::move(th);
  s["matched_mix"] = std::move(mx);
  Json lead{{"interval_s", quantiles_json(b.interval_s)}};
  Json lv = Json::object(), lvo = Json::object();
  for (const auto& [k, q] : b.lead_vs_lidar_only) lv[k] = quantiles_json(q);
  for (const auto& [k, q] : b.lead_vs_lidar_only_obstacles) lvo[k] = quantiles_json(q);
  lead["lead_vs_lidar_only_s"] = std::move(lv);
  lead["lead_vs_lidar_only_obstacles_s"] = std::move(lvo);
  Json lopen = Json::object();
  for (const auto& [k, n] : b.lead_vs_lidar_only_open) lopen[k] = n;
  lead["lead_vs_lidar_only_open"] = std::move(lopen);
  s["lead_time_v2"] = std::move(lead);
  Json ci = Json::object();
  for (const auto& [k, v] : b.ci95) ci[k] = opt(v, k.find("pct") != std::string::npos ? 2 : 4);
  s["ci95"] = std::move(ci);
}

}  // namespace

std::string summary_json(const Aggregate& a, const RunInfo& info) {
  const EvalDef& def = info.eval;
  const TableCounts empty(band_count(def));
  const TableCounts& head = a.stats.empty() ? empty : a.stats[0].table[0];
  const RecallStats no_recall;
  const RecallStats& rec = a.stats.empty() ? no_recall : a.stats[0].recall;
  Json s;
  s["scenario"] = info.scenario_path;
  s["scenario_name"] = info.scenario_name;
  if (!info.set.empty()) s["set"] = info.set;  // absent without overrides: those summaries are unchanged
  s["first_seed"] = info.first_seed;
  s["seeds"] = num(a.seeds);
  if (info.shard_n > 1) s["shard"] = std::to_string(info.shard_k) + "/" + std::to_string(info.shard_n);
  s["frames"] = num(a.frames);
  s["sampling_mode"] = "first";
  s["predictions"] = num(head.in_range());
  s["beyond_range"] = num(head.beyond());
  s["obstacle_self"] = num(head.self());
  s["bands"] = bands_json(head, def);
  s["incorrect_pct"] = num(head.overall_pct(PredClass::Incorrect), 2);
  s["mean_error_m"] = mean_errors_json(head);
  s["unseen_pct"] = num(head.overall_pct(PredClass::Unseen), 2);
  s["mean_error_unseen_m"] = num(head.mean_error(PredClass::Unseen));
  s["hidden_recall"] = num(rec.recall());
  s["hidden_recall_obstacles"] = num(rec.recall_obstacles());
  s["hidden_recall_people"] = num(rec.recall_people());
  s["hidden"] = Json{{"eligible", num(rec.eligible)},
                     {"recalled", num(rec.recalled)},
                     {"eligible_obstacles", num(rec.eligible_obstacles)},
                     {"recalled_obstacles", num(rec.recalled_obstacles)},
                     {"censored", num(rec.censored)}};
  s["lead_time_s_median"] = num(quantile(rec.lead_times, 0.5), 3);
  s["lead_time_s"] = lead_json(rec);
  Json sampling;
  for (int m = 0; m < 2; ++m)
    sampling[std::string(kSamplingNames[m])] =
        a.stats.empty() ? Json(nullptr) : table_json(a.stats[0].table[m], def, a.frames);
  s["sampling"] = std::move(sampling);
  Json ab = Json::object();
  for (std::size_t v = 1; v < a.variants.size(); ++v) {
    const auto& st = a.stats[v];
    ab[a.variants[v]] = Json{
        {"predictions", num(st.table[0].in_range())},
        {"predictions_frame", num(st.table[1].in_range())},
        {"incorrect_pct", num(st.table[0].overall_pct(PredClass::Incorrect), 2)},
        {"incorrect_pct_frame", num(st.table[1].overall_pct(PredClass::Incorrect), 2)},
        {"unseen_pct", num(st.table[0].overall_pct(PredClass::Unseen), 2)},
        // Counts beside the rounded shares, so a reader can compute exact percentages (issue 15).
        {"incorrect", num(st.table[0].in_range_class(PredClass::Incorrect))},
        {"unseen", num(st.table[0].in_range_class(PredClass::Unseen))},
        {"hidden_recall", num(st.recall.recall())},
        {"hidden_recalled", num(st.recall.recalled)},
        {"hidden_recall_obstacles", num(st.recall.recall_obstacles())},
        {"hidden_recall_people", num(st.recall.recall_people())},
        {"lead_time_s_median", num(quantile(st.recall.lead_times, 0.5), 3)},
        {"mean_error_m", mean_errors_json(st.table[0])},
        {"paper_incorrect_pct", num(st.table_location[0].overall_pct_paper(PredClass::Incorrect), 2)},
        {"paper_unseen_pct", num(st.table_location[0].overall_pct_paper(PredClass::Unseen), 2)},
        {"per_frame_incorrect_pct", num(st.table_location[1].overall_pct_paper(PredClass::Incorrect), 2)},
        {"self_predictions", num(st.table_location[0].self())},
        // The counts behind the three paper-reading shares (Self excluded), so readers print exact shares.
        {"paper_incorrect", num(st.table_location[0].in_range_class(PredClass::Incorrect))},
        {"paper_unseen", num(st.table_location[0].in_range_class(PredClass::Unseen))},
        {"per_frame_predictions", num(st.table_location[1].in_range_paper())},
        {"per_frame_incorrect", num(st.table_location[1].in_range_class(PredClass::Incorrect))}};
  }
  s["ablations"] = std::move(ab);
  add_benchmark(s, a, def);
  s["eval"] = Json{{"person_radius_m", num(def.person_radius)}, {"correct_radius_m", num(def.correct_radius)},
                   {"band_width_m", num(def.band_width)},       {"max_range_m", num(def.max_range)},
                   {"include_boundary", def.include_boundary},  {"cell_m", num(def.cell)}};
  s["config_hash"] = info.config_hash;
  s["result_hash"] = a.result_hash;
  if (info.navigation) s["navigation"] = navigation_object(*info.navigation);  // issue 12
  s["run"] = Json{
      {"wall_time_s", num(info.wall_s, 3)},
      {"jobs", info.jobs},
      {"seeds_run", num(info.seeds_run)},
      {"seeds_reused", num(info.seeds_reused)},
      {"command", info.command_line},
      // Where `scenario` (as given, relative to the working directory then) was: so that
      // `crowdsight report` finds it from anywhere.
      {"scenario_absolute", info.scenario_path.empty()
                                ? std::string()
                                : std::filesystem::absolute(info.scenario_path).lexically_normal().string()}};
  // Paths and command lines are bytes from the user: invalid UTF-8 is replaced rather than thrown.
  return s.dump(2, ' ', false, Json::error_handler_t::replace) + "\n";
}

}  // namespace crowdsight::eval
