// crowdsight run FILE --seed N --out DIR [--duration S]: simulate one episode and write it as CSV.
//
//   people.csv         frame,time,id,x,y,vx,vy,radius,stationary,visible,hits,reacting   (ground truth)
//   scans.csv          frame,time,robot_x,robot_y,robot_yaw,angle_min,angle_increment,r0..rN-1
//   tracks.csv         frame,time,id,x,y,vx,vy                  (what the robot's tracker reports)
//   obstacles.csv      id,type,boundary,cx,cy,radius,hx,hy,angle,vertices   (vertices "x y;x y;...")
//   obstacle_seen.csv  frame,time,id,seen                       (one row per obstacle per frame)
//   trajectories.txt   ETH/UCY text form "frame id x y", every person, every frame
#include "commands.hpp"

#include <crowdsight/eval/counted.hpp>
#include <crowdsight/eval/experiment.hpp>
#include <crowdsight/eval/navigation.hpp>
#include <crowdsight/eval/render_video.hpp>
#include <crowdsight/sim/atomic_file.hpp>
#include <crowdsight/sim/episode.hpp>

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

namespace crowdsight::cli {

namespace {

struct RunOptions {
  std::vector<std::string> sets;  // --set KEY=VALUE
  std::string file;
  std::uint64_t seed = 0;
  bool seed_given = false;
  std::string out;
  std::optional<double> duration;
  bool video = false, frames = false, costmap = false;  // rendering (eval/render_video.hpp)
  bool no_progress = false;
  std::string nav_variant = "predictor";  // a scenario with a robot goal: which planner drives (issue 12)
  bool nav_variant_given = false;
};

/// "[run] frame 120/600 (20%)  3.1 s elapsed  ETA 12.4 s" on stderr: in place on a terminal (at most
/// 4 per second), one line per 10 % otherwise. With `at_most` (a moving robot: the episode ends at the goal
/// or a collision) the total is a bound: "[run] frame 120 of at most 600  3.1 s elapsed", no ETA.
class RunProgress {
 public:
  RunProgress(std::int64_t total, bool enabled, bool at_most = false)
      : total_(std::max<std::int64_t>(1, total)),
        enabled_(enabled),
        at_most_(at_most),
        tty_(::isatty(2) == 1) {}
  /// The last line, with the frames the episode really had.
  void finish(std::int64_t done) {
    total_ = std::max<std::int64_t>(1, done);
    at_most_ = false;
    tick(total_);
  }
  void tick(std::int64_t done) {
    if (!enabled_) return;
    const auto now = std::chrono::steady_clock::now();
    const bool last = done >= total_;
    const std::int64_t step = done * 10 / total_;
    if (tty_ ? (!last && now - last_print_ < std::chrono::milliseconds(250)) : (step == last_step_ && !last))
      return;
    if (last && printed_last_) return;
    printed_last_ = last;
    last_step_ = step;
    last_print_ = now;
    const double el = std::chrono::duration<double>(now - start_).count();
    const double eta = done > 0 ? el / static_cast<double>(done) * static_cast<double>(total_ - done) : 0.0;
    char buf[160];
    if (at_most_)
      std::snprintf(buf, sizeof buf, "[run] frame %lld of at most %lld  %.1f s elapsed",
                    static_cast<long long>(done), static_cast<long long>(total_), el);
    else
      std::snprintf(buf, sizeof buf, "[run] frame %lld/%lld (%d%%)  %.1f s elapsed  ETA %.1f s",
                    static_cast<long long>(done), static_cast<long long>(total_),
                    static_cast<int>(100 * done / total_), el, std::max(0.0, eta));
    if (tty_)
      std::cerr << "\r" << buf << "   " << (last ? "\n" : "") << std::flush;
    else
      std::cerr << buf << "\n" << std::flush;
  }

 private:
  std::int64_t total_;
  bool enabled_, at_most_, tty_;
  bool printed_last_ = false;
  std::int64_t last_step_ = -1;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now(), last_print_{};
};

/// Fixed-format number (C locale, no stream state involved).
std::string num(double v, int digits = 4) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

const char* type_name(sim::ShapeType t) {
  switch (t) {
    case sim::ShapeType::Circle:
      return "circle";
    case sim::ShapeType::Box:
      return "box";
    case sim::ShapeType::Polygon:
      return "polygon";
  }
  return "?";
}

void write_obstacles(const std::string& path, const sim::World& world) {
  sim::AtomicFile f(path);
  auto& o = f.stream();
  o << "id,type,boundary,cx,cy,radius,hx,hy,angle,vertices\n";
  for (const auto& ob : world.obstacles()) {
    const auto& s = ob.shape;
    std::string verts;
    for (const auto& v : ob.outline) verts += (verts.empty() ? "" : ";") + num(v.x()) + " " + num(v.y());
    const sim::Vec2 c = s.type == sim::ShapeType::Polygon ? ob.bound_center : s.center;
    o << ob.id << ',' << type_name(s.type) << ',' << (ob.boundary ? 1 : 0) << ',' << num(c.x()) << ','
      << num(c.y()) << ',' << num(s.type == sim::ShapeType::Circle ? s.radius : 0.0) << ','
      << num(s.type == sim::ShapeType::Box ? s.half_extents.x() : 0.0) << ','
      << num(s.type == sim::ShapeType::Box ? s.half_extents.y() : 0.0) << ','
      << num(s.type == sim::ShapeType::Box ? s.angle : 0.0, 6) << ',' << verts << '\n';
  }
  f.commit();
}

int run(const RunOptions& opt) {
  sim::Overrides overrides;
  for (const auto& t : opt.sets) overrides.push_back(sim::parse_override(t));
  if (opt.costmap && !opt.video && !opt.frames)
    throw sim::InputError(
        sim::Diagnostic{"--costmap", 0, "", "draws into the video or the frames: add --video or --frames"});
  eval::Experiment experiment = eval::load_experiment(opt.file, overrides);
  sim::Scenario& scenario = experiment.scenario;
  if (opt.duration) scenario.duration = *opt.duration;
  const std::uint64_t seed = opt.seed_given ? opt.seed : scenario.seed;
  // Every option is checked before anything is written.
  int variant = -1;
  for (int v = 0; v < eval::kNavVariantCount; ++v)
    if (opt.nav_variant == eval::kNavVariantNames[static_cast<std::size_t>(v)]) variant = v;
  if (variant < 0)  // (CLI11 checks the name too; this keeps run() safe for other callers)
    throw sim::InputError(
        sim::Diagnostic{"--nav-variant", 0, "",
                        "expected lidar_only, predictor, oracle or memory, got '" + opt.nav_variant + "'"});
  if (opt.nav_variant_given && !scenario.robot.has_goal)
    throw sim::InputError(sim::Diagnostic{"--nav-variant", 0, "",
                                          opt.file +
                                              " has no robot.goal: its robot stands still and no planner "
                                              "drives it (give robot.goal to run the closed loop)"});
  prepare_out_dir(opt.out);
  const std::string dir = opt.out + "/";

  const auto t0 = std::chrono::steady_clock::now();
  sim::Episode episode(scenario, seed);
  write_obstacles(dir + "obstacles.csv", episode.world());

  sim::AtomicFile people(dir + "people.csv"), scans(dir + "scans.csv"), tracks(dir + "tracks.csv"),
      seen(dir + "obstacle_seen.csv"), traj(dir + "trajectories.txt");
  people.stream() << "frame,time,id,x,y,vx,vy,radius,stationary,visible,hits,reacting\n";
  scans.stream() << "frame,time,robot_x,robot_y,robot_yaw,angle_min,angle_increment";
  for (int i = 0; i < scenario.lidar.rays; ++i) scans.stream() << ",r" << i;
  scans.stream() << '\n';
  tracks.stream() << "frame,time,id,x,y,vx,vy\n";
  seen.stream() << "frame,time,id,seen\n";

  std::optional<eval::EpisodeRecorder> recorder;  // --video / --frames
  if (opt.video || opt.frames) {
    eval::RecordDef rd;
    rd.out_dir = opt.out;
    rd.video = opt.video;
    rd.frames = opt.frames;
    rd.render.show_costmap = opt.costmap;
    rd.predictor = experiment.predictor;
    rd.render.title = "crowdsight: " + scenario.name;
    rd.render.subtitle =
        "seed " + std::to_string(seed) +
        (scenario.robot.has_goal ? ", robot driven by the " + opt.nav_variant + " planner" : "");
    recorder.emplace(scenario, episode.world().obstacles(), rd);
  }
  std::int64_t frames = 0, visible = 0, person_samples = 0, reacting = 0;
  // Frames of the episode: one per LiDAR scan.
  RunProgress progress(std::llround(scenario.duration * scenario.lidar.rate_hz),
                       recorder.has_value() && !opt.no_progress, scenario.robot.has_goal);
  auto emit = [&](const sim::Frame& fr) {
    const std::string head = std::to_string(fr.index) + ',' + num(fr.time, 3) + ',';
    for (std::size_t i = 0; i < fr.people.size(); ++i) {
      const auto& p = fr.people[i];
      people.stream() << head << p.id << ',' << num(p.position.x()) << ',' << num(p.position.y()) << ','
                      << num(p.velocity.x()) << ',' << num(p.velocity.y()) << ',' << num(p.radius, 3) << ','
                      << (p.stationary ? 1 : 0) << ',' << (fr.person_visible[i] ? 1 : 0) << ','
                      << fr.person_hits[i] << ',' << (p.reacting ? 1 : 0) << '\n';
      traj.stream() << fr.index << ' ' << p.id << ' ' << num(p.position.x()) << ' ' << num(p.position.y())
                    << '\n';
      visible += fr.person_visible[i] ? 1 : 0;
      reacting += p.reacting ? 1 : 0;
      ++person_samples;
    }
    auto& s = scans.stream();
    s << head << num(fr.robot.x) << ',' << num(fr.robot.y) << ',' << num(fr.robot.yaw, 6) << ','
      << num(fr.lidar.scan.angle_min, 6) << ',' << num(fr.lidar.scan.angle_increment, 8);
    for (float r : fr.lidar.scan.ranges) s << ',' << num(r, 3);
    s << '\n';
    for (const auto& t : fr.tracks)
      tracks.stream() << head << t.id << ',' << num(t.position.x()) << ',' << num(t.position.y()) << ','
                      << num(t.velocity.x()) << ',' << num(t.velocity.y()) << '\n';
    for (std::size_t k = 0; k < fr.obstacle_seen.size(); ++k)
      seen.stream() << head << k << ',' << (fr.obstacle_seen[k] ? 1 : 0) << '\n';
    if (recorder) recorder->add(fr);
    ++frames;
    progress.tick(frames);
  };
  std::optional<eval::NavEpisodeResult> nav;
  if (scenario.robot
          .has_goal) {  // the robot drives itself (eval/navigation.hpp); the episode ends at the goal
    const eval::NavObserver observer = [&](const eval::NavFrameView& view) {
      if (recorder) {
        eval::NavOverlay o;
        o.path = view.path;
        const std::size_t n = view.path.size();
        const double v = n >= 2 ? (view.path[n - 1] - view.path[n - 2]).norm() * scenario.lidar.rate_hz : 0.0;
        o.status = "robot: " + opt.nav_variant + " planner, " + num(v, 2) + " m/s";
        if (view.last)
          o.status += (sim::Vec2(view.frame.robot.x, view.frame.robot.y) - scenario.robot.goal).norm() <=
                              scenario.robot.goal_tolerance
                          ? "; goal reached: the episode ends"
                          : "; contact: the episode ends";
        else if (view.command.chosen < 0)
          o.status += "; no admissible rollout: braking";
        if (view.command.chosen >= 0)
          o.rollout = view.planner.rollouts()[static_cast<std::size_t>(view.command.chosen)].poses;
        if (view.layer) o.layer = *view.layer;
        recorder->set_nav_overlay(std::move(o));
      }
      emit(view.frame);
    };
    nav = eval::run_nav_episode(experiment, seed, static_cast<eval::NavVariant>(variant),
                                eval::planner_def_for(scenario), &observer);
  } else {
    sim::Frame fr;
    while (episode.next(fr)) emit(fr);
  }
  people.commit();
  scans.commit();
  tracks.commit();
  seen.commit();
  traj.commit();
  if (recorder) {
    recorder->finish();
    progress.finish(frames);
    if (!recorder->message().empty()) std::cerr << "crowdsight run: " << recorder->message() << "\n";
    if (!recorder->video_path().empty())
      std::cerr << "crowdsight run: video " << recorder->video_path() << "\n";
    if (opt.frames) std::cerr << "crowdsight run: frames " << opt.out << "/frames/frame_*.png\n";
  }

  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double share =
      person_samples ? 100.0 * static_cast<double>(visible) / static_cast<double>(person_samples) : 0.0;
  const double react =
      person_samples ? 100.0 * static_cast<double>(reacting) / static_cast<double>(person_samples) : 0.0;
  const auto& obstacles = episode.world().obstacles();
  const auto walls =
      std::count_if(obstacles.begin(), obstacles.end(), [](const auto& o) { return o.boundary; });
  std::cerr << "crowdsight run: " << scenario.name << " seed " << seed << ": " << frames << " frames, "
            << eval::counted(episode.world().people().size(), "person", "people") << ", "
            << eval::counted(static_cast<std::int64_t>(obstacles.size()) - walls, "obstacle", "obstacles")
            << (walls ? " (+" + std::to_string(walls) + " boundary walls)" : std::string()) << "; visible "
            << num(share, 1) << "% of person-frames, reacting " << num(react, 1) << "%; " << num(secs, 2)
            << " s -> " << opt.out << "\n";
  if (nav)
    std::cerr << "crowdsight run: robot (" << opt.nav_variant << "): "
              << (nav->metrics.success ? "reached the goal in " + num(*nav->metrics.time_to_goal_s, 1) + " s"
                  : nav->metrics.collision ? std::string("collision with ") +
                                                 (nav->metrics.collision_person ? "person " : "obstacle ") +
                                                 std::to_string(nav->trace.contact_id) + " at " +
                                                 num(nav->trace.contact_time, 2) + " s"
                                           : std::string("time limit"))
              << ", path " << num(nav->metrics.path_length_m, 2) << " m, " << nav->metrics.surprises
              << " surprise(s)\n";
  if (nav && !nav->goal_reachable)
    std::cerr << "crowdsight run: warning: the static obstacles leave no path from the robot's start to its "
                 "goal (walled off?): the planner cannot reach it\n";
  // With a goal the navigation episode ran its own world (eval/navigation.hpp): its walkers' numbers.
  const sim::WalkerStats& ws = nav ? nav->walkers : episode.world().walker_stats();
  std::cerr << "crowdsight run: walkers: " << ws.goals_reached << " goals reached, " << ws.stuck_events
            << " stuck (no progress for " << num(scenario.walker.stuck_time, 1)
            << " s -> escape goal), longest immobile " << num(ws.max_stuck_s, 1) << " s\n";
  return kOk;
}

}  // namespace

void add_run(CLI::App& app) {
  auto opt = std::make_shared<RunOptions>();
  auto* cmd =
      app.add_subcommand("run", "Simulate one episode and write people, scans, tracks and obstacles as CSV");
  cmd->add_option("FILE", opt->file, "Scenario YAML file")->required();
  cmd->add_option("--seed", opt->seed, "Seed of the random layout, goals and noise (default: the scenario's)")
      ->check(non_negative_integer())
      ->each([opt](const std::string&) { opt->seed_given = true; });
  cmd->add_option("--out,-o", opt->out, "Output directory (created if missing)")->required();
  cmd->add_option("--duration", opt->duration, "Episode length in seconds (default: the scenario's)")
      ->check(positive_number());
  cmd->add_flag("--video", opt->video,
                "Also write DIR/episode.mp4 (H.264 avc1; MJPG episode.avi if unavailable)");
  cmd->add_flag("--frames", opt->frames, "Also write every frame as DIR/frames/frame_NNNNNN.png (1920x1080)");
  cmd->add_flag("--no-progress", opt->no_progress, "With --video/--frames: no progress line on stderr");
  cmd->add_option(
         "--nav-variant", opt->nav_variant,
         "Scenario with a robot goal: the planner that drives it (lidar_only, predictor, oracle, memory)")
      ->capture_default_str()
      ->check(CLI::IsMember(
          std::vector<std::string>(eval::kNavVariantNames.begin(), eval::kNavVariantNames.end())))
      ->each([opt](const std::string&) { opt->nav_variant_given = true; });
  cmd->add_flag("--costmap", opt->costmap,
                "Draw the predictions' costmap as a translucent layer in video/frames");
  cmd->add_option(
      "--set", opt->sets,
      "KEY=VALUE: set a scenario value as if written in the file (walker.model=orca); repeatable");
  cmd->callback([opt] {
    const int rc = run(*opt);
    if (rc != kOk) throw CLI::RuntimeError(rc);
  });
}

}  // namespace crowdsight::cli
