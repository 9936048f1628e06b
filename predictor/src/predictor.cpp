// The people-as-sensors pipeline: window & trigger -> noisy estimates -> clearing -> fusion -> decay/cost.
#include <crowdsight/predictor/kalman_fusion.hpp>
#include <crowdsight/predictor/noisy_estimates.hpp>
#include <crowdsight/predictor/predictor.hpp>
#include <crowdsight/predictor/sector_clearing.hpp>
#include <crowdsight/predictor/track_window.hpp>

#include <cmath>
#include <limits>

namespace crowdsight::predictor {

struct Predictor::Impl {
  PredictorDef def;
  TrackHistories histories;
  Fusion fusion;
  FrameDiagnostics diagnostics;
  SectorThresholds sectors;
  double last_time = -std::numeric_limits<double>::infinity();
  bool started = false;
  int scan_rays = 0;  // locked ray count (def.scan_rays, or learned from the first valid scan)

  void reset() {
    histories.clear();
    fusion.clear();
    diagnostics = {};
    last_time = -std::numeric_limits<double>::infinity();
    started = false;
    scan_rays = def.scan_rays;
  }
};

Predictor::Predictor(const PredictorDef& def) : impl_(std::make_unique<Impl>()) {
  impl_->def = def;
  impl_->scan_rays = def.scan_rays;
}
Predictor::~Predictor() = default;
Predictor::Predictor(Predictor&&) noexcept = default;
Predictor& Predictor::operator=(Predictor&&) noexcept = default;

const std::vector<Prediction>& Predictor::update(double time, const Pose2& robot,
                                                 std::span<const Track> tracks, const Scan& scan) {
  Impl& s = *impl_;
  const PredictorDef& def = s.def;
  FrameDiagnostics& diag = s.diagnostics;
  diag.raw.clear();
  diag.kept.clear();
  diag.skipped_tracks.clear();
  diag.frame_rejected = false;
  diag.scan_rejected = false;
  diag.triggered_tracks = 0;

  // Whole-frame rejection: the state is left exactly as it was.
  if (!std::isfinite(time) || time <= s.last_time || !std::isfinite(robot.x) || !std::isfinite(robot.y) ||
      !std::isfinite(robot.yaw)) {
    diag.frame_rejected = true;
    return s.fusion.predictions();
  }
  const double frame_dt = s.started ? time - s.last_time : 0.0;
  s.last_time = time;
  s.started = true;

  // 1. Windows & trigger, 2./3. noisy estimates with their Gaussian shapes.
  for (const WindowedTrack& wt : s.histories.update(time, tracks, def, diag.skipped_tracks)) {
    const WindowStats st = wt.window->stats();
    if (!trigger_fires(st, wt.track->velocity.norm(), def)) continue;
    ReactionInput in;
    if (!make_reaction_input(*wt.window, wt.track->id, def, in)) continue;
    ++diag.triggered_tracks;
    noisy_estimates(in, def, diag.raw);
  }

  // 4. Sensor-based clearing.
  if (def.enable_clearing) {
    const ScanStatus status = check_scan(scan, s.scan_rays);
    if (status != ScanStatus::Ok) {
      diag.scan_rejected = true;
    } else {
      if (s.scan_rays == 0) s.scan_rays = static_cast<int>(scan.ranges.size());
      compute_sector_thresholds(scan, def.sector_count, s.sectors);
      for (const Estimate& e : diag.raw)
        if (clearing_keeps(s.sectors, robot, e.mean)) diag.kept.push_back(e);
    }
  } else {
    diag.kept = diag.raw;
  }

  // 5. Fusion, 6. decay & cost.
  s.fusion.predict(time, frame_dt, def);
  s.fusion.correct(diag.kept, time, def);
  s.fusion.decay(time, def);
  return s.fusion.predictions();
}

const std::vector<Prediction>& Predictor::predictions() const {
  return impl_->fusion.predictions();
}
const FrameDiagnostics& Predictor::diagnostics() const {
  return impl_->diagnostics;
}
const PredictorDef& Predictor::def() const {
  return impl_->def;
}
std::size_t Predictor::tracked_count() const {
  return impl_->histories.size();
}
void Predictor::reset() {
  impl_->reset();
}

}  // namespace crowdsight::predictor
