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

}  // namespace

std::string write_suite_comparison(const std::vector<std::string>& dirs, const std::string& out) {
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
      "[95 % bootstrap CI over seeds].\n\n";
  Json all = Json::array();
  std::string overview =
      "| scenario | seeds | never-seen eligible | AP full | AP lidar_only | AP combined | AP prior | "
      "per-frame "
      "incorrect % full | never-seen recall full | never-seen matched recall full | … lidar_only | … "
      "combined "
      "|\n|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  std::string detail;
  for (const auto& d : dirs) {
    const Json s = read_summary(d);
    const Json& occ = at(s, "occupancy");
    const Json& ci = at(s, "ci95");
    const Json& rm = at(s, "hidden_recall_matched");
    const Json& rmo = at(s, "hidden_recall_matched_obstacles");
    const std::string name =
        at(s, "scenario_name").is_string() ? at(s, "scenario_name").get<std::string>() : d;
    Json row{{"scenario", name},
             {"dir", d},
             {"seeds", at(s, "seeds")},
             {"never_seen_eligible", at(at(s, "hidden"), "eligible_obstacles")}};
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
    overview += "| " + name + " | " + fmt(at(s, "seeds"), 0) + " | " +
                fmt(at(at(s, "hidden"), "eligible_obstacles"), 0) + " | " +
                fmt(at(at(occ, "full"), "ap"), 4) + " | " + fmt(at(at(occ, "lidar_only"), "ap"), 4) + " | " +
                fmt(at(at(occ, "combined"), "ap"), 4) + " | " + fmt(at(at(occ, "prior"), "ap"), 4) + " | " +
                fmt(at(at(s, "per_frame"), "incorrect_pct"), 1) + " | " +
                fmt(at(s, "hidden_recall_obstacles"), 3) + " | " + fmt(at(rmo, "full"), 3) + " | " +
                fmt(at(rmo, "lidar_only"), 3) + " | " + fmt(at(rmo, "combined"), 3) + " |\n";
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
    f.stream() << Json{{"scenarios", all}}.dump(2) << "\n";
    f.commit();
  }
  return md;
}

}  // namespace crowdsight::eval
