// Stage 1: turning angles, windows, trigger, and bad track input.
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
  // Jittered reports at t = 0, 0.04, 0.09, 0.13, 0.2: from 0.2 the latest >= 0.1 s older is 0.09 (0.13 is
  // only 0.07 older); from 0.09 none is (0 is 0.09 older): two samples read.
  TrackWindow j;
  for (double t : {0.0, 0.04, 0.09, 0.13, 0.2}) j.push(t, Vector2d::Zero(), Vector2d(1, 0), 0.5, 0.1);
  idx = j.read_indices();
  EXPECT_EQ(std::vector<std::size_t>(idx.begin(), idx.end()), (std::vector<std::size_t>{2, 4}));
  EXPECT_EQ(j.stats().steps, 1);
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
