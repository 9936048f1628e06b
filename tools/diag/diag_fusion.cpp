// crowdsight-diag-fusion: why does Kalman fusion lose hidden-space AP and recall? (issue 11)
//
//   crowdsight-diag-fusion SCENARIO [--seeds N] [--first-seed S] [--set KEY=VALUE ...]
//
// Runs the scenario's predictor (v2 defaults unless its predictor: section or --set says otherwise) and
// follows every kept estimate into the fused obstacle it joins (gated to the nearest candidate mean of the
// previous frame within gate_radius_m, or a new cluster), scoring both like `crowdsight batch`
// (eval/README.md section 3: location reading, Self excluded, in range). Prints:
//  - for estimates that are right on their own (no_fusion would output them): how often the obstacle they
//    join is wrong, split by gated / new cluster, and how far the fused mean is from the estimate;
//  - for obstacles supported this frame: the lag of the fused occupancy timestamp behind the freshest
//    supporting estimate's, and the costs (fused vs that estimate), split right / wrong;
//  - the fused position sigma. A measurement tool, not part of the protocol.
#include <crowdsight/eval/classify.hpp>
#include <crowdsight/eval/experiment.hpp>
#include <crowdsight/predictor/cost.hpp>
#include <crowdsight/predictor/predictor.hpp>
#include <crowdsight/sim/episode.hpp>

#include "diag_options.hpp"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <optional>
#include <string>
#include <unordered_map>
#include <variant>
#include <vector>

namespace ce = crowdsight::eval;
namespace cp = crowdsight::predictor;
namespace cs = crowdsight::sim;

namespace {

struct Acc {
  double n = 0, sum = 0, sum2 = 0;
  void add(double v) {
    n += 1;
    sum += v;
    sum2 += v * v;
  }
  double mean() const { return n > 0 ? sum / n : 0.0; }
};

std::map<std::string, Acc> rows;
void row(const std::string& k, double v) {
  rows[k].add(v);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Why does fusion lose AP and recall? (a measurement tool, issue 11)"};
  crowdsight::diag::ScenarioOptions opt;
  crowdsight::diag::add_scenario_options(app, opt, "scenario YAML", "number of seeds");
  const auto loaded = crowdsight::diag::start(app, argc, argv, opt);
  if (const int* rc = std::get_if<int>(&loaded)) return *rc;
  const ce::Experiment& ex = std::get<ce::Experiment>(loaded);
  const ce::EvalDef& edef = ex.eval;
  const cp::PredictorDef& def = ex.predictor;
  for (int k = 0; k < opt.seeds; ++k) {
    const std::uint64_t seed = opt.seed(k);
    cs::Episode episode(ex.scenario, seed);
    const auto& obstacles = episode.world().obstacles();
    cp::Predictor predictor(def);
    std::vector<cp::Prediction> prev;  // candidates after the previous frame (the gate's means)
    cs::Frame f;
    while (episode.next(f)) {
      predictor.update(f.time, f.robot, f.tracks, f.lidar.scan);
      const auto& cand = predictor.candidates();
      std::unordered_map<std::uint64_t, const cp::Prediction*> by_id;
      for (const auto& p : cand) by_id[p.id] = &p;
      auto as_pred = [&](const cp::Estimate& e) {
        cp::Prediction p;
        p.mean = e.mean;
        p.cov = e.cov;
        p.timestamp = e.timestamp;
        p.kind = e.kind;
        p.supporting_tracks = {e.source_track};
        return p;
      };
      // Freshest (latest timestamp) estimate per destination obstacle.
      std::unordered_map<std::uint64_t, double> fresh_ts;
      for (const cp::Estimate& e : predictor.diagnostics().kept) {
        const ce::Score se = ce::score_prediction(f, obstacles, as_pred(e), edef);
        if (se.band >= ce::band_count(edef) || se.cls_location == ce::PredClass::Self) continue;
        const bool right = se.cls_location != ce::PredClass::Incorrect;
        // Destination: nearest previous mean within the gate, if it survived; else the new obstacle
        // (nearest new candidate, first_seen == now).
        const cp::Prediction* dest = nullptr;
        bool gated = false;
        double best = def.gate_radius_m;
        for (const auto& p : prev) {
          const double d = (p.mean - e.mean).norm();
          if (d <= best) {
            best = d;
            dest = &p;
          }
        }
        if (dest != nullptr) {
          gated = true;
          auto it = by_id.find(dest->id);
          dest = it == by_id.end() ? nullptr : it->second;
        } else {
          best = 1e9;
          for (const auto& p : cand) {
            if (p.first_seen != f.time) continue;
            const double d = (p.mean - e.mean).norm();
            if (d < best) {
              best = d;
              dest = &p;
            }
          }
        }
        const std::string g = gated ? "gated" : "new";
        const std::string kind = e.kind == cp::EstimateKind::Front ? "front" : "side";
        if (dest == nullptr) {
          row(std::string("est ") + (right ? "right" : "wrong") + ", " + g + ": destination dropped", 1);
          continue;
        }
        auto ft = fresh_ts.find(dest->id);
        if (ft == fresh_ts.end() || e.timestamp > ft->second) fresh_ts[dest->id] = e.timestamp;
        const ce::Score sd = ce::score_prediction(f, obstacles, *dest, edef);
        const bool dright =
            sd.cls_location != ce::PredClass::Incorrect && sd.cls_location != ce::PredClass::Self;
        const double moved = (dest->mean - e.mean).norm();
        const std::string key = std::string("est ") + (right ? "right" : "wrong") + ", " + g;
        row(key + ": destination right (share)", dright ? 1 : 0);
        row(key + ": |fused mean - estimate| m", moved);
        row(key + ": destination confirmed (share)", dest->confirmed ? 1 : 0);
        if (right) {
          const bool same = sd.entity.kind == se.entity.kind && sd.entity.id == se.entity.id;
          row(key + ": destination nearest entity same as estimate's (share)", same ? 1 : 0);
          row(key + ", " + kind + ": destination right (share)", dright ? 1 : 0);
        }
      }
      for (const auto& p : cand) {
        const ce::Score s = ce::score_prediction(f, obstacles, p, edef);
        if (s.band >= ce::band_count(edef) || s.cls_location == ce::PredClass::Self) continue;
        const bool right = s.cls_location != ce::PredClass::Incorrect;
        const std::string kind = p.kind == cp::EstimateKind::Front ? "front" : "side";
        const std::string rw = right ? "right" : "wrong";
        const double sigma = std::sqrt(0.5 * p.cov.trace());
        row("obstacle " + rw + ": fused position sigma m", sigma);
        row("obstacle " + rw + ": cost", p.cost);
        row("obstacle " + rw + ": support_frames", p.support_frames);
        auto ft = fresh_ts.find(p.id);
        if (ft != fresh_ts.end() && p.first_seen != f.time) {
          row("supported now, " + kind + " " + rw + ": fresh estimate ts - fused ts (s)",
              ft->second - p.timestamp);
          row("supported now, " + kind + " " + rw + ": fused cost", p.cost);
          row("supported now, " + kind + " " + rw + ": freshest estimate's cost",
              cp::occupancy_cost(ft->second, f.time, def));
        }
        if (ft == fresh_ts.end()) row("not supported now, " + kind + " " + rw + ": fused cost", p.cost);
      }
      prev.assign(cand.begin(), cand.end());
    }
  }
  std::printf("# %s, %s\n\n| row | n | mean |\n|---|---:|---:|\n", opt.path.c_str(),
              opt.seed_range().c_str());
  for (const auto& [key, a] : rows) std::printf("| %s | %.0f | %.4f |\n", key.c_str(), a.n, a.mean());
  return 0;
}
