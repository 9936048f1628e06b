// crowdsight-diag-geometry: where do the kept estimates land relative to what the swerving person was
// actually avoiding? (issue 11)
//
//   crowdsight-diag-geometry SCENARIO [--seeds N] [--first-seed S] [--set KEY=VALUE ...]
//
// For every estimate that survives clearing (Predictor::diagnostics().kept) whose source person the
// simulator says was reacting to a person or an obstacle within the last window_s, prints, per estimate
// kind: the distance of the estimate from the source person against the distance of the cause's surface,
// the error to the cause's surface, and what share would lie within correct_radius of the cause if the
// estimate were pulled toward (or pushed away from) the person by a factor; and, in the frame of the
// person's heading at the window's start with `across` > 0 on the side they turned away from over the
// window (the predictor's own track window), where the estimates and the cause centres lie, and how often a
// side estimate on the turned-away side (the mirror) or the turned-toward side (the centre of curvature) is
// within correct_radius of the cause. Used for predictor/README.md's `side_estimates` row. A measurement
// tool, not part of the protocol.
#include <crowdsight/eval/experiment.hpp>
#include <crowdsight/eval/ground_truth.hpp>
#include <crowdsight/predictor/predictor.hpp>
#include <crowdsight/predictor/track_window.hpp>
#include <crowdsight/sim/episode.hpp>

#include "diag_options.hpp"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <unordered_map>
#include <variant>
#include <vector>

namespace ce = crowdsight::eval;
namespace cp = crowdsight::predictor;
namespace cs = crowdsight::sim;

namespace {

constexpr double kScales[] = {0.5, 0.6, 0.7, 0.8, 0.9, 1.0, 1.1, 1.2};
constexpr int kScaleCount = sizeof(kScales) / sizeof(kScales[0]);

struct Cause {
  double time = -1e300;
  int person = -1;    // cause person id, or -1
  int obstacle = -1;  // cause obstacle index, or -1
};

struct Stats {
  long n = 0;
  // Person frame with across > 0 on the side the person turned away from: estimate and cause centre.
  std::vector<double> e_along, e_across, c_along, c_across;
  long away = 0, away_hit = 0, toward = 0, toward_hit = 0;       // side estimates by side
  std::vector<double> est_dist, cause_dist, err, along, across;  // person frame: along = forward
  long hit[kScaleCount] = {};
};

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::nth_element(v.begin(), v.begin() + static_cast<long>(v.size() / 2), v.end());
  return v[v.size() / 2];
}
double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  const auto k = static_cast<long>(q * static_cast<double>(v.size() - 1));
  std::nth_element(v.begin(), v.begin() + k, v.end());
  return v[static_cast<std::size_t>(k)];
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Where do kept estimates land relative to the true cause? (a measurement tool, issue 11)"};
  crowdsight::diag::ScenarioOptions opt;
  crowdsight::diag::add_scenario_options(app, opt, "scenario YAML", "number of seeds");
  const auto loaded = crowdsight::diag::start(app, argc, argv, opt);
  if (const int* rc = std::get_if<int>(&loaded)) return *rc;
  const ce::Experiment& ex = std::get<ce::Experiment>(loaded);
  const double radius = ex.eval.correct_radius;
  Stats by_kind[2][2];  // [front/side][person/obstacle cause]
  long no_cause[2] = {};
  for (int k = 0; k < opt.seeds; ++k) {
    cs::Episode episode(ex.scenario, opt.seed(k));
    const auto& obstacles = episode.world().obstacles();
    cp::Predictor predictor(ex.predictor);
    std::unordered_map<int, Cause> last;  // per person, the latest reaction
    cp::TrackHistories windows;           // the predictor's own windows, fed the same tracks
    std::vector<int> skipped;
    cs::Frame f;
    while (episode.next(f)) {
      for (const auto& p : f.people) {
        if (!p.reacting || (p.reacting_to_person < 0 && p.reacting_to_obstacle < 0)) continue;
        last[p.id] = Cause{f.time, p.reacting_to_person, p.reacting_to_obstacle};
      }
      predictor.update(f.time, f.robot, f.tracks, f.lidar.scan);
      skipped.clear();
      windows.update(f.time, f.tracks, ex.predictor, skipped);
      for (const cp::Estimate& e : predictor.diagnostics().kept) {
        const int kind = e.kind == cp::EstimateKind::Front ? 0 : 1;
        const auto it = last.find(e.source_track);
        const cp::TrackWindow* w = windows.find(e.source_track);
        if (w == nullptr || w->samples().size() < 2 || it == last.end() ||
            it->second.time < f.time - ex.predictor.window_s - 1e-9) {
          ++no_cause[kind];
          continue;
        }
        const Cause& c = it->second;
        if (c.obstacle >= 0 && obstacles[static_cast<std::size_t>(c.obstacle)].boundary) {
          ++no_cause[kind];
          continue;
        }
        auto surface = [&](const cs::Vec2& q) {
          if (c.person >= 0) {
            const auto& o = f.people[static_cast<std::size_t>(c.person)];
            return ce::distance_to_disc(o.position, o.radius, q);
          }
          return ce::distance_to_obstacle(obstacles[static_cast<std::size_t>(c.obstacle)].shape, q);
        };
        // The person as the predictor saw them: tracked position and velocity, the window's start heading
        // and net turn (> 0: turned left).
        const cp::TrackSample& cur = w->samples().back();
        const cs::Vec2 v0 = w->samples().front().velocity;
        const double turn = w->stats().net_turn;
        Stats& s = by_kind[kind][c.person >= 0 ? 0 : 1];
        ++s.n;
        const cs::Vec2 r = e.mean - cur.position;
        s.est_dist.push_back(r.norm());
        s.cause_dist.push_back(surface(cur.position));
        s.err.push_back(surface(e.mean));
        const double vn = cur.velocity.norm();
        if (vn > 0.0) {
          s.along.push_back(r.dot(cur.velocity) / vn);
          s.across.push_back((cur.velocity.x() * r.y() - cur.velocity.y() * r.x()) / vn);
        }
        if (vn > 0.0 && v0.norm() > 0.0) {
          const cs::Vec2 fw = v0.normalized();  // heading at the window's start
          const cs::Vec2 away_dir = turn > 0 ? cs::Vec2(fw.y(), -fw.x()) : cs::Vec2(-fw.y(), fw.x());
          const cs::Vec2 cc = c.person >= 0 ? f.people[static_cast<std::size_t>(c.person)].position
                                            : obstacles[static_cast<std::size_t>(c.obstacle)].bound_center;
          const cs::Vec2 rc = cc - cur.position;
          s.e_along.push_back(r.dot(fw));
          s.e_across.push_back(r.dot(away_dir));
          s.c_along.push_back(rc.dot(fw));
          s.c_across.push_back(rc.dot(away_dir));
          if (kind == 1) {
            // As noisy_estimates places them: the centre of curvature lies along the current velocity's
            // left normal when the net turn is to the left; the mirror on the other side.
            const double left = cur.velocity.x() * r.y() - cur.velocity.y() * r.x();
            const bool centre = (left > 0) == (turn + ex.predictor.epsilon > 0);
            const bool hit = surface(e.mean) <= radius;
            if (!centre) {
              ++s.away;
              s.away_hit += hit;
            } else {
              ++s.toward;
              s.toward_hit += hit;
            }
          }
        }
        for (int j = 0; j < kScaleCount; ++j)
          if (surface(cur.position + kScales[j] * r) <= radius) ++s.hit[j];
      }
    }
  }
  std::printf("# %s, %s: kept estimates against the cause the simulator names\n\n", opt.path.c_str(),
              opt.seed_range().c_str());
  std::printf("no person/obstacle cause in the window: front %ld, side %ld\n\n", no_cause[0], no_cause[1]);
  std::printf(
      "| kind | cause | n | |est - person| median (p25-p75) | cause surface from person median | "
      "error to cause median | within %.1f m of cause at scale",
      radius);
  for (double sc : kScales) std::printf(" %.1f", sc);
  std::printf(" |\n|---|---|---:|---|---:|---:|---|\n");
  for (int kind = 0; kind < 2; ++kind)
    for (int cause = 0; cause < 2; ++cause) {
      const Stats& s = by_kind[kind][cause];
      if (s.n == 0) continue;
      std::printf("| %s | %s | %ld | %.2f (%.2f-%.2f) | %.2f | %.2f |", kind == 0 ? "front" : "side",
                  cause == 0 ? "person" : "obstacle", s.n, median(s.est_dist), quantile(s.est_dist, 0.25),
                  quantile(s.est_dist, 0.75), median(s.cause_dist), median(s.err));
      for (int j = 0; j < kScaleCount; ++j)
        std::printf(" %.0f", 100.0 * static_cast<double>(s.hit[j]) / static_cast<double>(s.n));
      std::printf(" %% | along %.2f across %.2f\n", median(s.along), median(s.across));
      std::printf(
          "    turned-away frame (start heading): estimate along %.2f across %.2f; cause centre along "
          "%.2f across %.2f (p25-p75 %.2f-%.2f); cause on the away side %.0f %%",
          median(s.e_along), median(s.e_across), median(s.c_along), median(s.c_across),
          quantile(s.c_across, 0.25), quantile(s.c_across, 0.75),
          100.0 *
              static_cast<double>(
                  std::count_if(s.c_across.begin(), s.c_across.end(), [](double x) { return x > 0; })) /
              static_cast<double>(std::max<std::size_t>(1, s.c_across.size())));
      if (kind == 1)
        std::printf("; side estimates away %ld (%.0f %% hit) / toward %ld (%.0f %% hit)", s.away,
                    100.0 * static_cast<double>(s.away_hit) / static_cast<double>(std::max(1L, s.away)),
                    s.toward,
                    100.0 * static_cast<double>(s.toward_hit) / static_cast<double>(std::max(1L, s.toward)));
      std::printf("\n");
    }
  return 0;
}
