// Navigation metrics of the closed-loop benchmark (issue 12): per episode and aggregated per variant
// with percentile-bootstrap CIs over seeds. Definitions: eval/README.md "Navigation".
#pragma once

#include <crowdsight/predictor/types.hpp>

#include <Eigen/Core>
#include <cstdint>
#include <limits>
#include <numbers>
#include <optional>
#include <span>
#include <string>
#include <unordered_set>
#include <vector>

namespace crowdsight::eval {

/// Distance below which a person counts as close (m, surface gap) and the surprise range (m).
inline constexpr double kNavCloseGap = 0.5;
inline constexpr double kNavSurpriseRange = 1.0;
inline constexpr double kNavFreezeSpeed = 0.05;   ///< m/s
inline constexpr double kNavFreezeMinTime = 2.0;  ///< s
/// A loop (eval/README.md, "Metrics per episode"): the direction of travel turns by more than kNavLoopTurn
/// within kNavLoopWindow, a position kept only kNavLoopMinStep or more from the last one kept.
inline constexpr double kNavLoopMinStep = 0.01;                     ///< m
inline constexpr double kNavLoopWindow = 8.0;                       ///< s
inline constexpr double kNavLoopTurn = 5.0 * std::numbers::pi / 3;  ///< rad (300 deg)
inline constexpr int kNavBootstrapResamples = 2000;
inline constexpr std::uint64_t kNavBootstrapSeed = 0x6e6176;  ///< "nav"

/// What one closed-loop episode recorded, one entry per frame (frame period frame_dt).
struct NavTrace {
  double frame_dt = 0.1;                  ///< s
  std::vector<double> time;               ///< s
  std::vector<Eigen::Vector2d> position;  ///< m, robot centre
  std::vector<double> speed;              ///< m/s
  std::vector<double> person_gap;         ///< m, min surface gap to a present person (+inf: none)
  int surprises = 0;                      ///< from SurpriseCounter
  bool reached = false;                   ///< goal reached (the last frame is the one that reached it)
  bool collided = false;                  ///< first contact (the episode ended there)
  bool collided_person = false;           ///< ... with a person (else an obstacle)
  int contact_id = -1;
  double contact_time = 0.0;  ///< s
  std::int64_t touches = 0;   ///< steps in contact while the robot was stopped (not collisions)
};

struct EpisodeMetrics {
  bool success = false;
  bool collision = false, collision_person = false, collision_obstacle = false;
  std::optional<double> time_to_goal_s;  ///< successful episodes only
  double path_length_m = 0.0;
  std::optional<double> min_person_distance_m;  ///< none without any person
  double close_time_s = 0.0;
  int surprises = 0;
  double freezing_s = 0.0;
  bool loop = false;  ///< contains_loop of the episode's frames
};

EpisodeMetrics episode_metrics(const NavTrace& trace);

/// Total duration of the runs of consecutive frames with speed < kNavFreezeSpeed lasting more than
/// kNavFreezeMinTime (a run of n frames lasts n * frame_dt).
double freezing_time(std::span<const double> speed, double frame_dt);

/// Whether the path turns by more than kNavLoopTurn within kNavLoopWindow (eval/README.md, "Metrics per
/// episode", `loop`). Kept samples q_0..q_M at times s_0..s_M: the first position, then each position at
/// least kNavLoopMinStep from the last kept one. Headings θ_k = atan2 of q_k − q_{k−1} (k = 1..M), turns
/// δ_k = θ_k − θ_{k−1} wrapped to (−π, π] (k = 2..M). True when some 1 <= i < j <= M with s_j − s_i <=
/// kNavLoopWindow (+1e-9 s) have |δ_{i+1} + … + δ_j| > kNavLoopTurn. Entries beyond the shorter span are
/// ignored.
bool contains_loop(std::span<const double> time, std::span<const Eigen::Vector2d> position);

/// One entity visible this frame: a key unique over people and obstacles and its nearest surface point.
struct Sighting {
  std::int64_t key = 0;
  Eigen::Vector2d nearest = Eigen::Vector2d::Zero();  ///< m, world frame
};

/// Counts first sightings within kNavSurpriseRange of the robot's surface and in front (|bearing| <= 90 deg).
/// Entities visible in the first frame given are never surprises.
class SurpriseCounter {
 public:
  /// Returns the number of surprises this frame.
  int add_frame(const predictor::Pose2& robot, double robot_radius, std::span<const Sighting> visible);
  int count() const { return count_; }

 private:
  std::unordered_set<std::int64_t> seen_;
  bool first_ = true;
  int count_ = 0;
};

/// Type-7 quantile of sorted values (linear interpolation between order statistics).
double quantile_sorted(std::span<const double> sorted, double p);

struct NavEstimate {
  std::optional<double> mean;    ///< none: no value in any seed
  std::optional<double> lo, hi;  ///< 95 % CI (percentile bootstrap, or Wilson for a rate)
  std::int64_t n = 0;            ///< seeds with a value
};

/// Mean and 95 % percentile-bootstrap CI of the values that are present (nullopt values are skipped in
/// the mean; resamples are of all entries, and a resample with no present value is skipped). Fewer than two
/// present values, or present values that are all equal, give the mean without an interval.
NavEstimate bootstrap_mean(std::span<const std::optional<double>> values,
                           int resamples = kNavBootstrapResamples, std::uint64_t seed = kNavBootstrapSeed);

/// A rate: the share of the present outcomes (each 0 or 1; nonzero counts as 1) and its 95 % Wilson score
/// interval (eval/README.md, Navigation: exact 0 below when no outcome is 1, exact 1 above when all are).
/// One present outcome is enough for an interval; none gives no mean.
NavEstimate wilson_rate(std::span<const std::optional<double>> outcomes);

/// A paired difference of two rates on the same seeds (variant − base, entry by entry; each outcome 0 or 1,
/// nonzero counts as 1; a seed where either has no outcome is left out): the difference of the two shares
/// and Newcombe's (1998) hybrid score interval for paired proportions (his method 10; eval/README.md,
/// Navigation): the two Wilson intervals, combined with the seeds' correlation. Unlike the bootstrap of the
/// per-seed differences it is not [0, 0] when no seed differs. Clamped to [−1, 1]; needs equal lengths.
NavEstimate newcombe_paired_rate(std::span<const std::optional<double>> variant,
                                 std::span<const std::optional<double>> base);

}  // namespace crowdsight::eval
