// Stage v2 (issue 11) — what the robot sees this frame: the scan ray by ray and the tracked people. An
// estimate or prediction in visible space carries no information about hidden obstacles (explain-away);
// a swerve with a visible cause (another tracked person, the robot) reveals nothing hidden.
#pragma once

#include <crowdsight/predictor/kalman_fusion.hpp>
#include <crowdsight/predictor/types.hpp>

#include <Eigen/Core>
#include <deque>
#include <memory>
#include <optional>
#include <span>
#include <utility>
#include <vector>

namespace crowdsight::predictor {

class VisibleSpace {
 public:
  /// Frame data: a scan that passed check_scan (or an empty scan: no ray evidence), the robot pose and the
  /// accepted tracks. The scan and tracks must outlive the queries.
  void build(const Scan& scan, const Pose2& robot, std::span<const Track> tracks);

  /// True if the LiDAR sees p: d = |p - robot| < range_max and some usable ray whose bearing lies within
  /// asin(min(1, footprint / d)) of p's bearing (the nearest ray at least) ends at or beyond d - margin
  /// (free space through p, or a return at p). Points beyond range_max, or with no ray evidence, are not
  /// seen.
  bool lidar_sees(const Eigen::Vector2d& p, double footprint, double margin) const;
  /// True if p is hidden by the person at q alone: the ray nearest p's bearing ends before d - margin
  /// (d = |p - robot| < range_max), at a point within `radius` of q. False without ray evidence.
  bool hidden_by(const Eigen::Vector2d& p, const Eigen::Vector2d& q, double radius, double margin) const;
  /// Index (into the tracks given to build) of the nearest tracked person within radius of p, or -1.
  int person_near(const Eigen::Vector2d& p, double radius) const;
  /// Tracks within radius of p (indices into the tracks given to build, sorted by distance).
  void people_within(const Eigen::Vector2d& p, double radius, std::vector<int>& out) const;
  /// True if one of p's supporting people (Prediction::supporting_tracks) is among the tracks given to
  /// build and within `radius` of p's mean (explain_supporter_overlap). Cost: a bounding-box test, then a
  /// binary search per supporter.
  bool supporter_within(const Prediction& p, double radius) const;
  std::span<const Track> tracks() const { return tracks_; }
  const Pose2& robot() const { return robot_; }

 private:
  static constexpr long kNoRay = -1;
  /// Index of the ray nearest the bearing of d (p - robot), the one of the bearing's turns nearest the scan's
  /// middle ray (so outside [0, n) only beyond a partial scan's ends); none for a degenerate scan.
  std::optional<long> nearest_ray(const Eigen::Vector2d& d) const;
  /// Ray k wrapped onto a full-circle scan; kNoRay outside a partial one.
  long ray_at(long k) const;

  const Scan* scan_ = nullptr;
  bool rays_ok_ = false;
  bool full_circle_ = false;  // the rays span the whole circle (index arithmetic wraps)
  double turn_rays_ = 0.0;    // rays per full turn, 2 pi / |angle_increment|
  double mid_ray_ = 0.0;      // index of the scan's middle ray, (n - 1) / 2
  Pose2 robot_;
  std::span<const Track> tracks_;
  std::vector<Eigen::Vector2d> points_;
  std::vector<std::pair<int, int>> by_id_;  // (track id, index into tracks_), sorted
  Eigen::Vector2d lo_ = Eigen::Vector2d::Zero(), hi_ = Eigen::Vector2d::Zero();  // tracks' bounding box
  PointIndex index_;
};

/// The scans of the last window (PredictorDef::recently_seen): what the LiDAR saw, and from where, a moment
/// ago. Each scan is copied, so the caller's may change; storage is recycled, so a steady stream allocates
/// nothing after the first window.
class RecentScans {
 public:
  /// Forgets the scans more than `horizon` older than `now` (longer_than with `tolerance`).
  void forget_older(double now, double horizon, double tolerance);
  /// Keeps a scan that passed check_scan, taken at `time` from `robot`.
  void add(double time, const Scan& scan, const Pose2& robot);
  /// True if one of the kept scans sees p (VisibleSpace::lidar_sees with footprint and margin).
  bool any_sees(const Eigen::Vector2d& p, double footprint, double margin) const;
  std::size_t size() const { return kept_.size(); }
  void clear();
  /// PredictorDef::recently_seen over one frame's estimates: forgets the scans older than window_s, takes out
  /// of `estimates` each one a kept scan sees (appended to `alone` with Alone, dropped with Drop), then keeps
  /// this frame's scan if it passed check_scan (`scan_ok`). Returns how many it took out; Fuse: none.
  std::size_t sort_out(std::vector<Estimate>& estimates, std::vector<Estimate>& alone, double time,
                       const Scan& scan, const Pose2& robot, bool scan_ok, const PredictorDef& def);

 private:
  struct Kept {
    double time = 0.0;
    Scan scan;
    VisibleSpace visible;
  };
  void retire_oldest();  ///< the oldest kept scan's storage goes to spare_
  std::deque<std::unique_ptr<Kept>> kept_;
  std::vector<std::unique_ptr<Kept>> spare_;
};

/// Is a swerve explained by something the robot sees? `pos` and `heading` (any length) are the person's
/// position and heading before the reaction, `turn` the signed net turn (left > 0). A cause is a point c with
/// rel = c - pos: |rel| <= range, ahead (rel . h > 0) and either within `lateral` of the path
/// (|h x rel| <= lateral) or on the side the person turned away from ((h x rel) * turn < 0).
bool explains_swerve(const Eigen::Vector2d& pos, const Eigen::Vector2d& heading, double turn,
                     const Eigen::Vector2d& cause, double range, double lateral);

}  // namespace crowdsight::predictor
