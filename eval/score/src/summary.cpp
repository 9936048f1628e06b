#include <crowdsight/eval/summary.hpp>

#include <algorithm>
#include <cinttypes>
#include <cmath>
#include <cstdio>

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
  for (const auto& x : r.records) {
    if (x.band >= band_count(def)) continue;
    const auto m = static_cast<std::size_t>(x.sampling), c = static_cast<std::size_t>(x.cls);
    const auto b = static_cast<std::size_t>(cost_bin(x.cost));
    ++bin_count[m][c][b];
    bin_error[m][c][b] += x.error;
  }
}

std::string json_string(const std::string& s) {
  std::string o = "\"";
  for (char ch : s) {
    const auto c = static_cast<unsigned char>(ch);
    if (ch == '"' || ch == '\\') {
      o += '\\';
      o += ch;
    } else if (c < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", c);
      o += buf;
    } else {
      o += ch;
    }
  }
  return o + "\"";
}

namespace {

std::string num(double v, int digits = 4) {
  if (!std::isfinite(v)) return "null";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  // trim trailing zeros for readability ("12.5000" -> "12.5", "3.0000" -> "3.0")
  std::string s = buf;
  if (s.find('.') != std::string::npos) {
    while (s.back() == '0') s.pop_back();
    if (s.back() == '.') s += '0';
  }
  if (s == "-0.0") s = "0.0";
  return s;
}
std::string num(std::optional<double> v, int digits = 4) {
  return v ? num(*v, digits) : "null";
}
std::string num(std::int64_t v) {
  return std::to_string(v);
}

std::string bands_json(const TableCounts& t, const EvalDef& def, const std::string& indent) {
  std::string s = "[";
  for (int b = 0; b < t.bands(); ++b) {
    s += b ? ",\n" + indent : "\n" + indent;
    s += "{\"min_m\": " + num(b * def.band_width, 2) + ", \"max_m\": " + num((b + 1) * def.band_width, 2) +
         ", \"count\": " + num(t.band_total(b));
    for (int c = 0; c < kClassCount; ++c)
      s += ", \"" + std::string(kClassNames[c]) + "_pct\": " + num(t.pct(b, static_cast<PredClass>(c)), 2);
    for (int c = 0; c < kClassCount; ++c)
      s += ", \"" + std::string(kClassNames[c]) + "\": " + num(t.counts[static_cast<std::size_t>(b)][c]);
    s += "}";
  }
  return s + "]";
}

std::string mean_errors_json(const TableCounts& t) {
  return "{\"agent\": " + num(t.mean_error(PredClass::Agent)) +
         ", \"obstacle\": " + num(t.mean_error(PredClass::Obstacle)) +
         ", \"unseen\": " + num(t.mean_error(PredClass::Unseen)) +
         ", \"incorrect\": " + num(t.mean_error(PredClass::Incorrect)) + "}";
}

std::string table_json(const TableCounts& t, const EvalDef& def, std::int64_t frames) {
  std::string s = "{\"predictions\": " + num(t.in_range()) + ", \"beyond_range\": " + num(t.beyond()) +
                  ", \"obstacle_self\": " + num(t.self);
  if (frames > 0)
    s += ", \"per_frame\": " + num(static_cast<double>(t.in_range()) / static_cast<double>(frames), 4);
  s += ", \"incorrect_pct\": " + num(t.overall_pct(PredClass::Incorrect), 2);
  s += ", \"unseen_pct\": " + num(t.overall_pct(PredClass::Unseen), 2);
  s += ", \"mean_error_m\": " + mean_errors_json(t);
  s += ",\n      \"bands\": " + bands_json(t, def, "        ") + "}";
  return s;
}

std::string lead_json(const RecallStats& r) {
  const auto& l = r.lead_times;
  std::string s =
      "{\"count\": " + num(static_cast<std::int64_t>(l.size())) + ", \"censored\": " + num(r.censored);
  double mean = 0.0;
  for (double v : l) mean += v;
  s += ", \"mean\": " + (l.empty() ? std::string("null") : num(mean / static_cast<double>(l.size()), 3));
  for (auto [name, q] : {std::pair{"p10", 0.1}, {"p25", 0.25}, {"median", 0.5}, {"p75", 0.75}, {"p90", 0.9}})
    s += std::string(", \"") + name + "\": " + num(quantile(l, q), 3);
  // histogram in 0.5 s bins up to the largest lead time
  double mx = 0.0;
  for (double v : l) mx = std::max(mx, v);
  const int nbins = l.empty() ? 0 : static_cast<int>(std::floor(mx / 0.5)) + 1;
  std::vector<std::int64_t> h(static_cast<std::size_t>(nbins), 0);
  for (double v : l)
    ++h[static_cast<std::size_t>(std::clamp(static_cast<int>(std::floor(v / 0.5)), 0, nbins - 1))];
  s += ", \"histogram\": [";
  for (int i = 0; i < nbins; ++i)
    s += (i ? ", " : "") + std::string("{\"min_s\": ") + num(i * 0.5, 1) +
         ", \"max_s\": " + num((i + 1) * 0.5, 1) + ", \"count\": " + num(h[static_cast<std::size_t>(i)]) +
         "}";
  return s + "]}";
}

}  // namespace

std::string summary_json(const Aggregate& a, const RunInfo& info) {
  const EvalDef& def = info.eval;
  const TableCounts empty(band_count(def));
  const TableCounts& head = a.stats.empty() ? empty : a.stats[0].table[0];
  const RecallStats no_recall;
  const RecallStats& rec = a.stats.empty() ? no_recall : a.stats[0].recall;
  std::string s = "{\n";
  s += "  \"scenario\": " + json_string(info.scenario_path) + ",\n";
  s += "  \"scenario_name\": " + json_string(info.scenario_name) + ",\n";
  s += "  \"first_seed\": " + std::to_string(info.first_seed) + ",\n";
  s += "  \"seeds\": " + num(a.seeds) + ",\n";
  if (info.shard_n > 1)
    s += "  \"shard\": \"" + std::to_string(info.shard_k) + "/" + std::to_string(info.shard_n) + "\",\n";
  s += "  \"frames\": " + num(a.frames) + ",\n";
  s += "  \"sampling_mode\": \"first\",\n";
  s += "  \"predictions\": " + num(head.in_range()) + ",\n";
  s += "  \"beyond_range\": " + num(head.beyond()) + ",\n";
  s += "  \"obstacle_self\": " + num(head.self) + ",\n";
  s += "  \"bands\": " + bands_json(head, def, "    ") + ",\n";
  s += "  \"incorrect_pct\": " + num(head.overall_pct(PredClass::Incorrect), 2) + ",\n";
  s += "  \"mean_error_m\": " + mean_errors_json(head) + ",\n";
  s += "  \"unseen_pct\": " + num(head.overall_pct(PredClass::Unseen), 2) + ",\n";
  s += "  \"mean_error_unseen_m\": " + num(head.mean_error(PredClass::Unseen)) + ",\n";
  s += "  \"hidden_recall\": " + num(rec.recall()) + ",\n";
  s += "  \"hidden_recall_obstacles\": " + num(rec.recall_obstacles()) + ",\n";
  s += "  \"hidden_recall_people\": " + num(rec.recall_people()) + ",\n";
  s += "  \"hidden\": {\"eligible\": " + num(rec.eligible) + ", \"recalled\": " + num(rec.recalled) +
       ", \"eligible_obstacles\": " + num(rec.eligible_obstacles) +
       ", \"recalled_obstacles\": " + num(rec.recalled_obstacles) + ", \"censored\": " + num(rec.censored) +
       "},\n";
  s += "  \"lead_time_s_median\": " + num(quantile(rec.lead_times, 0.5), 3) + ",\n";
  s += "  \"lead_time_s\": " + lead_json(rec) + ",\n";
  s += "  \"sampling\": {\n";
  for (int m = 0; m < 2; ++m)
    s += "    \"" + std::string(kSamplingNames[m]) +
         "\": " + (a.stats.empty() ? std::string("null") : table_json(a.stats[0].table[m], def, a.frames)) +
         (m == 0 ? ",\n" : "\n");
  s += "  },\n";
  s += "  \"ablations\": {";
  for (std::size_t v = 1; v < a.variants.size(); ++v) {
    const auto& st = a.stats[v];
    s += (v > 1 ? ",\n    " : "\n    ") + json_string(a.variants[v]) + ": {";
    s += "\"predictions\": " + num(st.table[0].in_range());
    s += ", \"predictions_frame\": " + num(st.table[1].in_range());
    s += ", \"incorrect_pct\": " + num(st.table[0].overall_pct(PredClass::Incorrect), 2);
    s += ", \"incorrect_pct_frame\": " + num(st.table[1].overall_pct(PredClass::Incorrect), 2);
    s += ", \"unseen_pct\": " + num(st.table[0].overall_pct(PredClass::Unseen), 2);
    s += ", \"hidden_recall\": " + num(st.recall.recall());
    s += ", \"hidden_recalled\": " + num(st.recall.recalled);
    s += ", \"hidden_recall_obstacles\": " + num(st.recall.recall_obstacles());
    s += ", \"hidden_recall_people\": " + num(st.recall.recall_people());
    s += ", \"lead_time_s_median\": " + num(quantile(st.recall.lead_times, 0.5), 3);
    s += ", \"mean_error_m\": " + mean_errors_json(st.table[0]) + "}";
  }
  s += "\n  },\n";
  s += "  \"eval\": {\"person_radius_m\": " + num(def.person_radius) +
       ", \"correct_radius_m\": " + num(def.correct_radius) + ", \"band_width_m\": " + num(def.band_width) +
       ", \"max_range_m\": " + num(def.max_range) +
       ", \"include_boundary\": " + (def.include_boundary ? "true" : "false") + "},\n";
  s += "  \"config_hash\": " + json_string(info.config_hash) + ",\n";
  s += "  \"result_hash\": " + json_string(a.result_hash) + ",\n";
  if (!info.navigation_json.empty()) s += "  \"navigation\": " + info.navigation_json + ",\n";  // issue 12
  s += "  \"run\": {\"wall_time_s\": " + num(info.wall_s, 3) + ", \"jobs\": " + std::to_string(info.jobs) +
       ", \"seeds_run\": " + num(info.seeds_run) + ", \"seeds_reused\": " + num(info.seeds_reused) +
       ", \"command\": " + json_string(info.command_line) + "}\n";
  s += "}\n";
  return s;
}

}  // namespace crowdsight::eval
