#include <crowdsight/eval/motion_report.hpp>
#include <crowdsight/sim/atomic_file.hpp>
#include <crowdsight/sim/diagnostics.hpp>
#include <crowdsight/sim/scenario_loader.hpp>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <filesystem>

namespace crowdsight::eval {

namespace fs = std::filesystem;

const std::vector<MetricInfo>& motion_metrics() {
  static const std::vector<MetricInfo> m{{"speed", "speed", "m/s"},
                                         {"turning", "turning angle per 0.4 s", "deg"},
                                         {"nn_distance", "nearest-neighbour distance", "m"},
                                         {"swerve_obstacle", "obstacle distance at swerve onset", "m"}};
  return m;
}

const std::vector<double>& metric_samples(const MotionSamples& s, std::size_t index) {
  switch (index) {
    case 0:
      return s.speed;
    case 1:
      return s.turning_deg;
    case 2:
      return s.nn_distance;
    default:
      return s.swerve_obstacle_m;
  }
}

namespace {

const char* model_name(sim::WalkerModelKind m) {
  switch (m) {
    case sim::WalkerModelKind::Reactive:
      return "reactive";
    case sim::WalkerModelKind::SocialForce:
      return "social_force";
    case sim::WalkerModelKind::Orca:
      return "orca";
  }
  return "?";
}

sim::Scenario dataset_scenario(const std::string& dataset) {
  std::error_code ec;
  const fs::path p(dataset);
  if (!fs::exists(p, ec)) throw sim::InputError(sim::Diagnostic{dataset, 0, "", "no such dataset"});
  const bool dir = fs::is_directory(p, ec);
  const std::string text = "name: walkers_real\ndataset: {format: " + std::string(dir ? "ewap" : "csv") +
                           ", path: \"" + fs::absolute(p).lexically_normal().string() + "\"}\n";
  return sim::parse_scenario(text, dataset);
}

double mean(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return v.empty() ? 0.0 : s / static_cast<double>(v.size());
}

std::string fmt(double v, int digits) {
  char b[64];
  std::snprintf(b, sizeof b, "%.*f", digits, v);
  return b;
}

}  // namespace

WalkerCheckResult run_walker_check(const WalkerCheckOptions& o) {
  WalkerCheckResult res;
  {
    const sim::Scenario real = dataset_scenario(o.dataset);
    fs::path norm = fs::absolute(o.dataset).lexically_normal();
    if (norm.filename().empty()) norm = norm.parent_path();
    res.dataset_name = norm.filename().string();
    const auto obstacles = scenario_obstacles(real);
    std::vector<sim::Obstacle> statics;
    for (const auto& ob : obstacles) statics.push_back(ob);
    collect_motion(series_from_recorded(real.recorded, o.motion), statics, o.motion, res.real);
  }
  const int jobs = o.jobs > 0 ? o.jobs : tbb::info::default_concurrency();
  tbb::task_arena arena(jobs);
  for (const auto& file : o.scenarios) {
    const sim::Scenario base = sim::load_scenario(file);
    std::vector<sim::WalkerModelKind> models;
    for (const auto& m : o.models) {
      if (m == "reactive")
        models.push_back(sim::WalkerModelKind::Reactive);
      else if (m == "social_force")
        models.push_back(sim::WalkerModelKind::SocialForce);
      else if (m == "orca")
        models.push_back(sim::WalkerModelKind::Orca);
      else
        throw sim::InputError(
            sim::Diagnostic{"--models", 0, "", "expected reactive, social_force or orca, got '" + m + "'"});
    }
    if (models.empty()) models.push_back(base.walker.model);
    for (const auto model : models) {
      sim::Scenario s = base;
      s.walker.model = model;
      const std::size_t n = static_cast<std::size_t>(std::max(o.seeds, 0));
      std::vector<MotionSamples> per(n);
      std::vector<sim::WalkerStats> stats(n);
      arena.execute([&] {
        tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 1),
                          [&](const tbb::blocked_range<std::size_t>& r) {
                            for (std::size_t i = r.begin(); i != r.end(); ++i)
                              per[i] = simulate_motion(s, o.first_seed + i, o.motion, &stats[i]);
                          });
      });
      WalkerCheckRow row;
      row.scenario = base.name;
      row.model = model_name(model);
      for (std::size_t i = 0; i < n; ++i) {  // in seed order: deterministic for any thread count
        row.samples.append(per[i]);
        row.stuck_events += stats[i].stuck_events;
        row.goals_reached += stats[i].goals_reached;
        row.max_stuck_s = std::max(row.max_stuck_s, stats[i].max_stuck_s);
      }
      res.rows.push_back(std::move(row));
    }
  }
  return res;
}

std::string write_walker_check(const WalkerCheckResult& r, const WalkerCheckOptions& o) {
  fs::create_directories(o.out_dir);
  const auto& metrics = motion_metrics();
  std::string md = "# Walkers against recorded people (" + r.dataset_name + ")\n\n";
  md += "Two-sample KS statistic / Wasserstein-1 distance of each simulated distribution against " +
        r.dataset_name + "'s, seeds " + std::to_string(o.first_seed) + "–" +
        std::to_string(o.first_seed + static_cast<std::uint64_t>(std::max(o.seeds, 1)) - 1) +
        " (eval/README.md, \"Walkers against recorded people\").\n\n";
  md += "| scenario | model |";
  for (const auto& m : metrics) md += std::string(" ") + m.key + " KS | " + m.key + " W1 (" + m.unit + ") |";
  md += " stuck events | longest immobile (s) |\n|---|---|";
  for (std::size_t i = 0; i < metrics.size(); ++i) md += "---:|---:|";
  md += "---:|---:|\n";
  nlohmann::json j;
  j["dataset"] = r.dataset_name;
  j["seeds"] = o.seeds;
  j["first_seed"] = o.first_seed;
  j["step_s"] = o.motion.step_s;
  j["swerve_deg"] = o.motion.swerve_deg;
  j["command"] = o.command_line;
  nlohmann::json real;
  for (std::size_t k = 0; k < metrics.size(); ++k) {
    const auto& v = metric_samples(r.real, k);
    real[metrics[k].key] = {{"n", v.size()}, {"mean", mean(v)}};
  }
  j["real"] = real;
  j["rows"] = nlohmann::json::array();
  for (const auto& row : r.rows) {
    md += "| " + row.scenario + " | " + row.model + " |";
    nlohmann::json jr;
    jr["scenario"] = row.scenario;
    jr["model"] = row.model;
    jr["stuck_events"] = row.stuck_events;
    jr["goals_reached"] = row.goals_reached;
    jr["max_immobile_s"] = row.max_stuck_s;
    for (std::size_t k = 0; k < metrics.size(); ++k) {
      const auto& sim_v = metric_samples(row.samples, k);
      const auto& real_v = metric_samples(r.real, k);
      const double ks = ks_statistic(sim_v, real_v), w1 = wasserstein1(sim_v, real_v);
      md += " " + fmt(ks, 3) + " | " + fmt(w1, k == 1 ? 2 : 3) + " |";
      jr[metrics[k].key] = {{"ks", ks}, {"w1", w1}, {"n", sim_v.size()}, {"mean", mean(sim_v)}};
    }
    md += " " + std::to_string(row.stuck_events) + " | " + fmt(row.max_stuck_s, 1) + " |\n";
    j["rows"].push_back(jr);
  }
  md += "\nMeans (simulated rows, then " + r.dataset_name + "):\n\n| scenario | model |";
  for (const auto& m : metrics) md += std::string(" ") + m.key + " (" + m.unit + ") |";
  md += " samples (speed) |\n|---|---|";
  for (std::size_t i = 0; i < metrics.size(); ++i) md += "---:|";
  md += "---:|\n";
  for (const auto& row : r.rows) {
    md += "| " + row.scenario + " | " + row.model + " |";
    for (std::size_t k = 0; k < metrics.size(); ++k)
      md += " " + fmt(mean(metric_samples(row.samples, k)), 2) + " |";
    md += " " + std::to_string(row.samples.speed.size()) + " |\n";
  }
  md += "| " + r.dataset_name + " | recorded |";
  for (std::size_t k = 0; k < metrics.size(); ++k) md += " " + fmt(mean(metric_samples(r.real, k)), 2) + " |";
  md += " " + std::to_string(r.real.speed.size()) + " |\n";
  sim::write_file_atomic((fs::path(o.out_dir) / "table.md").string(), md);
  sim::write_file_atomic((fs::path(o.out_dir) / "summary.json").string(), j.dump(2) + "\n");
  return md;
}

}  // namespace crowdsight::eval
