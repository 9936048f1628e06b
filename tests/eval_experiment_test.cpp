// eval::Experiment: one file, three owners. The simulator parses its sections, the predictor: and
// eval: sections are parsed in eval/score, and every problem is still `file:line: key: message`.
#include <crowdsight/eval/experiment.hpp>
#include <crowdsight/sim/episode.hpp>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

using namespace crowdsight;
using ::testing::HasSubstr;

namespace {
const char* kMinimal = "world: {min: [-5, -5], max: [5, 5]}\n";

std::vector<sim::Diagnostic> problems(const std::string& yaml) {
  return eval::check_experiment_text(yaml, "x.yaml");
}
}  // namespace

TEST(Experiment, PredictorSectionGoesToThePredictorDef) {
  const auto x = eval::parse_experiment(std::string(kMinimal) +
                                            "predictor:\n  window_s: 2.5\n  velocity_source: current\n"
                                            "  enable_fusion: false\n",
                                        "x.yaml");
  EXPECT_DOUBLE_EQ(x.predictor.window_s, 2.5);
  EXPECT_EQ(x.predictor.velocity_source, predictor::VelocitySource::Current);
  EXPECT_FALSE(x.predictor.enable_fusion);
  EXPECT_DOUBLE_EQ(x.predictor.gate_radius_m, predictor::PredictorDef{}.gate_radius_m);
  EXPECT_DOUBLE_EQ(x.scenario.bounds.max.x(), 5.0);
}

TEST(Experiment, AbsentSectionsKeepTheDefaults) {
  const auto x = eval::parse_experiment(kMinimal, "x.yaml");
  EXPECT_DOUBLE_EQ(x.predictor.window_s, predictor::PredictorDef{}.window_s);
  EXPECT_DOUBLE_EQ(x.eval.correct_radius, eval::EvalDef{}.correct_radius);
}

TEST(Experiment, PredictorProblemsAreFileLineKey) {
  const auto ds = problems(std::string(kMinimal) +
                           "predictor:\n  window_s: -1\n  gate_radius: 0.7\n  trigger_mean_turn_rad: 0.3\n");
  ASSERT_EQ(ds.size(), 3u);
  EXPECT_EQ(ds[0].str(), "x.yaml:3: predictor.window_s: value -1 is out of range (0, 60]");
  // The cross-field check is reported at the section when the key itself is absent.
  EXPECT_EQ(ds[1].str(), "x.yaml:3: predictor.trigger_max_turn_rad: must be >= trigger_mean_turn_rad (0.3)");
  EXPECT_EQ(ds[2].str(), "x.yaml:4: predictor.gate_radius: unknown key (did you mean 'gate_radius_m'?)");
}

TEST(Experiment, GateProbabilityIsBelowOne) {
  // p = 1 would make the chi-square gate infinite (-2 ln 0).
  const auto ds = problems(std::string(kMinimal) + "predictor:\n  gate_probability: 1\n");
  ASSERT_EQ(ds.size(), 1u);
  EXPECT_EQ(ds[0].str(), "x.yaml:3: predictor.gate_probability: value 1 is out of range (0, 0.999999]");
}

TEST(Experiment, UnknownTopLevelKeysAreStillRejected) {
  const auto ds = problems(std::string(kMinimal) + "predicter: {window_s: 1}\n");
  ASSERT_EQ(ds.size(), 1u);
  EXPECT_EQ(ds[0].str(), "x.yaml:2: predicter: unknown key (did you mean 'predictor'?)");
}

TEST(Experiment, TheSimulatorAloneRejectsThePredictorSection) {
  // sim knows nothing of the predictor: its loader accepts the section only when eval registers it.
  try {
    sim::parse_scenario(std::string(kMinimal) + "predictor: {window_s: 1}\n", "x.yaml");
    FAIL() << "accepted";
  } catch (const sim::InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("x.yaml:2: predictor: unknown key"));
  }
}

TEST(Experiment, EvalSectionAndItsDefaults) {
  auto x = eval::parse_experiment(std::string(kMinimal) + "lidar: {range_max: 4.5}\n", "x.yaml");
  EXPECT_DOUBLE_EQ(x.eval.max_range, 4.5);  // range_m defaults to lidar.range_max
  EXPECT_DOUBLE_EQ(x.eval.band_width, 0.5);
  EXPECT_DOUBLE_EQ(x.eval.correct_radius, 0.4);
  EXPECT_DOUBLE_EQ(x.eval.cell, 0.1);
  EXPECT_FALSE(x.eval.include_boundary);
  x = eval::parse_experiment(std::string(kMinimal) +
                                 "lidar: {range_max: 4.5}\neval:\n  range_m: 2\n  band_width_m: 0.25\n"
                                 "  correct_radius_m: 0.3\n  include_boundary: true\n  cell_m: 0.05\n",
                             "x.yaml");
  EXPECT_DOUBLE_EQ(x.eval.max_range, 2.0);
  EXPECT_DOUBLE_EQ(x.eval.band_width, 0.25);
  EXPECT_DOUBLE_EQ(x.eval.correct_radius, 0.3);
  EXPECT_DOUBLE_EQ(x.eval.cell, 0.05);
  EXPECT_TRUE(x.eval.include_boundary);
}

TEST(Experiment, EvalSectionProblems) {
  const auto ds = problems(std::string(kMinimal) + "eval: {range_m: 0, cel_m: 0.1, include_boundary: 3}\n");
  ASSERT_EQ(ds.size(), 3u);
  EXPECT_EQ(ds[0].str(), "x.yaml:2: eval.range_m: value 0 is out of range (0, 1000]");
  EXPECT_EQ(ds[1].str(), "x.yaml:2: eval.include_boundary: expected true or false, got '3'");
  EXPECT_EQ(ds[2].str(), "x.yaml:2: eval.cel_m: unknown key (did you mean 'cell_m'?)");
}

// The occlusion family (scenarios/README.md): every shipped scenario loads; the occ_* ones vary per
// seed and have static obstacles within range that the LiDAR does not see at the start.
TEST(Experiment, ShippedScenariosLoadAndTheOcclusionFamilyHidesObstacles) {
  namespace fs = std::filesystem;
  int family = 0;
  for (const auto& e : fs::directory_iterator(fs::path(CROWDSIGHT_SOURCE_DIR) / "scenarios")) {
    if (e.path().extension() != ".yaml") continue;
    const auto ds = eval::check_experiment_file(e.path().string());
    for (const auto& d : ds) ADD_FAILURE() << d.str();
    if (!ds.empty() || e.path().filename().string().rfind("occ_", 0) != 0) continue;
    ++family;
    const auto x = eval::load_experiment(e.path().string());
    EXPECT_EQ(sim::identical_seeds_warning(x.scenario), "") << e.path();
    sim::Episode ep(x.scenario, 0);
    sim::Frame f;
    ASSERT_TRUE(ep.next(f));
    const Eigen::Vector2d robot{f.robot.x, f.robot.y};
    int hidden = 0;
    const auto& obstacles = ep.world().obstacles();
    for (std::size_t i = 0; i < obstacles.size(); ++i) {
      if (!eval::is_scored_obstacle(obstacles[i], x.eval)) continue;
      const eval::EntityRef ref{eval::EntityKind::Obstacle, static_cast<int>(i)};
      if (eval::entity_hidden(f, ref) &&
          eval::distance_to_entity(f, obstacles, ref, robot, x.eval) <= x.eval.max_range)
        ++hidden;
    }
    EXPECT_GE(hidden, 2) << e.path() << ": hidden static obstacles within range at t = 0";
  }
  EXPECT_EQ(family, 5);
}

// The held-out scenes (scenarios/README.md, "Held-out scenes") load cleanly, each says in its header that
// it is never tuned on, and their names are their file names (a suite's output directories).
TEST(Experiment, HeldOutScenesLoadAndSayTheyAreHeldOut) {
  namespace fs = std::filesystem;
  int scenes = 0;
  for (const auto& e : fs::directory_iterator(fs::path(CROWDSIGHT_SOURCE_DIR) / "scenarios" / "held_out")) {
    if (e.path().extension() != ".yaml") continue;
    ++scenes;
    const auto ds = eval::check_experiment_file(e.path().string());
    for (const auto& d : ds) ADD_FAILURE() << d.str();
    if (!ds.empty()) continue;
    std::ifstream in(e.path());
    std::string first;
    std::getline(in, first);
    EXPECT_EQ(first.rfind("# Held out: never used to tune anything", 0), 0u) << e.path();
    EXPECT_EQ(eval::load_experiment(e.path().string()).scenario.name, e.path().stem().string());
  }
  EXPECT_EQ(scenes, 8);
}

TEST(Experiment, PredictorPresetPaperWithOverridesInAnyOrder) {
  // Issue 11: preset first, then the keys beside it, whatever their order in the file.
  const auto s = eval::parse_experiment(
      std::string(kMinimal) + "predictor: {retention_s: 2.0, preset: paper}\n", "t.yaml");
  EXPECT_FALSE(s.predictor.side_over_window);
  EXPECT_FALSE(s.predictor.persistent_clearing);
  EXPECT_DOUBLE_EQ(s.predictor.retention_s, 2.0);
  const auto v2 = eval::parse_experiment(std::string(kMinimal) + "predictor: {preset: v2}\n", "t.yaml");
  EXPECT_TRUE(v2.predictor.persistent_clearing);
  const auto ds = problems(std::string(kMinimal) + "predictor: {preset: papr}\n");
  ASSERT_EQ(ds.size(), 1u);
  EXPECT_EQ(ds[0].key, "predictor.preset");
  EXPECT_EQ(ds[0].line, 2);
  EXPECT_THAT(ds[0].message, HasSubstr("expected paper or v2"));
}

TEST(Experiment, CostmapSectionGoesToTheCostmapDefAndIsChecked) {
  const auto x = eval::parse_experiment(std::string(kMinimal) +
                                            "costmap:\n  error_sigma_m: 0.05\n  footprint_radius_m: 0.3\n"
                                            "  support_confidence: false\n  single_support_wrong: 0.4\n"
                                            "  include_unconfirmed: false\n  draw_spread: false\n",
                                        "x.yaml");
  EXPECT_DOUBLE_EQ(x.costmap.error_sigma_m, 0.05);
  EXPECT_DOUBLE_EQ(x.costmap.footprint_radius_m, 0.3);
  EXPECT_FALSE(x.costmap.support_confidence);
  EXPECT_DOUBLE_EQ(x.costmap.single_support_wrong, 0.4);
  EXPECT_FALSE(x.costmap.include_unconfirmed);
  EXPECT_FALSE(x.costmap.draw_spread);
  EXPECT_DOUBLE_EQ(x.costmap.cutoff_sigma, predictor::CostmapDef{}.cutoff_sigma);
  const auto d = eval::parse_experiment(kMinimal, "x.yaml");  // absent: the defaults
  EXPECT_TRUE(d.costmap.support_confidence);
  EXPECT_TRUE(d.costmap.include_unconfirmed);
  EXPECT_TRUE(d.costmap.draw_spread);
  EXPECT_DOUBLE_EQ(d.costmap.error_sigma_m, 0.1);
  const auto ds =
      problems(std::string(kMinimal) + "costmap:\n  error_sigma: 0.1\n  single_support_wrong: 2\n");
  ASSERT_EQ(ds.size(), 2u);
  EXPECT_EQ(ds[0].str(), "x.yaml:3: costmap.error_sigma: unknown key (did you mean 'error_sigma_m'?)");
  EXPECT_EQ(ds[1].str(), "x.yaml:4: costmap.single_support_wrong: value 2 is out of range [0, 1]");
}

TEST(Experiment, PredictorMeanRayClearingSwitch) {
  // persistent_clearing_mean_ray (ETH diagnosis, eval/README.md) loads from YAML; off in v2.
  const auto s = eval::parse_experiment(
      std::string(kMinimal) + "predictor: {persistent_clearing_mean_ray: true}\n", "t.yaml");
  EXPECT_TRUE(s.predictor.persistent_clearing_mean_ray);
  EXPECT_FALSE(
      eval::parse_experiment(std::string(kMinimal), "t.yaml").predictor.persistent_clearing_mean_ray);
}

TEST(Experiment, PredictorIssue11MeasuredSwitches) {
  // The switches measured in predictor/README.md load from YAML (v2 turns the first two and the last on); a
  // bad choice names its key.
  const auto s =
      eval::parse_experiment(std::string(kMinimal) +
                                 "predictor: {explain_own_shadow: false, single_support_window_retention: "
                                 "false, side_estimates: turned_away, fresh_occupancy_time: true, "
                                 "output_recent_support: false, retain_until_cleared: false, "
                                 "explain_supporter_overlap: false, gate_mahalanobis: true, "
                                 "gate_probability: 0.9, recently_seen: alone}\n",
                             "t.yaml");
  EXPECT_TRUE(s.predictor.gate_mahalanobis);
  EXPECT_EQ(s.predictor.recently_seen, crowdsight::predictor::RecentlySeen::Alone);
  EXPECT_DOUBLE_EQ(s.predictor.gate_probability, 0.9);
  EXPECT_FALSE(s.predictor.explain_own_shadow);
  EXPECT_FALSE(s.predictor.retain_until_cleared);
  EXPECT_FALSE(s.predictor.explain_supporter_overlap);
  EXPECT_FALSE(s.predictor.single_support_window_retention);
  EXPECT_FALSE(s.predictor.output_recent_support);
  EXPECT_EQ(s.predictor.side_estimates, crowdsight::predictor::SideEstimates::TurnedAway);
  EXPECT_TRUE(s.predictor.fresh_occupancy_time);
  const auto d = eval::parse_experiment(std::string(kMinimal) + "predictor: {preset: v2}\n", "t.yaml");
  EXPECT_TRUE(d.predictor.explain_own_shadow);  // v2 defaults
  EXPECT_TRUE(d.predictor.single_support_window_retention);
  EXPECT_TRUE(d.predictor.output_recent_support);
  EXPECT_TRUE(d.predictor.retain_until_cleared);
  EXPECT_TRUE(d.predictor.explain_supporter_overlap);
  EXPECT_EQ(d.predictor.side_estimates, crowdsight::predictor::SideEstimates::Both);
  EXPECT_FALSE(d.predictor.fresh_occupancy_time);  // measured, off (predictor/README.md)
  EXPECT_FALSE(d.predictor.gate_mahalanobis);      // measured, off
  EXPECT_EQ(d.predictor.recently_seen, crowdsight::predictor::RecentlySeen::Fuse);  // measured, off
  // 2026-12-25: the clock tolerance and the moving window start load too, and the paper preset has neither.
  EXPECT_DOUBLE_EQ(d.predictor.clock_tolerance_s, 1e-4);
  EXPECT_TRUE(d.predictor.moving_window_start);
  const auto c = eval::parse_experiment(
      std::string(kMinimal) + "predictor: {clock_tolerance_s: 0.001, moving_window_start: false}\n",
      "t.yaml");
  EXPECT_DOUBLE_EQ(c.predictor.clock_tolerance_s, 0.001);
  EXPECT_FALSE(c.predictor.moving_window_start);
  const auto p = eval::parse_experiment(std::string(kMinimal) + "predictor: {preset: paper}\n", "t.yaml");
  EXPECT_DOUBLE_EQ(p.predictor.clock_tolerance_s, 0.0);
  EXPECT_FALSE(p.predictor.moving_window_start);
  // The trigger's two steps counted in time (v2) or in reports (the paper preset, or switched off).
  EXPECT_TRUE(d.predictor.trigger_span_steps);
  EXPECT_FALSE(p.predictor.trigger_span_steps);
  EXPECT_FALSE(
      eval::parse_experiment(std::string(kMinimal) + "predictor: {trigger_span_steps: false}\n", "t.yaml")
          .predictor.trigger_span_steps);
  const auto neg = problems(std::string(kMinimal) + "predictor: {clock_tolerance_s: -1}\n");
  ASSERT_EQ(neg.size(), 1u);
  EXPECT_EQ(neg[0].key, "predictor.clock_tolerance_s");
  const auto ds = problems(std::string(kMinimal) + "predictor: {side_estimates: left}\n");
  ASSERT_EQ(ds.size(), 1u);
  EXPECT_EQ(ds[0].key, "predictor.side_estimates");
  EXPECT_THAT(ds[0].message, HasSubstr("expected both, turned_away or turn_centre"));
}
