// The simulator benchmarks' world (BM_SimStep*, BM_LidarScan): a 20 x 20 m walled room with 20 static
// boxes and `people` walkers at 1.3 m/s on random goals, `standing` of them standing, dt 0.05 s.
// tests/sim_world_test.cpp pins episodes of this world, so a speed-up measured here is proven to change
// nothing there.
#pragma once

#include <crowdsight/sim/scenario.hpp>

namespace crowdsight::bench {

inline sim::Scenario bench_room(int people, int standing = 0) {
  sim::Scenario s;
  s.name = "bench_room";
  s.bounds.min = {-10.0, -10.0};
  s.bounds.max = {10.0, 10.0};
  s.bounds.walls = true;
  sim::ObstacleGeneratorDef boxes;
  boxes.count_min = boxes.count_max = 20;
  boxes.box_fraction = 1.0;
  boxes.size_min = 0.4;
  boxes.size_max = 1.0;
  boxes.keepout_radius = 1.0;
  boxes.margin = 0.5;
  s.obstacle_generators.push_back(boxes);
  sim::CrowdGeneratorDef crowd;
  crowd.count = people;
  crowd.stationary_count = standing;
  crowd.speed_min = crowd.speed_max = 1.3;
  crowd.keepout_radius = 0.5;
  s.crowd_generators.push_back(crowd);
  s.dt = 0.05;
  return s;
}

}  // namespace crowdsight::bench
