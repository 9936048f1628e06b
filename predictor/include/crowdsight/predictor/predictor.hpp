// The people-as-sensors pipeline: trigger -> noisy estimates -> clearing -> fusion -> decay/cost.
#pragma once

#include <crowdsight/predictor/predictor_def.hpp>
#include <crowdsight/predictor/types.hpp>

#include <memory>
#include <span>
#include <vector>

namespace crowdsight::predictor {

/// Per-frame diagnostics, for evaluation and rendering.
struct FrameDiagnostics {
  std::vector<Estimate> raw;        ///< estimates produced this frame, before clearing
  std::vector<Estimate> kept;       ///< estimates that survived clearing this frame
  std::vector<int> skipped_tracks;  ///< ids of tracks rejected as invalid this frame (sorted, unique)
  bool frame_rejected = false;  ///< whole frame ignored (time not after the previous frame, or not finite;
                                ///< robot pose not finite): state untouched
  bool scan_rejected = false;   ///< scan unusable for clearing (empty, bad geometry, wrong size): this
                                ///< frame's estimates were all dropped (clearing cannot validate them)
  int triggered_tracks = 0;     ///< tracks whose trigger fired this frame
};

class Predictor {
 public:
  explicit Predictor(const PredictorDef& def = {});
  ~Predictor();
  Predictor(Predictor&&) noexcept;
  Predictor& operator=(Predictor&&) noexcept;

  /// Advance to `time` (s) with this frame's robot pose, visible tracks and scan.
  /// Returns the current fused predictions (valid until the next call).
  const std::vector<Prediction>& update(double time, const Pose2& robot, std::span<const Track> tracks,
                                        const Scan& scan);

  const std::vector<Prediction>& predictions() const;
  /// Every fused obstacle held, confirmed or not (Prediction::confirmed): what the costmap may draw at low
  /// confidence (CostmapDef::include_unconfirmed). Equal to predictions() without corroboration.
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
