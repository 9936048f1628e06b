// PredictorDef::paper() is the reproduction of the paper's pipeline as it stood before predictor v2
// (issue 11). This test pins what it predicts: FNV-1a 64 of its serialized prediction stream (every
// prediction of every frame, %.9g) over seeds 0-15 of scenarios/paper.yaml. The value was computed with
// the pre-v2 defaults (PredictorDef{} at commit 9ed46fa) before any v2 change; if it moves, the paper
// reproduction changed — that must never happen by accident. Re-pinned once for a simulator fix (issue
// 13, stuck walkers get escape goals: paper.yaml's reactive walkers no longer stand in corners for up to
// 56 s), which changes the episodes, not the predictor: was 61833 predictions, fnv1a64 b1cd3e79da098295.
#include <crowdsight/predictor/predictor.hpp>
#include <crowdsight/sim/episode.hpp>
#include <crowdsight/sim/scenario_loader.hpp>

#include <gtest/gtest.h>

#include <cinttypes>
#include <cstdint>
#include <cstdio>
#include <string>

namespace {

namespace predictor = crowdsight::predictor;
namespace sim = crowdsight::sim;

struct Fnv {
  std::uint64_t h = 1469598103934665603ull;
  void add(const std::string& s) {
    for (unsigned char c : s) {
      h ^= c;
      h *= 1099511628211ull;
    }
  }
};

std::string serialize(double t, const predictor::Prediction& p) {
  char buf[512];
  std::snprintf(buf, sizeof buf, "%.9g %" PRIu64 " %.9g %.9g %.9g %.9g %.9g %.9g %.9g %d %d", t, p.id,
                p.mean.x(), p.mean.y(), p.cov(0, 0), p.cov(0, 1), p.cov(1, 1), p.timestamp, p.cost,
                static_cast<int>(p.kind), p.fused_count);
  std::string s(buf);
  for (int id : p.supporting_tracks) s += " " + std::to_string(id);
  s += "\n";
  return s;
}

}  // namespace

TEST(PaperPreset, PredictionStreamOver16SeedsIsPinned) {
  const sim::Scenario sc = sim::load_scenario(std::string(CROWDSIGHT_SOURCE_DIR) + "/scenarios/paper.yaml");
  Fnv fnv;
  std::size_t total = 0;
  for (int seed = 0; seed < 16; ++seed) {
    sim::Episode episode(sc, static_cast<std::uint64_t>(seed));
    predictor::Predictor pred(predictor::PredictorDef::paper());
    sim::Frame frame;
    while (episode.next(frame)) {
      for (const predictor::Prediction& p :
           pred.update(frame.time, frame.robot, frame.tracks, frame.lidar.scan)) {
        fnv.add(serialize(frame.time, p));
        ++total;
      }
    }
  }
  std::printf("paper preset: %zu predictions over 16 seeds, fnv1a64 %016" PRIx64 "\n", total, fnv.h);
  EXPECT_GT(total, 1000u);
  EXPECT_EQ(total, 63644u);
  EXPECT_EQ(fnv.h, 0xe8e7e68fb7a5f339ull)
      << "PredictorDef::paper() no longer predicts what the pre-v2 pipeline predicted";
}
