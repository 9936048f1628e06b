// End-to-end closed loop (issue 12): sim + tracker + predictor + planner, on a scenario built so that the
// hidden person walks into the robot's path; the oracle (which knows where they are) must never do worse
// than the LiDAR alone. Plus: determinism, and batch writing navigation.md / summary.json.
#include <crowdsight/eval/experiment.hpp>
#include <crowdsight/eval/navigation.hpp>
#include <crowdsight/sim/scenario_loader.hpp>

#include <gtest/gtest.h>

#include <sys/wait.h>

#include <filesystem>
#include <fstream>
#include <sstream>

using namespace crowdsight;

namespace {
const std::string kHidden = std::string(CROWDSIGHT_SOURCE_DIR) + "/tests/scenarios/nav_hidden_crossing.yaml";

std::string slurp(const std::string& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}
}  // namespace

TEST(NavClosedLoop, OracleNeverWorseThanLidarOnlyWhenTheHiddenPersonWouldHit) {
  const eval::Experiment ex = eval::load_experiment(kHidden);
  const sim::Scenario& sc = ex.scenario;
  // Built so the hidden person would hit it: a robot that drives straight on, blind, collides with them.
  {
    sim::Episode ep(sc, 0);
    sim::Frame f;
    while (ep.next(f) && !ep.world().robot_contact() && f.robot.x < 4.0)
      ep.world().set_robot_command(1.0, 0.0);
    ASSERT_TRUE(ep.world().robot_contact().has_value());
    EXPECT_TRUE(ep.world().robot_contact()->person);
    EXPECT_EQ(ep.world().robot_contact()->id, 0);
  }
  const auto def = eval::planner_def_for(sc);
  const auto lidar = eval::run_nav_episode(ex, 0, eval::NavVariant::LidarOnly, def);
  const auto oracle = eval::run_nav_episode(ex, 0, eval::NavVariant::Oracle, def);
  // With the LiDAR the person is first seen within 1 m in front: a surprise.
  EXPECT_EQ(lidar.metrics.surprises, 1);
  EXPECT_LE(oracle.metrics.collision, lidar.metrics.collision);
  EXPECT_LE(oracle.metrics.surprises, lidar.metrics.surprises);
  EXPECT_GE(oracle.metrics.success, lidar.metrics.success);
  EXPECT_TRUE(oracle.metrics.success) << "the oracle reaches the goal without contact";
  // The oracle reacts before the person is in sight: it has turned away by the time they appear.
  ASSERT_GE(lidar.trace.position.size(), 50u);
  ASSERT_GE(oracle.trace.position.size(), 50u);
  EXPECT_LT(oracle.trace.position[48].y(), lidar.trace.position[48].y() - 0.03);
}

TEST(NavClosedLoop, EpisodesAreDeterministicForAnyThreadCount) {
  const eval::Experiment ex =
      eval::load_experiment(std::string(CROWDSIGHT_SOURCE_DIR) + "/scenarios/nav_doorway.yaml");
  const sim::Scenario& sc = ex.scenario;
  const auto def = eval::planner_def_for(sc);
  const auto one = eval::run_navigation(ex, {3, 4}, 1, def);
  const auto two = eval::run_navigation(ex, {3, 4}, 2, def);
  EXPECT_EQ(eval::navigation_csv(one), eval::navigation_csv(two));
  EXPECT_EQ(eval::navigation_json(one), eval::navigation_json(two));
  EXPECT_EQ(one.episodes[1][0].trace.position, two.episodes[1][0].trace.position);
}

TEST(NavClosedLoop, BatchWritesNavigationOutputs) {
  const std::string out = std::string(CROWDSIGHT_BINARY_DIR) + "/tests/nav_batch_out";
  std::filesystem::remove_all(out);
  const std::string cmd = std::string(CROWDSIGHT_CLI) + " batch " + kHidden +
                          " --seeds 2 --no-ablations --jobs 2 --out " + out + " > /dev/null 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  const std::string md = slurp(out + "/navigation.md"), js = slurp(out + "/summary.json");
  EXPECT_NE(md.find("| success |"), std::string::npos);
  EXPECT_NE(md.find("predictor − lidar_only"), std::string::npos);
  for (const char* k :
       {"\"navigation\"", "\"lidar_only\"", "\"predictor\"", "\"oracle\"", "\"success_rate\"",
        "\"collision_rate\"", "\"time_to_goal_s\"", "\"path_length_m\"", "\"min_person_distance_m\"",
        "\"surprises_per_run\"", "\"freezing_s\"", "\"ci95\"", "\"paired_predictor_minus_lidar_only\""})
    EXPECT_NE(js.find(k), std::string::npos) << k;
  EXPECT_NE(slurp(out + "/navigation.csv").find("seed,variant,success"), std::string::npos);
}

TEST(NavClosedLoop, RunDrivesTheRobotAndRejectsAnUnknownVariant) {
  const std::string out = std::string(CROWDSIGHT_BINARY_DIR) + "/tests/nav_run_out";
  std::filesystem::remove_all(out);
  const std::string base = std::string(CROWDSIGHT_CLI) + " run " + kHidden + " --out " + out;
  ASSERT_EQ(std::system((base + " --nav-variant oracle 2> " + out + ".err").c_str()), 0);
  const std::string err = slurp(out + ".err");
  EXPECT_NE(err.find("robot (oracle): reached the goal"), std::string::npos) << err;
  // The scans are taken from the moving pose: robot_x of the last frame is near the goal's x = 4.
  const std::string scans = slurp(out + "/scans.csv");
  const auto last = scans.rfind('\n', scans.size() - 2);
  ASSERT_NE(last, std::string::npos);
  const std::string row = scans.substr(last + 1);
  std::stringstream ss(row);
  std::string frame, t, x;
  std::getline(ss, frame, ',');
  std::getline(ss, t, ',');
  std::getline(ss, x, ',');
  EXPECT_NEAR(std::stod(x), 4.0, 0.35);
  const int rc = std::system((base + " --nav-variant bogus > /dev/null 2>&1").c_str());
  EXPECT_EQ(WEXITSTATUS(rc), 2);
}
