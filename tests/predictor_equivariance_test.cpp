// The predictor reads geometry and time, not coordinates: moving the whole world (a rotation and a
// translation of every track, the robot's pose and so every prediction) or starting the clock elsewhere
// (a ROS stamp is ~1.7e9 s of Unix time) must move its predictions the same way and change nothing else.
// Recorded simulator frames are replayed twice, as recorded and transformed, and the two prediction
// streams are compared prediction by prediction. A rule written in world axes (the paper's slope
// m = dv_y / dv_x, an epsilon in a denominator, a tolerance in absolute seconds) fails this.
// The same frames thinned to a 5 Hz tracker are judged after the same time of track (PredictorRate).
#include <crowdsight/predictor/predictor.hpp>
#include <crowdsight/sim/episode.hpp>
#include <crowdsight/sim/scenario_loader.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <random>
#include <string>
#include <vector>

namespace {

namespace predictor = crowdsight::predictor;
namespace sim = crowdsight::sim;

struct Recorded {
  double time = 0.0;
  predictor::Pose2 robot;
  std::vector<predictor::Track> tracks;
  predictor::Scan scan;
};

std::vector<Recorded> record(const std::string& scenario, std::uint64_t seed) {
  const sim::Scenario sc = sim::load_scenario(std::string(CROWDSIGHT_SOURCE_DIR) + "/scenarios/" + scenario);
  sim::Episode episode(sc, seed);
  std::vector<Recorded> out;
  sim::Frame frame;
  while (episode.next(frame)) out.push_back({frame.time, frame.robot, frame.tracks, frame.lidar.scan});
  return out;
}

/// p -> R(phi) p + shift, t -> t + time_shift. The scan is in the robot frame: unchanged.
struct Motion {
  double phi = 0.0;
  Eigen::Vector2d shift = Eigen::Vector2d::Zero();
  double time_shift = 0.0;

  Eigen::Matrix2d rotation() const {
    return (Eigen::Matrix2d() << std::cos(phi), -std::sin(phi), std::sin(phi), std::cos(phi)).finished();
  }
  Recorded apply(Recorded r) const {
    const Eigen::Matrix2d R = rotation();
    r.time += time_shift;
    const Eigen::Vector2d p = R * Eigen::Vector2d(r.robot.x, r.robot.y) + shift;
    r.robot = {p.x(), p.y(), r.robot.yaw + phi};
    for (predictor::Track& t : r.tracks) {
      t.position = R * t.position + shift;
      t.velocity = R * t.velocity;
    }
    return r;
  }
};

using Stream = std::vector<std::vector<predictor::Prediction>>;

Stream run(const predictor::PredictorDef& def, const std::vector<Recorded>& frames, const Motion& motion) {
  predictor::Predictor pred(def);
  Stream out;
  for (const Recorded& f : frames) {
    const Recorded g = motion.apply(f);
    out.push_back(pred.update(g.time, g.robot, g.tracks, g.scan));
  }
  return out;
}

/// Compares `moved` with `ref` carried by `motion`; returns the number of frames that differ (0 = the
/// same stream), reporting the first difference.
int differing_frames(const Stream& ref, const Stream& moved, const Motion& motion, std::size_t* total) {
  const Eigen::Matrix2d R = motion.rotation();
  int bad = 0;
  *total = 0;
  for (std::size_t f = 0; f < ref.size(); ++f) {
    *total += ref[f].size();
    bool same = ref[f].size() == moved[f].size();
    for (std::size_t k = 0; same && k < ref[f].size(); ++k) {
      const predictor::Prediction& a = ref[f][k];
      const predictor::Prediction& b = moved[f][k];
      // Decisions (which obstacles, what supports them, how many frames) must be the same exactly; values
      // only up to rounding. A shifted clock's stamps are rounded to its ulp (2.4e-7 s at 1.7e9 s), and
      // every duration the filter reads (a 0.1 s frame step in its process noise) carries that error.
      const double ts = motion.time_shift;
      const double clock_ulp = 2.3e-16 * std::abs(ts);
      const double rel = 1e-9 + 100.0 * clock_ulp / 0.05;
      const auto near = [&](const Eigen::Matrix2d& x, const Eigen::Matrix2d& y) {
        return (R * x * R.transpose() - y).norm() <= rel * (1e-6 + x.norm());
      };
      const double t_tol = 1e-9 + 4.0 * clock_ulp;
      same = a.id == b.id && a.kind == b.kind && a.supporting_tracks == b.supporting_tracks &&
             a.fused_count == b.fused_count && a.support_frames == b.support_frames &&
             a.confirmed == b.confirmed && (R * a.mean + motion.shift - b.mean).norm() < 1e-6 + rel &&
             near(a.cov, b.cov) && near(a.shape, b.shape) && near(a.spread, b.spread) &&
             std::abs(a.timestamp + ts - b.timestamp) < t_tol + rel &&
             std::abs(a.first_seen + ts - b.first_seen) < t_tol &&
             std::abs(a.last_support + ts - b.last_support) < t_tol && std::abs(a.cost - b.cost) < 1e-6 + rel;
      if (!same && bad == 0)
        ADD_FAILURE() << "frame " << f << ", prediction " << a.id << " vs " << b.id << ": mean ("
                      << (R * a.mean + motion.shift).transpose() << ") vs (" << b.mean.transpose()
                      << "), cost " << a.cost << " vs " << b.cost << ", fused " << a.fused_count << " vs "
                      << b.fused_count << ", frames " << a.support_frames << " vs " << b.support_frames;
    }
    if (!same) {
      if (bad == 0 && ref[f].size() != moved[f].size())
        ADD_FAILURE() << "frame " << f << ": " << ref[f].size() << " predictions vs " << moved[f].size();
      ++bad;
    }
  }
  return bad;
}

struct Case {
  const char* scenario;
  std::uint64_t seed;
};
constexpr Case kCases[] = {
    {"paper.yaml", 0}, {"crowd.yaml", 1}, {"occ_colonnade.yaml", 2}, {"occ_corner.yaml", 4}};

void expect_equivariant(const predictor::PredictorDef& def, const Motion& motion) {
  for (const Case& c : kCases) {
    SCOPED_TRACE(std::string(c.scenario) + " seed " + std::to_string(c.seed));
    const std::vector<Recorded> frames = record(c.scenario, c.seed);
    const Stream ref = run(def, frames, Motion{});
    const Stream moved = run(def, frames, motion);
    std::size_t total = 0;
    const int bad = differing_frames(ref, moved, motion, &total);
    EXPECT_GT(total, 50u) << "too few predictions for the comparison to say anything";
    EXPECT_EQ(bad, 0) << "of " << ref.size() << " frames";
  }
}

}  // namespace

TEST(PredictorEquivariance, RotatedAndTranslatedWorldMovesThePredictions) {
  expect_equivariant(predictor::PredictorDef{}, Motion{0.9, {12.5, -7.25}, 0.0});
}

TEST(PredictorEquivariance, LargeRotationAndFarTranslationMoveThePredictions) {
  expect_equivariant(predictor::PredictorDef{}, Motion{-2.5, {-300.0, 41.0}, 0.0});
}

TEST(PredictorEquivariance, ClockStartingLaterChangesNothing) {
  expect_equivariant(predictor::PredictorDef{}, Motion{0.0, {0.0, 0.0}, 1000.0});
}

TEST(PredictorEquivariance, UnixEpochStampsChangeNothing) {
  expect_equivariant(predictor::PredictorDef{}, Motion{0.0, {0.0, 0.0}, 1.7e9});
}

TEST(PredictorEquivariance, JitteredReportTimesKeepThePredictions) {
  // A real tracker's reports are not exactly 0.1 s apart. Each report time moved by up to +-3 ms (uniform,
  // fixed seed) must keep at least 95 % of the predictions the exact clock gives over the same frames.
  // Measured: 2591 exact, 2651 jittered; with a strict 0.1 s step (a report 2 ms early was no step and the
  // window was read at 5 Hz there) it was 2580 / 2440 (94.6 %).
  std::size_t exact = 0, jittered = 0;
  for (const Case& c : kCases)
    for (std::uint64_t seed = c.seed; seed < c.seed + 4; ++seed) {
      std::vector<Recorded> frames = record(c.scenario, seed);
      for (const auto& f : run(predictor::PredictorDef{}, frames, Motion{})) exact += f.size();
      std::mt19937_64 rng(seed);
      std::uniform_real_distribution<double> u(-0.003, 0.003);
      for (Recorded& f : frames) f.time += u(rng);
      for (const auto& f : run(predictor::PredictorDef{}, frames, Motion{})) jittered += f.size();
    }
  std::printf("exact clock %zu predictions, jittered %zu\n", exact, jittered);
  EXPECT_GT(exact, 1000u);
  EXPECT_GE(static_cast<double>(jittered), 0.95 * static_cast<double>(exact)) << jittered << " of " << exact;
}

namespace {
/// For each person the trigger fired on (a swerve that was not a recovery turn), the first time it did.
std::map<int, double> first_fired(const predictor::PredictorDef& def, const std::vector<Recorded>& frames) {
  predictor::Predictor pred(def);
  std::map<int, double> first;
  for (const Recorded& f : frames) {
    pred.update(f.time, f.robot, f.tracks, f.scan);
    for (const predictor::Estimate& e : pred.diagnostics().raw) first.emplace(e.source_track, f.time);
  }
  return first;
}
}  // namespace

TEST(PredictorRate, AFiveHzTrackerIsJudgedAfterTheSameTimeAsATenHzOne) {
  // The same recorded episodes read at 10 Hz and thinned to every other frame (a 5 Hz tracker, LiDAR and
  // predictor). Counting the trigger's two steps in reports, a 5 Hz person needs 0.4 s of track to fire;
  // counted in time (trigger_span_steps) 0.2 s, as at 10 Hz. So with the rule the 5 Hz stream fires on
  // more of the people the 10 Hz stream fires on, and within about one 5 Hz report of when it does.
  // Measured (12 episodes): 68 people at 10 Hz; at 5 Hz 67 in time, mean first firing 0.17 s earlier than at
  // 10 Hz, against 65 and 0.56 s later counted in reports.
  const predictor::PredictorDef on;
  const predictor::PredictorDef off = [&] {
    predictor::PredictorDef d = on;
    d.trigger_span_steps = false;
    return d;
  }();
  struct Tally {
    std::size_t people = 0;  // of the 10 Hz stream's
    double delay = 0.0;      // s, summed over the people both streams fire on, 5 Hz first time - 10 Hz
  } ten, five_on, five_off;
  for (const char* scenario : {"occ_parked_row.yaml", "occ_doorway.yaml", "paper.yaml"})
    for (std::uint64_t seed = 0; seed < 4; ++seed) {
      const std::vector<Recorded> frames = record(scenario, seed);
      std::vector<Recorded> thinned;
      for (std::size_t k = 0; k < frames.size(); k += 2) thinned.push_back(frames[k]);
      const std::map<int, double> a = first_fired(on, frames);
      ten.people += a.size();
      for (auto [tally, def] : {std::pair{&five_on, &on}, std::pair{&five_off, &off}})
        for (const auto& [id, t] : first_fired(*def, thinned))
          if (const auto it = a.find(id); it != a.end()) {
            ++tally->people;
            tally->delay += t - it->second;
          }
    }
  std::printf(
      "fired on at 10 Hz: %zu people; of them at 5 Hz, counted in time %zu (mean first-fire delay %.3f s), "
      "in reports %zu (%.3f s)\n",
      ten.people, five_on.people, five_on.delay / five_on.people, five_off.people,
      five_off.delay / five_off.people);
  EXPECT_GT(ten.people, 50u);
  EXPECT_GT(five_on.people, five_off.people);
  EXPECT_LT(five_on.delay / five_on.people, five_off.delay / five_off.people);
  EXPECT_LT(std::fabs(five_on.delay / five_on.people), 0.25);
}
