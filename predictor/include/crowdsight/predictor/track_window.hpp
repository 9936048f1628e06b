// Stage 1 — window & trigger: per-track 1 s trajectory windows, turning angles, and the trigger that
// fires the noisy model (paper: "thresholding ... the average turning angle and the maximum turning
// angle, both derived from dynamic windows that observe 1-second segments").
#pragma once

#include <crowdsight/predictor/predictor_def.hpp>
#include <crowdsight/predictor/types.hpp>

#include <Eigen/Core>
#include <span>
#include <unordered_map>
#include <vector>

namespace crowdsight::predictor {

/// Signed angle (rad, in (-pi, pi]) that rotates v_prev onto v_cur: atan2(cross, dot).
/// Positive = counter-clockwise (left) turn. 0 if either vector is zero.
double turning_angle(const Eigen::Vector2d& v_prev, const Eigen::Vector2d& v_cur);

/// One tracker report kept in a window.
struct TrackSample {
  double time = 0.0;                                   ///< s
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  ///< m
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();  ///< m/s
  double turn = 0.0;  ///< rad, signed turning angle from the previous sample's velocity (0 for the first)
};

/// Summary of one window (the trigger's inputs).
struct WindowStats {
  int steps = 0;               ///< number of turning angles inside the window (read samples - 1)
  double mean_abs_turn = 0.0;  ///< rad/step, mean |turning angle| ("average turning angle")
  double max_abs_turn = 0.0;   ///< rad/step, max |turning angle|
  double net_turn = 0.0;       ///< rad, sum of signed turning angles (heading change over the window)
  double avg_speed = 0.0;      ///< m/s, mean |velocity| over the window's samples
  double path_length = 0.0;    ///< m, sum of the distances between consecutive samples (v2 side radius)
  double span_s = 0.0;         ///< s, time from the first to the last sample read
  Eigen::Vector2d mean_velocity = Eigen::Vector2d::Zero();  ///< m/s, mean velocity vector
};

/// The trajectory of one person over the last `window_s` seconds.
///
/// Read at the reference step (PredictorDef::reference_step_s, > 0): stats() and is_recovery() use the
/// newest sample and, walking back, each latest sample at least one step older than the last one read, so
/// a 20 Hz tracker's window is read as every other report and a 10 Hz one as every report. The same swerve
/// then gives the same statistics, with the same noise, at any rate >= 1 / step. A slower tracker (or a
/// missed report) is read report by report, its angle over the longer lag unscaled, as per report. With
/// step 0 (the paper preset) every sample is read and a step is one report.
class TrackWindow {
 public:
  /// Appends a sample (time must be later than the last one; the caller guarantees it).
  /// If the gap to the previous sample exceeds max_gap_s, the history restarts at this sample
  /// (a turning angle across a tracking gap would be meaningless). `reference_step_s` (s, >= 0) is how the
  /// window is read (above); the latest push sets it.
  /// A gap within `clock_tolerance_s` (PredictorDef::clock_tolerance_s) of max_gap_s is not longer than it.
  void push(double time, const Eigen::Vector2d& position, const Eigen::Vector2d& velocity, double max_gap_s,
            double reference_step_s = 0.0, double clock_tolerance_s = 0.0);
  /// Drops samples older than now - window_s (a sample window_s old, to the larger of 1e-9 s and
  /// `clock_tolerance_s`, is kept).
  void prune(double now, double window_s, double clock_tolerance_s = 0.0);
  std::span<const TrackSample> samples() const { return samples_; }
  /// Indices into samples() of the samples read at the reference step, oldest first (every index when the
  /// step is 0). Valid until the next push / prune / read_indices call. It fills a scratch buffer, so
  /// stats(), is_recovery() and this must not run concurrently on one window (one Predictor per thread).
  std::span<const std::size_t> read_indices() const;
  /// True when every sample is read (step 0, or no two consecutive samples closer than a step).
  bool reads_every_sample() const;
  bool empty() const { return samples_.empty(); }
  double last_time() const { return samples_.empty() ? 0.0 : samples_.back().time; }
  WindowStats stats() const;
  /// v2 (recovery turns): the velocity the person held before their current reaction (set by the predictor
  /// while the trigger does not fire; forgotten when the history restarts).
  void set_reference(const Eigen::Vector2d& v) {
    reference_ = v;
    has_reference_ = true;
  }
  bool has_reference() const { return has_reference_; }
  const Eigen::Vector2d& reference() const { return reference_; }

 private:
  std::vector<TrackSample> samples_;
  double step_ = 0.0;                      // s, reference step of the latest push
  mutable std::vector<std::size_t> read_;  // scratch of read_indices()
  Eigen::Vector2d reference_ = Eigen::Vector2d::Zero();
  bool has_reference_ = false;
};

/// v2: true if the person is turning back toward `reference` (recovery, not avoidance): the current
/// deviation |angle(reference, v_t)| is below the largest deviation of the window's samples (those read at
/// the reference step) by more than `tolerance` rad.
bool is_recovery(const TrackWindow& window, const Eigen::Vector2d& reference, double tolerance);

/// Paper's trigger: mean |turn| > trigger_mean_turn_rad AND max |turn| > trigger_max_turn_rad, with at
/// least 2 turning steps in the window, the window's average speed >= min_speed_mps and the current
/// speed >= min_speed_mps (a person standing still and shuffling is not a reaction). With
/// PredictorDef::trigger_span_steps and a reference step, one turning angle whose window spans two steps of
/// time is enough (a tracker slower than 1 / reference_step_s).
bool trigger_fires(const WindowStats& stats, double current_speed, const PredictorDef& def);

/// The sample a reaction is measured from: the window's oldest, or with `moving_only`
/// (PredictorDef::moving_window_start) its oldest at least `min_speed` fast, the newest if none is. The
/// window must not be empty.
const TrackSample& window_start(const TrackWindow& window, bool moving_only, double min_speed);

/// True if every coordinate of the track is finite.
bool track_is_finite(const Track& t);

/// A track accepted this frame and its updated window.
struct WindowedTrack {
  const Track* track = nullptr;
  TrackWindow* window = nullptr;
};

/// All per-track windows, keyed by track id. Memory is bounded: a history not refreshed for longer
/// than window_s is dropped, and every window holds at most window_s of samples.
class TrackHistories {
 public:
  /// Feeds one frame. Tracks with non-finite position/velocity, and every track whose id occurs more
  /// than once in the frame, are skipped (their ids are appended to `skipped`, once each, sorted) and do
  /// not touch their history. Returns, for each accepted track (input order), its updated window.
  const std::vector<WindowedTrack>& update(double time, std::span<const Track> tracks,
                                           const PredictorDef& def, std::vector<int>& skipped);
  const TrackWindow* find(int id) const;
  std::size_t size() const { return windows_.size(); }
  void clear() { windows_.clear(); }

 private:
  std::unordered_map<int, TrackWindow> windows_;
  std::vector<WindowedTrack> updated_;
  std::vector<int> ids_scratch_;
};

}  // namespace crowdsight::predictor
