#include <crowdsight/eval/share_pct.hpp>
#include <crowdsight/eval/suite.hpp>
#include <crowdsight/sim/atomic_file.hpp>
#include <crowdsight/sim/diagnostics.hpp>

#include <nlohmann/json.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace crowdsight::eval {

namespace {

using Json = nlohmann::ordered_json;
namespace fs = std::filesystem;

std::string fmt(const Json& v, int digits) {
  if (!v.is_number()) return "–";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v.get<double>());
  return buf;
}

std::string with_ci(const Json& v, const Json& ci, int digits) {
  std::string s = fmt(v, digits);
  if (ci.is_array() && ci.size() == 2 && ci[0].is_number() && ci[1].is_number())
    s += " [" + fmt(ci[0], digits) + "–" + fmt(ci[1], digits) + "]";
  return s;
}

const Json& at(const Json& j, const std::string& k) {
  static const Json null;
  return j.is_object() && j.contains(k) ? j[k] : null;
}

Json read_summary(const fs::path& dir) {
  const fs::path p = dir / "summary.json";
  std::ifstream in(p);
  if (!in) throw sim::InputError(sim::Diagnostic{p.string(), 0, "", "cannot read (not a finished batch?)"});
  std::stringstream ss;
  ss << in.rdbuf();
  try {
    return Json::parse(ss.str());
  } catch (const std::exception& e) {
    throw sim::InputError(sim::Diagnostic{p.string(), 0, "", std::string("not valid JSON: ") + e.what()});
  }
}

/// The headline metrics of the walker-model comparison, their summary.json places and CI keys.
struct Headline {
  const char* key;    ///< comparison.json name
  const char* title;  ///< comparison.md heading
  int digits;
};
constexpr Headline kHeadlines[] = {
    {"paper_table_incorrect_pct", "Paper-table incorrect % (once per fused obstacle, location reading)", 1},
    {"per_frame_incorrect_pct", "Per-frame incorrect % (every prediction at every frame)", 1},
    {"ap", "Hidden-space AP (base rate = prior)", 4},
    {"never_seen_recall_matched", "Never-seen obstacles recalled at the full predictor's false-alarm budget",
     3},
};
constexpr const char* kHeadlineVariants[] = {"full", "paper", "lidar_only", "prior"};

std::optional<double> number(const Json& j) {
  return j.is_number() ? std::optional(j.get<double>()) : std::nullopt;
}

/// The incorrect share of a table object (paper_table, per_frame) from its bands' counts (one rounding,
/// eval/README.md section 7), else its rounded incorrect_pct.
Json table_incorrect_pct(const Json& t) {
  std::vector<BandCounts> counts;
  const Json& bands = at(t, "bands");
  for (const auto& b : bands.is_array() ? bands : Json::array())
    counts.push_back({number(at(b, "count")), number(at(b, "incorrect"))});
  if (const auto pct = share_of_bands(counts)) return *pct;
  return at(t, "incorrect_pct");
}

/// 100 * count / n of an ablation, else its rounded share (summaries before the counts).
Json ablation_pct(const Json& a, const char* count, const Json& n, const char* rounded) {
  if (const auto pct = share_pct(number(at(a, count)), number(n))) return *pct;
  return at(a, rounded);
}

/// {value, ci95} of headline `h` for variant `v` in summary `s` (null where the summary has none).
std::pair<Json, Json> headline(const Json& s, const std::string& h, const std::string& v) {
  const Json& ci = at(s, "ci95");
  const bool full = v == "full";
  const Json& a = at(at(s, "ablations"), v);
  if (h == "paper_table_incorrect_pct") {
    if (v == "prior") return {Json(), Json()};
    if (full) return {table_incorrect_pct(at(s, "paper_table")), at(ci, "incorrect_pct")};
    const Json n = at(a, "predictions").is_number() && at(a, "self_predictions").is_number()
                       ? Json(at(a, "predictions").get<double>() - at(a, "self_predictions").get<double>())
                       : Json();
    return {ablation_pct(a, "paper_incorrect", n, "paper_incorrect_pct"), Json()};
  }
  if (h == "per_frame_incorrect_pct") {
    if (v == "prior") return {Json(), Json()};
    return full ? std::pair{table_incorrect_pct(at(s, "per_frame")), at(ci, "per_frame_incorrect_pct")}
                : std::pair{ablation_pct(a, "per_frame_incorrect", at(a, "per_frame_predictions"),
                                         "per_frame_incorrect_pct"),
                            at(ci, "per_frame_incorrect_pct_" + v)};
  }
  if (h == "ap") return {at(at(at(s, "occupancy"), v), "ap"), at(ci, "ap_" + v)};
  return {at(at(s, "hidden_recall_matched_obstacles"), v), at(ci, "hidden_recall_matched_obstacles_" + v)};
}

}  // namespace

std::string write_suite_comparison(const std::vector<std::string>& dirs, const std::string& out) {
  std::vector<SuiteEntry> entries;
  for (const auto& d : dirs) entries.push_back({d, ""});
  return write_suite_comparison(entries, out);
}

std::string write_suite_comparison(const std::vector<SuiteEntry>& entries, const std::string& out) {
  bool models = false;
  for (const auto& e : entries) models = models || !e.walker_model.empty();
  std::string md =
      "# Scenario comparison\n\n"
      "Every variant on the same seeds of each scenario (eval/README.md sections 10-14). **AP**: average "
      "precision of the costmap on the hidden space (cells the LiDAR cannot see; the constant prior's AP is "
      "the base rate). **Per-frame incorrect**: share of wrong predictions among all predictions at all "
      "frames, Self excluded. **Matched recall**: hidden intervals recalled when every variant may mark as "
      "much free hidden space as the full predictor does (never-seen static obstacles separately). "
      "**combined**: the full predictor beside the LiDAR memory (per-cell max of their scores), the fair "
      "test "
      "of what people-as-sensors add to the memory. **Never-seen recall** (unmatched): never-seen static "
      "obstacles a prediction of the full predictor came within 0.4 m of before the LiDAR saw them. "
      "**reaction_oracle**: the ceiling of people-as-sensors — every entity a tracked person swerved from "
      "in the last window, drawn exactly, revealed static obstacles remembered; **reaction_oracle_window**: "
      "the same, static obstacles only while a swerve round them is in the window (eval/README.md 10). "
      "[95 % bootstrap CI over seeds].\n\n";
  Json all = Json::array();
  std::string overview =
      "| scenario | seeds | never-seen eligible | AP full | AP lidar_only | AP combined | AP prior | "
      "per-frame "
      "incorrect % full | never-seen recall full | never-seen matched recall full | … lidar_only | … "
      "combined | AP reaction_oracle | AP reaction_oracle_window "
      "|\n|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  std::string detail;
  std::vector<Json> summaries;
  for (const auto& e : entries) summaries.push_back(read_summary(e.dir));
  auto bare_name = [&](std::size_t i) {
    const Json& s = summaries[i];
    return at(s, "scenario_name").is_string() ? at(s, "scenario_name").get<std::string>() : entries[i].dir;
  };
  auto plain = [&](std::size_t i) {
    std::string name = bare_name(i);
    // Two files with one `name:` (a copy edited for a trial): the rows say which directory is which.
    for (std::size_t j = 0; j < entries.size(); ++j)
      if (j != i && bare_name(j) == name && entries[j].walker_model == entries[i].walker_model) {
        name += " (" + fs::path(entries[i].dir).filename().string() + ")";
        break;
      }
    return name;
  };
  auto label = [&](std::size_t i) {
    return entries[i].walker_model.empty() ? plain(i) : plain(i) + " · " + entries[i].walker_model;
  };
  Json model_rows = Json::array();
  if (models) {
    md +=
        "## Walker models\n\n"
        "The same scenarios and seeds with each walker model (`walker.model` set on the command line; "
        "eval/README.md section 15). `reactive` swerves suddenly when something is in its way — the "
        "predictor's assumption, built in; `social_force` and `orca` avoid smoothly and early, by "
        "construction not like the trigger expects. What the predictor keeps against `lidar_only` and "
        "`prior` under them is what does not come from walkers built to match it. [95 % bootstrap CI "
        "over seeds; the paper-table incorrect % has a CI for `full` only.]\n\n";
    // One line per (scenario, model) without CIs: the README's table (copied as is).
    md +=
        "### At a glance\n\n| scenario | walkers | full predictions | AP full | AP paper | AP lidar_only | "
        "AP prior | "
        "never-seen "
        "recall full | … lidar_only | per-frame incorrect % full | … paper | paper-table incorrect % full "
        "|\n|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
    for (std::size_t i = 0; i < entries.size(); ++i) {
      const Json& s = summaries[i];
      md += "| " + plain(i) + " | " + (entries[i].walker_model.empty() ? "(file)" : entries[i].walker_model) +
            " | " + fmt(at(at(s, "paper_table"), "predictions"), 0) + " | ";
      for (const char* v : kHeadlineVariants) md += fmt(headline(s, "ap", v).first, 4) + " | ";
      md += fmt(headline(s, "never_seen_recall_matched", "full").first, 3) + " | " +
            fmt(headline(s, "never_seen_recall_matched", "lidar_only").first, 3) + " | " +
            fmt(headline(s, "per_frame_incorrect_pct", "full").first, 1) + " | " +
            fmt(headline(s, "per_frame_incorrect_pct", "paper").first, 1) + " | " +
            fmt(headline(s, "paper_table_incorrect_pct", "full").first, 1) + " |\n";
    }
    md += "\n";
    for (const auto& h : kHeadlines) {
      md += "### " + std::string(h.title) + "\n\n| scenario | walkers |";
      for (const char* v : kHeadlineVariants) md += " " + std::string(v) + " |";
      md += "\n|---|---|---:|---:|---:|---:|\n";
      for (std::size_t i = 0; i < entries.size(); ++i) {
        const Json& s = summaries[i];
        md += "| " + plain(i) + " | " +
              (entries[i].walker_model.empty() ? "(file)" : entries[i].walker_model) + " |";
        for (const char* v : kHeadlineVariants) {
          const auto [x, c] = headline(s, h.key, v);
          md += " " + with_ci(x, c, h.digits) + " |";
        }
        md += "\n";
      }
      md += "\n";
    }
    for (std::size_t i = 0; i < entries.size(); ++i) {
      const Json& s = summaries[i];
      Json row{{"scenario", at(s, "scenario_name")},
               {"walker_model", entries[i].walker_model},
               {"dir", entries[i].dir},
               {"seeds", at(s, "seeds")},
               {"never_seen_eligible", at(at(s, "hidden"), "eligible_obstacles")},
               {"full_predictions", at(at(s, "paper_table"), "predictions")}};
      Json vars = Json::object();
      for (const char* v : kHeadlineVariants) {
        Json m = Json::object();
        for (const auto& h : kHeadlines) {
          auto [x, c] = headline(s, h.key, v);
          m[h.key] = std::move(x);
          m[std::string(h.key) + "_ci95"] = std::move(c);
        }
        vars[v] = std::move(m);
      }
      row["variants"] = std::move(vars);
      model_rows.push_back(std::move(row));
    }
  }
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const std::string& d = entries[i].dir;
    const Json& s = summaries[i];
    const Json& occ = at(s, "occupancy");
    const Json& ci = at(s, "ci95");
    const Json& rm = at(s, "hidden_recall_matched");
    const Json& rmo = at(s, "hidden_recall_matched_obstacles");
    const std::string name = label(i);
    Json row{{"scenario", at(s, "scenario_name").is_string() ? at(s, "scenario_name") : Json(d)},
             {"dir", d},
             {"seeds", at(s, "seeds")},
             {"never_seen_eligible", at(at(s, "hidden"), "eligible_obstacles")}};
    if (models) row["walker_model"] = entries[i].walker_model;
    Json vars = Json::object();
    detail +=
        "## " + name + "\n\n`" + (at(s, "scenario").is_string() ? at(s, "scenario").get<std::string>() : "") +
        "`, " + fmt(at(s, "seeds"), 0) + " seeds, " + fmt(at(at(s, "hidden"), "eligible_obstacles"), 0) +
        " eligible never-seen-obstacle intervals, " + fmt(at(at(s, "hidden"), "eligible"), 0) +
        " eligible hidden intervals in all.\n\n"
        "| variant | hidden-space AP | per-frame incorrect % | hidden recall at matched budget | never-seen "
        "obstacles at matched budget |\n|---|---:|---:|---:|---:|\n";
    for (const auto& [v, o] : occ.items()) {
      Json pf = v == "full" ? at(at(s, "per_frame"), "incorrect_pct")
                            : at(at(at(s, "ablations"), v), "per_frame_incorrect_pct");
      const Json& pf_ci = at(ci, v == "full" ? "per_frame_incorrect_pct" : "per_frame_incorrect_pct_" + v);
      detail += "| " + v + " | " + with_ci(at(o, "ap"), at(ci, "ap_" + v), 4) + " | " +
                (v == "prior" ? std::string("–") : with_ci(pf, pf_ci, 1)) + " | " +
                with_ci(at(rm, v), at(ci, "hidden_recall_matched_" + v), 3) + " | " +
                with_ci(at(rmo, v), at(ci, "hidden_recall_matched_obstacles_" + v), 3) + " |\n";
      vars[v] =
          Json{{"ap", at(o, "ap")},
               {"ap_ci95", at(ci, "ap_" + v)},
               {"per_frame_incorrect_pct", v == "prior" ? Json() : pf},
               {"per_frame_incorrect_pct_ci95", pf_ci},
               {"hidden_recall_matched", at(rm, v)},
               {"hidden_recall_matched_ci95", at(ci, "hidden_recall_matched_" + v)},
               {"hidden_recall_matched_obstacles", at(rmo, v)},
               {"hidden_recall_matched_obstacles_ci95", at(ci, "hidden_recall_matched_obstacles_" + v)}};
    }
    detail += "\n";
    // Every cell with its interval where summary.json has one: at a few seeds the point values can order
    // the variants the other way round from 80 seeds.
    auto ap = [&](const char* v) { return with_ci(at(at(occ, v), "ap"), at(ci, std::string("ap_") + v), 4); };
    auto matched = [&](const char* v) {
      return with_ci(at(rmo, v), at(ci, std::string("hidden_recall_matched_obstacles_") + v), 3);
    };
    overview += "| " + name + " | " + fmt(at(s, "seeds"), 0) + " | " +
                fmt(at(at(s, "hidden"), "eligible_obstacles"), 0) + " | " + ap("full") + " | " +
                ap("lidar_only") + " | " + ap("combined") + " | " + ap("prior") + " | " +
                with_ci(at(at(s, "per_frame"), "incorrect_pct"), at(ci, "per_frame_incorrect_pct"), 1) +
                " | " + with_ci(at(s, "hidden_recall_obstacles"), at(ci, "hidden_recall_obstacles"), 3) +
                " | " + matched("full") + " | " + matched("lidar_only") + " | " + matched("combined") +
                " | " + ap("reaction_oracle") + " | " + ap("reaction_oracle_window") + " |\n";
    row["variants"] = std::move(vars);
    all.push_back(std::move(row));
  }
  md += overview + "\n" + detail;
  fs::create_directories(out);
  {
    sim::AtomicFile f((fs::path(out) / "comparison.md").string());
    f.stream() << md;
    f.commit();
  }
  {
    sim::AtomicFile f((fs::path(out) / "comparison.json").string());
    Json j{{"scenarios", all}};
    if (models) j["walker_models"] = std::move(model_rows);
    f.stream() << j.dump(2) << "\n";
    f.commit();
  }
  return md;
}

}  // namespace crowdsight::eval
