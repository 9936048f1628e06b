#include <crowdsight/eval/counted.hpp>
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

namespace {

std::string fmt(const char* f, auto... args) {
  char buf[512];
  const int n = std::snprintf(buf, sizeof buf, f, args...);
  return std::string(buf, static_cast<std::size_t>(std::clamp(n, 0, static_cast<int>(sizeof buf) - 1)));
}

}  // namespace

ReplayReport run_replay(const ReplayOptions& o, std::ostream& log) {
  const auto t0 = std::chrono::steady_clock::now();
  for (const auto& n : o.experiment.scenario.dataset.notes) log << "[replay] " << n << "\n";
  if (o.experiment.scenario.obstacles.empty() && !o.experiment.scenario.bounds.walls)
    log << "[replay] no obstacle map: predictions are scored against people only (a prediction near no "
           "person is Incorrect; Obstacle means the person whose swerve produced it)\n";
  std::vector<sim::Scenario> scenarios;
  std::vector<ReplayPose> poses = o.poses;
  if (poses.empty() && o.auto_poses > 0) {
    PoseChoiceDef pd = o.pose_choice;
    pd.count = o.auto_poses;
    const PoseChoice ch = choose_poses(o.experiment.scenario, pd);
    log << describe_pose_choice(ch, o.experiment.scenario.lidar.range_max);
    if (ch.chosen.empty())
      throw sim::InputError(
          sim::Diagnostic{o.experiment.scenario.path, 0, "--poses",
                          "no robot pose keeps clear of every track and obstacle; give --robot"});
    for (const auto& c : ch.chosen) poses.push_back(c.pose);
  }
  if (poses.empty())
    poses.push_back(
        {o.experiment.scenario.robot.x, o.experiment.scenario.robot.y, o.experiment.scenario.robot.yaw});
  // Every pose (given, chosen, or the scenario's own) must see something recorded, checked against the
  // recording itself before the world grows to hold the pose. One a recorded person walks through is
  // allowed (it may be what the user wants) but said, since recorded people do not avoid the robot.
  const char* pose_source = !o.poses.empty() ? "--robot" : o.auto_poses > 0 ? "--poses" : "robot";
  for (std::size_t k = 0; k < poses.size(); ++k) {
    const auto& sc = o.experiment.scenario;
    const auto& p = poses[k];
    const PoseSurroundings ps = pose_surroundings(sc, p);
    const double reach = sc.lidar.range_max, person_r = sc.dataset.person_radius;
    if (ps.nearest_person_m - person_r > reach && ps.nearest_obstacle_m > reach)
      throw sim::InputError(sim::Diagnostic{
          pose_source, 0, "",
          fmt("pose %zu at (%.6g, %.6g): no recorded person comes within the LiDAR's %.3g m (the nearest "
              "passes %.3g m from the robot's centre)%s: nothing could be seen or scored",
              k, p.x, p.y, reach, ps.nearest_person_m,
              sc.obstacles.empty() ? ""
                                   : fmt(" and the map is %.3g m away", ps.nearest_obstacle_m).c_str())});
    if (ps.nearest_person_m <= sc.robot.radius + person_r)
      log << fmt(
          "[replay] warning: pose %zu at (%.6g, %.6g): recorded person %d walks through the robot "
          "(%.2f m from its centre at t = %.1f s); recorded people do not avoid it, and what they hide "
          "or reveal there is not what a robot standing there would see (--poses keeps clear of "
          "every track)\n",
          k, p.x, p.y, ps.person_id, ps.nearest_person_m, ps.person_t);
  }
  sim::Bounds bounds = o.experiment.scenario.bounds;
  if (o.experiment.scenario.dataset.auto_bounds)  // bounds from the data: make room for every pose too
    for (const auto& p : poses) {
      bounds.min = bounds.min.cwiseMin(Eigen::Vector2d(p.x - 1.0, p.y - 1.0));
      bounds.max = bounds.max.cwiseMax(Eigen::Vector2d(p.x + 1.0, p.y + 1.0));
    }
  // A duration past the recording's last sample would add frames with nobody in them (they dilute every
  // per-frame number): the replay ends with the recording, and says so.
  double recording_end = -1e300;
  for (const auto& tr : o.experiment.scenario.recorded)
    if (!tr.samples.empty()) recording_end = std::max(recording_end, tr.samples.back().t);
  const double duration = recording_end > 0.0 ? std::min(o.experiment.scenario.duration, recording_end)
                                              : o.experiment.scenario.duration;
  if (duration < o.experiment.scenario.duration)
    log << fmt(
        "[replay] warning: duration %.6g s runs past the recording's end at %.6g s: replaying %.6g s\n",
        o.experiment.scenario.duration, recording_end, duration);
  for (std::size_t k = 0; k < poses.size(); ++k) {
    sim::Scenario s = o.experiment.scenario;
    s.duration = duration;
    s.bounds = bounds;
    s.robot.x = poses[k].x, s.robot.y = poses[k].y, s.robot.yaw = poses[k].yaw;
    auto ds = sim::validate_scenario(s);
    if (!ds.empty()) {
      for (auto& d : ds) d.key = fmt("--robot %zu (%.6g, %.6g): ", k, poses[k].x, poses[k].y) + d.key;
      throw sim::InputError(std::move(ds));
    }
    scenarios.push_back(std::move(s));
  }
  const auto variants = make_variants(o.experiment.predictor, o.ablations, o.experiment.costmap);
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
  // A rerun into the same directory replaces what an earlier replay left (its poses/pose_k, and the
  // report drawn from it): nothing of two runs is mixed.
  {
    std::error_code ec;
    bool old_report = false;
    for (const char* stale : {"report.html", "plots", "frames_sample"})
      if (fs::exists(dir / stale, ec)) old_report = fs::remove_all(dir / stale, ec) > 0 || old_report;
    if (fs::exists(dir / "poses", ec)) fs::remove_all(dir / "poses", ec);
    if (old_report)
      log << "[replay] removed the report of an earlier run in " << dir.string() << " (crowdsight report "
          << dir.string() << " draws this run's)\n";
  }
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
  OutputWriter writer(dir.string(), o.experiment.eval);
  std::string poses_csv = "pose,x,y,yaw_deg,frames,predictions_first,hidden_eligible,hidden_recalled\n";
  for (std::size_t k = 0; k < poses.size(); ++k) {
    const SeedResult& r = rep.per_pose[k];
    const std::string text = serialize_seed(r, cfg, o.experiment.eval);
    writer.add(r, text);
    Aggregate one;
    one.add_seed(r, o.experiment.eval);
    one.result_hash = hex64(fnv1a64(text));
    RunInfo pi = info;
    pi.first_seed = k;
    pi.seeds = 1;
    const fs::path pd = dir / "poses" / ("pose_" + std::to_string(k));
    fs::create_directories(pd);
    sim::write_file_atomic((pd / "summary.json").string(), summary_json(one, pi));
    sim::write_file_atomic((pd / "table.md").string(), table_markdown(one, pi));
    const auto& st = r.stats.front();
    poses_csv += fmt("%zu,%.3f,%.3f,%.1f,%" PRId64 ",%" PRId64 ",%" PRId64 ",%" PRId64 "\n", k, poses[k].x,
                     poses[k].y, poses[k].yaw * 180.0 / std::numbers::pi, r.frames, st.table[0].in_range(),
                     st.recall.eligible, st.recall.recalled);
  }
  rep.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  info.wall_s = rep.wall_s;
  sim::write_file_atomic((dir / "poses.csv").string(), poses_csv);
  const Aggregate all = writer.finish(info);
  rep.result_hash = all.result_hash;
  if (!all.stats.empty()) {
    const auto& t = all.stats[0].table_location[0];  // the paper table's reading, as batch prints it
    const auto& rc = all.stats[0].recall;
    std::string scored = "nothing scored (no prediction within range)";
    if (t.in_range_paper() > 0)
      scored = fmt("%s, incorrect %.1f %%", paper_count_phrase(t, "range").c_str(),
                   t.overall_pct_paper(PredClass::Incorrect).value_or(0.0));
    else if (t.self() > 0)
      scored = fmt("nothing scored but %s (on the person who swerved)",
                   counted(t.self(), "Self prediction", "Self predictions").c_str());
    std::string recall = "no hidden entity anyone reacted to (recall not scored)";
    if (rc.eligible > 0)
      recall = fmt("hidden recall %.3f (%" PRId64 "/%" PRId64 ")", rc.recall().value_or(0.0), rc.recalled,
                   rc.eligible);
    log << fmt("[replay] %s, %" PRId64 " frames, %s, %s, %.1f s wall -> %s\n",
               counted(poses.size(), "pose", "poses").c_str(), all.frames, scored.c_str(), recall.c_str(),
               rep.wall_s, dir.string().c_str());
  }
  return rep;
}

}  // namespace crowdsight::eval
