// BM_ClosedLoopFrame/<P>: one frame of the closed-loop navigation benchmark (issue 12) with P walkers in
// a 10 x 10 m room with 6 boxes: the sim's steps to the next LiDAR frame (2 x 50 ms), the 360-ray scan,
// the tracker, Predictor::update, rasterising the predictions into the planner's 7 x 7 m layer, and the
// DWA planner (66 rollouts x 20 steps). The robot shuttles between two goals so it never stops.
// Target: <= 1 ms at P = 20.
#include <crowdsight/eval/navigation.hpp>
#include <crowdsight/predictor/predictor.hpp>
#include <crowdsight/sim/episode.hpp>

#include <benchmark/benchmark.h>

#include <memory>

namespace {

namespace cs = crowdsight;

cs::sim::Scenario room(int people) {
  cs::sim::Scenario s;
  s.name = "bench_nav";
  s.bounds.min = {-5, -5};
  s.bounds.max = {5, 5};
  s.duration = 1e6;
  for (int i = 0; i < 6; ++i) {
    cs::sim::ObstacleDef o;
    o.type = cs::sim::ShapeType::Box;
    o.center = {-3.0 + 1.2 * i, (i % 2 ? 2.0 : -2.0)};
    o.half_extents = {0.3, 0.3};
    s.obstacles.push_back(o);
  }
  cs::sim::CrowdGeneratorDef g;
  g.count = people;
  s.crowd_generators.push_back(g);
  s.robot.x = -4.0, s.robot.y = 0.0;
  s.robot.has_goal = true;
  s.robot.goal = {4.0, 0.0};
  return s;
}

void BM_ClosedLoopFrame(benchmark::State& state) {
  cs::sim::Scenario sc = room(static_cast<int>(state.range(0)));
  auto ep = std::make_unique<cs::sim::Episode>(sc, 1);
  const cs::predictor::PredictorDef pred_def;  // predictor defaults (no experiment file here)
  cs::predictor::Predictor pred(pred_def);
  cs::nav::Planner planner(cs::eval::planner_def_for(sc));
  const cs::nav::GoalField to_east = cs::eval::route_for(sc, ep->world().obstacles());
  sc.robot.goal = {-4.0, 0.0};
  const cs::nav::GoalField to_west = cs::eval::route_for(sc, ep->world().obstacles());
  std::vector<Eigen::Vector2d> returns;
  cs::sim::Frame f;
  bool east = true;
  for (auto _ : state) {
    ep->next(f);
    pred.update(f.time, f.robot, f.tracks, f.lidar.scan);
    const cs::predictor::Costmap layer =
        cs::predictor::rasterize(pred.candidates(), cs::eval::layer_def_at({}, f.robot));  // default drawing
    cs::nav::scan_points(f.robot, f.lidar.scan, returns);
    if (east && f.robot.x > 3.5) east = false;
    if (!east && f.robot.x < -3.5) east = true;
    cs::nav::PlannerInput in;
    in.pose = f.robot;
    in.v = ep->world().robot_state().v;
    in.omega = ep->world().robot_state().omega;
    in.goal = east ? Eigen::Vector2d(4.0, 0.0) : Eigen::Vector2d(-4.0, 0.0);
    in.returns = returns;
    in.people = f.tracks;
    in.layer = &layer;
    in.route = east ? &to_east : &to_west;
    const auto cmd = planner.plan(in);
    ep->world().set_robot_command(cmd.v, cmd.omega);
    benchmark::DoNotOptimize(cmd);
  }
}
BENCHMARK(BM_ClosedLoopFrame)->Arg(5)->Arg(20)->Arg(50)->Unit(benchmark::kMicrosecond);

}  // namespace
