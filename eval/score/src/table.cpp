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

std::string band_table_markdown(const TableCounts& t, const EvalDef& def, bool paper) {
  const bool with_paper = paper && t.bands() == static_cast<int>(kPaperTable.size());
  std::string s = "| Distance (m) | n |";
  for (const char* c : {"Agent", "Obstacle", "Incorrect", "Unseen"}) {
    s += std::string(" ") + c + " % (count) |";
    if (with_paper) s += " paper | Δ |";
  }
  s += "\n|---|---:|";
  for (int c = 0; c < kClassCount; ++c) s += with_paper ? "---:|---:|---:|" : "---:|";
  s += "\n";
  for (int b = 0; b < t.bands(); ++b) {
    s += "| " + band_label(b, def) + " | " + std::to_string(t.band_total(b)) + " |";
    for (int c = 0; c < kClassCount; ++c) {
      const auto pct = t.pct(b, static_cast<PredClass>(c));
      s += " " + f1(pct) + " (" + std::to_string(t.counts[static_cast<std::size_t>(b)][c]) + ") |";
      if (with_paper) {
        const double p = kPaperTable[static_cast<std::size_t>(b)][static_cast<std::size_t>(c)];
        char buf[32];
        std::snprintf(buf, sizeof buf, "%.2f", p);
        s += std::string(" ") + buf + " | " + (pct ? signed1(*pct - p) : "–") + " |";
      }
    }
    s += "\n";
  }
  s += "| all 0–" + f1(def.max_range) + " | " + std::to_string(t.in_range()) + " |";
  for (int c = 0; c < kClassCount; ++c) {
    s += " " + f1(t.overall_pct(static_cast<PredClass>(c))) + " (" +
         std::to_string(t.in_range_class(static_cast<PredClass>(c))) + ") |";
    if (with_paper) s += " | |";
  }
  s += "\n";
  return s;
}

bool is_paper_scenario(const RunInfo& info) {
  const std::filesystem::path p(info.scenario_path);
  return info.scenario_name == "paper" ||
         (p.stem() == "paper" && (p.extension() == ".yaml" || p.extension() == ".yml"));
}

std::string table_markdown(const Aggregate& a, const RunInfo& info) {
  const bool paper = is_paper_scenario(info);
  std::string s = "# Table 1: predictions by distance from the robot\n\n";
  s += "Scenario `" + info.scenario_path + "`, seeds " + std::to_string(info.first_seed) + "–" +
       std::to_string(info.first_seed + static_cast<std::uint64_t>(std::max<std::int64_t>(a.seeds, 1)) - 1) +
       " (" + std::to_string(a.seeds) + " seeds, " + std::to_string(a.frames) +
       " frames). Protocol: eval/README.md. Each row sums to 100 %" +
       (paper ? "; Δ = ours − paper (percentage points).\n\n"
              : ". Not the paper's setup (scenarios/paper.yaml), so no paper columns.\n\n");
  if (a.stats.empty()) return s + "No results.\n";
  const auto& full = a.stats[0];
  s += "## Sampled once per fused obstacle at first confirmation (the paper's counting" +
       (paper ? "; paper n = " + std::to_string(kPaperPredictions) : std::string()) + ")\n\n";
  s += band_table_markdown(full.table[0], info.eval, paper);
  s += "\nBeyond " + f1(info.eval.max_range) +
       " m (not in the table): " + std::to_string(full.table[0].beyond()) + ". Mean error (m): agent " +
       f3(full.table[0].mean_error(PredClass::Agent)) + ", obstacle " +
       f3(full.table[0].mean_error(PredClass::Obstacle)) + ", unseen " +
       f3(full.table[0].mean_error(PredClass::Unseen)) + ".\n\n";
  s += "## Sampled every frame\n\n";
  s += band_table_markdown(full.table[1], info.eval, paper);
  s += "\nBeyond range: " + std::to_string(full.table[1].beyond()) + ".\n\n";
  const auto& r = full.recall;
  s += "## Hidden entities\n\nRecall " + f3(r.recall()) + " (" + std::to_string(r.recalled) + " of " +
       std::to_string(r.eligible) + " hidden intervals a tracked person reacted to); lead time median " +
       f3(quantile(r.lead_times, 0.5)) + " s over " + std::to_string(r.lead_times.size()) + " sighted (" +
       std::to_string(r.censored) +
       " recalled but never sighted). Static obstacles never seen before: " + f3(r.recall_obstacles()) +
       " (" + std::to_string(r.recalled_obstacles) + " of " + std::to_string(r.eligible_obstacles) +
       "); people: " + f3(r.recall_people()) + ".\n";
  return s;
}

std::string ablations_markdown(const Aggregate& a, const RunInfo& info) {
  std::string s =
      "# Ablations\n\nSame simulated frames for every variant (eval/README.md section 1). "
      "`first` = once per fused obstacle, `frame` = every frame.\n\n";
  s += "| variant | n first | incorrect % | unseen % | n frame | incorrect % frame | hidden recall | "
       "recalled / eligible | obstacles recall | people recall | lead time median (s) |\n"
       "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (std::size_t v = 0; v < a.variants.size(); ++v) {
    const auto& st = a.stats[v];
    s += "| " + a.variants[v] + " | " + std::to_string(st.table[0].in_range()) + " | " +
         f1(st.table[0].overall_pct(PredClass::Incorrect)) + " | " +
         f1(st.table[0].overall_pct(PredClass::Unseen)) + " | " + std::to_string(st.table[1].in_range()) +
         " | " + f1(st.table[1].overall_pct(PredClass::Incorrect)) + " | " + f3(st.recall.recall()) + " | " +
         std::to_string(st.recall.recalled) + " / " + std::to_string(st.recall.eligible) + " | " +
         f3(st.recall.recall_obstacles()) + " | " + f3(st.recall.recall_people()) + " | " +
         f3(quantile(st.recall.lead_times, 0.5)) + " |\n";
  }
  for (std::size_t v = 0; v < a.variants.size(); ++v) {
    s += "\n## " + a.variants[v] + "\n\nFirst confirmation:\n\n" +
         band_table_markdown(a.stats[v].table[0], info.eval, false);
    s += "\nEvery frame:\n\n" + band_table_markdown(a.stats[v].table[1], info.eval, false);
  }
  return s;
}

}  // namespace crowdsight::eval
