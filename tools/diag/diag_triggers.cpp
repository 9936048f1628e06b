// crowdsight-diag-triggers: where do the predictor's turning-angle triggers go? (issue 11, ETH)
//
//   crowdsight-diag-triggers SCENARIO [--seeds N] [--first-seed S] [--set KEY=VALUE ...]
//                            [--robot X,Y,YAW_DEG ...]
//
// SCENARIO is a simulated scenario or one with a `dataset:` section (a replay; each --robot pose is then
// one "seed", as in `crowdsight replay`). Re-runs the predictor's per-frame pipeline (predictor.cpp
// Predictor::update) stage by stage with the scenario's PredictorDef (v2 defaults unless its predictor:
// section or --set says otherwise) and counts, in pipeline order, what each stage drops: trigger fires
// -> recovery -> visible cause / robot cause -> reaction range -> sector clearing -> explain visible ->
// own shadow -> fusion -> persistent clearing / expiry -> corroboration (output). The replica is checked
// against a real Predictor frame by frame (the same output ids). Each rule that is off is still measured
// ("would drop"). Then, per trigger episode (first firing frame of a track that is not a recovery), what
// the ground truth offers: the nearest other person ahead on the side turned away from (or on the path)
// and whether the robot tracks them, the nearest obstacle ahead, the reaction-range-free estimates'
// distance from the person, and whether one of them lands within correct_radius of a hidden person.
// A measurement tool, not part of the protocol.
#include <crowdsight/eval/experiment.hpp>
#include <crowdsight/eval/ground_truth.hpp>
#include <crowdsight/predictor/kalman_fusion.hpp>
#include <crowdsight/predictor/noisy_estimates.hpp>
#include <crowdsight/predictor/predictor.hpp>
#include <crowdsight/predictor/sector_clearing.hpp>
#include <crowdsight/predictor/track_window.hpp>
#include <crowdsight/predictor/visible_space.hpp>
#include <crowdsight/sim/dataset.hpp>
#include <crowdsight/sim/episode.hpp>

#include "diag_options.hpp"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <numbers>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <unordered_map>
#include <variant>
#include <vector>

namespace ce = crowdsight::eval;
namespace cp = crowdsight::predictor;
namespace cs = crowdsight::sim;

namespace {

struct Funnel {
  long track_frames = 0, fires = 0, recovery = 0, visible_cause = 0, robot_cause = 0, reach_estimates = 0;
  long would_visible_cause = 0, would_robot_cause = 0;  // measured even when the rule is off
  long est_unlimited = 0, est_front_unlimited = 0, est_side_unlimited = 0;
  long range_dropped = 0, triggers_all_range_dropped = 0;
  long raw = 0, clearing_dropped = 0, explain_visible_dropped = 0, own_shadow_dropped = 0,
       recently_seen_dropped = 0, alone = 0, kept = 0;
  long born = 0, born_front = 0, born_side = 0, confirmed = 0, persistent_dropped = 0, supporter_dropped = 0,
       persistent_dropped_unconfirmed = 0, expired_unconfirmed = 0,
       stale = 0;  // confirmed obstacle-frames not output (output_recent_support)
  long mismatch_frames = 0, stage_mismatch_frames = 0, frames = 0;
  // Estimates within correct_radius of a hidden (present, untracked) person's surface, per stage.
  long good_unlimited = 0, good_ranged = 0, good_cleared = 0, good_kept = 0;
  long hidden_person_frames = 0;
  // Persistent-clearing drops: of them, the mean is hidden by the evaluator's shadow test (nearest ray) /
  // the mean lies within correct_radius of a hidden person.
  long persistent_centre_hidden = 0,
       persistent_good = 0;  // present people within eval range of the robot, not tracked
};

// A copy of predictor.cpp's explained_by_visible (an anonymous helper there).
bool explained_by_visible(const cp::VisibleSpace& visible, const cp::TrackHistories& histories,
                          std::vector<int>& near, const cp::Track& track, const cp::TrackWindow& window,
                          const cp::WindowStats& st, const cp::Pose2& robot, const cp::PredictorDef& def,
                          bool people) {
  const auto samples = window.samples();
  const cp::TrackSample& start = samples.front();
  const Eigen::Vector2d& h = start.velocity;
  const double turn = st.net_turn, range = def.cause_range_m, lat = def.cause_lateral_m;
  const Eigen::Vector2d robot_pos(robot.x, robot.y);
  if (cp::explains_swerve(track.position, h, turn, robot_pos, range, lat) ||
      cp::explains_swerve(start.position, h, turn, robot_pos, range, lat))
    return true;
  if (!people) return false;
  visible.people_within(track.position, range + st.path_length, near);
  for (int k : near) {
    const cp::Track& other = visible.tracks()[static_cast<std::size_t>(k)];
    if (other.id == track.id) continue;
    if (cp::explains_swerve(track.position, h, turn, other.position, range, lat)) return true;
    const cp::TrackWindow* ow = histories.find(other.id);
    if (ow == nullptr || ow->empty()) continue;
    const auto os = ow->samples();
    Eigen::Vector2d then = os.front().position;
    for (const cp::TrackSample& x : os)
      if (x.time <= start.time + 1e-9) then = x.position;
    if (cp::explains_swerve(start.position, h, turn, then, range, lat)) return true;
  }
  return false;
}

struct Quant {
  std::vector<double> v;
  void add(double x) { v.push_back(x); }
  std::string str() {
    if (v.empty()) return "n 0";
    std::sort(v.begin(), v.end());
    auto q = [&](double f) {
      return v[std::min(v.size() - 1, static_cast<std::size_t>(f * (v.size() - 1) + 0.5))];
    };
    auto frac = [&](double x) {
      return 100.0 * static_cast<double>(std::upper_bound(v.begin(), v.end(), x) - v.begin()) /
             static_cast<double>(v.size());
    };
    char b[256];
    std::snprintf(
        b, sizeof b,
        "n %zu | p10 %.2f p25 %.2f median %.2f p75 %.2f p90 %.2f | <=1 m %.0f %% <=2 m %.0f %% <=3 m %.0f %%",
        v.size(), q(0.1), q(0.25), q(0.5), q(0.75), q(0.9), frac(1.0), frac(2.0), frac(3.0));
    return b;
  }
};

struct Episodes {
  long n = 0;  // trigger episodes (first firing frame, not recovery)
  long cause_person_tracked = 0, cause_person_hidden = 0, cause_none = 0;  // nearest candidate cause ahead
  long gt_reacting = 0;               // ground truth (simulator, or the replay's label) says reacting
  long est_hits_hidden = 0;           // an unlimited-range estimate within correct_radius of a hidden person
  long est_hits_hidden_in_range = 0;  // ... and that estimate is within max_reaction_range_m
  Quant d_person_ahead, d_obstacle_ahead, d_gt_cause, implied_front, implied_side, speed, implied_over_cause;
};

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Where do the predictor's triggers go, stage by stage? (a measurement tool, issue 11)"};
  crowdsight::diag::ScenarioOptions opt;
  std::vector<std::string> robots;
  crowdsight::diag::add_scenario_options(app, opt, "scenario YAML (simulated, or with a dataset: section)",
                                         "number of seeds (simulated scenarios)");
  app.add_option("--robot", robots, "replay: robot pose X,Y,YAW_DEG (repeatable; one episode each)");
  const auto loaded = crowdsight::diag::start(app, argc, argv, opt);
  if (const int* rc = std::get_if<int>(&loaded)) return *rc;
  const ce::Experiment& ex = std::get<ce::Experiment>(loaded);
  std::vector<cs::Scenario> runs;
  std::vector<std::uint64_t> run_seeds;
  if (!robots.empty()) {
    for (std::size_t k = 0; k < robots.size(); ++k) {
      std::vector<double> v;
      std::stringstream ss(robots[k]);
      std::string tok;
      bool ok = true;
      while (ok && std::getline(ss, tok, ',')) {
        char* end = nullptr;
        const double d = std::strtod(tok.c_str(), &end);
        ok = !tok.empty() && *end == '\0' && std::isfinite(d);
        v.push_back(d);
      }
      if (!ok || v.size() != 3) {
        std::fprintf(stderr, "--robot %s: expected X,Y,YAW_DEG\n", robots[k].c_str());
        return 2;
      }
      cs::Scenario s = ex.scenario;
      if (s.dataset.auto_bounds) {
        s.bounds.min = s.bounds.min.cwiseMin(Eigen::Vector2d(v[0] - 1.0, v[1] - 1.0));
        s.bounds.max = s.bounds.max.cwiseMax(Eigen::Vector2d(v[0] + 1.0, v[1] + 1.0));
      }
      s.robot.x = v[0], s.robot.y = v[1], s.robot.yaw = v[2] * std::numbers::pi / 180.0;
      runs.push_back(std::move(s));
      run_seeds.push_back(k);
    }
  } else {
    for (int k = 0; k < opt.seeds; ++k) {
      runs.push_back(ex.scenario);
      run_seeds.push_back(opt.seed(k));
    }
  }
  const cp::PredictorDef& def = ex.predictor;
  cp::PredictorDef unlimited = def;
  unlimited.max_reaction_range_m = 0.0;
  unlimited.reaction_time_s = 0.0;
  Funnel F;
  Episodes E;
  for (std::size_t r = 0; r < runs.size(); ++r) {
    cs::Episode episode(runs[r], run_seeds[r]);
    const auto& obstacles = episode.world().obstacles();
    cp::Predictor real(def);
    cp::TrackHistories hist;
    cp::Fusion fusion;
    cp::VisibleSpace visible;
    cp::RecentScans recent;  // recently_seen
    cp::SectorThresholds sectors;
    std::vector<cp::Track> accepted;
    std::vector<int> near, skipped;
    std::vector<cp::Estimate> raw, kept, all, ranged;
    std::unordered_map<int, bool> fired_last;  // track id -> fired (not recovery) at the previous frame
    std::map<std::uint64_t, bool> alive;       // fused id -> confirmed
    std::set<std::uint64_t> ever_confirmed;
    int scan_rays = def.scan_rays;
    double last_time = -1e300;
    bool started = false;
    cs::Frame f;
    while (episode.next(f)) {
      ++F.frames;
      const Funnel before = F;  // this frame's stage counts, to check against FrameDiagnostics
      const double time = f.time;
      const double frame_dt = started ? time - last_time : 0.0;
      last_time = time;
      started = true;
      const cp::Pose2& robot = f.robot;
      const cp::Scan& scan = f.lidar.scan;
      const bool v2_visible = def.explain_visible || def.explain_visible_cause || def.persistent_clearing ||
                              def.explain_own_shadow || def.explain_supporter_overlap;
      const cp::ScanStatus scan_status = cp::check_scan(scan, scan_rays);
      skipped.clear();
      const auto& windowed = hist.update(time, f.tracks, def, skipped);
      accepted.clear();
      for (const auto& wt : windowed) accepted.push_back(*wt.track);
      static const cp::Scan kNoScan{};
      visible.build(scan_status == cp::ScanStatus::Ok ? scan : kNoScan, robot, accepted);
      (void)v2_visible;
      const auto good = [&](const cp::Estimate& e) {
        for (const auto& q : f.people)
          if (q.present && q.id != e.source_track && !f.person_visible[static_cast<std::size_t>(q.id)] &&
              (e.mean - q.position).norm() - q.radius <= ex.eval.correct_radius)
            return true;
        return false;
      };
      const auto count_good = [&](const std::vector<cp::Estimate>& v) {
        return static_cast<long>(std::count_if(v.begin(), v.end(), good));
      };
      for (const auto& q : f.people)
        if (q.present && !f.person_visible[static_cast<std::size_t>(q.id)] &&
            (q.position - Eigen::Vector2d(f.robot.x, f.robot.y)).norm() <= ex.eval.max_range)
          ++F.hidden_person_frames;
      raw.clear();
      std::unordered_map<int, bool> fired_now;
      for (const auto& wt : windowed) {
        ++F.track_frames;
        const cp::WindowStats st = wt.window->stats();
        if (!cp::trigger_fires(st, wt.track->velocity.norm(), def)) {
          if (def.ignore_recovery && wt.track->velocity.norm() >= def.min_speed_mps)
            wt.window->set_reference(wt.track->velocity);
          continue;
        }
        cp::ReactionInput in;
        if (!cp::make_reaction_input(*wt.window, wt.track->id, def, in)) continue;
        ++F.fires;
        if (def.ignore_recovery && wt.window->has_reference() &&
            cp::is_recovery(*wt.window, wt.window->reference(), def.recovery_tolerance_rad)) {
          ++F.recovery;
          continue;
        }
        const bool vc =
            explained_by_visible(visible, hist, near, *wt.track, *wt.window, st, robot, def, true);
        const bool rc =
            explained_by_visible(visible, hist, near, *wt.track, *wt.window, st, robot, def, false);
        F.would_visible_cause += vc;
        F.would_robot_cause += rc;
        all.clear();
        cp::noisy_estimates(in, unlimited, all);
        // Ground truth of a trigger episode (first frame of a run of firing frames).
        fired_now[wt.track->id] = true;
        if (!fired_last.count(wt.track->id)) {
          ++E.n;
          const auto samples = wt.window->samples();
          const Eigen::Vector2d p0 = samples.front().position, h = samples.front().velocity;
          const double hn = h.norm();
          E.speed.add(st.avg_speed);
          E.implied_front.add(cp::front_relative_position(def.obstacle_clearance_m, in.turn, def.epsilon));
          E.implied_side.add(std::fabs(cp::side_radius(in.path_length, in.net_turn, def.epsilon)));
          double best = 1e300;
          int best_id = -1;
          for (const auto& q : f.people) {
            if (!q.present || q.id == wt.track->id) continue;
            const Eigen::Vector2d rel = q.position - p0;
            if (hn <= 0 || rel.dot(h) <= 0) continue;
            const double cross = (h.x() * rel.y() - h.y() * rel.x()) / hn;
            if (!(std::fabs(cross) <= def.cause_lateral_m || cross * st.net_turn < 0)) continue;
            const double d = rel.norm() - q.radius;
            if (d < best) best = d, best_id = q.id;
          }
          if (best_id >= 0) {
            E.d_person_ahead.add(best);
            (f.person_visible[static_cast<std::size_t>(best_id)] ? E.cause_person_tracked
                                                                 : E.cause_person_hidden)++;
          } else {
            ++E.cause_none;
          }
          double bo = 1e300;
          for (const auto& o : obstacles) {
            if (o.boundary) continue;
            if (hn <= 0 || (o.bound_center - p0).dot(h) <= 0) continue;
            bo = std::min(bo, ce::distance_to_obstacle(o.shape, p0));
          }
          if (bo < 1e299) E.d_obstacle_ahead.add(bo);
          const auto& me = f.people[static_cast<std::size_t>(wt.track->id)];
          if (me.reacting) {
            ++E.gt_reacting;
            double dc = -1;
            if (me.reacting_to_person >= 0)
              dc = (f.people[static_cast<std::size_t>(me.reacting_to_person)].position - me.position).norm() -
                   f.people[static_cast<std::size_t>(me.reacting_to_person)].radius;
            else if (me.reacting_to_obstacle >= 0)
              dc = ce::distance_to_obstacle(
                  obstacles[static_cast<std::size_t>(me.reacting_to_obstacle)].shape, me.position);
            else
              dc = (Eigen::Vector2d(robot.x, robot.y) - me.position).norm();
            if (dc >= 0) {
              E.d_gt_cause.add(dc);
              E.implied_over_cause.add(
                  std::min(cp::front_relative_position(def.obstacle_clearance_m, in.turn, def.epsilon),
                           std::fabs(cp::side_radius(in.path_length, in.net_turn, def.epsilon))) /
                  std::max(dc, 0.05));
            }
          }
          bool hit = false, hit_in = false;
          const double range = cp::reaction_range(in, def);
          for (const auto& e : all)
            for (const auto& q : f.people) {
              if (!q.present || q.id == wt.track->id || f.person_visible[static_cast<std::size_t>(q.id)])
                continue;
              if ((e.mean - q.position).norm() - q.radius <= ex.eval.correct_radius) {
                hit = true;
                if ((e.mean - in.position).norm() <= range + 1e-9) hit_in = true;
              }
            }
          E.est_hits_hidden += hit;
          E.est_hits_hidden_in_range += hit_in;
        }
        if (def.explain_visible_cause && vc) {
          ++F.visible_cause;
          continue;
        }
        if (def.explain_robot_cause && !def.explain_visible_cause && rc) {
          ++F.robot_cause;
          continue;
        }
        ++F.reach_estimates;
        ranged.clear();
        cp::noisy_estimates(in, def, ranged);
        F.est_unlimited += static_cast<long>(all.size());
        for (const auto& e : all)
          (e.kind == cp::EstimateKind::Front ? F.est_front_unlimited : F.est_side_unlimited)++;
        F.range_dropped += static_cast<long>(all.size() - ranged.size());
        F.good_unlimited += count_good(all);
        F.good_ranged += count_good(ranged);
        if (!all.empty() && ranged.empty()) ++F.triggers_all_range_dropped;
        raw.insert(raw.end(), ranged.begin(), ranged.end());
      }
      fired_last = std::move(fired_now);
      F.raw += static_cast<long>(raw.size());
      kept.clear();
      if (def.enable_clearing) {
        if (scan_status == cp::ScanStatus::Ok) {
          if (scan_rays == 0) scan_rays = static_cast<int>(scan.ranges.size());
          cp::compute_sector_thresholds(scan, def.sector_count, sectors);
          for (const auto& e : raw)
            if (cp::clearing_keeps(sectors, robot, e.mean)) kept.push_back(e);
        }
      } else {
        kept = raw;
      }
      F.clearing_dropped += static_cast<long>(raw.size() - kept.size());
      F.good_cleared += count_good(kept);
      if (def.explain_visible)
        F.explain_visible_dropped += static_cast<long>(std::erase_if(kept, [&](const cp::Estimate& e) {
          return visible.person_near(e.mean, def.explain_person_radius_m) >= 0 ||
                 visible.lidar_sees(e.mean, def.footprint_radius_m, def.explain_margin_m);
        }));
      if (def.explain_own_shadow && scan_status == cp::ScanStatus::Ok)
        F.own_shadow_dropped += static_cast<long>(std::erase_if(kept, [&](const cp::Estimate& e) {
          const cp::TrackWindow* w = hist.find(e.source_track);
          if (w == nullptr || w->empty()) return false;
          return visible.hidden_by(e.mean, w->samples().back().position,
                                   def.footprint_radius_m + def.explain_margin_m, def.explain_margin_m);
        }));
      std::vector<cp::Estimate> alone;  // they reach fusion too, as obstacles of their own
      (def.recently_seen == cp::RecentlySeen::Alone ? F.alone : F.recently_seen_dropped) += static_cast<long>(
          recent.sort_out(kept, alone, time, scan, robot, scan_status == cp::ScanStatus::Ok, def));
      F.kept += static_cast<long>(kept.size() + alone.size());
      F.good_kept += count_good(kept) + count_good(alone);
      fusion.predict(time, frame_dt, def);
      fusion.correct(kept, time, def);
      fusion.add_alone(alone, time, def);
      fusion.decay(time, def);
      for (const auto& p : fusion.predictions())
        if (!alive.count(p.id)) {
          ++F.born;
          (p.kind == cp::EstimateKind::Front ? F.born_front : F.born_side)++;
          alive[p.id] = false;
        }
      // Drops the fused obstacles `gone` says are not there (it also tallies them), as the predictor does.
      std::vector<char> drop;
      const auto drop_where = [&](const auto& gone) {
        const auto& preds = fusion.predictions();
        drop.assign(preds.size(), 0);
        bool any = false;
        for (std::size_t i = 0; i < preds.size(); ++i)
          if (gone(preds[i])) {
            drop[i] = 1;
            any = true;
            alive.erase(preds[i].id);
          }
        if (any) fusion.drop(drop);
      };
      if (def.persistent_clearing && scan_status == cp::ScanStatus::Ok)
        drop_where([&](const cp::Prediction& p) {
          if (!visible.lidar_sees(p.mean, def.persistent_clearing_mean_ray ? 0.0 : def.footprint_radius_m,
                                  def.persistent_clearing_mean_ray ? 0.0 : def.explain_margin_m))
            return false;
          ++F.persistent_dropped;
          if (!visible.lidar_sees(p.mean, 0.0, 0.0)) ++F.persistent_centre_hidden;
          for (const auto& q : f.people)
            if (q.present && !f.person_visible[static_cast<std::size_t>(q.id)] &&
                (p.mean - q.position).norm() - q.radius <= ex.eval.correct_radius) {
              ++F.persistent_good;
              break;
            }
          if (!p.confirmed && !ever_confirmed.count(p.id)) ++F.persistent_dropped_unconfirmed;
          return true;
        });
      if (def.explain_supporter_overlap)
        drop_where([&](const cp::Prediction& p) {
          if (!visible.supporter_within(p, def.explain_person_radius_m)) return false;
          ++F.supporter_dropped;
          return true;
        });
      // Lifecycle: births, confirmations, expiries of never-confirmed obstacles.
      std::map<std::uint64_t, bool> now;
      for (const auto& p : fusion.predictions()) {
        now[p.id] = p.confirmed;
        if (p.confirmed && ever_confirmed.insert(p.id).second) ++F.confirmed;
      }
      for (const auto& [id, c] : alive)
        if (!now.count(id) && !ever_confirmed.count(id)) ++F.expired_unconfirmed;
      alive = std::move(now);
      // Check the replica against the real predictor.
      const auto& out = real.update(time, robot, f.tracks, scan);
      std::vector<std::uint64_t> a, b;
      for (const auto& p : out) a.push_back(p.id);
      for (const auto& p : fusion.predictions()) {
        const cp::ListStatus st = cp::list_status(p, time, def);
        F.stale += st == cp::ListStatus::Stale;
        if (st == cp::ListStatus::Listed) b.push_back(p.id);
      }
      if (a != b) ++F.mismatch_frames;
      // ... and its stage counts against the real predictor's (FrameDiagnostics).
      const cp::FrameDiagnostics& dg = real.diagnostics();
      if (F.recovery - before.recovery != dg.stages.recovery_turns ||
          F.visible_cause + F.robot_cause - before.visible_cause - before.robot_cause !=
              dg.stages.visible_causes ||
          F.clearing_dropped - before.clearing_dropped != dg.stages.sector_cleared ||
          F.explain_visible_dropped - before.explain_visible_dropped != dg.stages.explained_visible ||
          F.own_shadow_dropped - before.own_shadow_dropped != dg.stages.own_shadow ||
          F.recently_seen_dropped - before.recently_seen_dropped != dg.stages.recently_seen ||
          F.alone - before.alone != dg.stages.fused_alone ||
          F.persistent_dropped - before.persistent_dropped != dg.stages.persistent_cleared ||
          F.supporter_dropped - before.supporter_dropped != dg.stages.supporter_overlap ||
          F.stale - before.stale != dg.stages.stale)
        ++F.stage_mismatch_frames;
    }
  }
  std::printf("# %s, %zu episode(s)%s\n\n", opt.path.c_str(), runs.size(),
              robots.empty() ? "" : " (one per --robot pose)");
  std::printf("frames %ld, replica mismatches %ld frames (outputs), %ld frames (stage counts)\n\n", F.frames,
              F.mismatch_frames, F.stage_mismatch_frames);
  std::printf("| stage (pipeline order) | count | dropped here |\n|---|---:|---:|\n");
  std::printf("| track-frames windowed | %ld | |\n", F.track_frames);
  std::printf("| trigger fires (track-frames) | %ld | |\n", F.fires);
  std::printf("| recovery turn (ignore_recovery %s) | | %ld |\n", def.ignore_recovery ? "on" : "off",
              F.recovery);
  std::printf("| visible cause (explain_visible_cause %s; would drop %ld) | | %ld |\n",
              def.explain_visible_cause ? "on" : "off", F.would_visible_cause, F.visible_cause);
  std::printf("| robot cause (explain_robot_cause %s; would drop %ld) | | %ld |\n",
              def.explain_robot_cause ? "on" : "off", F.would_robot_cause, F.robot_cause);
  std::printf("| triggers making estimates | %ld | |\n", F.reach_estimates);
  std::printf("| estimates, no range cap (front / side) | %ld (%ld / %ld) | |\n", F.est_unlimited,
              F.est_front_unlimited, F.est_side_unlimited);
  std::printf(
      "| reaction range (max_reaction_range_m %.2f, reaction_time_s %.2f) | | %ld (triggers left with none: "
      "%ld) |\n",
      def.max_reaction_range_m, def.reaction_time_s, F.range_dropped, F.triggers_all_range_dropped);
  std::printf("| sector clearing (enable_clearing %s) | | %ld |\n", def.enable_clearing ? "on" : "off",
              F.clearing_dropped);
  std::printf("| explain visible (%s) | | %ld |\n", def.explain_visible ? "on" : "off",
              F.explain_visible_dropped);
  std::printf("| own shadow (explain_own_shadow %s) | | %ld |\n", def.explain_own_shadow ? "on" : "off",
              F.own_shadow_dropped);
  const char* recently_seen = "?";
  for (const auto& [name, value] : cp::recently_seen_names())
    if (value == def.recently_seen) recently_seen = name;
  std::printf("| recently seen (recently_seen %s): dropped / fused alone | | %ld / %ld |\n", recently_seen,
              F.recently_seen_dropped, F.alone);
  std::printf("| estimates into fusion | %ld | |\n", F.kept);
  std::printf("| fused obstacles born (front / side) | %ld (%ld / %ld) | |\n", F.born, F.born_front,
              F.born_side);
  std::printf("| persistent clearing (%s): drops / of never-confirmed | | %ld / %ld |\n",
              def.persistent_clearing ? "on" : "off", F.persistent_dropped, F.persistent_dropped_unconfirmed);
  std::printf("| supporter overlap (%s): drops | | %ld |\n", def.explain_supporter_overlap ? "on" : "off",
              F.supporter_dropped);
  std::printf(
      "| persistent drops whose mean the nearest ray does not see (evaluator's shadow test) / within "
      "correct_radius of a hidden person | | %ld / %ld |\n",
      F.persistent_centre_hidden, F.persistent_good);
  std::printf("| expired before confirmation | | %ld |\n", F.expired_unconfirmed);
  std::printf("| confirmed (output; corroboration %d people / %d frames) | %ld | |\n", def.confirm_min_people,
              def.confirm_min_frames, F.confirmed);
  std::printf(
      "| listed only while supported within window_s (output_recent_support, %s): obstacle-frames held "
      "back | | %ld |\n\n",
      def.output_recent_support ? "on" : "off", F.stale);
  std::printf(
      "estimates within correct_radius of a hidden person (hidden person-frames within range: %ld): no range "
      "cap %ld, after the range cap %ld, after sector clearing %ld, into fusion %ld\n\n",
      F.hidden_person_frames, F.good_unlimited, F.good_ranged, F.good_cleared, F.good_kept);
  std::printf("trigger episodes (first firing frame, not recovery): %ld\n", E.n);
  std::printf(
      "  nearest other person ahead, turned-away side or on the path: tracked %ld, hidden %ld, none %ld\n",
      E.cause_person_tracked, E.cause_person_hidden, E.cause_none);
  std::printf("  ground truth reacting (simulator; replay: label) %ld\n", E.gt_reacting);
  std::printf(
      "  an estimate (no range cap) within correct_radius %.2f m of a hidden person: %ld (within the range "
      "cap: %ld)\n",
      ex.eval.correct_radius, E.est_hits_hidden, E.est_hits_hidden_in_range);
  std::printf("  distance to that person's surface at the window start, m: %s\n",
              E.d_person_ahead.str().c_str());
  std::printf("  distance to the nearest obstacle ahead, m: %s\n", E.d_obstacle_ahead.str().c_str());
  std::printf("  ground-truth cause distance, m: %s\n", E.d_gt_cause.str().c_str());
  std::printf("  implied front distance 0.4/|tan turn|, m: %s\n", E.implied_front.str().c_str());
  std::printf("  implied side radius path/|turn|, m: %s\n", E.implied_side.str().c_str());
  std::printf("  min(implied) / ground-truth cause distance: %s\n", E.implied_over_cause.str().c_str());
  std::printf("  window mean speed, m/s: %s\n", E.speed.str().c_str());
  return 0;
}
