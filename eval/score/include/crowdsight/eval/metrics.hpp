// Aggregable statistics of one predictor variant: the per-band class table for both sampling
// modes, hidden-entity recall and lead times. See eval/README.md sections 2-4.
#pragma once

#include <crowdsight/eval/classify.hpp>
#include <crowdsight/eval/occupancy.hpp>

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

namespace crowdsight::eval {

/// When a prediction is scored: once per fused obstacle at first confirmation, or every frame.
enum class Sampling : std::uint8_t { First = 0, Frame = 1 };
inline constexpr std::array<std::string_view, 2> kSamplingNames{"first", "frame"};

/// Class counts per band; the last row (index band_count) holds predictions beyond range.
struct TableCounts {
  std::vector<std::array<std::int64_t, kClassCount>> counts;  ///< [band][class]
  std::array<double, kClassCount> error_sum{};                ///< m, in-range predictions only

  explicit TableCounts(int bands = 6) : counts(static_cast<std::size_t>(bands) + 1) {}
  int bands() const { return static_cast<int>(counts.size()) - 1; }
  void add(const Score& s, Reading r);
  std::int64_t self() const { return in_range_class(PredClass::Self); }
  /// The paper comparison: 100 * count / (band total - Self); nullopt when that is 0 or c is Self.
  std::optional<double> pct_paper(int band, PredClass c) const;
  std::optional<double> overall_pct_paper(PredClass c) const;
  std::int64_t band_total_paper(int band) const;
  std::int64_t in_range_paper() const { return in_range() - self(); }
  void merge(const TableCounts& o);
  std::int64_t band_total(int band) const;
  std::int64_t in_range() const;  ///< all in-range predictions
  std::int64_t beyond() const { return band_total(bands()); }
  std::int64_t in_range_class(PredClass c) const;
  /// 100 * count / band total; nullopt for an empty band.
  std::optional<double> pct(int band, PredClass c) const;
  std::optional<double> overall_pct(PredClass c) const;
  std::optional<double> mean_error(PredClass c) const;
};

/// One eligible hidden interval as a variant saw it (README sections 4, 11, 12). The list of a seed is
/// in the same order for every variant (it depends on the ground truth only).
struct HiddenInterval {
  bool obstacle = false;  ///< a never-seen static obstacle (else a person)
  bool sighted = false;   ///< ended by the LiDAR seeing it (else censored)
  double start = 0.0;     ///< s, first hidden frame
  double end = 0.0;       ///< s, sighting time (or the last hidden frame when censored)
  double t_first = -1.0;  ///< s, first frame with a prediction within correct_radius; -1 none
  std::uint8_t peak = 0;  ///< max occupancy score near the entity over the interval
};

struct RecallStats {
  std::int64_t eligible = 0;       ///< hidden intervals during which a tracked person reacted to the entity
  std::int64_t recalled = 0;       ///< ... with a prediction within correct_radius before sight
  std::int64_t censored = 0;       ///< recalled intervals never sighted (left range / episode ended)
  std::vector<double> lead_times;  ///< s, one per recalled sighted interval
  std::int64_t eligible_obstacles = 0;  ///< the part of `eligible` that are static obstacles
  std::int64_t recalled_obstacles = 0;
  std::vector<HiddenInterval> intervals;  ///< eligible intervals, in order
  void merge(const RecallStats& o);
  std::optional<double> recall() const;
  std::optional<double> recall_obstacles() const;
  std::optional<double> recall_people() const;
};

struct VariantStats {
  std::array<TableCounts, 2> table;           ///< [Sampling], strict reading
  std::array<TableCounts, 2> table_location;  ///< [Sampling], location reading
  RecallStats recall;
  OccupancyCounts occupancy;
  explicit VariantStats(int bands = 6)
      : table{TableCounts(bands), TableCounts(bands)},
        table_location{TableCounts(bands), TableCounts(bands)},
        occupancy(bands) {}
  const TableCounts& tables(Reading r, Sampling m) const {
    return (r == Reading::Strict ? table : table_location)[static_cast<std::size_t>(m)];
  }
  void merge(const VariantStats& o);
};

/// Quantile (linear interpolation between order statistics, q in [0,1]) of unsorted values.
std::optional<double> quantile(std::vector<double> values, double q);

/// Streams the frames of one episode and the predictions of one variant, and finds the hidden
/// intervals, their eligibility, recall and lead time (README section 4).
class HiddenRecallTracker {
 public:
  HiddenRecallTracker(std::span<const sim::Obstacle> obstacles, const EvalDef& def);
  /// Call once per frame, in order, with the variant's predictions output at that frame and its
  /// occupancy scores over `grid`'s window (empty: no peak scores). A person's peak is taken on their
  /// entry in `own` when they have one (own-excluded scores, eval/README.md sections 10, 11).
  void observe(const sim::Frame& frame, std::span<const predictor::Prediction> predictions,
               const HiddenGrid* grid = nullptr, std::span<const std::uint8_t> scores = {},
               std::span<const PersonScores> own = {});
  /// Close the intervals still open (censored). Call once after the last frame.
  void finish();
  const RecallStats& stats() const { return stats_; }

 private:
  struct Interval {
    bool open = false, eligible = false, predicted = false;
    bool ever_seen = false;  ///< obstacles: sighted once -> no more intervals (known to a map)
    double t_first = 0.0;
    double start = 0.0, last = 0.0;
    std::uint8_t peak = 0;
  };
  void step(Interval& iv, EntityRef e, const sim::Frame& frame, std::span<const predictor::Prediction> preds,
            const HiddenGrid* grid, std::span<const std::uint8_t> scores, std::span<const PersonScores> own);
  void close(Interval& iv, bool sighted, double time, bool obstacle);
  std::vector<sim::Obstacle> obstacles_;
  EvalDef def_;
  std::vector<Interval> obstacle_iv_, person_iv_;
  RecallStats stats_;
};

}  // namespace crowdsight::eval
