// Occupancy of the hidden space: every frame, the grid cells within range that the LiDAR cannot see,
// their truth (static obstacle, person, free) and the score a variant's costmap gives them; counts
// per score level and the metrics computed from them (AP, AUROC, Brier, threshold figures).
// See eval/README.md sections 10 and 11.
#pragma once

#include <crowdsight/eval/ground_truth.hpp>
#include <crowdsight/predictor/costmap.hpp>

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

namespace crowdsight::eval {

inline constexpr int kScoreLevels = 255;         ///< score = nav2 cost byte 0..254
inline constexpr int kOccupancyThreshold = 127;  ///< the stated threshold: cost >= 127 (value >= 0.5)

enum class CellTruth : std::uint8_t { Free = 0, Static = 1, Person = 2 };
inline constexpr int kTruthCount = 3;

/// Which cells count as positives / negatives: All (static or person vs free), Static (static vs
/// free, person cells left out), People (person vs free, static cells left out).
enum class OccupancySplit : std::uint8_t { All = 0, Static = 1, People = 2 };

/// Cells [q0, q1] x [r0, r1] of `window` (row-major, cell centres at origin + (index + 0.5) resolution) in
/// the box around a disc, clamped to the window: where a disc's cells can be (HiddenGrid, ReactionOracle).
std::array<int, 4> window_cells(const predictor::CostmapDef& window, const Vec2& centre, double radius);

/// N[band][truth][score] over evaluated cells.
struct OccupancyCounts {
  std::vector<std::array<std::array<std::int64_t, kScoreLevels>, kTruthCount>> n;
  explicit OccupancyCounts(int bands = 6) : n(static_cast<std::size_t>(bands)) {}
  int bands() const { return static_cast<int>(n.size()); }
  void merge(const OccupancyCounts& o);
  bool operator==(const OccupancyCounts&) const = default;
};

struct OccupancyMetrics {
  std::int64_t positives = 0, negatives = 0;
  std::optional<double> ap, auroc, brier;
  std::optional<double> precision, recall;  ///< at kOccupancyThreshold
  double false_alarm_m2 = 0.0;              ///< m^2 per frame, at kOccupancyThreshold
};

/// Metrics of a split, over all bands (band < 0) or one band. `cell` m, `frames` for the area rate.
OccupancyMetrics occupancy_metrics(const OccupancyCounts& c, OccupancySplit split, int band, double cell,
                                   std::int64_t frames, int threshold = kOccupancyThreshold);
/// The constant-prior baseline: score = the hidden-cell occupancy rate of these counts.
OccupancyMetrics prior_metrics(const OccupancyCounts& c, OccupancySplit split, int band, double cell,
                               std::int64_t frames);
/// m^2 per frame of free evaluated cells with score >= t (all bands).
double false_alarm_area(const OccupancyCounts& c, int t, double cell, std::int64_t frames);
/// Smallest t in [1, 254] with false_alarm_area(t) <= budget; 255 if none.
int matched_threshold(const OccupancyCounts& c, double budget_m2, double cell, std::int64_t frames);

/// The randomized operating point at a false-alarm budget (eval/README.md 11, ROC interpolation): mark
/// every cell with score >= threshold, and with probability `mix` (one draw for the whole run) also the
/// cells at score threshold - 1, so that the expected false-alarm area equals the budget whenever the
/// budget lies between two operating points. threshold = matched_threshold(); mix = (B - FA(t)) /
/// (FA(t - 1) - FA(t)) in [0, 1) for t > 1, else 0.
struct MatchedPoint {
  int threshold = kScoreLevels;
  double mix = 0.0;
};
MatchedPoint matched_point(const OccupancyCounts& c, double budget_m2, double cell, std::int64_t frames);
/// Expected share of `peaks` the randomized point marks: (#{peak >= t} + mix * #{peak == t - 1}) / n
/// over the peaks with include[i] != 0 (all if `include` is empty); nullopt when n = 0.
std::optional<double> matched_recall(std::span<const std::uint8_t> peaks, std::span<const char> include,
                                     const MatchedPoint& point);

/// The `combined` variant's score (eval/README.md sections 1, 10): out[i] = max(a[i], b[i]), a = the full
/// predictor's costmap, b = the LiDAR memory's score of the same window. Throws std::invalid_argument
/// when the sizes differ.
void combine_scores(std::span<const std::uint8_t> a, std::span<const std::uint8_t> b,
                    std::vector<std::uint8_t>& out);

/// One hidden person's own-excluded scores of a frame (eval/README.md section 10, "own evidence"): the
/// variant's window scores without that person's own evidence (the obstacles their swerve supports, the
/// memory cells their returns last hit). Row-major over the HiddenGrid's window, like the scores.
struct PersonScores {
  int person = -1;
  std::vector<std::uint8_t> scores;
};

/// The PersonScores of `person` in `own`, or nullptr.
const PersonScores* find_person(std::span<const PersonScores> own, int person);

/// Ids of the people present and hidden at `frame` (entity_hidden) whose centre is within `reach` m of the
/// robot (every hidden person when reach <= 0): the people whose own evidence section 10 leaves out.
std::vector<int> hidden_people(const sim::Frame& frame, double reach);

/// The predictor side of the own-evidence rule (eval/README.md section 10): `out` = one entry per person
/// of `people` whom some obstacle of `drawn` names among its supporting_tracks, scored by `style` drawn
/// (predictor::rasterize_into) without those obstacles. Nothing for a person no obstacle names.
void own_excluded_costmaps(std::span<const predictor::Prediction> drawn, const predictor::CostmapDef& style,
                           std::span<const int> people, std::vector<PersonScores>& out);

/// The evaluated cells of one frame, in a grid-aligned window around the robot that is also the
/// costmap window handed to predictor::rasterize.
class HiddenGrid {
 public:
  struct Cell {
    std::int32_t index;  ///< row-major in the window (row 0 = lowest y)
    CellTruth truth;
    std::uint8_t band;
  };
  explicit HiddenGrid(const EvalDef& def);
  void build(const sim::Frame& frame, std::span<const sim::Obstacle> obstacles);
  const predictor::CostmapDef& window() const { return window_; }
  std::span<const Cell> cells() const { return cells_; }
  /// Adds the score of every evaluated cell (scores.size() == window cells) to `out`.
  void accumulate(std::span<const std::uint8_t> scores, OccupancyCounts& out) const;
  /// `out` = `scores`, except every evaluated person cell, which takes the max over the present people
  /// whose disc (person_radius) holds its centre of that person's own-excluded score (their entry in
  /// `own`; `scores` for a person without one): a hidden person's cells scored without their own
  /// evidence (eval/README.md section 10). Same `frame` as build().
  void exclude_own(std::span<const std::uint8_t> scores, const sim::Frame& frame,
                   std::span<const PersonScores> own, std::vector<std::uint8_t>& out) const;
  /// Max score over the evaluated cells of this frame (cells()) whose centre is within def.correct_radius
  /// of entity e's surface: the same cells the false-alarm budget is counted on (eval/README.md 11).
  std::uint8_t peak(std::span<const std::uint8_t> scores, const sim::Frame& frame,
                    std::span<const sim::Obstacle> obstacles, EntityRef e) const;

 private:
  EvalDef def_;
  predictor::CostmapDef window_;
  std::vector<Cell> cells_;
  std::vector<CellTruth> truth_;
  std::vector<char> evaluated_;  ///< per window cell: 1 = in cells_
  // Per-window-cell geometry relative to the robot, cached while pose and scan layout stay put.
  struct Geo {
    std::int32_t index;
    std::int32_t ray;  ///< -1: no ray looks there
    float distance;
    std::uint8_t band;
  };
  std::vector<Geo> geo_;
  std::array<double, 8> geo_key_{};
};

}  // namespace crowdsight::eval
