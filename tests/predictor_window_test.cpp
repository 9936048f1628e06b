// Stage 1: turning angles, windows, trigger, and bad track input.
#include <crowdsight/predictor/noisy_estimates.hpp>
#include <crowdsight/predictor/track_window.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

using namespace crowdsight::predictor;
using Eigen::Vector2d;

TEST(TurningAngle, SignedAngleBetweenVelocities) {
  EXPECT_NEAR(turning_angle({1, 0}, {0, 1}), std::numbers::pi / 2, 1e-12);    // left turn
  EXPECT_NEAR(turning_angle({1, 0}, {0, -1}), -std::numbers::pi / 2, 1e-12);  // right turn
  EXPECT_NEAR(turning_angle({1, 0}, {0.8, 0.6}), 0.6435011087932844, 1e-12);  // atan2(0.6, 0.8)
  EXPECT_NEAR(turning_angle({2, 0}, {5, 0}), 0.0, 1e-12);                     // speed change only
  EXPECT_EQ(turning_angle({0, 0}, {1, 0}), 0.0);                              // undefined -> 0
}

TEST(TrackWindow, WorkedStatsOverThreeSteps) {
  // Velocities (1,0) -> rotate +0.1 -> +0.2 more -> -0.1: turns 0.1, 0.2, -0.1 (first sample has none).
  TrackWindow w;
  double heading = 0.0;
  const double turns[] = {0.0, 0.1, 0.2, -0.1};
  for (int i = 0; i < 4; ++i) {
    heading += turns[i];
    w.push(0.1 * i, Vector2d(0.1 * i, 0), 2.0 * Vector2d(std::cos(heading), std::sin(heading)), 0.5);
  }
  const WindowStats st = w.stats();
  EXPECT_EQ(st.steps, 3);
  EXPECT_NEAR(st.mean_abs_turn, (0.1 + 0.2 + 0.1) / 3, 1e-12);
  EXPECT_NEAR(st.max_abs_turn, 0.2, 1e-12);
  EXPECT_NEAR(st.net_turn, 0.2, 1e-12);
  EXPECT_NEAR(st.avg_speed, 2.0, 1e-12);
  EXPECT_NEAR(st.span_s, 0.3, 1e-12);
}

// The window is read at the reference step (0.1 s), so the same walk gives the same trigger inputs from a
// 10 or 20 Hz tracker. A walker turning at 1 rad/s for 1 s at 1 m/s, sampled at rate r over t = 0 ... 1:
// 20 Hz is read as every other report (t = 0, 0.1, ..., 1) and 10 Hz as every report, so every trigger angle
// is 0.1 rad; 5 Hz (slower than the step) is read report by report, 0.2 rad each. net_turn is the heading
// change, 1 rad, at every rate.
TEST(TrackWindow, TriggerAnglesArePerReferenceStepAtAnyRate) {
  struct Case {
    int rate_hz;
    int steps;
    double angle;
  };
  for (const Case c : {Case{20, 10, 0.1}, Case{10, 10, 0.1}, Case{5, 5, 0.2}}) {
    SCOPED_TRACE(c.rate_hz);
    TrackWindow w;
    for (int i = 0; i <= c.rate_hz; ++i) {
      const double t = static_cast<double>(i) / c.rate_hz;  // heading = 1 rad/s * t
      w.push(t, Vector2d(t, 0), Vector2d(std::cos(t), std::sin(t)), 0.5, 0.1);
    }
    const WindowStats st = w.stats();
    EXPECT_EQ(st.steps, c.steps);
    EXPECT_NEAR(st.mean_abs_turn, c.angle, 1e-9);
    EXPECT_NEAR(st.max_abs_turn, c.angle, 1e-9);
    EXPECT_NEAR(st.net_turn, 1.0, 1e-9);
    EXPECT_NEAR(st.avg_speed, 1.0, 1e-12);
  }
  // Reference step 0 (the paper preset): every report is a step, 0.05 rad at 20 Hz.
  TrackWindow w;
  for (int i = 0; i <= 20; ++i) {
    const double t = i / 20.0;
    w.push(t, Vector2d(t, 0), Vector2d(std::cos(t), std::sin(t)), 0.5, 0.0);
  }
  EXPECT_EQ(w.stats().steps, 20);
  EXPECT_NEAR(w.stats().mean_abs_turn, 0.05, 1e-9);
}

TEST(TrackWindow, ReadIndicesWalkBackOneStepAtATime) {
  TrackWindow w;
  for (int i = 0; i <= 10; ++i) w.push(0.05 * i, Vector2d::Zero(), Vector2d(1, 0), 0.5, 0.1);
  auto idx = w.read_indices();
  EXPECT_EQ(std::vector<std::size_t>(idx.begin(), idx.end()), (std::vector<std::size_t>{0, 2, 4, 6, 8, 10}));
  // Irregular reports at t = 0, 0.04, 0.09, 0.13, 0.2; a step is >= 3/4 of 0.1 s (at_least_one_step). From
  // 0.2 the latest >= 0.075 s older is 0.09 (0.13 is only 0.07 older); from 0.09 it is 0 (0.04 is 0.05
  // older, 0 is 0.09): three samples read, two steps.
  TrackWindow j;
  for (double t : {0.0, 0.04, 0.09, 0.13, 0.2}) j.push(t, Vector2d::Zero(), Vector2d(1, 0), 0.5, 0.1);
  idx = j.read_indices();
  EXPECT_EQ(std::vector<std::size_t>(idx.begin(), idx.end()), (std::vector<std::size_t>{0, 2, 4}));
  EXPECT_EQ(j.stats().steps, 2);
}

TEST(TrackWindow, JitteredTrackerIsReadAtItsRate) {
  // A 10 Hz tracker whose reports come a few ms early or late (intervals 0.098, 0.103, 0.096, 0.103 s):
  // every interval is at least 3/4 of the 0.1 s step, so every report is read, four steps. At a strict
  // 0.1 s the 0.098 and 0.096 intervals would not be steps and the window would be read at 5 Hz.
  TrackWindow ten;
  for (double t : {0.0, 0.098, 0.201, 0.297, 0.4}) ten.push(t, Vector2d::Zero(), Vector2d(1, 0), 0.5, 0.1);
  EXPECT_EQ(ten.read_indices().size(), 5u);
  EXPECT_EQ(ten.stats().steps, 4);
  // A jittered 20 Hz tracker (0, 0.052, 0.099, 0.151, 0.2) is still read every other report: from 0.2,
  // 0.151 is 0.049 s older (no) and 0.099 is 0.101 (yes); from 0.099, 0.052 is 0.047 (no) and 0 is 0.099.
  TrackWindow twenty;
  for (double t : {0.0, 0.052, 0.099, 0.151, 0.2}) twenty.push(t, Vector2d::Zero(), Vector2d(1, 0), 0.5, 0.1);
  const auto idx = twenty.read_indices();
  EXPECT_EQ(std::vector<std::size_t>(idx.begin(), idx.end()), (std::vector<std::size_t>{0, 2, 4}));
  EXPECT_EQ(twenty.stats().steps, 2);
}

TEST(TrackWindow, DurationsEqualToTheirLimitUpToRoundingAreNotLonger) {
  // A 0.5 s gap limit and a clock counting 0.05 s steps (the simulator's): 12 * 0.05 - 2 * 0.05 is
  // 0.50000000000000011, 13 * 0.05 - 3 * 0.05 is 0.5 exactly. With the clock tolerance both gaps equal the
  // limit and the history is kept; compared exactly, the first one's rounding restarts it. A real gap 1 ms
  // longer restarts it either way.
  EXPECT_GT(12 * 0.05 - 2 * 0.05, 0.5);
  EXPECT_FALSE(longer_than(12 * 0.05 - 2 * 0.05, 0.5, 1e-6));
  EXPECT_TRUE(longer_than(12 * 0.05 - 2 * 0.05, 0.5, 0.0));
  EXPECT_TRUE(longer_than(0.5 + 1e-5, 0.5, 1e-6));
  // A log printed to microseconds (crowdsight predict reads CSV): 1700000000.5 and 1700000001.000001 are a
  // 0.5 s gap that the printing made 1 us longer; the default tolerance (0.1 ms) still reads it as 0.5 s.
  const double tol_default = PredictorDef{}.clock_tolerance_s;
  EXPECT_FALSE(longer_than(1700000001.000001 - 1700000000.5, 0.5, tol_default));
  EXPECT_TRUE(longer_than(1700000001.000001 - 1700000000.5, 0.5, 0.0));
  for (const double tol : {tol_default, 0.0}) {
    TrackWindow w;
    w.push(2 * 0.05, Vector2d::Zero(), Vector2d(1, 0), 0.5, 0.1, tol);
    w.push(12 * 0.05, Vector2d::Zero(), Vector2d(1, 0), 0.5, 0.1, tol);
    EXPECT_EQ(w.samples().size(), tol > 0.0 ? 2u : 1u) << "clock tolerance " << tol;
    w.push(12 * 0.05 + 0.5 + 1e-3, Vector2d::Zero(), Vector2d(1, 0), 0.5, 0.1, tol);
    EXPECT_EQ(w.samples().size(), 1u);
  }
}

TEST(TrackWindow, MissedReportIsOneStepAsPerReport) {
  // 10 Hz, the report at t = 0.2 missed (a 0.2 s gap, shorter than max_gap_s): headings 0, 0.1, 0.3. Both
  // samples are read; the angle over the gap, 0.2, is one step, as in the paper's per-report reading.
  for (const double step : {0.1, 0.0}) {
    TrackWindow w;
    const double t[] = {0.0, 0.1, 0.3}, h[] = {0.0, 0.1, 0.3};
    for (int i = 0; i < 3; ++i)
      w.push(t[i], Vector2d::Zero(), Vector2d(std::cos(h[i]), std::sin(h[i])), 0.5, step);
    const WindowStats st = w.stats();
    EXPECT_EQ(st.steps, 2);
    EXPECT_NEAR(st.mean_abs_turn, 0.15, 1e-12);
    EXPECT_NEAR(st.max_abs_turn, 0.2, 1e-12);
    EXPECT_NEAR(st.net_turn, 0.3, 1e-12);
  }
}

TEST(TrackWindow, PruneKeepsExactlyWindowSeconds) {
  TrackWindow w;
  for (int i = 0; i <= 20; ++i) w.push(0.1 * i, Vector2d::Zero(), Vector2d(1, 0), 0.5);
  w.prune(2.0, 1.0);
  ASSERT_EQ(w.samples().size(), 11u);  // t = 1.0 ... 2.0 (the sample exactly 1 s old is kept)
  EXPECT_NEAR(w.samples().front().time, 1.0, 1e-9);
}

TEST(TrackWindow, GapRestartsHistory) {
  TrackWindow w;
  w.push(0.0, Vector2d::Zero(), Vector2d(1, 0), 0.5);
  w.push(0.1, Vector2d::Zero(), Vector2d(1, 0), 0.5);
  w.push(0.9, Vector2d::Zero(), Vector2d(0, 1), 0.5);  // 0.8 s gap > 0.5 s
  ASSERT_EQ(w.samples().size(), 1u);
  EXPECT_EQ(w.samples().front().turn, 0.0);  // no turn across the gap
}

TEST(Trigger, ThresholdsAndSpeed) {
  PredictorDef def;  // mean > 0.05, max > 0.15, speed >= 0.15
  WindowStats st;
  st.steps = 10;
  st.mean_abs_turn = 0.06;
  st.max_abs_turn = 0.2;
  st.avg_speed = 1.0;
  EXPECT_TRUE(trigger_fires(st, 1.0, def));
  EXPECT_FALSE(trigger_fires(st, 0.1, def));  // current speed too low
  WindowStats s2 = st;
  s2.mean_abs_turn = 0.05;  // must exceed, not equal
  EXPECT_FALSE(trigger_fires(s2, 1.0, def));
  s2 = st;
  s2.max_abs_turn = 0.1;
  EXPECT_FALSE(trigger_fires(s2, 1.0, def));
  s2 = st;
  s2.avg_speed = 0.1;
  EXPECT_FALSE(trigger_fires(s2, 1.0, def));
  s2 = st;
  s2.steps = 1;
  EXPECT_FALSE(trigger_fires(s2, 1.0, def));
}

TEST(Trigger, TwoStepsAreTwoStepsOfTimeNotTwoReports) {
  // A 5 Hz tracker: reports at 0 and 0.2 s, headings 0 and 0.2 rad, 1 m/s. One turning angle, 0.2 rad, over
  // a window spanning 0.2 s = two reference steps: v2 fires (mean = max = 0.2 > 0.05 and > 0.15), as a 10 Hz
  // tracker's three reports over the same 0.2 s would. Counted in reports (trigger_span_steps off, or the
  // paper preset, whose step is a report) it needs a third report, 0.4 s of track.
  const auto window = [](std::initializer_list<double> times, double step) {
    TrackWindow w;
    double h = 0.0;
    for (double t : times) {
      w.push(t, Vector2d::Zero(), Vector2d(std::cos(h), std::sin(h)), 0.5, step);
      h += 0.2;
    }
    return w;
  };
  const PredictorDef v2;
  PredictorDef by_reports = v2;
  by_reports.trigger_span_steps = false;
  const TrackWindow five = window({0.0, 0.2}, v2.reference_step_s);
  const WindowStats st = five.stats();
  EXPECT_EQ(st.steps, 1);
  EXPECT_NEAR(st.span_s, 0.2, 1e-12);
  EXPECT_NEAR(st.max_abs_turn, 0.2, 1e-12);
  EXPECT_TRUE(trigger_fires(st, 1.0, v2));
  EXPECT_FALSE(trigger_fires(st, 1.0, by_reports));
  EXPECT_FALSE(trigger_fires(window({0.0, 0.2}, 0.0).stats(), 1.0, PredictorDef::paper()));
  // A 10 Hz tracker's two reports span one step: not yet, whatever the angle.
  EXPECT_FALSE(trigger_fires(window({0.0, 0.1}, v2.reference_step_s).stats(), 1.0, v2));
  // Two steps less a quarter step of jitter, as at_least_one_step() allows one step less a quarter: the
  // boundary is 0.175 s (a 5 Hz report 25 ms early); 24 ms early is two steps, 26 ms early is not.
  EXPECT_TRUE(at_least_steps(0.176, 2, 0.1));
  EXPECT_FALSE(at_least_steps(0.174, 2, 0.1));
  EXPECT_TRUE(at_least_steps(0.076, 1, 0.1));
  EXPECT_FALSE(at_least_steps(0.074, 1, 0.1));
  EXPECT_EQ(at_least_steps(0.076, 1, 0.1), at_least_one_step(0.076, 0.1));
  EXPECT_EQ(at_least_steps(0.074, 1, 0.1), at_least_one_step(0.074, 0.1));
  EXPECT_TRUE(trigger_fires(window({0.0, 0.18}, v2.reference_step_s).stats(), 1.0, v2));
  EXPECT_FALSE(trigger_fires(window({0.0, 0.17}, v2.reference_step_s).stats(), 1.0, v2));
  // The thresholds still apply to the one angle: 0.12 rad is below the 0.15 max-turn threshold.
  TrackWindow gentle;
  gentle.push(0.0, Vector2d::Zero(), Vector2d(1, 0), 0.5, v2.reference_step_s);
  gentle.push(0.2, Vector2d::Zero(), Vector2d(std::cos(0.12), std::sin(0.12)), 0.5, v2.reference_step_s);
  EXPECT_FALSE(trigger_fires(gentle.stats(), 1.0, v2));
}

TEST(Trigger, StraightWalkerNeverFires) {
  PredictorDef def;
  TrackHistories h;
  std::vector<int> skipped;
  for (int f = 0; f < 50; ++f) {
    Track t{1, Vector2d(0.12 * f, 0.05 * f), Vector2d(1.2, 0.5)};
    for (const WindowedTrack& wt : h.update(0.1 * f, std::span<const Track>(&t, 1), def, skipped))
      EXPECT_FALSE(trigger_fires(wt.window->stats(), wt.track->velocity.norm(), def)) << "frame " << f;
  }
  EXPECT_TRUE(skipped.empty());
}

TEST(TrackHistories, SkipsNonFiniteAndDuplicateIdsWithoutTouchingHistory) {
  PredictorDef def;
  TrackHistories h;
  std::vector<int> skipped;
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  std::vector<Track> f0 = {{1, {0, 0}, {1, 0}}, {2, {0, 1}, {1, 0}}, {3, {0, 2}, {1, 0}}};
  h.update(0.0, f0, def, skipped);
  ASSERT_TRUE(skipped.empty());
  std::vector<Track> f1 = {{1, {nan, 0}, {1, 0}},
                           {2, {0.1, 1}, {inf, 0}},
                           {3, {0.1, 2}, {1, 0}},
                           {3, {5, 5}, {1, 0}},
                           {4, {0, 3}, {1, 0}}};
  const auto& acc = h.update(0.1, f1, def, skipped);
  EXPECT_EQ(skipped, (std::vector<int>{1, 2, 3}));
  ASSERT_EQ(acc.size(), 1u);
  EXPECT_EQ(acc[0].track->id, 4);
  for (int id : {1, 2, 3}) {
    ASSERT_NE(h.find(id), nullptr);
    EXPECT_EQ(h.find(id)->samples().size(), 1u) << id;  // untouched
  }
}

TEST(TrackHistories, StaleHistoriesAreDropped) {
  PredictorDef def;
  TrackHistories h;
  std::vector<int> skipped;
  Track a{1, {0, 0}, {1, 0}}, b{2, {0, 0}, {1, 0}};
  std::vector<Track> both = {a, b};
  h.update(0.0, both, def, skipped);
  EXPECT_EQ(h.size(), 2u);
  for (int f = 1; f <= 12; ++f) h.update(0.1 * f, std::span<const Track>(&a, 1), def, skipped);
  EXPECT_EQ(h.size(), 1u);  // id 2 not seen for > window_s
  EXPECT_EQ(h.find(2), nullptr);
  EXPECT_LE(h.find(1)->samples().size(), 11u);  // bounded by the window
}

TEST(TrackWindow, MovingWindowStartSkipsSamplesWithoutAHeading) {
  // A person at rest at t = 0 (velocity 0, then 0.1 m/s: below min_speed 0.15) sets off north at 1 m/s.
  // The window's oldest sample has no heading; the oldest one at least 0.15 m/s fast is t = 0.2.
  TrackWindow w;
  const double t[] = {0.0, 0.1, 0.2, 0.3};
  const Vector2d v[] = {{0, 0}, {0, 0.1}, {0, 1}, {0.2, 1}};
  for (int i = 0; i < 4; ++i) w.push(t[i], Vector2d(0, 0.1 * i), v[i], 0.5, 0.1);
  EXPECT_DOUBLE_EQ(window_start(w, false, 0.15).time, 0.0);
  EXPECT_DOUBLE_EQ(window_start(w, true, 0.15).time, 0.2);
  // What the front estimate is aimed along (velocity_source window_start): north, not atan2(0, 0) = +x.
  PredictorDef def;
  ReactionInput in;
  ASSERT_TRUE(make_reaction_input(w, 7, def, in));
  EXPECT_EQ(in.direction, Vector2d(0, 1));
  def.moving_window_start = false;  // the paper preset's reading
  ASSERT_TRUE(make_reaction_input(w, 7, def, in));
  EXPECT_EQ(in.direction, Vector2d(0, 0));
  // Nobody in the window fast enough: the newest sample.
  TrackWindow still;
  for (int i = 0; i < 3; ++i) still.push(0.1 * i, Vector2d::Zero(), Vector2d(0.05, 0), 0.5, 0.1);
  EXPECT_DOUBLE_EQ(window_start(still, true, 0.15).time, 0.2);
  EXPECT_FALSE(PredictorDef::paper().moving_window_start);
}
