// Simulator figures quoted in the README:
//   BM_SimStep/<N>   one physics + walker step of N people in a 20 x 20 m room with 20 static boxes,
//                    random goals, preferred speed 1.3 m/s, dt 0.05 s; items_per_second = agent-steps/s.
//   BM_SimStepSocialForce/<N>, BM_SimStepOrca/<N>  the same with walker.model social_force / orca.
//   BM_LidarScan/<N> one 360-ray, 3 m scan from the room centre in the same world.
#include <crowdsight/sim/lidar.hpp>
#include <crowdsight/sim/world.hpp>

#include "bench_room.hpp"

#include <benchmark/benchmark.h>

namespace {

using namespace crowdsight;

using bench::bench_room;

void BM_SimStep(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  sim::World world(bench_room(n), 1);
  for (int i = 0; i < 20; ++i) world.step();  // past the start-up transient
  for (auto _ : state) world.step();
  state.SetItemsProcessed(state.iterations() * n);
}
BENCHMARK(BM_SimStep)->Arg(10)->Arg(100)->Arg(1000)->Unit(benchmark::kMicrosecond);

// The same room with the other walker models (issue 13); both route with A* (walker.route auto).
void sim_step_with(benchmark::State& state, sim::WalkerModelKind model) {
  const int n = static_cast<int>(state.range(0));
  sim::Scenario s = bench_room(n);
  s.walker.model = model;
  sim::World world(s, 1);
  for (int i = 0; i < 20; ++i) world.step();
  for (auto _ : state) world.step();
  state.SetItemsProcessed(state.iterations() * n);
}
void BM_SimStepSocialForce(benchmark::State& state) {
  sim_step_with(state, sim::WalkerModelKind::SocialForce);
}
void BM_SimStepOrca(benchmark::State& state) {
  sim_step_with(state, sim::WalkerModelKind::Orca);
}
BENCHMARK(BM_SimStepSocialForce)->Arg(100)->Arg(1000)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_SimStepOrca)->Arg(100)->Arg(1000)->Unit(benchmark::kMicrosecond);

void BM_LidarScan(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  sim::World world(bench_room(n), 1);
  for (int i = 0; i < 20; ++i) world.step();
  sim::LidarDef lidar;  // 360 rays over 360 deg, 3 m
  sim::Rng noise(7);
  sim::LidarScan scan;
  for (auto _ : state) {
    sim::cast_scan(world, lidar, noise, scan);
    benchmark::DoNotOptimize(scan.scan.ranges.data());
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_LidarScan)->Arg(10)->Arg(100)->Arg(1000)->Unit(benchmark::kMicrosecond);

}  // namespace
