// crowdsight-diag-nav: what are the closed-loop navigation benchmark's collisions? (issue 12)
//
//   crowdsight-diag-nav SCENARIO --seeds N [--first-seed K] --variant lidar_only|predictor|oracle|memory
//                       [--set KEY=VALUE ...]
//
// Runs the navigation episode of one variant on seeds K..K+N-1 exactly as `crowdsight batch` does
// (eval::run_nav_episode; an eval::NavObserver only watches) and prints one line per collision. For a
// collision with person i at contact time t_c, everything is read at the last planned frame k before the
// contact (t_k < t_c <= t_k + one LiDAR period; the episode ends at the frame after it):
//   tracked      t_c − the first frame of the unbroken run of frames up to k in which i is tracked
//                (Frame::person_visible); "not in view" (0 s in the summary) when i is not tracked at
//                frame k;
//   first        t_c − the first frame of the episode in which i is tracked ("never" if none);
//   bearing      angle of i's centre − the robot's centre from the robot's heading (deg, left > 0);
//   closing      −d/dt of the centre distance, −(v_i − v_robot)·u with u the unit vector from the robot
//                to i and v_robot = speed · (cos yaw, sin yaw) (m/s, > 0: approaching); "person" is i's
//                own part −v_i·u;
//   v_cmd        the planner's command at frame k, the one in force at the contact (v: its speed then).
// Summary: collisions (with a person / an obstacle), reached, timeouts; person contacts whose person was
// first tracked < 2 s before the contact (or never); the median and minimum `tracked` over person
// contacts and the ranges of |bearing|, closing and v_cmd; last, the episodes with a loop (the `loop`
// metric, of every episode). A measurement tool, not part of the protocol (eval/README.md, Navigation).
#include <crowdsight/eval/experiment.hpp>
#include <crowdsight/eval/navigation.hpp>
#include <crowdsight/sim/scenario_loader.hpp>

#include "diag_options.hpp"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace ce = crowdsight::eval;
namespace cs = crowdsight::sim;

namespace {

constexpr double kEarlyTracked = 2.0;  ///< s: a person first tracked less than this before the contact

/// What the observer keeps of each planned frame: the robot's pose, its command, and every person.
struct FrameRow {
  double t = 0, x = 0, y = 0, yaw = 0, v_cmd = 0;
  std::vector<char> tracked;
  std::vector<Eigen::Vector2d> pos, vel;
};

struct Range {
  double lo = INFINITY, hi = -INFINITY;
  void add(double v) { lo = std::min(lo, v), hi = std::max(hi, v); }
};

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "Who, when and how does the robot collide in the navigation benchmark? (a measurement tool, "
      "issue 12)"};
  crowdsight::diag::ScenarioOptions opt;
  std::string variant_name;
  crowdsight::diag::add_scenario_options(app, opt, "scenario YAML with a robot goal", "number of seeds");
  opt.seeds_option->required();
  app.add_option("--variant", variant_name, "navigation variant")
      ->required()
      ->check(
          CLI::IsMember(std::vector<std::string>(ce::kNavVariantNames.begin(), ce::kNavVariantNames.end())));
  const auto loaded = crowdsight::diag::start(app, argc, argv, opt);
  if (const int* rc = std::get_if<int>(&loaded)) return *rc;
  const ce::Experiment& ex = std::get<ce::Experiment>(loaded);
  if (!ex.scenario.robot.has_goal) {
    std::fprintf(stderr, "%s: robot: goal: missing; the navigation benchmark needs a robot goal\n",
                 opt.path.c_str());
    return 2;
  }
  const auto variant = static_cast<ce::NavVariant>(
      std::find(ce::kNavVariantNames.begin(), ce::kNavVariantNames.end(), variant_name) -
      ce::kNavVariantNames.begin());
  const auto def = ce::planner_def_for(ex.scenario);
  constexpr double kDeg = 180.0 / std::numbers::pi;

  int collisions = 0, with_person = 0, reached = 0, early = 0, loops = 0;
  std::vector<double> tracked_runs;
  Range bearing, closing, v_cmd;
  std::printf("%s, variant %s, %s\n", ex.scenario.name.c_str(), variant_name.c_str(),
              opt.seed_range().c_str());
  for (int n = 0; n < opt.seeds; ++n) {
    const std::uint64_t seed = opt.seed(n);
    std::vector<FrameRow> rows;
    ce::NavObserver obs = [&](const ce::NavFrameView& fv) {
      if (fv.last) return;  // read at planned frames only (the contact frame has no command)
      const cs::Frame& f = fv.frame;
      FrameRow r{f.time, f.robot.x, f.robot.y, f.robot.yaw, fv.command.v, {}, {}, {}};
      for (std::size_t i = 0; i < f.people.size(); ++i) {
        r.tracked.push_back(i < f.person_visible.size() && f.person_visible[i] ? 1 : 0);
        r.pos.push_back(f.people[i].position);
        r.vel.push_back(f.people[i].velocity);
      }
      rows.push_back(std::move(r));
    };
    const ce::NavEpisodeResult res = ce::run_nav_episode(ex, seed, variant, def, &obs);
    const ce::NavTrace& tr = res.trace;
    if (tr.reached) ++reached;
    if (res.metrics.loop) ++loops;
    if (!tr.collided) continue;
    ++collisions;
    if (!tr.collided_person || rows.empty()) {
      std::printf("seed %llu: obstacle %d at %.2f s\n", static_cast<unsigned long long>(seed), tr.contact_id,
                  tr.contact_time);
      continue;
    }
    ++with_person;
    const auto id = static_cast<std::size_t>(tr.contact_id);
    const std::size_t k = rows.size() - 1;  // the last planned frame; trace index k too
    const FrameRow& L = rows[k];
    double first = -1.0;
    for (const auto& r : rows)
      if (id < r.tracked.size() && r.tracked[id]) {
        first = r.t;
        break;
      }
    const bool in_view = id < L.tracked.size() && L.tracked[id];
    double run_start = L.t;
    for (std::size_t j = k + 1; j-- > 0 && id < rows[j].tracked.size() && rows[j].tracked[id];)
      run_start = rows[j].t;
    const double run = in_view ? tr.contact_time - run_start : 0.0;
    if (first < 0 || tr.contact_time - first < kEarlyTracked) ++early;
    tracked_runs.push_back(run);
    const Eigen::Vector2d d = L.pos[id] - Eigen::Vector2d(L.x, L.y);
    const Eigen::Vector2d u = d / std::max(d.norm(), 1e-9);
    const double b = std::remainder(std::atan2(d.y(), d.x()) - L.yaw, 2 * std::numbers::pi) * kDeg;
    const double speed = k < tr.speed.size() ? tr.speed[k] : 0.0;
    const Eigen::Vector2d v_robot = speed * Eigen::Vector2d(std::cos(L.yaw), std::sin(L.yaw));
    const double close = -(L.vel[id] - v_robot).dot(u), own = -L.vel[id].dot(u);
    bearing.add(std::abs(b));
    closing.add(close);
    v_cmd.add(L.v_cmd);
    char tracked_text[32], first_text[32];
    if (in_view)
      std::snprintf(tracked_text, sizeof tracked_text, "%.2f s", run);
    else
      std::snprintf(tracked_text, sizeof tracked_text, "not in view");
    if (first >= 0)
      std::snprintf(first_text, sizeof first_text, "%.2f s", tr.contact_time - first);
    else
      std::snprintf(first_text, sizeof first_text, "never");
    std::printf(
        "seed %llu: person %d at %.2f s, tracked %s (first %s before), bearing %+.0f deg, closing "
        "%.2f m/s (person %.2f), v_cmd %.2f m/s (v %.2f)\n",
        static_cast<unsigned long long>(seed), tr.contact_id, tr.contact_time, tracked_text, first_text, b,
        close, own, L.v_cmd, speed);
  }
  std::printf(
      "collisions %d / %d (person %d, obstacle %d), reached %d, timeout %d; person contacts first "
      "tracked < %.0f s before (or never): %d",
      collisions, opt.seeds, with_person, collisions - with_person, reached, opt.seeds - reached - collisions,
      kEarlyTracked, early);
  if (!tracked_runs.empty())
    std::printf(
        "; tracked without a break before the contact: median %.2f s, min %.2f s; |bearing| %.0f-%.0f "
        "deg, closing %.2f to %.2f m/s, v_cmd %.2f-%.2f m/s",
        median(tracked_runs), *std::min_element(tracked_runs.begin(), tracked_runs.end()), bearing.lo,
        bearing.hi, closing.lo, closing.hi, v_cmd.lo, v_cmd.hi);
  std::printf("; episodes with a loop: %d\n", loops);
  return 0;
}
