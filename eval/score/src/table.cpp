#include <crowdsight/eval/baseline.hpp>
#include <crowdsight/eval/counted.hpp>
#include <crowdsight/eval/table.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>

namespace crowdsight::eval {

namespace {

std::string f1(std::optional<double> v) {
  if (!v) return "–";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f", *v);
  return buf;
}

std::string signed1(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%+.1f", v);
  return buf;
}

std::string f3(std::optional<double> v) {
  if (!v) return "–";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", *v);
  return buf;
}

}  // namespace

bool paper_comparable(const RunInfo& info) {
  // The paper's columns only for the paper's scenario (by name or file) and bands: six of 0.5 m up to 3 m.
  return is_paper_scenario(info) && band_count(info.eval) == static_cast<int>(kPaperTable.size()) &&
         std::abs(info.eval.band_width - 0.5) < 1e-9 && std::abs(info.eval.max_range - 3.0) < 1e-9;
}

std::string paper_count_phrase(const TableCounts& t, const std::string& within) {
  const std::int64_t n = t.in_range_paper(), self = t.self();
  return counted(n, "prediction", "predictions") + " within " + within + " (first confirmation; " +
         counted(self, "more was", "more were") + " Self, left out)";
}

std::string band_table_markdown(const TableCounts& t, const EvalDef& def) {
  std::string s = "| Distance (m) | n |";
  for (int c = 0; c < kClassCount; ++c) s += std::string(" ") + std::string(kClassNames[c]) + " % (count) |";
  s += "\n|---|---:|";
  for (int c = 0; c < kClassCount; ++c) s += "---:|";
  s += "\n";
  auto row = [&](const std::string& label, std::int64_t n, auto&& pct, auto&& count) {
    s += "| " + label + " | " + std::to_string(n) + " |";
    for (int c = 0; c < kClassCount; ++c)
      s += " " + f1(pct(static_cast<PredClass>(c))) + " (" + std::to_string(count(c)) + ") |";
    s += "\n";
  };
  for (int b = 0; b < t.bands(); ++b)
    row(
        band_label(b, def), t.band_total(b), [&](PredClass c) { return t.pct(b, c); },
        [&](int c) { return t.counts[static_cast<std::size_t>(b)][c]; });
  row(
      "all 0–" + f1(def.max_range), t.in_range(), [&](PredClass c) { return t.overall_pct(c); },
      [&](int c) { return t.in_range_class(static_cast<PredClass>(c)); });
  return s;
}

std::string paper_table_markdown(const TableCounts& t, const TableCounts& strict, const EvalDef& def,
                                 bool paper) {
  const bool with_paper = paper && t.bands() == static_cast<int>(kPaperTable.size());
  constexpr std::array<PredClass, 4> cls{PredClass::Agent, PredClass::Obstacle, PredClass::Incorrect,
                                         PredClass::Unseen};
  std::string s = "| Distance (m) | n |";
  for (const char* c : {"Agent", "Obstacle", "Incorrect", "Unseen"}) {
    s += std::string(" ") + c + " % (count) |";
    if (with_paper) s += " paper | Δ |";
  }
  s += " Self (excluded) | Unseen, strict % |\n|---|---:|";
  for (std::size_t c = 0; c < cls.size(); ++c) s += with_paper ? "---:|---:|---:|" : "---:|";
  s += "---:|---:|\n";
  for (int b = 0; b < t.bands(); ++b) {
    s += "| " + band_label(b, def) + " | " + std::to_string(t.band_total_paper(b)) + " |";
    for (std::size_t c = 0; c < cls.size(); ++c) {
      const auto pct = t.pct_paper(b, cls[c]);
      s += " " + f1(pct) + " (" +
           std::to_string(t.counts[static_cast<std::size_t>(b)][static_cast<int>(cls[c])]) + ") |";
      if (with_paper) {
        const double p = kPaperTable[static_cast<std::size_t>(b)][c];
        char buf[32];
        std::snprintf(buf, sizeof buf, "%.1f", p);
        s += std::string(" ") + buf + " | " + (pct ? signed1(*pct - p) : "–") + " |";
      }
    }
    s += " " + std::to_string(t.counts[static_cast<std::size_t>(b)][static_cast<int>(PredClass::Self)]) +
         " | " + f1(strict.pct_paper(b, PredClass::Unseen)) + " |\n";
  }
  s += "| all 0–" + f1(def.max_range) + " | " + std::to_string(t.in_range_paper()) + " |";
  for (auto c : cls) {
    s += " " + f1(t.overall_pct_paper(c)) + " (" + std::to_string(t.in_range_class(c)) + ") |";
    if (with_paper) s += " | |";
  }
  s += " " + std::to_string(t.self()) + " | " + f1(strict.overall_pct_paper(PredClass::Unseen)) + " |\n";
  return s;
}

namespace {

std::string ci_text(const Benchmark& b, const std::string& key, int digits) {
  for (const auto& [k, v] : b.ci95)
    if (k == key && v) {
      char buf[64];
      std::snprintf(buf, sizeof buf, "[%.*f–%.*f]", digits, (*v)[0], digits, (*v)[1]);
      return buf;
    }
  return "";
}

std::string f4(std::optional<double> v) {
  if (!v) return "–";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4f", *v);
  return buf;
}

}  // namespace

std::string occupancy_markdown(const Aggregate& a, const RunInfo& info) {
  const Benchmark& b = a.benchmark(info.eval);
  char buf[256];
  std::snprintf(
      buf, sizeof buf,
      "Cells of %.2f m within %.1f m that the LiDAR cannot see (inside visible entities left out); "
      "score = the costmap byte; threshold cost ≥ %d; LiDAR memory forgets after %.0f s; budget for "
      "matched recall = full's false-alarm area, %.4f m² per frame.\n\n",
      info.eval.cell, info.eval.max_range, kOccupancyThreshold, LidarMemoryDef{}.forget_s, b.budget_m2);
  std::string s = buf;
  s += "| variant | AP [95 % CI] | AUROC | Brier | precision | recall | false alarm (m²/frame) | AP static | "
       "AP "
       "people | recall at matched budget [95 % CI] | never-seen obstacles at matched budget |\n"
       "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const auto& o : b.occupancy) {
    std::snprintf(buf, sizeof buf, "%.4f", o.all.false_alarm_m2);
    s += "| " + o.variant + " | " + f4(o.all.ap) + " " + ci_text(b, "ap_" + o.variant, 4) + " | " +
         f3(o.all.auroc) + " | " + f4(o.all.brier) + " | " + f3(o.all.precision) + " | " + f3(o.all.recall) +
         " | " + buf + " | " + f4(o.statics.ap) + " | " + f4(o.people.ap) + " | " + f3(o.recall_matched) +
         " " + ci_text(b, "hidden_recall_matched_" + o.variant, 3) + " | " + f3(o.recall_matched_obstacles) +
         " |\n";
  }
  return s;
}

bool is_paper_scenario(const RunInfo& info) {
  const std::filesystem::path p(info.scenario_path);
  return info.scenario_name == "paper" ||
         (p.stem() == "paper" && (p.extension() == ".yaml" || p.extension() == ".yml"));
}

namespace {
/// " with `--set a=b`, `--set c=d`" for the overrides a run applied ("" for none): the numbers are not
/// those of the file as written.
std::string with_overrides(const RunInfo& info) {
  std::string with;
  for (const auto& kv : info.set) with += (with.empty() ? " with `--set " : ", `--set ") + kv + "`";
  return with;
}
}  // namespace

std::string table_markdown(const Aggregate& a, const RunInfo& info) {
  std::string s = "# Table 1 (protocol v2): predictions by distance from the robot\n\n";
  const std::uint64_t last =
      info.first_seed + static_cast<std::uint64_t>(std::max<std::int64_t>(a.seeds, 1)) - 1;
  s += "Scenario `" + info.scenario_path + "`" + with_overrides(info) +
       (a.seeds == 1 ? ", seed " + std::to_string(info.first_seed)
                     : ", seeds " + std::to_string(info.first_seed) + "–" + std::to_string(last)) +
       " (" + counted(a.seeds, "seed", "seeds") + ", " + std::to_string(a.frames) +
       " frames). Protocol: eval/README.md (sections 3, 10-14). Self (a prediction on the very person whose "
       "swerve produced it) is excluded from the percentages, as the paper counts only cross-agent "
       "predictions; "
       "Unseen is the location reading (the prediction lies where the LiDAR cannot see), the strict reading "
       "(the nearest entity is wholly hidden) beside it. Rows sum to 100 %";
  const bool paper = paper_comparable(info);
  s += paper ? "; Δ = ours − paper (percentage points).\n\n"
             : ". Not the paper's setup (scenarios/paper.yaml with its six 0.5 m bands), so no paper "
               "columns.\n\n";
  if (a.stats.empty()) return s + "No results.\n";
  const auto& full = a.stats[0];
  const Benchmark& b = a.benchmark(info.eval);
  s += "## Once per fused obstacle, at first confirmation (the paper's counting";
  s += paper ? "; paper n = " + std::to_string(kPaperPredictions) + ")\n\n" : ")\n\n";
  s += "How often the predictor's decisions are right when it makes them.\n\n";
  s += paper_table_markdown(full.table_location[0], full.table[0], info.eval, paper);
  s += "\nIncorrect " + f1(full.table_location[0].overall_pct_paper(PredClass::Incorrect)) + " % " +
       ci_text(b, "incorrect_pct", 1) + ", Unseen " +
       f1(full.table_location[0].overall_pct_paper(PredClass::Unseen)) + " % " + ci_text(b, "unseen_pct", 1) +
       " (95 % bootstrap CIs over seeds). Beyond " + f1(info.eval.max_range) +
       " m (not in the table): " + std::to_string(full.table[0].beyond()) + ". Mean error (m): agent " +
       f3(full.table[0].mean_error(PredClass::Agent)) + ", obstacle " +
       f3(full.table[0].mean_error(PredClass::Obstacle)) + ", unseen (strict) " +
       f3(full.table[0].mean_error(PredClass::Unseen)) + ".\n\n";
  s += "## Every frame (what a planner sees at any moment)\n\n";
  s += "A wrong obstacle that lives 5 s counts 50 times: this is the rate of wrong marks in the costmap a "
       "planner is handed.\n\n";
  s += paper_table_markdown(full.table_location[1], full.table[1], info.eval, paper);
  s += "\nIncorrect " + f1(full.table_location[1].overall_pct_paper(PredClass::Incorrect)) + " % " +
       ci_text(b, "per_frame_incorrect_pct", 1) + ", Unseen " +
       f1(full.table_location[1].overall_pct_paper(PredClass::Unseen)) + " % " +
       ci_text(b, "per_frame_unseen_pct", 1) + ". Beyond range: " + std::to_string(full.table[1].beyond()) +
       ".\n\n";
  s += "## Occupancy of the hidden space (the fair comparison, section 10)\n\n";
  s += occupancy_markdown(a, info);
  const auto& r = full.recall;
  s += "\n## Hidden entities\n\nRecall " + f3(r.recall()) + " " + ci_text(b, "hidden_recall", 3) + " (" +
       std::to_string(r.recalled) + " of " + std::to_string(r.eligible) +
       " hidden intervals a tracked person reacted to). Static obstacles never seen before: " +
       f3(r.recall_obstacles()) + " (" + std::to_string(r.recalled_obstacles) + " of " +
       std::to_string(r.eligible_obstacles) + "); people: " + f3(r.recall_people()) + ".\n\n";
  s += "Lead time against the LiDAR: median " + f3(quantile(r.lead_times, 0.5)) + " s over " +
       std::to_string(r.lead_times.size()) + " sighted (" + std::to_string(r.censored) +
       " recalled but never sighted); the sighted intervals themselves last median " +
       f3(b.interval_s.median) + " s (p90 " + f3(b.interval_s.p90) +
       " s), so the lead time is mostly the interval's length (section 12).";
  if (auto it = b.lead_vs_lidar_only.find(a.variants[0]); it != b.lead_vs_lidar_only.end()) {
    s += " Against the LiDAR's memory: median " + f3(it->second.median) + " s, mean " + f3(it->second.mean) +
         " s earlier (p90 " + f3(it->second.p90) + " s) over " + std::to_string(it->second.count) +
         " recalled intervals";
    const auto open = b.lead_vs_lidar_only_open.find(a.variants[0]);
    if (open != b.lead_vs_lidar_only_open.end() && open->second > 0)
      s +=
          "; " + std::to_string(open->second) +
          " of them were never sighted and never in the memory, so theirs runs to the interval's last hidden "
          "frame (the episode's end): a count of what the memory missed, not a lead (section 12)";
    s += ".";
  }
  s += "\n";
  return s;
}

std::string ablations_markdown(const Aggregate& a, const RunInfo& info) {
  std::string s =
      "# Ablations\n\nSame simulated frames for every variant (eval/README.md section 1). "
      "`first` = once per fused obstacle, `frame` = every frame.\n\n";
  s += "Percentages: Self excluded, location reading (table.md). AP: occupancy of the hidden space "
       "(eval/README.md section 10).\n\n";
  if (!info.set.empty())  // every variant starts from the scenario as overridden, `full` included
    s += "Scenario `" + info.scenario_path + "`" + with_overrides(info) +
         ": `full` is the predictor these settings give.\n\n";
  s += "| variant | n first | Self first | incorrect % | unseen % | n frame | incorrect % frame | "
       "hidden-space AP | "
       "hidden recall | recalled / eligible | obstacles recall | people recall | lead time median (s) |\n"
       "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  const Benchmark& bench = a.benchmark(info.eval);
  for (std::size_t v = 0; v < a.variants.size(); ++v) {
    const auto& st = a.stats[v];
    const auto& lf = st.table_location[0];
    const auto& lt = st.table_location[1];
    const auto* occ = bench.find(a.variants[v]);
    s += "| " + a.variants[v] + " | " + std::to_string(lf.in_range_paper()) + " | " +
         std::to_string(lf.self()) + " | " + f1(lf.overall_pct_paper(PredClass::Incorrect)) + " | " +
         f1(lf.overall_pct_paper(PredClass::Unseen)) + " | " + std::to_string(lt.in_range_paper()) + " | " +
         f1(lt.overall_pct_paper(PredClass::Incorrect)) + " | " + (occ ? f3(occ->all.ap) : "–") + " | " +
         f3(st.recall.recall()) + " | " + std::to_string(st.recall.recalled) + " / " +
         std::to_string(st.recall.eligible) + " | " + f3(st.recall.recall_obstacles()) + " | " +
         f3(st.recall.recall_people()) + " | " + f3(quantile(st.recall.lead_times, 0.5)) + " |\n";
  }
  for (std::size_t v = 0; v < a.variants.size(); ++v) {
    s += "\n## " + a.variants[v] + "\n\nFirst confirmation (Self excluded, location reading):\n\n" +
         paper_table_markdown(a.stats[v].table_location[0], a.stats[v].table[0], info.eval, false);
    s += "\nEvery frame:\n\n" +
         paper_table_markdown(a.stats[v].table_location[1], a.stats[v].table[1], info.eval, false);
  }
  return s;
}

}  // namespace crowdsight::eval
