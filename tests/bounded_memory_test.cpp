// Bounded memory (issue 6): a 1-hour episode (36,000 LiDAR frames at 10 Hz) through the predictor.
// The predictor's state must stay bounded — live predictions and per-track histories never exceed a
// fixed bound independent of the episode length — and the process's resident memory must not creep
// between minute 10 and minute 60.
//
// Track ids churn like a real tracker's: every time a person is re-acquired after a gap (and every 5 s
// anyway: id switches) they get a fresh id, and ids are recycled from a pool of 5000, so a predictor that
// never forgets ids would grow.
#include <crowdsight/eval/experiment.hpp>
#include <crowdsight/predictor/predictor.hpp>
#include <crowdsight/sim/episode.hpp>
#include <crowdsight/sim/scenario_loader.hpp>

#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

using namespace crowdsight;

namespace {

/// Resident set size of this process in bytes (/proc/self/statm, field 2).
long rss_bytes() {
  std::ifstream in("/proc/self/statm");
  long size = 0, resident = 0;
  in >> size >> resident;
  return resident * sysconf(_SC_PAGESIZE);
}

constexpr double kMiB = 1024.0 * 1024.0;

// The bounds. The paper's scene has 10 walkers; retention 3 s and a 1 s window bound the state.
constexpr std::size_t kMaxPredictions = 100;  ///< live fused predictions at any frame
constexpr std::size_t kMaxHistories = 40;     ///< per-track histories (<= 2 ids per person within the window)
constexpr double kMaxRssGrowthMiB = 4.0;      ///< RSS(minute 60) - RSS(minute 10)

/// Re-labels ground-truth person ids the way a real tracker does: a new id whenever a person is
/// re-acquired after a gap, drawn from a recycled pool of `pool` ids.
class IdChurn {
 public:
  explicit IdChurn(int pool) : pool_(pool) {}
  void relabel(std::vector<predictor::Track>& tracks, std::int64_t frame) {
    for (auto& t : tracks) {
      const auto pid = static_cast<std::size_t>(t.id);
      if (pid >= last_seen_.size()) last_seen_.resize(pid + 1, -10), label_.resize(pid + 1, 0);
      // Re-acquired after a gap, or a periodic id switch (every 5 s, staggered): a new id.
      if (last_seen_[pid] != frame - 1 || (frame + 7 * t.id) % 50 == 0) label_[pid] = next_++ % pool_;
      last_seen_[pid] = frame;
      t.id = label_[pid];
    }
  }
  int issued() const { return next_; }

 private:
  int pool_;
  int next_ = 0;
  std::vector<std::int64_t> last_seen_;
  std::vector<int> label_;
};

}  // namespace

TEST(BoundedMemory, OneHourEpisodeKeepsPredictorStateAndRssBounded) {
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "ASan's quarantine and shadow memory make RSS meaningless; run in Release";
#endif
  eval::Experiment x = eval::load_experiment(std::string(CROWDSIGHT_SOURCE_DIR) + "/scenarios/paper.yaml");
  sim::Scenario& sc = x.scenario;
  sc.duration = 3600.0;
  sim::Episode episode(sc, 7);
  predictor::Predictor predictor(x.predictor);
  IdChurn churn(5000);  // ids are recycled after 5000 issues

  sim::Frame frame;
  std::size_t max_predictions = 0, max_histories = 0, total_predictions = 0;
  long rss_min10 = 0, rss_min60 = 0;
  std::int64_t frames = 0;
  while (episode.next(frame)) {
    churn.relabel(frame.tracks, frame.index);
    const auto& out = predictor.update(frame.time, frame.robot, frame.tracks, frame.lidar.scan);
    max_predictions = std::max(max_predictions, out.size());
    max_histories = std::max(max_histories, predictor.tracked_count());
    total_predictions += out.size();
    if (frame.index == 10 * 600) rss_min10 = rss_bytes();
    ++frames;
  }
  rss_min60 = rss_bytes();
  const double growth_mib = (rss_min60 - rss_min10) / kMiB;
  std::printf(
      "frames %lld, track ids issued %d, max live predictions %zu (mean %.1f), max histories %zu, "
      "RSS min 10 %.1f MiB, min 60 %.1f MiB, growth %.2f MiB\n",
      static_cast<long long>(frames), churn.issued(), max_predictions,
      static_cast<double>(total_predictions) / static_cast<double>(frames), max_histories, rss_min10 / kMiB,
      rss_min60 / kMiB, growth_mib);
  RecordProperty("max_predictions", static_cast<int>(max_predictions));
  RecordProperty("max_histories", static_cast<int>(max_histories));
  RecordProperty("rss_growth_kib", static_cast<int>(growth_mib * 1024));

  ASSERT_EQ(frames, 36000);
  EXPECT_GT(churn.issued(), 1000) << "id churn did not happen: the test would not exercise forgetting";
  EXPECT_GT(total_predictions, 0u) << "the predictor never fired: the test would not exercise its state";
  EXPECT_LE(max_predictions, kMaxPredictions);
  EXPECT_LE(max_histories, kMaxHistories);
  EXPECT_LT(growth_mib, kMaxRssGrowthMiB);
}

TEST(BoundedMemory, FreshIdEveryFrameDoesNotAccumulateHistories) {
  // Worst case for per-track state: 30 people, each with a brand-new id on every frame, for 1 hour.
  predictor::Predictor predictor;
  predictor::Scan scan;
  scan.angle_increment = 2 * 3.141592653589793 / 360;
  scan.ranges.assign(360, 3.0f);
  std::vector<predictor::Track> tracks(30);
  std::size_t max_histories = 0;
  int next_id = 0;
  for (int f = 0; f < 36000; ++f) {
    const double t = 0.1 * f;
    for (int i = 0; i < 30; ++i) {
      const double a = 0.2 * i + 0.05 * t;
      tracks[static_cast<std::size_t>(i)].id = next_id++;
      tracks[static_cast<std::size_t>(i)].position = {2.0 * std::cos(a), 2.0 * std::sin(a)};
      tracks[static_cast<std::size_t>(i)].velocity = {-0.1 * std::sin(a), 0.1 * std::cos(a)};
    }
    predictor.update(t, {}, tracks, scan);
    max_histories = std::max(max_histories, predictor.tracked_count());
  }
  // Window 1 s at 10 Hz: at most ~11 frames of 30 fresh ids are remembered.
  EXPECT_LE(max_histories, 30u * 12u);
  EXPECT_GE(max_histories, 30u);  // the accessor counts something
}
