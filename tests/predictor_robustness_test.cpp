// Predictor robustness (issue 6): hostile inputs found by fuzz_predictor_update, as minimal unit tests.
// The predictor must never crash and its outputs must stay finite whatever the caller feeds it.
#include <crowdsight/predictor/predictor.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <set>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

using namespace crowdsight::predictor;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

Scan free_scan(int rays = 360) {
  Scan s;
  s.angle_increment = 2.0 * std::numbers::pi / rays;
  s.angle_min = 0.5 * s.angle_increment;
  s.range_max = 3.0;
  s.ranges.assign(static_cast<std::size_t>(rays), 3.0f);
  return s;
}

/// A person walking a tight arc (0.25 rad per 0.1 s frame at 1 m/s) far from the robot: the trigger fires.
Track arc_walker(int frame) {
  const double turn = 0.25, r = 1.0 / (turn / 0.1);  // radius = speed / yaw rate
  const double a = turn * frame;
  Track t;
  t.id = 1;
  t.position = {6.0 + r * std::sin(a), 1.0 - r * std::cos(a)};
  t.velocity = {std::cos(a), std::sin(a)};
  return t;
}

PredictorDef no_clearing() {
  PredictorDef d;
  d.enable_clearing = false;  // keep the estimates whatever the scan says
  // The walker circles with nothing to avoid, so every mark is their own motion, which v2 drops as they walk
  // onto it (explain_supporter_overlap, predictor_v2_supporter_test); these tests need the state it makes.
  d.explain_supporter_overlap = false;
  return d;
}

/// Feeds `frames` frames of the arc walker at 10 Hz; returns the time of the last frame.
double warm_up(Predictor& p, int frames) {
  const Scan scan = free_scan();
  double t = 0.0;
  for (int f = 0; f < frames; ++f) {
    t = 0.1 * f;
    const Track tr = arc_walker(f);
    p.update(t, {}, std::span<const Track>(&tr, 1), scan);
  }
  return t;
}

void expect_finite(const std::vector<Prediction>& ps) {
  for (const auto& p : ps) {
    EXPECT_TRUE(p.mean.allFinite()) << "prediction " << p.id;
    EXPECT_TRUE(p.cov.allFinite()) << "prediction " << p.id;
    EXPECT_TRUE(std::isfinite(p.cost)) << "prediction " << p.id;
  }
}

}  // namespace

TEST(PredictorRobustness, ArcWalkerProducesPredictions) {
  // Precondition of the tests below: the warm-up really creates state.
  Predictor p(no_clearing());
  warm_up(p, 20);
  EXPECT_FALSE(p.predictions().empty());
}

TEST(PredictorRobustness, HugeTimeJumpWithoutDecayKeepsCovarianceFinite) {
  // Found by fuzz_predictor_update: with decay off, a jump to t = DBL_MAX grew the process noise
  // (variance += q * dt) to inf, and the covariance became [inf nan; nan inf].
  PredictorDef d = no_clearing();
  d.enable_decay = false;
  d.process_noise = 5.0;  // q * DBL_MAX overflows (the default 0.01 does not)
  Predictor p(d);
  warm_up(p, 20);
  ASSERT_FALSE(p.predictions().empty());
  const auto& out = p.update(std::numeric_limits<double>::max(), {}, {}, free_scan());
  EXPECT_FALSE(p.diagnostics().frame_rejected && out.empty());
  expect_finite(out);
}

TEST(PredictorRobustness, HugeTimeJumpWithDecayForgetsEverything) {
  Predictor p(no_clearing());
  warm_up(p, 20);
  ASSERT_FALSE(p.predictions().empty());
  const auto& out = p.update(1e9, {}, {}, free_scan());
  expect_finite(out);
  EXPECT_TRUE(out.empty()) << "predictions outlived retention_s by 1e9 s";
}

TEST(PredictorRobustness, NonFiniteTimeAndPoseAreRejectedWithoutTouchingState) {
  Predictor p(no_clearing());
  const double t = warm_up(p, 20);
  const std::vector<Prediction> before = p.predictions();
  const Track tr = arc_walker(20);
  for (double bad_t : {kNaN, kInf, -kInf, t, t - 1.0}) {
    p.update(bad_t, {}, std::span<const Track>(&tr, 1), free_scan());
    EXPECT_TRUE(p.diagnostics().frame_rejected) << bad_t;
    EXPECT_EQ(p.diagnostics().frame_status,
              std::isfinite(bad_t) ? FrameStatus::TimeNotAfterPrevious : FrameStatus::TimeNotFinite)
        << bad_t;
  }
  for (Pose2 bad : {Pose2{kNaN, 0, 0}, Pose2{0, kInf, 0}, Pose2{0, 0, kNaN}}) {
    p.update(t + 0.1, bad, std::span<const Track>(&tr, 1), free_scan());
    EXPECT_TRUE(p.diagnostics().frame_rejected);
    EXPECT_EQ(p.diagnostics().frame_status, FrameStatus::PoseNotFinite);
  }
  // Both wrong: the time is named (the first check).
  p.update(kNaN, Pose2{kNaN, 0, 0}, std::span<const Track>(&tr, 1), free_scan());
  EXPECT_EQ(p.diagnostics().frame_status, FrameStatus::TimeNotFinite);
  ASSERT_EQ(p.predictions().size(), before.size());
  for (std::size_t i = 0; i < before.size(); ++i) EXPECT_EQ(p.predictions()[i].mean, before[i].mean);
}

TEST(PredictorRobustness, NonFiniteAndDuplicateTracksAreSkipped) {
  Predictor p(no_clearing());
  const double t = warm_up(p, 20);
  std::vector<Track> tracks(5, arc_walker(20));
  tracks[0].id = 7, tracks[0].position.x() = kNaN;
  tracks[1].id = 8, tracks[1].velocity.y() = -kInf;
  tracks[2].id = 9, tracks[2].position = {1e300, -1e300};
  tracks[3].id = 3, tracks[4].id = 3;  // duplicate id
  const auto& out = p.update(t + 0.1, {}, tracks, free_scan());
  expect_finite(out);
  const auto& skipped = p.diagnostics().skipped_tracks;
  for (int id : {3, 7, 8}) EXPECT_NE(std::find(skipped.begin(), skipped.end(), id), skipped.end()) << id;
}

TEST(PredictorRobustness, BadScansNeverCrashAndKeepOutputFinite) {
  Predictor p;  // clearing on
  double t = warm_up(p, 10);
  std::vector<Scan> scans;
  scans.push_back(free_scan(0));   // empty
  scans.push_back(free_scan(17));  // wrong size after 360
  Scan s = free_scan();
  s.ranges[3] = static_cast<float>(kNaN), s.ranges[4] = -1.0f,
  s.ranges[5] = std::numeric_limits<float>::infinity();
  scans.push_back(s);
  s = free_scan();
  s.angle_increment = kNaN;
  scans.push_back(s);
  s = free_scan();
  s.range_max = -kInf;
  scans.push_back(s);
  s = free_scan();
  s.angle_min = 1e300;
  scans.push_back(s);
  for (std::size_t i = 0; i < scans.size(); ++i) {
    t += 0.1;
    const Track tr = arc_walker(10 + static_cast<int>(i));
    expect_finite(p.update(t, {}, std::span<const Track>(&tr, 1), scans[i]));
  }
}

// A PredictorDef outside its ranges is refused when the Predictor is built, naming every bad field: the
// walkthrough's negative window read freed memory and sector_count 0 wrote out of bounds in update().
TEST(PredictorDefCheck, DefaultsAndPaperAreUsableAndBadValuesAreNamed) {
  EXPECT_TRUE(check(PredictorDef{}).empty());
  EXPECT_TRUE(check(PredictorDef::paper()).empty());
  PredictorDef d;
  d.window_s = -1.0;
  d.sector_count = 0;
  const auto problems = check(d);
  ASSERT_EQ(problems.size(), 2u);
  EXPECT_EQ(problems[0].field, "window_s");
  EXPECT_EQ(problems[0].message, "value -1 is out of range (0, 60]");
  EXPECT_EQ(problems[1].field, "sector_count");
  EXPECT_EQ(problems[1].message, "value 0 is out of range [3, 3600]");
  try {
    Predictor p(d);
    FAIL() << "a bad PredictorDef was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(),
                 "PredictorDef: window_s: value -1 is out of range (0, 60]; sector_count: value 0 is out of "
                 "range [3, 3600]");
  }
  PredictorDef nan;
  nan.window_s = kNaN;
  EXPECT_EQ(check(nan).at(0).message, "value nan is out of range (0, 60]");
  PredictorDef order;
  order.trigger_max_turn_rad = 0.01;  // below the mean threshold 0.05
  ASSERT_EQ(check(order).size(), 1u);
  EXPECT_EQ(check(order)[0].message, "must be >= trigger_mean_turn_rad (0.05)");
  PredictorDef e;
  e.velocity_source = static_cast<VelocitySource>(7);
  ASSERT_EQ(check(e).size(), 1u);
  EXPECT_EQ(check(e)[0].field, "velocity_source");
}

// Every enum field: each named value passes check(), names and values are distinct, and the value one past
// the table (a cast from a stale config) is named as the field's problem.
TEST(PredictorDefCheck, EnumNamesAreTheOneListOfValues) {
  const auto each = [](auto names, auto PredictorDef::*member, const char* field) {
    SCOPED_TRACE(field);
    std::set<std::string> seen_names;
    std::set<int> seen_values;
    for (const auto& [name, value] : names) {
      PredictorDef d;
      d.*member = value;
      EXPECT_TRUE(check(d).empty()) << name;
      EXPECT_TRUE(seen_names.insert(name).second) << name;
      EXPECT_TRUE(seen_values.insert(static_cast<int>(value)).second) << name;
    }
    PredictorDef bad;
    bad.*member = static_cast<std::remove_reference_t<decltype(bad.*member)>>(static_cast<int>(names.size()));
    ASSERT_EQ(check(bad).size(), 1u);
    EXPECT_EQ(check(bad)[0].field, field);
  };
  each(velocity_source_names(), &PredictorDef::velocity_source, "velocity_source");
  each(turn_source_names(), &PredictorDef::front_turn_source, "front_turn_source");
  each(shape_orientation_names(), &PredictorDef::shape_orientation, "shape_orientation");
  each(side_estimates_names(), &PredictorDef::side_estimates, "side_estimates");
  EXPECT_EQ(velocity_source_names().size(), 4u);  // current, previous, window_mean, window_start
}

// Every numeric field: its default is in range, just outside either end is named, and the ends themselves
// are accepted (a strict lower end excepted).
TEST(PredictorDefCheck, EveryRangeIsEnforcedAtItsEnds) {
  for (const RealField& f : real_fields()) {
    PredictorDef d;
    EXPECT_TRUE(check(d).empty()) << f.key;
    d.*f.member = f.hi;
    if (std::string(f.key) == "trigger_mean_turn_rad") d.trigger_max_turn_rad = f.hi;
    EXPECT_TRUE(check(d).empty()) << f.key << " at its upper end";
    d = {};
    d.*f.member = std::nextafter(f.hi, kInf);
    ASSERT_FALSE(check(d).empty()) << f.key;
    EXPECT_EQ(check(d)[0].field, f.key);
    d = {};
    d.*f.member = f.strict_lo ? f.lo : std::nextafter(f.lo, -kInf);
    ASSERT_FALSE(check(d).empty()) << f.key;
    EXPECT_EQ(check(d)[0].field, f.key);
  }
  for (const IntField& f : int_fields()) {
    PredictorDef d;
    d.*f.member = f.lo;
    EXPECT_TRUE(check(d).empty()) << f.key;
    d.*f.member = f.lo - 1;
    ASSERT_EQ(check(d).size(), 1u) << f.key;
    EXPECT_EQ(check(d)[0].field, f.key);
    d.*f.member = f.hi + 1;
    ASSERT_EQ(check(d).size(), 1u) << f.key;
  }
}
