// The moving robot (issue 12): unicycle kinematics with limits, contacts recorded (not resolved),
// LiDAR from the moving pose, people reacting to it, and the robot: keys of the loader.
#include "sim_test_util.hpp"

#include <crowdsight/sim/episode.hpp>
#include <crowdsight/sim/lidar.hpp>
#include <crowdsight/sim/scenario_loader.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace crowdsight::sim {
namespace {

using test::circle;
using test::empty_room;
using test::standing;

Scenario moving_room() {
  Scenario s = empty_room();
  s.robot.x = -4.0, s.robot.y = 0.0, s.robot.yaw = 0.0;
  s.robot.has_goal = true;
  s.robot.goal = {4.0, 0.0};
  s.robot.v_max = 1.0;
  s.robot.accel_max = 1.0;
  s.robot.omega_max = 1.5;
  s.robot.alpha_max = 4.0;
  return s;
}

TEST(SimRobot, AcceleratesAtTheLimitAndHoldsTheTopSpeed) {
  World w(moving_room(), 0);
  w.set_robot_command(5.0, 0.0);  // beyond v_max: clamped to 1 m/s
  for (int k = 0; k < 20; ++k) w.step();
  // v_k = min(1, 0.05 k) after step k; x advances by v_k * dt: 0.05 * 0.05 * (1 + ... + 20) = 0.525 m.
  EXPECT_NEAR(w.robot_state().v, 1.0, 1e-12);
  EXPECT_NEAR(w.robot_pose().x, -4.0 + 0.525, 1e-9);
  EXPECT_NEAR(w.robot_pose().y, 0.0, 1e-12);
  for (int k = 0; k < 20; ++k) w.step();
  EXPECT_NEAR(w.robot_pose().x, -4.0 + 0.525 + 1.0, 1e-9);  // 20 more steps at 1 m/s
}

TEST(SimRobot, TurnRateAndItsChangeAreLimited) {
  World w(moving_room(), 0);
  w.set_robot_command(0.0, 10.0);
  w.step();
  EXPECT_NEAR(w.robot_state().omega, 0.2, 1e-12);  // alpha_max * dt = 4 * 0.05
  for (int k = 0; k < 19; ++k) w.step();
  EXPECT_NEAR(w.robot_state().omega, 1.5, 1e-12);  // omega_max
  // yaw = sum of omega_k dt: 0.05*(0.2+0.4+...+1.4) + 13 * 1.5 * 0.05 = 0.28 + 0.975
  EXPECT_NEAR(w.robot_pose().yaw, 0.28 + 0.975, 1e-9);
  EXPECT_NEAR(w.robot_pose().x, -4.0, 1e-12);  // turning in place
  w.set_robot_command(-1.0, 0.0);              // no reversing
  for (int k = 0; k < 10; ++k) w.step();
  EXPECT_EQ(w.robot_state().v, 0.0);
}

TEST(SimRobot, AFixedRobotIgnoresCommands) {
  Scenario s = empty_room();
  World w(s, 0);
  w.set_robot_command(1.0, 1.0);
  for (int k = 0; k < 10; ++k) w.step();
  EXPECT_FALSE(w.robot_moving());
  EXPECT_EQ(w.robot_pose().x, s.robot.x);
  EXPECT_EQ(w.robot_pose().y, s.robot.y);
  EXPECT_FALSE(w.robot_contact().has_value());
}

TEST(SimRobot, ObstacleContactIsRecordedAndNotResolved) {
  Scenario s = moving_room();
  s.obstacles.push_back(circle({-1.0, 0.0}, 0.5));
  World w(s, 0);
  w.set_robot_command(1.0, 0.0);
  for (int k = 0; k < 100; ++k) w.step();
  ASSERT_TRUE(w.robot_contact().has_value());
  EXPECT_FALSE(w.robot_contact()->person);
  EXPECT_EQ(w.robot_contact()->id, 0);
  // Contact once the centre passes x = -1.5 - 0.25 = -1.75, i.e. after 2.25 m: 0.525 m in the first second,
  // then 1 m/s: t = 1 + 1.725 = 2.725 s, the first step ending beyond is at 2.75 s.
  EXPECT_NEAR(w.robot_contact()->time, 2.75, 1e-9);
  // Nothing pushed the robot back: it drove on through the obstacle (5 s: 0.525 + 4 m).
  EXPECT_NEAR(w.robot_pose().x, -4.0 + 4.525, 1e-9);
}

TEST(SimRobot, PersonContactNamesThePerson) {
  Scenario s = moving_room();
  s.people.push_back(standing({-2.0, 0.6}));  // off the line: no contact
  s.people.push_back(standing({-2.0, 0.0}));  // on it
  World w(s, 0);
  w.set_robot_command(1.0, 0.0);
  for (int k = 0; k < 60; ++k) w.step();
  ASSERT_TRUE(w.robot_contact().has_value());
  EXPECT_TRUE(w.robot_contact()->person);
  EXPECT_EQ(w.robot_contact()->id, 1);
}

TEST(SimRobot, LidarScansFromTheMovingPose) {
  Scenario s = moving_room();
  s.obstacles.push_back(circle({2.0, 0.0}, 0.5));
  s.lidar.rays = 360;
  s.lidar.range_max = 10.0;
  World w(s, 0);
  Rng noise(1);
  LidarScan scan;
  cast_scan(w, s.lidar, noise, scan);
  const auto ahead = [&] {  // the ray whose bearing is 0 in the robot frame (index 180 of -pi..pi)
    return static_cast<double>(scan.scan.ranges[180]);
  };
  EXPECT_NEAR(ahead(), 5.5, 1e-4);
  w.set_robot_command(1.0, 0.0);
  for (int k = 0; k < 40; ++k) w.step();  // x = -4 + 1.525
  cast_scan(w, s.lidar, noise, scan);
  EXPECT_NEAR(ahead(), 5.5 - 1.525, 1e-4);
  // Turned by 90 deg the obstacle is no longer at bearing 0 but at -90 deg (index 90).
  World w2(s, 0);
  w2.set_robot_command(0.0, 1.5);
  int k = 0;
  while (w2.robot_pose().yaw < std::numbers::pi / 2 - 0.02 && k++ < 200) w2.step();
  w2.set_robot_command(0.0, 0.0);
  for (int j = 0; j < 20; ++j) w2.step();
  const double yaw = w2.robot_pose().yaw;
  cast_scan(w2, s.lidar, noise, scan);
  const int idx = static_cast<int>(std::lround((-yaw + std::numbers::pi) / (2 * std::numbers::pi / 360)));
  EXPECT_NEAR(scan.scan.ranges[static_cast<std::size_t>(idx)], 5.5, 0.05);
}

TEST(SimRobot, PeopleSwerveAroundTheMovingRobot) {
  Scenario s = moving_room();
  s.robot.x = 0.0;
  s.robot.goal = {4.0, 4.0};
  s.people.push_back(test::walker({-3.0, 0.05}, {{3.0, 0.05}}, 1.0));
  World w(s, 0);
  bool reacted = false;
  double min_gap = 1e9;
  for (int k = 0; k < 120; ++k) {
    w.step();
    const auto& p = w.people()[0];
    if (p.reacting && p.reacting_to_person < 0 && p.reacting_to_obstacle < 0) reacted = true;
    min_gap = std::min(min_gap, (p.position - Vec2(w.robot_pose().x, w.robot_pose().y)).norm() - 0.45);
  }
  EXPECT_TRUE(reacted);
  EXPECT_GT(min_gap, 0.0);
  EXPECT_FALSE(w.robot_contact().has_value());
}

TEST(SimRobot, LoaderReadsTheMovingRobot) {
  const Scenario s = parse_scenario(R"(
world: {min: [-5, -5], max: [5, 5]}
robot: {start: [-4, 1, 90], goal: [4, -1], v_max: 0.8, accel_max: 0.5, omega_max_deg: 45, alpha_max_deg: 90,
        goal_tolerance: 0.2}
)",
                                    "inline.yaml");
  EXPECT_TRUE(s.robot.has_goal);
  EXPECT_EQ(s.robot.x, -4.0);
  EXPECT_NEAR(s.robot.yaw, std::numbers::pi / 2, 1e-12);
  EXPECT_EQ(s.robot.goal, Vec2(4.0, -1.0));
  EXPECT_EQ(s.robot.v_max, 0.8);
  EXPECT_EQ(s.robot.accel_max, 0.5);
  EXPECT_NEAR(s.robot.omega_max, std::numbers::pi / 4, 1e-12);
  EXPECT_NEAR(s.robot.alpha_max, std::numbers::pi / 2, 1e-12);
  EXPECT_EQ(s.robot.goal_tolerance, 0.2);
  const Scenario fixed =
      parse_scenario("world: {min: [-5, -5], max: [5, 5]}\nrobot: {pose: [1, 1]}\n", "f.yaml");
  EXPECT_FALSE(fixed.robot.has_goal);
  try {
    parse_scenario("world: {min: [-5, -5], max: [5, 5]}\nrobot: {pose: [1, 1], start: [1, 1]}\n", "b.yaml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("b.yaml:2: robot.start: give either pose or start"),
              std::string::npos)
        << e.what();
  }
}

TEST(SimRobot, EpisodeFramesCarryTheMovingPose) {
  Scenario s = moving_room();
  Episode ep(s, 0);
  Frame f;
  ASSERT_TRUE(ep.next(f));
  EXPECT_EQ(f.robot.x, -4.0);
  ep.world().set_robot_command(1.0, 0.0);
  for (int k = 0; k < 10; ++k) ASSERT_TRUE(ep.next(f));  // 1 s
  EXPECT_NEAR(f.robot.x, -4.0 + 0.525, 1e-9);
}

}  // namespace
}  // namespace crowdsight::sim
