// The people-as-sensors pipeline: trigger -> noisy estimates -> clearing -> fusion -> decay/cost.
#pragma once

#include <crowdsight/predictor/predictor_def.hpp>
#include <crowdsight/predictor/sector_clearing.hpp>
#include <crowdsight/predictor/types.hpp>

#include <cstdint>
#include <memory>
#include <span>
#include <vector>

namespace crowdsight::predictor {

/// What each stage removed, in pipeline order (0 while its rule is off), so a caller can say why nothing came
/// out: per frame in FrameDiagnostics::stages, summed over a log with +=.
struct StageCounts {
  // Triggered tracks that yield no estimate:
  std::int64_t recovery_turns =
      0;  ///< a recovery turn back toward the pre-reaction heading (ignore_recovery)
  std::int64_t visible_causes = 0;  ///< a swerve a visible person or the robot explains (explain_*_cause)
  // Estimates (of FrameDiagnostics::raw) that do not reach fusion; raw.size() minus these four is
  // kept.size():
  std::int64_t sector_cleared = 0;     ///< the paper's sector clearing, or every estimate of a rejected scan
  std::int64_t explained_visible = 0;  ///< in space the robot sees (explain_visible)
  std::int64_t own_shadow =
      0;  ///< hidden from the LiDAR by their own source person only (explain_own_shadow)
  std::int64_t recently_seen = 0;  ///< in a place a scan of the last window saw (recently_seen: drop)
  /// Of kept, those in a place a scan of the last window saw, each an obstacle of its own (recently_seen:
  /// alone; at the end of kept)
  std::int64_t fused_alone = 0;
  // Fused obstacles:
  std::int64_t expired = 0;             ///< dropped by retention or the max_predictions cap
  std::int64_t persistent_cleared = 0;  ///< dropped because the current scan sees them (persistent_clearing)
  std::int64_t supporter_overlap =
      0;  ///< dropped because one of their supporters now overlaps them (explain_supporter_overlap)
  std::int64_t unconfirmed =
      0;  ///< held after the frame but not output, not yet corroborated (confirm_min_*)
  /// held and confirmed but not output: last support > window_s ago (output_recent_support); still in
  /// candidates(), which the costmap draws
  std::int64_t stale = 0;

  StageCounts& operator+=(const StageCounts& o) {
    recovery_turns += o.recovery_turns;
    visible_causes += o.visible_causes;
    sector_cleared += o.sector_cleared;
    explained_visible += o.explained_visible;
    own_shadow += o.own_shadow;
    recently_seen += o.recently_seen;
    fused_alone += o.fused_alone;
    expired += o.expired;
    persistent_cleared += o.persistent_cleared;
    supporter_overlap += o.supporter_overlap;
    unconfirmed += o.unconfirmed;
    stale += o.stale;
    return *this;
  }
};

/// Whether a fused obstacle is output at time `now` (s), and if not why: the one rule of
/// Predictor::predictions() (and of any replica of it). Unconfirmed: corroboration (confirm_min_*) is on and
/// it is not yet corroborated; Stale: output_recent_support is on and its last support is more than window_s
/// old. Both stay in Predictor::candidates().
enum class ListStatus { Listed, Unconfirmed, Stale };
inline ListStatus list_status(const Prediction& p, double now, const PredictorDef& def) {
  if ((def.confirm_min_people > 0 || def.confirm_min_frames > 0) && !p.confirmed)
    return ListStatus::Unconfirmed;
  if (def.output_recent_support && longer_than(now - p.last_support, def.window_s, def.clock_tolerance_s))
    return ListStatus::Stale;
  return ListStatus::Listed;
}

/// Why update() ignored a whole frame (FrameDiagnostics::frame_status).
enum class FrameStatus {
  Ok,
  TimeNotFinite,         ///< time is NaN or infinite
  TimeNotAfterPrevious,  ///< time <= the previous accepted frame's (a repeated or out-of-order frame)
  PoseNotFinite,         ///< a coordinate or the yaw of the robot pose is NaN or infinite
};

/// Per-frame diagnostics, for evaluation and rendering.
struct FrameDiagnostics {
  std::vector<Estimate> raw;        ///< estimates produced this frame, before clearing
  std::vector<Estimate> kept;       ///< estimates that survived clearing this frame
  std::vector<int> skipped_tracks;  ///< ids of tracks rejected as invalid this frame (sorted, unique)
  bool frame_rejected = false;  ///< whole frame ignored (time not after the previous frame, or not finite;
                                ///< robot pose not finite): state untouched
  FrameStatus frame_status = FrameStatus::Ok;  ///< why (the first check that failed, in the enum's order)
  bool scan_rejected = false;  ///< scan unusable for clearing (empty, bad geometry, wrong size): this
                               ///< frame's estimates were all dropped (clearing cannot validate them)
  ScanStatus scan_status = ScanStatus::Ok;  ///< why (sector_clearing.hpp); Ok for a rejected frame
  int triggered_tracks = 0;                 ///< tracks whose trigger fired this frame
  StageCounts stages;                       ///< what each stage removed this frame (StageCounts)
};

/// Not thread-safe: call one Predictor from one thread at a time. Distinct instances share no mutable state,
/// so one per thread (e.g. one per LiDAR) needs no locking.
class Predictor {
 public:
  /// Throws std::invalid_argument naming every field of `def` outside its range (check(), predictor_def.hpp).
  explicit Predictor(const PredictorDef& def = {});
  ~Predictor();
  Predictor(Predictor&&) noexcept;
  Predictor& operator=(Predictor&&) noexcept;

  /// Advance to `time` (s) with this frame's robot pose, visible tracks and scan.
  /// Returns the current fused predictions (valid until the next call). Bad input does not throw: it is
  /// skipped and reported in diagnostics() (frame_rejected, scan_rejected and scan_status, skipped_tracks;
  /// the table in predictor/README.md). A bad PredictorDef is refused by the constructor (predictor_def.hpp).
  const std::vector<Prediction>& update(double time, const Pose2& robot, std::span<const Track> tracks,
                                        const Scan& scan);

  const std::vector<Prediction>& predictions() const;
  /// Every fused obstacle held, confirmed or not (Prediction::confirmed), supported recently or not: what the
  /// costmap draws (unconfirmed ones at low confidence, CostmapDef::include_unconfirmed). Equal to
  /// predictions() without corroboration and output_recent_support.
  const std::vector<Prediction>& candidates() const;
  const FrameDiagnostics& diagnostics() const;
  const PredictorDef& def() const;
  /// Per-track trajectory histories currently held (ids not seen for window_s are dropped).
  std::size_t tracked_count() const;
  void reset();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace crowdsight::predictor
