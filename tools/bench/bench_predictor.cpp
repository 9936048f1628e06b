// BM_PredictorFrame/<P>: one Predictor::update with P tracked people (1 s histories, a quarter of them
// circling tightly so their trigger keeps firing, the rest walking straight), a 360-ray scan with a few
// occluders, in steady state (fused obstacles present). Targets (issue 7): <= 50 us at P = 20, <= 1 ms at
// P = 500, linear in P. Track generation is inside the timed loop (2 trig calls per circling person).
// BM_PredictorFrameDriving/<s>: 20 people of the same crowd and the same scan around a robot driving +x at
// 1 m/s, timed after <s> seconds of driving: what the swerves revealed behind it is out of its LiDAR's reach,
// so nothing clears it and v2 (retain_until_cleared) holds it until the max_predictions cap (4096): the
// frame cost of a long run's memory (counter `held`: obstacles held). 1000 timed frames (100 s more), as the
// memory keeps growing while the robot drives. The crowd's circling people avoid nothing, so every mark is
// their own motion, which v2 drops as they walk onto it (explain_supporter_overlap); to measure a memory of
// this size the rule is off here (its own cost, a bounding box and a lookup per supporter, is in
// BM_PredictorFrame).
// BM_PredictorFrameRecentlySeen/<P>: BM_PredictorFrame with PredictorDef::recently_seen = Alone.
// BM_Rasterize/<N>: rasterize_into of N fused obstacles (v2 CostmapDef: 0.2 m footprint, 0.1 m error sigma,
// the witness spread drawn) into a 12 x 12 m window at 5 cm, a robot node's rolling costmap (the library
// walkthrough measured 181 us for a large spread); each obstacle's drawn box grows with its spread.
#include <crowdsight/predictor/costmap.hpp>
#include <crowdsight/predictor/predictor.hpp>

#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>
#include <vector>

namespace {

namespace cp = crowdsight::predictor;
constexpr double kPi = std::numbers::pi;
constexpr double kDt = 0.1;  // 10 Hz frames

struct Crowd {
  int people = 0;
  std::vector<cp::Track> tracks;

  explicit Crowd(int p) : people(p), tracks(static_cast<std::size_t>(p)) {}

  // Person i: every 4th circles (radius 0.64 m at 1 m/s: 0.157 rad per frame), the others walk straight
  // lines that wrap inside a 12 x 12 m box around the robot. Positions are deterministic functions of t.
  void at(double t) {
    for (int i = 0; i < people; ++i) {
      cp::Track& tr = tracks[static_cast<std::size_t>(i)];
      tr.id = i;
      const double a0 = 2.399963 * i;  // golden-angle spread
      const double r0 = 0.5 + 5.0 * std::fmod(0.618034 * i, 1.0);
      const Eigen::Vector2d base(r0 * std::cos(a0), r0 * std::sin(a0));
      if (i % 4 == 0) {
        const double radius = 2.0 / kPi * 1.0;  // period 4 s
        const double ph = a0 + t / radius;
        tr.position = base + radius * Eigen::Vector2d(std::cos(ph), std::sin(ph));
        tr.velocity = Eigen::Vector2d(-std::sin(ph), std::cos(ph));
      } else {
        const Eigen::Vector2d v(std::cos(a0 + 1.0), std::sin(a0 + 1.0));
        Eigen::Vector2d p = base + 1.1 * t * v;
        for (int k = 0; k < 2; ++k) p[k] = std::fmod(std::fmod(p[k] + 6.0, 12.0) + 12.0, 12.0) - 6.0;
        tr.position = p;
        tr.velocity = 1.1 * v;
      }
    }
  }
};

cp::Scan make_scan() {
  cp::Scan s;
  s.angle_increment = 2.0 * kPi / 360;
  s.angle_min = 0.5 * s.angle_increment;
  s.range_max = 3.0;
  s.ranges.assign(360, 3.0f);
  for (int i = 0; i < 360; ++i) {
    if ((i / 30) % 3 == 0) s.ranges[static_cast<std::size_t>(i)] = 1.0f + 0.01f * static_cast<float>(i % 30);
  }
  return s;
}

void predictor_frame(benchmark::State& state, const cp::PredictorDef& def) {
  const int people = static_cast<int>(state.range(0));
  Crowd crowd(people);
  const cp::Scan scan = make_scan();
  const cp::Pose2 robot{};
  cp::Predictor predictor(def);
  double t = 0.0;
  for (int warm = 0; warm < 50; ++warm, t += kDt) {  // 5 s: windows full, obstacles fused and expiring
    crowd.at(t);
    predictor.update(t, robot, crowd.tracks, scan);
  }
  double predictions = 0.0, raw = 0.0, frames = 0.0;
  for (auto _ : state) {
    crowd.at(t);
    const auto& out = predictor.update(t, robot, crowd.tracks, scan);
    benchmark::DoNotOptimize(out.data());
    predictions += static_cast<double>(out.size());
    raw += static_cast<double>(predictor.diagnostics().raw.size());
    frames += 1.0;
    t += kDt;
  }
  state.counters["predictions"] = predictions / frames;
  state.counters["estimates"] = raw / frames;
  state.SetComplexityN(people);
}

void BM_PredictorFrame(benchmark::State& state) {
  predictor_frame(state, cp::PredictorDef{});
}

// The same with recently_seen: alone (measured, not the default): every estimate is checked against the
// last window's ten scans.
void BM_PredictorFrameRecentlySeen(benchmark::State& state) {
  cp::PredictorDef def;
  def.recently_seen = cp::RecentlySeen::Alone;
  predictor_frame(state, def);
}

void BM_PredictorFrameDriving(benchmark::State& state) {
  Crowd crowd(20);
  const cp::Scan scan = make_scan();
  cp::PredictorDef def;
  def.explain_supporter_overlap = false;  // see the header: the crowd's marks are its own motion
  cp::Predictor predictor(def);
  double t = 0.0;
  const auto frame = [&] {
    crowd.at(t);
    for (auto& tr : crowd.tracks) {
      tr.position.x() += t;  // the crowd moves with the robot; its velocities are relative to the ground
      tr.velocity.x() += 1.0;
    }
    return &predictor.update(t, cp::Pose2{t, 0.0, 0.0}, crowd.tracks, scan);
  };
  const int warm_frames = static_cast<int>(state.range(0) / kDt);  // <s> of driving before the timing
  for (int warm = 0; warm < warm_frames; ++warm, t += kDt) frame();
  double held = 0.0, frames = 0.0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(frame()->data());
    held += static_cast<double>(predictor.candidates().size());
    frames += 1.0;
    t += kDt;
  }
  state.counters["held"] = held / frames;
}

// N obstacles inside the window, cov 4 cm (fused), witness spread sigma 0.15 / 0.3 / 0.5 m in turn.
void BM_Rasterize(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  std::vector<cp::Prediction> preds(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    cp::Prediction& p = preds[static_cast<std::size_t>(i)];
    const double a = 2.399963 * i, r = 0.5 + 5.0 * std::fmod(0.618034 * i, 1.0);
    p.mean = {r * std::cos(a), r * std::sin(a)};
    p.cov = 0.04 * 0.04 * Eigen::Matrix2d::Identity();
    const double s = (i % 3 == 0 ? 0.15 : i % 3 == 1 ? 0.3 : 0.5);
    p.spread = s * s * Eigen::Matrix2d::Identity();
    p.cost = 0.5 + 0.5 * std::fmod(0.37 * i, 1.0);
    p.support_frames = 1 + i % 5;
    p.supporting_tracks = {i};
  }
  cp::CostmapDef def;
  def.resolution = 0.05;
  def.width = def.height = 240;
  def.centre_on(0.0, 0.0);
  cp::Costmap map;
  for (auto _ : state) {
    cp::rasterize_into(preds, def, map);
    benchmark::DoNotOptimize(map.cells.data());
  }
  state.SetComplexityN(n);
}

}  // namespace

BENCHMARK(BM_Rasterize)->Arg(5)->Arg(20)->Arg(100)->Unit(benchmark::kMicrosecond)->Complexity(benchmark::oN);

BENCHMARK(BM_PredictorFrame)
    ->Arg(5)
    ->Arg(20)
    ->Arg(50)
    ->Arg(200)
    ->Arg(500)
    ->Unit(benchmark::kMicrosecond)
    ->Complexity(benchmark::oN);

BENCHMARK(BM_PredictorFrameRecentlySeen)->Arg(20)->Arg(500)->Unit(benchmark::kMicrosecond);

BENCHMARK(BM_PredictorFrameDriving)->Arg(300)->Arg(7200)->Iterations(1000)->Unit(benchmark::kMicrosecond);
