#include <crowdsight/eval/hashing.hpp>
#include <crowdsight/eval/replay.hpp>
#include <crowdsight/eval/summary.hpp>
#include <crowdsight/eval/table.hpp>
#include <crowdsight/sim/atomic_file.hpp>
#include <crowdsight/sim/diagnostics.hpp>
#include <crowdsight/sim/scenario_loader.hpp>

#include <tbb/blocked_range.h>
#include <tbb/info.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <chrono>
#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>
#include <ostream>

namespace crowdsight::eval {

namespace fs = std::filesystem;

std::vector<ReplayPose> default_eth_poses() {
  constexpr double kDeg = std::numbers::pi / 180.0;
  return {
      {13.2, 4.2, 90.0 * kDeg},   // south of the door: the door frame and people leaving hide each other
      {12.5, 8.5, 180.0 * kDeg},  // north of the door, against the building wall people walk along
      {10.0, 3.0, 90.0 * kDeg},   // beside the stream: near people hide far ones (no map nearby)
  };
}

namespace {

std::string fmt(const char* f, auto... args) {
  char buf[512];
  const int n = std::snprintf(buf, sizeof buf, f, args...);
  return std::string(buf, static_cast<std::size_t>(std::clamp(n, 0, static_cast<int>(sizeof buf) - 1)));
}

std::string entity_label(EntityRef e) {
  if (e.kind == EntityKind::Obstacle) return "o" + std::to_string(e.id);
  if (e.kind == EntityKind::Person) return "p" + std::to_string(e.id);
  return "-";
}

}  // namespace

ReplayReport run_replay(const ReplayOptions& o, std::ostream& log) {
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<sim::Scenario> scenarios;
  std::vector<ReplayPose> poses = o.poses;
  if (poses.empty())
    poses.push_back(
        {o.experiment.scenario.robot.x, o.experiment.scenario.robot.y, o.experiment.scenario.robot.yaw});
  sim::Bounds bounds = o.experiment.scenario.bounds;
  if (o.experiment.scenario.dataset.auto_bounds)  // bounds from the data: make room for every pose too
    for (const auto& p : poses) {
      bounds.min = bounds.min.cwiseMin(Eigen::Vector2d(p.x - 1.0, p.y - 1.0));
      bounds.max = bounds.max.cwiseMax(Eigen::Vector2d(p.x + 1.0, p.y + 1.0));
    }
  for (std::size_t k = 0; k < poses.size(); ++k) {
    sim::Scenario s = o.experiment.scenario;
    s.bounds = bounds;
    s.robot.x = poses[k].x, s.robot.y = poses[k].y, s.robot.yaw = poses[k].yaw;
    auto ds = sim::validate_scenario(s);
    if (!ds.empty()) {
      for (auto& d : ds) d.key = "--robot " + std::to_string(k) + ": " + d.key;
      throw sim::InputError(std::move(ds));
    }
    scenarios.push_back(std::move(s));
  }
  const auto variants = make_variants(o.experiment.predictor, o.ablations);
  std::string pose_text;
  for (const auto& p : poses) pose_text += fmt("%.17g,%.17g,%.17g\n", p.x, p.y, p.yaw);
  const std::string cfg = config_hash(o.scenario_text + "\nposes\n" + pose_text, variants, o.experiment.eval);

  ReplayReport rep;
  rep.per_pose.resize(poses.size());
  const int jobs = o.jobs > 0 ? o.jobs : tbb::info::default_concurrency();
  tbb::task_arena arena(jobs);
  arena.execute([&] {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, poses.size(), 1), [&](const auto& r) {
      for (std::size_t k = r.begin(); k != r.end(); ++k)
        rep.per_pose[k] = evaluate_seed(scenarios[k], k, variants, o.experiment.eval);
    });
  });

  const fs::path dir(o.out_dir);
  fs::create_directories(dir / "poses");
  RunInfo info;
  info.scenario_path = o.experiment.scenario.path;
  info.scenario_name = o.experiment.scenario.name;
  info.config_hash = cfg;
  info.first_seed = 0;
  info.seeds = static_cast<std::int64_t>(poses.size());
  info.eval = o.experiment.eval;
  info.jobs = jobs;
  info.command_line = o.command_line;
  info.seeds_run = info.seeds;
  Aggregate all;
  std::string pred =
      "seed,time,x,y,distance,band,class,error,cost,timestamp,kind,source_track,sampling,pred_id,fused_count,"
      "entity\n";
  std::string scatter = "error,cost,class\n";
  std::string poses_csv = "pose,x,y,yaw_deg,frames,predictions_first,hidden_eligible,hidden_recalled\n";
  std::vector<std::string> labels;
  for (int b = 0; b <= band_count(o.experiment.eval); ++b) labels.push_back(band_label(b, o.experiment.eval));
  for (std::size_t k = 0; k < poses.size(); ++k) {
    const SeedResult& r = rep.per_pose[k];
    all.add_seed(r, o.experiment.eval);
    Aggregate one;
    one.add_seed(r, o.experiment.eval);
    one.result_hash = hex64(fnv1a64(serialize_seed(r, cfg, o.experiment.eval)));
    RunInfo pi = info;
    pi.first_seed = k;
    pi.seeds = 1;
    const fs::path pd = dir / "poses" / ("pose_" + std::to_string(k));
    fs::create_directories(pd);
    sim::write_file_atomic((pd / "summary.json").string(), summary_json(one, pi));
    sim::write_file_atomic((pd / "table.md").string(), table_markdown(one, pi));
    for (const auto& x : r.records) {
      pred += fmt("%zu,%.9g,%.9g,%.9g,%.9g,%s,%s,%.9g,%.9g,%.9g,%s,%d,%s,%" PRIu64 ",%d,%s\n", k, x.time, x.x,
                  x.y, x.distance, labels[static_cast<std::size_t>(x.band)].c_str(),
                  kClassNames[static_cast<std::size_t>(x.cls)].data(), x.error, x.cost, x.timestamp,
                  x.kind == predictor::EstimateKind::Front ? "front" : "side", x.source_track,
                  kSamplingNames[static_cast<std::size_t>(x.sampling)].data(), x.pred_id, x.fused_count,
                  entity_label(x.entity).c_str());
      if (x.sampling == Sampling::First && x.band < band_count(o.experiment.eval))
        scatter +=
            fmt("%.9g,%.9g,%s\n", x.error, x.cost, kClassNames[static_cast<std::size_t>(x.cls)].data());
    }
    const auto& st = r.stats.front();
    poses_csv += fmt("%zu,%.3f,%.3f,%.1f,%" PRId64 ",%" PRId64 ",%" PRId64 ",%" PRId64 "\n", k, poses[k].x,
                     poses[k].y, poses[k].yaw * 180.0 / std::numbers::pi, r.frames, st.table[0].in_range(),
                     st.recall.eligible, st.recall.recalled);
  }
  std::string text_all;
  for (const auto& r : rep.per_pose) text_all += serialize_seed(r, cfg, o.experiment.eval);
  all.result_hash = hex64(fnv1a64(text_all));
  rep.result_hash = all.result_hash;
  std::string bins = "sampling,class,cost_min,cost_max,count,mean_error_m\n";
  for (int m = 0; m < 2; ++m)
    for (int c = 0; c < kClassCount; ++c)
      for (int b = 0; b < kCostBins; ++b) {
        const auto n = all.bin_count[m][c][b];
        bins += fmt("%s,%s,%.1f,%.1f,%" PRId64 ",", kSamplingNames[m].data(), kClassNames[c].data(), b * 0.1,
                    (b + 1) * 0.1, n);
        if (n > 0) bins += fmt("%.6f", all.bin_error[m][c][b] / static_cast<double>(n));
        bins += "\n";
      }
  rep.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  info.wall_s = rep.wall_s;
  sim::write_file_atomic((dir / "predictions.csv").string(), pred);
  sim::write_file_atomic((dir / "scatter.csv").string(), scatter);
  sim::write_file_atomic((dir / "cost_bins.csv").string(), bins);
  sim::write_file_atomic((dir / "poses.csv").string(), poses_csv);
  sim::write_file_atomic((dir / "table.md").string(), table_markdown(all, info));
  sim::write_file_atomic((dir / "ablations.md").string(), ablations_markdown(all, info));
  sim::write_file_atomic((dir / "summary.json").string(), summary_json(all, info));
  if (!all.stats.empty()) {
    const auto& t = all.stats[0].table[0];
    const auto& rc = all.stats[0].recall;
    log << fmt(
        "[replay] %zu pose(s), %" PRId64 " frames, %" PRId64
        " predictions within range (first confirmation), incorrect %.1f %%, hidden recall %.3f (%" PRId64
        "/%" PRId64 "), %.1f s wall -> %s\n",
        poses.size(), all.frames, t.in_range(), t.overall_pct(PredClass::Incorrect).value_or(0.0),
        rc.recall().value_or(0.0), rc.recalled, rc.eligible, rep.wall_s, dir.string().c_str());
  }
  return rep;
}

}  // namespace crowdsight::eval
