// libFuzzer target: decode bytes into a PredictorDef and a sequence of Predictor::update calls with
// hostile inputs — NaN, +-inf, huge and denormal numbers, time jumps and time going backwards,
// duplicate track ids, empty and wrong-size scans. The predictor must never crash, and what it
// outputs must stay finite (a NaN in the input must not poison the fused state).
#include <crowdsight/predictor/predictor.hpp>

#include <fuzzer/FuzzedDataProvider.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <vector>

namespace {

using namespace crowdsight::predictor;

[[noreturn]] void fail(const char* what) {
  std::fprintf(stderr, "fuzz_predictor_update: %s\n", what);
  std::abort();
}

/// A double that is usually ordinary (uniform in [-range, range]) and sometimes hostile.
double pick(FuzzedDataProvider& in, double range) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  switch (in.ConsumeIntegralInRange<int>(0, 15)) {
    case 0:
      return std::numeric_limits<double>::quiet_NaN();
    case 1:
      return kInf;
    case 2:
      return -kInf;
    case 3:
      return 1e300;
    case 4:
      return -1e300;
    case 5:
      return std::numeric_limits<double>::denorm_min();
    case 6:
      return 4.9e-310;
    case 7:
      return -0.0;
    case 8:
      return std::numeric_limits<double>::max();
    case 9:
      return std::numeric_limits<double>::lowest();
    case 10:
      return in.ConsumeFloatingPoint<double>();  // anything at all
    default:
      return in.ConsumeFloatingPointInRange<double>(-range, range);
  }
}

float pick_range(FuzzedDataProvider& in, float range_max) {
  switch (in.ConsumeIntegralInRange<int>(0, 19)) {
    case 0:
      return std::numeric_limits<float>::quiet_NaN();
    case 1:
      return std::numeric_limits<float>::infinity();
    case 2:
      return -1.0f;
    case 3:
      return 0.0f;
    case 4:
      return std::numeric_limits<float>::denorm_min();
    case 5:
      return 3e38f;
    default:
      return in.ConsumeFloatingPointInRange<float>(
          0.0f, range_max > 0 && std::isfinite(range_max) ? range_max : 3.0f);
  }
}

PredictorDef make_def(FuzzedDataProvider& in) {
  PredictorDef d;
  if (!in.ConsumeBool()) return d;  // defaults half of the time
  // Values predictor::check accepts (predictor_def.hpp; the scenario loader reads with the same ranges).
  d.window_s = in.ConsumeFloatingPointInRange<double>(0.05, 5.0);
  d.trigger_mean_turn_rad = in.ConsumeFloatingPointInRange<double>(0.0, 0.5);
  d.trigger_max_turn_rad = d.trigger_mean_turn_rad + in.ConsumeFloatingPointInRange<double>(0.0, 1.0);
  d.min_speed_mps = in.ConsumeFloatingPointInRange<double>(0.0, 2.0);
  d.epsilon = in.ConsumeFloatingPointInRange<double>(1e-9, 1.0);
  d.velocity_source = static_cast<VelocitySource>(in.ConsumeIntegralInRange<int>(0, 2));
  d.enable_front = in.ConsumeBool();
  d.enable_side = in.ConsumeBool();
  d.enable_clearing = in.ConsumeBool();
  d.sector_count = in.ConsumeIntegralInRange<int>(3, 3600);
  d.enable_fusion = in.ConsumeBool();
  d.gate_radius_m = in.ConsumeFloatingPointInRange<double>(0.01, 100.0);
  d.c1 = in.ConsumeFloatingPointInRange<double>(1.0001, 10.0);
  d.c2 = in.ConsumeFloatingPointInRange<double>(0.0, 10.0);
  d.process_noise = in.ConsumeFloatingPointInRange<double>(0.0, 10.0);
  d.enable_decay = in.ConsumeBool();
  d.retention_s = in.ConsumeFloatingPointInRange<double>(0.0, 100.0);
  d.retain_until_cleared = in.ConsumeBool();  // off: retention_s decides (on, v2's default, it is unused)
  d.explain_supporter_overlap = in.ConsumeBool();
  d.gate_mahalanobis = in.ConsumeBool();
  d.gate_probability = in.ConsumeFloatingPointInRange<double>(1e-6, 0.999999);  // its valid range
  d.recently_seen = static_cast<RecentlySeen>(in.ConsumeIntegralInRange<int>(0, 2));
  d.cost_horizon_s = in.ConsumeFloatingPointInRange<double>(0.01, 100.0);
  d.cost_min = in.ConsumeFloatingPointInRange<double>(0.0, 1.0);
  return d;
}

/// FUZZ_TRACE=1 prints every decoded call, to turn a crash file into a unit test.
const bool kTrace = std::getenv("FUZZ_TRACE") != nullptr;

void trace(double t, const Pose2& robot, const std::vector<Track>& tracks, const Scan& scan) {
  if (!kTrace) return;
  std::fprintf(
      stderr, "update t=%.17g robot=(%.17g, %.17g, %.17g) scan: %zu rays min=%.17g inc=%.17g max=%.17g\n", t,
      robot.x, robot.y, robot.yaw, scan.ranges.size(), scan.angle_min, scan.angle_increment, scan.range_max);
  for (std::size_t i = 0; i < scan.ranges.size(); ++i)
    if (scan.ranges[i] != static_cast<float>(scan.range_max))
      std::fprintf(stderr, "  ray[%zu]=%.9g\n", i, scan.ranges[i]);
  for (const auto& tr : tracks)
    std::fprintf(stderr, "  track id=%d p=(%.17g, %.17g) v=(%.17g, %.17g)\n", tr.id, tr.position.x(),
                 tr.position.y(), tr.velocity.x(), tr.velocity.y());
}

bool finite(const Eigen::Vector2d& v) {
  return std::isfinite(v.x()) && std::isfinite(v.y());
}
bool finite(const Eigen::Matrix2d& m) {
  return m.allFinite();
}

void check(const std::vector<Prediction>& ps) {
  for (const auto& p : ps) {
    if (!finite(p.mean)) fail("prediction mean is not finite");
    if (!finite(p.cov)) fail("prediction covariance is not finite");
    if (!std::isfinite(p.cost) || p.cost < 0.0 || p.cost > 1.0) fail("prediction cost outside [0, 1]");
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  FuzzedDataProvider in(data, size);
  const PredictorDef def = make_def(in);
  if (kTrace)
    std::fprintf(
        stderr,
        "def window=%.17g mean_turn=%.17g max_turn=%.17g min_speed=%.17g eps=%.17g vsrc=%d front=%d side=%d "
        "clearing=%d sectors=%d fusion=%d gate=%.17g c1=%.17g c2=%.17g q=%.17g decay=%d retention=%.17g "
        "retain=%d overlap=%d mahalanobis=%d gate_p=%.17g recent=%d horizon=%.17g cost_min=%.17g\n",
        def.window_s, def.trigger_mean_turn_rad, def.trigger_max_turn_rad, def.min_speed_mps, def.epsilon,
        static_cast<int>(def.velocity_source), def.enable_front, def.enable_side, def.enable_clearing,
        def.sector_count, def.enable_fusion, def.gate_radius_m, def.c1, def.c2, def.process_noise,
        def.enable_decay, def.retention_s, def.retain_until_cleared, def.explain_supporter_overlap,
        def.gate_mahalanobis, def.gate_probability, static_cast<int>(def.recently_seen), def.cost_horizon_s,
        def.cost_min);
  Predictor predictor(def);
  double t = 0.0;
  // Persistent people so that trajectories are coherent enough to reach the trigger and fusion.
  std::vector<Track> people(in.ConsumeIntegralInRange<int>(0, 12));
  for (std::size_t i = 0; i < people.size(); ++i) {
    people[i].id = static_cast<int>(i);
    people[i].position = {in.ConsumeFloatingPointInRange<double>(-3, 3),
                          in.ConsumeFloatingPointInRange<double>(-3, 3)};
    people[i].velocity = {in.ConsumeFloatingPointInRange<double>(-1.5, 1.5),
                          in.ConsumeFloatingPointInRange<double>(-1.5, 1.5)};
  }
  const int frames = in.ConsumeIntegralInRange<int>(1, 200);
  for (int f = 0; f < frames && in.remaining_bytes() > 0; ++f) {
    // --- time: mostly +0.1 s, sometimes jumps, repeats, goes backwards or is not finite.
    switch (in.ConsumeIntegralInRange<int>(0, 15)) {
      case 0:
        t += in.ConsumeFloatingPointInRange<double>(1.0, 1e6);
        break;
      case 1:
        t -= in.ConsumeFloatingPointInRange<double>(0.0, 10.0);
        break;
      case 2:
        break;  // same time again
      case 3:
        t = pick(in, 1e3);
        break;
      case 4:
        t += in.ConsumeFloatingPointInRange<double>(0.0, 1e-9);
        break;
      default:
        t += 0.1;
    }
    Pose2 robot;
    if (in.ConsumeIntegralInRange<int>(0, 7) == 0) robot = {pick(in, 5), pick(in, 5), pick(in, 7)};
    // --- tracks: the persistent people (turning a bit), plus hostile extras.
    std::vector<Track> tracks;
    for (auto& p : people) {
      const double turn = in.ConsumeFloatingPointInRange<double>(-0.6, 0.6);
      const double c = std::cos(turn), s = std::sin(turn);
      p.velocity =
          Eigen::Vector2d{c * p.velocity.x() - s * p.velocity.y(), s * p.velocity.x() + c * p.velocity.y()};
      p.position += 0.1 * p.velocity;
      if (in.ConsumeIntegralInRange<int>(0, 3) != 0) tracks.push_back(p);  // sometimes occluded
    }
    const int extra = in.ConsumeIntegralInRange<int>(0, 4);
    for (int k = 0; k < extra; ++k) {
      Track tr;
      tr.id = in.ConsumeIntegralInRange<int>(-2, 15);  // collides with people ids and with itself
      tr.position = {pick(in, 10), pick(in, 10)};
      tr.velocity = {pick(in, 3), pick(in, 3)};
      tracks.push_back(tr);
    }
    // --- scan: usually 360 rays over 2 pi, sometimes empty, wrong size or bad geometry.
    Scan scan;
    scan.angle_min = -M_PI;
    scan.angle_increment = 2 * M_PI / 360;
    scan.range_max = 3.0;
    std::size_t rays = 360;
    switch (in.ConsumeIntegralInRange<int>(0, 9)) {
      case 0:
        rays = 0;
        break;
      case 1:
        rays = in.ConsumeIntegralInRange<std::size_t>(1, 1000);
        break;
      case 2:
        scan.angle_min = pick(in, 7);
        scan.angle_increment = pick(in, 0.1);
        scan.range_max = pick(in, 10);
        break;
      default:
        break;
    }
    const float range_max = static_cast<float>(scan.range_max);
    scan.ranges.resize(rays, std::isfinite(range_max) ? range_max : 3.0f);
    const int edits = in.ConsumeIntegralInRange<int>(0, 8);
    for (int e = 0; e < edits && rays > 0; ++e)
      scan.ranges[in.ConsumeIntegralInRange<std::size_t>(0, rays - 1)] = pick_range(in, range_max);
    if (rays > 0 && in.ConsumeIntegralInRange<int>(0, 3) == 0) {  // a solid arc: a visible wall
      const std::size_t a = in.ConsumeIntegralInRange<std::size_t>(0, rays - 1);
      const std::size_t n = in.ConsumeIntegralInRange<std::size_t>(0, rays);
      const float r = pick_range(in, range_max);
      for (std::size_t i = 0; i < n; ++i) scan.ranges[(a + i) % rays] = r;
    }

    trace(t, robot, tracks, scan);
    const auto& out = predictor.update(t, robot, tracks, scan);
    if (kTrace)
      for (const auto& p : out)
        std::fprintf(
            stderr, "  -> prediction id=%llu mean=(%.17g, %.17g) cov=[%.17g %.17g; %.17g %.17g] cost=%.17g\n",
            static_cast<unsigned long long>(p.id), p.mean.x(), p.mean.y(), p.cov(0, 0), p.cov(0, 1),
            p.cov(1, 0), p.cov(1, 1), p.cost);
    check(out);
    if (&out != &predictor.predictions() && out.size() != predictor.predictions().size())
      fail("update() and predictions() disagree");
    if (in.ConsumeIntegralInRange<int>(0, 63) == 0) predictor.reset();
  }
  return 0;
}
