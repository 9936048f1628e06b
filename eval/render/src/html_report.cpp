// DIR/report.html: one self-contained page (images as base64 data URIs) with the scenario, our table
// beside the paper's, the plots, a sample frame sequence t-dt, t, t+dt, the ablations, the run time
// and the command that reproduces the batch.
#include <crowdsight/eval/batch.hpp>
#include <crowdsight/eval/experiment.hpp>
#include <crowdsight/eval/hashing.hpp>  // base64 (libcrypto)
#include <crowdsight/eval/render_frame.hpp>
#include <crowdsight/eval/render_report.hpp>
#include <crowdsight/eval/share_pct.hpp>
#include <crowdsight/predictor/predictor.hpp>
#include <crowdsight/sim/atomic_file.hpp>
#include <crowdsight/sim/episode.hpp>
#include <crowdsight/sim/scenario_loader.hpp>

#include "html_occlusion.hpp"
#include "nav_report.hpp"
#include "render_data.hpp"
#include "render_draw.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>

namespace crowdsight::eval {

namespace fs = std::filesystem;

namespace {

std::string esc(const std::string& s) {
  std::string o;
  for (char c : s) {
    switch (c) {
      case '&':
        o += "&amp;";
        break;
      case '<':
        o += "&lt;";
        break;
      case '>':
        o += "&gt;";
        break;
      case '"':
        o += "&quot;";
        break;
      default:
        o += c;
    }
  }
  return o;
}

std::string img_tag(const std::string& png_bytes, const std::string& alt, const std::string& cls = "") {
  return "<img" + (cls.empty() ? std::string() : " class=\"" + cls + "\"") + " alt=\"" + esc(alt) +
         "\" src=\"data:image/png;base64," + base64(png_bytes) + "\">";
}

std::string num_or_dash(std::optional<double> v, int decimals, const std::string& unit = "") {
  return v ? draw::fmt(*v, decimals) + unit : std::string("&ndash;");
}

struct Sample {
  std::uint64_t seed = 0;
  double t = 0;
  std::vector<std::string> pngs;  // t-dt, t, t+dt
  std::vector<double> times;
  std::string overview;  // t = 0, whole world
  std::string note;
  bool chosen = false;  // t is the first prediction of a hidden entity (else an arbitrary moment)
};

/// The first unseen-class prediction of the batch far enough from the episode's ends, or nullopt.
/// predictions.csv holds every per-frame row (tens of MB for 80 seeds): stream it line by line
/// instead of loading it, so the report stays within the batch's memory budget.
std::optional<std::pair<std::uint64_t, double>> pick_moment(const fs::path& dir, double dt, double duration) {
  std::ifstream in(dir / "predictions.csv");
  if (!in) return std::nullopt;
  std::string line;
  if (!std::getline(in, line)) return std::nullopt;
  const auto header = data::parse_csv(line).header;
  auto col = [&](const char* name) {
    for (std::size_t i = 0; i < header.size(); ++i)
      if (header[i] == name) return static_cast<int>(i);
    return -1;
  };
  const int cs = col("seed"), ct = col("time"), ck = col("class"), cm = col("sampling");
  if (cs < 0 || ct < 0 || ck < 0) return std::nullopt;
  std::vector<std::string> cells;
  while (std::getline(in, line)) {
    if (line.find("unseen") == std::string::npos) continue;  // cheap pre-filter
    cells.clear();
    std::size_t start = 0;
    while (true) {
      const std::size_t comma = line.find(',', start);
      cells.push_back(line.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
      if (comma == std::string::npos) break;
      start = comma + 1;
    }
    const auto n = static_cast<int>(cells.size());
    if (std::max({cs, ct, ck, cm}) >= n || cells[ck] != "unseen") continue;
    if (cm >= 0 && cells[cm] != "first") continue;
    char* end = nullptr;
    const double t = std::strtod(cells[ct].c_str(), &end);
    const double sd = std::strtod(cells[cs].c_str(), nullptr);
    if (end != cells[ct].c_str() && t >= dt && t + dt <= duration - 0.05 && sd >= 0)
      return std::make_pair(static_cast<std::uint64_t>(sd), t);
  }
  return std::nullopt;
}

Sample render_sample(const Experiment& experiment, std::uint64_t seed, double t, const ReportDef& def) {
  const sim::Scenario& scenario = experiment.scenario;
  Sample out;
  out.seed = seed;
  out.t = t;
  const double want[3] = {t - def.sample_dt_s, t, t + def.sample_dt_s};
  sim::Episode ep(scenario, seed);
  predictor::Predictor pred(experiment.predictor);
  RenderDef rd;
  rd.view_half_size_m = def.sample_view_m;
  rd.cost_min = experiment.predictor.cost_min;
  rd.title = "crowdsight: " + scenario.name;
  rd.subtitle = "seed " + std::to_string(seed) + "  (sample for the report)";
  FrameRenderer r(scenario, ep.world().obstacles(), rd);
  RenderDef od;
  od.title = rd.title;
  od.cost_min = rd.cost_min;
  od.subtitle = "seed " + std::to_string(seed) + ": the world at t = 0";
  FrameRenderer overview(scenario, ep.world().obstacles(), od);
  sim::Frame f;
  std::size_t next = 0;
  const double half_frame = 0.5 / std::max(1e-6, scenario.lidar.rate_hz);
  while (next < 3 && ep.next(f)) {
    const auto& p = pred.update(f.time, f.robot, f.tracks, f.lidar.scan);
    if (f.index == 0) {
      const auto img = overview.render(f, p, &pred.diagnostics());
      const auto png = encode_png(img);
      out.overview.assign(png.begin(), png.end());
    }
    if (std::abs(f.time - want[next]) <= half_frame) {
      const auto img = r.render(f, p, &pred.diagnostics());
      const auto png = encode_png(img);
      out.pngs.emplace_back(png.begin(), png.end());
      out.times.push_back(f.time);
      ++next;
    } else {
      r.remember(f);
    }
  }
  return out;
}

/// Percentages in the report follow table.md's rule: 100 * count / n from the counts, printed once with
/// one decimal (%.1f); a value only known rounded (2 decimals in summary.json) is printed with one decimal.
std::optional<double> pct_of(const data::Json& j, const std::string& cls) {
  const auto n = j.number("count"), c = j.number(cls);
  if (n && c && *n > 0) return 100.0 * *c / *n;
  return j.number(cls + "_pct");
}

/// Whether a difference ours - paper is better (+1), worse (-1) or neither (0) for a class: fewer
/// Incorrect is better, more Unseen (true occlusion predictions) is better; Agent and Obstacle shares
/// are neither (a prediction on a visible person or obstacle is correct but not what the method is for).
int better(int cls, double d) {
  if (cls == 2) return d < 0 ? 1 : d > 0 ? -1 : 0;  // incorrect
  if (cls == 3) return d > 0 ? 1 : d < 0 ? -1 : 0;  // unseen
  return 0;
}

std::string table_html(const data::Json& s) {
  // The paper table (Self excluded, location reading, as table.md); summaries from before it: the bands.
  const data::Json* bands = data::paper_reading(s).get("bands");
  const bool self_col = s.get("paper_table") != nullptr;
  const bool paper_cols = is_paper_scenario(s.string("scenario_name"), s.string("scenario"));
  std::ostringstream h;
  h << "<div class=\"scroll\"><table class=\"bands\"><thead><tr><th rowspan=\"2\">Distance (m)</th><th "
       "rowspan=\"2\">n</th><th colspan=\"4\">Ours (%)</th>";
  if (self_col) h << "<th rowspan=\"2\">Self (excluded)</th>";
  if (paper_cols)
    h << "<th colspan=\"4\">Paper Table 1 (%)</th><th colspan=\"4\">Ours &minus; paper (points)</th>";
  h << "</tr><tr>";
  for (int k = 0; k < (paper_cols ? 3 : 1); ++k)
    h << "<th>Agent</th><th>Obstacle</th><th>Incorrect</th><th>Unseen</th>";
  h << "</tr></thead><tbody>\n";
  const auto& paper = paper_table1();
  const std::size_t nj = bands && bands->type == data::Json::Type::Array ? bands->arr.size() : 0;
  const std::size_t n = paper_cols ? std::max(paper.size(), nj) : nj;
  const char* keys[4] = {"agent", "obstacle", "incorrect", "unseen"};
  for (std::size_t b = 0; b < n; ++b) {
    const data::Json* j = b < nj ? &bands->arr[b] : nullptr;
    const double lo = j ? j->number("min_m").value_or(0.5 * b) : paper[b].min_m;
    const double hi = j ? j->number("max_m").value_or(0.5 * b + 0.5) : paper[b].max_m;
    h << "<tr><td>" << draw::fmt(lo, 1) << "&ndash;" << draw::fmt(hi, 1) << "</td><td>"
      << (j ? num_or_dash(j->number("count"), 0) : "&ndash;") << "</td>";
    std::optional<double> ours[4], theirs[4];
    for (int k = 0; k < 4; ++k) {
      if (j) ours[k] = pct_of(*j, keys[k]);
      if (b < paper.size()) {
        const double v[4] = {paper[b].agent, paper[b].obstacle, paper[b].incorrect, paper[b].unseen};
        theirs[k] = v[k];
      }
    }
    for (int k = 0; k < 4; ++k) h << "<td>" << num_or_dash(ours[k], 1) << "</td>";
    if (self_col) h << "<td>" << (j ? num_or_dash(j->number("self"), 0) : "&ndash;") << "</td>";
    if (paper_cols) {
      for (int k = 0; k < 4; ++k) h << "<td class=\"paper\">" << num_or_dash(theirs[k], 2) << "</td>";
      for (int k = 0; k < 4; ++k) {
        if (ours[k] && theirs[k]) {
          const double d = *ours[k] - *theirs[k];
          const int q = better(k, d);
          const std::string txt = draw::fmt(d, 1);
          h << "<td class=\""
            << (q > 0   ? "better"
                : q < 0 ? "worse"
                        : "neutral")
            << "\">" << (d >= 0 && txt != "0.0" ? "+" : "") << txt << "</td>";
        } else {
          h << "<td>&ndash;</td>";
        }
      }
    }
    h << "</tr>\n";
  }
  h << "</tbody></table></div>\n";
  if (paper_cols)
    h << "<p class=\"note\">&Delta; colours: <span class=\"better\">green = better</span>, <span "
         "class=\"worse\">red = worse</span> than the paper: fewer <b>Incorrect</b> is better, more "
         "<b>Unseen</b> (true occlusion predictions) is better; <b>Agent</b> and <b>Obstacle</b> shares are "
         "neither better nor worse (uncoloured).</p>\n";
  else
    h << "<p class=\"note\">Scenario " << esc(s.string("scenario_name", s.string("scenario")))
      << " is not the paper's setup (scenarios/paper.yaml): the paper's Table 1 columns are left out.</p>\n";
  return h.str();
}

/// Overall share of a class over the bands (first confirmation), from the counts; else summary.json's value.
/// The paper table's (Self excluded, location reading) when summary.json has it, else the top level's.
/// Share of class `cls` in a table object (paper_table, per_frame or an old summary's top level), from its
/// bands' counts when it has them (one rounding, eval/README.md section 7), else its rounded share.
std::optional<double> table_pct(const data::Json& t, const std::string& cls) {
  if (const data::Json* bands = t.get("bands"); bands && bands->type == data::Json::Type::Array) {
    std::vector<BandCounts> counts;
    for (const auto& b : bands->arr) counts.push_back({b.number("count"), b.number(cls)});
    if (const auto pct = share_of_bands(counts)) return pct;
  }
  return t.number(cls + "_pct");  // older summaries have only the rounded shares
}

std::optional<double> overall_pct(const data::Json& s, const std::string& cls) {
  return table_pct(data::paper_reading(s), cls);
}

/// 100 * count / n from an ablation's counts, else its rounded share (summaries before the counts).
std::optional<double> count_pct(const data::Json& j, const char* count, std::optional<double> n,
                                const char* rounded) {
  if (const auto pct = share_pct(j.number(count), n)) return pct;
  return j.number(rounded);
}

std::string ablation_html(const data::Json& s) {
  const data::Json* ab = s.get("ablations");
  if (!ab || !ab->is_object() || ab->obj.empty()) return "<p>No ablations in this batch.</p>\n";
  std::ostringstream h;
  h << "<div class=\"scroll\"><table class=\"abl\"><thead><tr><th>Variant</th><th>Predictions (Self "
       "excluded)</th><th>Incorrect (%)</th><th>Unseen (%)</th><th>Incorrect, every frame (%)</th><th>Hidden "
       "recall</th><th>Lead time median (s)</th><th>Mean error unseen (m)</th></tr></thead><tbody>\n";
  // The full predictor's numbers are summary.json's top level (its bands give exact percentages).
  auto row = [&](const std::string& name, const data::Json& j, std::optional<double> n,
                 std::optional<double> inc, std::optional<double> uns, std::optional<double> frame) {
    const data::Json* me = j.get("mean_error_m");
    h << "<tr><td>" << esc(name) << "</td><td>" << num_or_dash(n, 0) << "</td><td>" << num_or_dash(inc, 1)
      << "</td><td>" << num_or_dash(uns, 1) << "</td><td>" << num_or_dash(frame, 1) << "</td><td>"
      << num_or_dash(j.number("hidden_recall"), 3) << "</td><td>"
      << num_or_dash(j.number("lead_time_s_median"), 2) << "</td><td>"
      << (me ? num_or_dash(me->number("unseen"), 3) : "&ndash;") << "</td></tr>\n";
  };
  const auto minus = [](std::optional<double> a, std::optional<double> b) {
    return a && b ? std::optional(*a - *b) : std::nullopt;
  };
  if (!ab->get("full")) {
    const data::Json* pf = s.get("per_frame");
    row("full", s, data::paper_reading(s).number("predictions"), overall_pct(s, "incorrect"),
        overall_pct(s, "unseen"), pf ? table_pct(*pf, "incorrect") : std::nullopt);
  }
  for (const auto& [name, j] : ab->obj) {
    if (j.number("paper_incorrect_pct")) {  // the paper table's reading (summaries since issue 11)
      const auto n = minus(j.number("predictions"), j.number("self_predictions"));
      row(name, j, n, count_pct(j, "paper_incorrect", n, "paper_incorrect_pct"),
          count_pct(j, "paper_unseen", n, "paper_unseen_pct"),
          count_pct(j, "per_frame_incorrect", j.number("per_frame_predictions"), "per_frame_incorrect_pct"));
      continue;
    }
    const auto n = j.number("predictions");
    row(name, j, n, count_pct(j, "incorrect", n, "incorrect_pct"), count_pct(j, "unseen", n, "unseen_pct"),
        std::nullopt);
  }
  h << "</tbody></table></div>\n";
  return h.str();
}

const char* kStyle = R"(
body{font-family:-apple-system,"Segoe UI",Roboto,"DejaVu Sans",Arial,sans-serif;margin:0;background:#f4f5f7;color:#1e2126}
main{max-width:1400px;margin:0 auto;padding:24px 32px 64px;background:#fff}
h1{font-size:28px;margin:8px 0 4px}h2{font-size:21px;margin:36px 0 10px;border-bottom:1px solid #dde1e6;padding-bottom:6px}
p.lead{color:#5b626d;margin-top:0}
table{border-collapse:collapse;margin:10px 0;font-size:14px}
th,td{border:1px solid #d5d9df;padding:5px 9px;text-align:right}th{background:#eef0f3;text-align:center}
td:first-child{text-align:left}td.paper{color:#5b626d;background:#fafbfc}.better{color:#1a7f37}.worse{color:#b42318}
td.neutral{color:#1e2126}p.note{color:#5b626d;font-size:14px}
.scroll{max-width:100%;overflow-x:auto;-webkit-overflow-scrolling:touch}.scroll table{margin:0}
@media (max-width:900px){main{padding:12px}table{font-size:12px}th,td{padding:3px 5px}.grid2{grid-template-columns:1fr}}
img{max-width:100%;height:auto;border:1px solid #e3e6ea;display:block;margin:8px 0}
.grid2{display:grid;grid-template-columns:1fr 1fr;gap:12px}
.kv td:first-child{color:#5b626d}
pre{background:#f6f8fa;border:1px solid #e3e6ea;padding:10px;overflow:auto;font-size:13px}
figure{margin:0}figcaption{color:#5b626d;font-size:14px;margin-bottom:14px}
)";

}  // namespace

void check_report_inputs(const std::string& dir_s) {
  const fs::path dir(dir_s);
  const auto need = [&](const char* name, const std::string& why) {
    if (!fs::is_regular_file(dir / name))
      throw sim::InputError(sim::Diagnostic{(dir / name).string(), 0, "", "missing (" + why + ")"});
  };
  const std::string rerun = "a batch writes it; rerun the batch, or crowdsight merge its shards";
  need("summary.json", rerun);
  const data::Json s = data::read_json((dir / "summary.json").string());  // file:line on bad JSON
  const std::string summary = (dir / "summary.json").string();
  if (!s.is_object()) throw sim::InputError(sim::Diagnostic{summary, 0, "", "must be a JSON object"});
  if (const auto n = s.number("seeds"); !n || *n < 1)
    throw sim::InputError(sim::Diagnostic{summary, 0, "seeds", "missing or not a positive number"});
  if (!s.get("paper_table"))
    throw sim::InputError(sim::Diagnostic{
        summary, 0, "paper_table",
        "missing: written by an older crowdsight (before protocol v2) or damaged; rerun the batch"});
  need("scatter.csv", rerun);
  need("cost_bins.csv", rerun);
  if (s.get("navigation")) need("navigation_paths.csv", rerun + " (summary.json has navigation results)");
  if (fs::is_regular_file(dir / "manifest.json")) {
    const data::Json m = data::read_json((dir / "manifest.json").string());
    const auto format = m.number("format");
    if (!format || *format != kSeedFormatVersion)
      throw sim::InputError(
          sim::Diagnostic{(dir / "manifest.json").string(), 0, "format",
                          "is " + num_or_dash(format, 0) + ", this crowdsight reads format " +
                              std::to_string(kSeedFormatVersion) + ": rerun the batch with this version"});
  }
}

std::string write_report(const std::string& dir_s, const ReportDef& def) {
  const auto t0 = std::chrono::steady_clock::now();
  const fs::path dir(dir_s);
  const auto plots = write_batch_plots(dir_s, def.plots);
  data::Json s;
  if (fs::exists(dir / "summary.json")) s = data::read_json((dir / "summary.json").string());
  const std::string scenario_field = s.string("scenario");
  const data::Json* run = s.get("run");

  // Sample frames: find the scenario file, pick a moment, simulate that seed again.
  Sample sample;
  std::string scenario_text, scenario_used;
  std::optional<Experiment> experiment;
  {
    std::vector<fs::path> candidates;
    if (!def.scenario_path.empty()) candidates.push_back(def.scenario_path);
    if (!scenario_field.empty()) {
      candidates.push_back(scenario_field);
      if (run && !run->string("scenario_absolute").empty())
        candidates.push_back(run->string("scenario_absolute"));
      candidates.push_back(dir / scenario_field);
      candidates.push_back(dir.parent_path() / scenario_field);
    }
    for (const auto& c : candidates)
      if (!c.empty() && fs::is_regular_file(c)) {
        scenario_used = c.string();
        break;
      }
    if (!scenario_used.empty()) {
      // The batch's own --set values (manifest.json) unless the caller gave some: same episodes.
      experiment =
          load_experiment(scenario_used, def.overrides.empty() ? batch_overrides(dir_s) : def.overrides);
      scenario_text = data::read_text(scenario_used);
    }
  }
  const sim::Scenario* scenario = experiment ? &experiment->scenario : nullptr;
  if (def.sample_frames && scenario) {
    const auto moment = pick_moment(dir, def.sample_dt_s, scenario->duration);
    const std::uint64_t seed =
        moment ? moment->first : static_cast<std::uint64_t>(s.number("first_seed").value_or(0));
    const double t = moment ? moment->second : std::min(scenario->duration / 2, 10.0);
    sample = render_sample(*experiment, seed, t, def);
    sample.chosen = moment.has_value();
  } else if (def.sample_frames) {
    sample.note = "Scenario file not found (" +
                  (scenario_field.empty() ? std::string("no scenario in summary.json") : scenario_field) +
                  "); pass --scenario to draw sample frames.";
  }
  if (!sample.pngs.empty()) {
    fs::create_directories(dir / "frames_sample");
    const char* names[3] = {"t_minus_dt.png", "t.png", "t_plus_dt.png"};
    for (std::size_t i = 0; i < sample.pngs.size(); ++i)
      sim::write_file_atomic((dir / "frames_sample" / names[i]).string(), sample.pngs[i]);
  }

  std::string command = def.command;
  if (command.empty() && run) command = run->string("command");
  if (command.empty())
    command = "crowdsight batch " + (scenario_field.empty() ? std::string("SCENARIO.yaml") : scenario_field) +
              " --seeds " + num_or_dash(s.number("seeds"), 0) + " --first-seed " +
              num_or_dash(s.number("first_seed"), 0) + " --out " + dir_s;

  std::ostringstream h;
  const std::string name = s.string("scenario_name", scenario ? scenario->name : "batch");
  h << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n<title>crowdsight report: "
    << esc(name)
    << "</title>\n<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n<style>" << kStyle
    << "</style></head>\n<body><main>\n";
  const data::Json* paper_table = s.get("paper_table");
  const data::Json* eval_def = s.get("eval");
  h << "<h1>crowdsight report: " << esc(name)
    << "</h1>\n<p class=\"lead\">People as sensors: obstacles hidden from the "
       "robot's LiDAR predicted from how visible people swerve. "
    << num_or_dash(s.number("seeds"), 0) << " seeds from " << num_or_dash(s.number("first_seed"), 0) << ", "
    << num_or_dash(data::paper_reading(s).number("predictions"), 0)
    << " scored predictions (first confirmation, within "
    << num_or_dash(eval_def ? eval_def->number("max_range_m") : std::optional<double>(3.0), 1) << " m)";
  if (paper_table)
    h << "; " << num_or_dash(paper_table->number("self"), 0)
      << " more lie on the very person who swerved (<b>Self</b>) and are left out, as in the paper";
  h << ".</p>\n";

  // Headline numbers: the paper table's reading (Self excluded, location reading), as table.md.
  const data::Json* me = s.get("mean_error_m");
  h << "<table class=\"kv\"><tbody>\n";
  h << "<tr><td>Incorrect predictions (error &gt; 0.4 m)</td><td>"
    << num_or_dash(overall_pct(s, "incorrect"), 1, " %") << "</td></tr>\n";
  if (const data::Json* pf = s.get("per_frame"))
    h << "<tr><td>Incorrect, every prediction at every frame (what a planner is handed)</td><td>"
      << num_or_dash(table_pct(*pf, "incorrect"), 1, " %") << "</td></tr>\n";
  if (paper_table)
    h << "<tr><td>Unseen: the prediction lies where the LiDAR cannot see (location reading)</td><td>"
      << num_or_dash(overall_pct(s, "unseen"), 1, " %") << "</td></tr>\n";
  if (me)
    h << "<tr><td>Mean error: agent / obstacle / unseen (strict)</td><td>"
      << num_or_dash(me->number("agent"), 3) << " / " << num_or_dash(me->number("obstacle"), 3) << " / "
      << num_or_dash(me->number("unseen"), 3) << " m</td></tr>\n";
  h << "<tr><td>Hidden recall (hidden entities predicted within 0.4 m before the LiDAR saw them)</td><td>"
    << num_or_dash(s.number("hidden_recall"), 3) << "</td></tr>\n";
  h << "<tr><td>Lead time, median</td><td>" << num_or_dash(s.number("lead_time_s_median"), 2, " s")
    << "</td></tr>\n";
  h << "<tr><td>Frames simulated</td><td>" << num_or_dash(s.number("frames"), 0) << "</td></tr>\n";
  h << "</tbody></table>\n";

  // Scenario.
  h << "<h2>Scenario</h2>\n<p>" << esc(scenario_field.empty() ? scenario_used : scenario_field);
  // The --set overrides the batch applied: the numbers are not those of the file as written.
  std::string overrides;
  if (const data::Json* set = s.get("set"); set && set->type == data::Json::Type::Array)
    for (const auto& kv : set->arr)
      if (kv.type == data::Json::Type::String)
        overrides += (overrides.empty() ? "" : ", ") + std::string("<code>--set ") + esc(kv.s) + "</code>";
  if (!overrides.empty())
    h << ", run with " << overrides
      << " (the file below is as written; every number here is of the overridden "
      << "scenario, <code>full</code> included)";
  h << "</p>\n";
  if (!sample.overview.empty())
    h << "<figure>" << img_tag(sample.overview, "scenario overview") << "<figcaption>Seed " << sample.seed
      << " at t = 0: static obstacles (solid = seen by the LiDAR, hatched = hidden), people, the robot and "
         "its "
         "visible region.</figcaption></figure>\n";
  if (!scenario_text.empty())
    h << "<details><summary>Scenario file</summary><pre>" << esc(scenario_text) << "</pre></details>\n";

  // Table.
  h << (is_paper_scenario(s.string("scenario_name"), s.string("scenario"))
            ? "<h2>Predictions by distance band, beside the paper's Table 1</h2>\n"
            : "<h2>Predictions by distance band</h2>\n")
    << table_html(s);
  h << occlusion_html(s);
  h << "<p>Classes (eval/README.md section 3, protocol v2): <b>Incorrect</b> error &gt; 0.4 m; else "
       "<b>Self</b> the nearest entity is a person, in view or not, whose swerve supports the prediction "
       "(left out of the shares); else <b>Unseen</b> the prediction lies where the LiDAR cannot see "
       "(location reading; table.md has the strict reading, the nearest entity hidden, beside it); else "
       "<b>Agent</b> a person; else <b>Obstacle</b>.</p>\n";

  // Plots.
  h << "<h2>Plots</h2>\n";
  const bool paper_bars = is_paper_scenario(s.string("scenario_name"), s.string("scenario"));
  const std::vector<std::pair<std::string, std::string>> captions = {
      {"scatter.png",
       "Prediction error vs cost, coloured by class, with the 0.4 m margin (the paper's left panel)."},
      {"cost_bins.png", "Mean error per cost bin and class (the paper's right panel)."},
      {"bands.png", paper_bars ? "The band table as stacked bars, ours beside the paper's."
                               : "The band table as stacked bars (not the paper's setup: no paper bars)."},
      {"lead_time.png", "How long before first sight hidden entities were predicted."},
      {"ablations.png",
       "Per variant: the incorrect share of its predictions (first confirmation, Self excluded, location "
       "reading) and its hidden-space AP, with the constant prior dashed. A low incorrect share alone can be "
       "bought by predicting little: read the two together. lidar_only's predictions are the memory's "
       "occupied cells, where its rays ended, so it is never incorrect and says nothing about hidden space "
       "beyond what it saw; combined inherits them."}};
  for (const auto& [file, cap] : captions) {
    const fs::path p = dir / "plots" / file;
    if (!fs::exists(p)) continue;
    h << "<figure>" << img_tag(data::read_text(p.string()), file) << "<figcaption>" << esc(cap)
      << "</figcaption></figure>\n";
  }

  // Sample sequence.
  h << "<h2>Sample frames: t &minus; &delta;t, t, t + &delta;t</h2>\n";
  if (!sample.pngs.empty()) {
    h << "<p>Seed " << sample.seed << ", t = " << draw::fmt(sample.t, 2)
      << (sample.chosen ? " s (the first prediction of a hidden entity in the batch)"
                        : " s (an arbitrary moment: predictions.csv has no prediction of a hidden entity far "
                          "enough from the episode's ends)")
      << ", &delta;t = " << draw::fmt(def.sample_dt_s, 2) << " s. Ellipses are the 1&sigma; and "
      << "2&sigma; regions of the fused predictions, coloured by cost; solid = front estimate, dashed = "
         "side."
      << (scenario && scenario->robot.has_goal
              ? " The robot stands at its start here: the occlusion metrics score the scenario with the "
                "robot "
                "fixed; the closed-loop episodes, with the robot driving to its goal, are in the navigation "
                "section (and <code>crowdsight run --nav-variant V --frames</code> draws them)."
              : "")
      << "</p>\n";
    const char* labels[3] = {"t − δt", "t", "t + δt"};
    for (std::size_t i = 0; i < sample.pngs.size(); ++i)
      h << "<figure>" << img_tag(sample.pngs[i], labels[i]) << "<figcaption>" << labels[i] << " = "
        << draw::fmt(sample.times[i], 2) << " s</figcaption></figure>\n";
  }
  if (!sample.note.empty()) h << "<p>" << esc(sample.note) << "</p>\n";

  // Navigation (issue 12): only when the scenario has a robot goal.
  h << navigation_html(dir, s, scenario ? &*scenario : nullptr,
                       [](const std::string& png, const std::string& alt) { return img_tag(png, alt); });

  // Ablations.
  h << "<h2>Ablations</h2>\n" << ablation_html(s);

  // Run.
  const double report_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  h << "<h2>Run</h2>\n<table class=\"kv\"><tbody>\n";
  if (run) {
    h << "<tr><td>Batch wall time</td><td>" << num_or_dash(run->number("wall_time_s"), 1, " s")
      << "</td></tr>\n";
    h << "<tr><td>Jobs</td><td>" << num_or_dash(run->number("jobs"), 0) << "</td></tr>\n";
    h << "<tr><td>Seeds run / reused</td><td>" << num_or_dash(run->number("seeds_run"), 0) << " / "
      << num_or_dash(run->number("seeds_reused"), 0) << "</td></tr>\n";
  }
  h << "<tr><td>Report drawn in</td><td>" << draw::fmt(report_s, 1) << " s</td></tr>\n";
  h << "<tr><td>result_hash</td><td><code>" << esc(s.string("result_hash", "-")) << "</code></td></tr>\n";
  h << "</tbody></table>\n<p>Reproduce:</p>\n<pre>" << esc(command) << "\ncrowdsight report " << esc(dir_s)
    << "</pre>\n";
  h << "</main></body></html>\n";
  const std::string path = (dir / "report.html").string();
  sim::write_file_atomic(path, h.str());
  return path;
}

}  // namespace crowdsight::eval
