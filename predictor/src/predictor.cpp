// The people-as-sensors pipeline: window & trigger -> noisy estimates -> clearing -> fusion -> decay/cost.
#include <crowdsight/predictor/kalman_fusion.hpp>
#include <crowdsight/predictor/noisy_estimates.hpp>
#include <crowdsight/predictor/predictor.hpp>
#include <crowdsight/predictor/sector_clearing.hpp>
#include <crowdsight/predictor/track_window.hpp>
#include <crowdsight/predictor/visible_space.hpp>

#include <cmath>
#include <limits>
#include <stdexcept>

namespace crowdsight::predictor {

struct Predictor::Impl {
  PredictorDef def;
  TrackHistories histories;
  Fusion fusion;
  FrameDiagnostics diagnostics;
  SectorThresholds sectors;
  VisibleSpace visible;
  RecentScans recent;           // the last window's scans (recently_seen)
  std::vector<Estimate> alone;  // this frame's estimates fused alone (recently_seen: alone)
  std::vector<Track> accepted;  // this frame's accepted tracks (v2 visibility)
  std::vector<int> near;
  std::vector<char> drop;
  std::vector<Prediction> output;  // the confirmed predictions (corroboration on)
  double last_time = -std::numeric_limits<double>::infinity();
  bool started = false;
  int scan_rays = 0;     // expected ray count: def.scan_rays, or learned (0 = none yet)
  int pending_rays = 0;  // size of the last scan refused for its size while learning (0 = none)

  void reset() {
    histories.clear();
    fusion.clear();
    diagnostics = {};
    last_time = -std::numeric_limits<double>::infinity();
    started = false;
    scan_rays = def.scan_rays;
    pending_rays = 0;
    output.clear();
    recent.clear();
    alone.clear();
  }

  /// The scan's status. With def.scan_rays set, any other size is WrongSize. Learning (scan_rays 0), the
  /// first usable scan sets the size and a new size is learned from its second scan in a row: one odd sweep
  /// is refused, a sensor whose first sweep was short (or that changed mode) is not refused for good.
  ScanStatus scan_check(const Scan& scan) {
    const ScanStatus st = check_scan(scan);
    if (st != ScanStatus::Ok) {
      pending_rays = 0;  // "in a row": an unusable scan between two of the new size breaks the run
      return st;
    }
    const int n = static_cast<int>(scan.ranges.size());
    if (def.scan_rays > 0) return n == def.scan_rays ? ScanStatus::Ok : ScanStatus::WrongSize;
    if (scan_rays == 0 || n == scan_rays || n == pending_rays) {
      scan_rays = n;
      pending_rays = 0;
      return ScanStatus::Ok;
    }
    pending_rays = n;
    return ScanStatus::WrongSize;
  }

  bool corroborating() const { return def.confirm_min_people > 0 || def.confirm_min_frames > 0; }
  bool filtering() const { return corroborating() || def.output_recent_support; }
  /// What the predictor outputs: every fused obstacle, or only the confirmed ones (corroboration) supported
  /// within the last window (output_recent_support).
  const std::vector<Prediction>& out() const { return filtering() ? output : fusion.predictions(); }
  /// Rebuilds `output` from the fused obstacles; counts what is held back into `stages`.
  void refresh_output(double now, StageCounts& stages) {
    if (!filtering()) return;
    std::size_t n = 0;
    for (const Prediction& p : fusion.predictions()) {
      const ListStatus st = list_status(p, now, def);
      stages.unconfirmed += st == ListStatus::Unconfirmed;
      stages.stale += st == ListStatus::Stale;
      if (st != ListStatus::Listed) continue;
      if (n < output.size())
        output[n] = p;  // reuses the supporting_tracks storage
      else
        output.push_back(p);
      ++n;
    }
    output.resize(n);
  }
};

namespace {

/// v2 (issue 11): is the swerve of `track` explained by the robot ahead of it, on the side it turned away
/// from (or on its path), at the current position or at the window's start?
bool explained_by_robot(const Track& track, const TrackWindow& window, const WindowStats& st,
                        const Pose2& robot, const PredictorDef& def) {
  const TrackSample& start = window_start(window, def.moving_window_start, def.min_speed_mps);
  const Eigen::Vector2d robot_pos(robot.x, robot.y);
  return explains_swerve(track.position, start.velocity, st.net_turn, robot_pos, def.cause_range_m,
                         def.cause_lateral_m) ||
         explains_swerve(start.position, start.velocity, st.net_turn, robot_pos, def.cause_range_m,
                         def.cause_lateral_m);
}

/// v2 (issue 11): is the swerve of `track` explained by another tracked person or by the robot, ahead of
/// it and on the side it turned away from? Checked at the current positions and at the window's start.
bool explained_by_visible(const VisibleSpace& visible, const TrackHistories& histories,
                          std::vector<int>& near, const Track& track, const TrackWindow& window,
                          const WindowStats& st, const Pose2& robot, const PredictorDef& def) {
  const TrackSample& start = window_start(window, def.moving_window_start, def.min_speed_mps);
  const Eigen::Vector2d& h = start.velocity;
  const double turn = st.net_turn;
  const double range = def.cause_range_m, lat = def.cause_lateral_m;
  const Eigen::Vector2d robot_pos(robot.x, robot.y);
  if (explains_swerve(track.position, h, turn, robot_pos, range, lat) ||
      explains_swerve(start.position, h, turn, robot_pos, range, lat))
    return true;
  // Candidates: people within range of the current position, or of the window's start (range + the path).
  visible.people_within(track.position, range + st.path_length, near);
  for (int k : near) {
    const Track& other = visible.tracks()[static_cast<std::size_t>(k)];
    if (other.id == track.id) continue;
    if (explains_swerve(track.position, h, turn, other.position, range, lat)) return true;
    const TrackWindow* ow = histories.find(other.id);
    if (ow == nullptr || ow->empty()) continue;
    // The other person's position at the time of the window's start (nearest sample not after it).
    const auto os = ow->samples();
    Eigen::Vector2d then = os.front().position;
    for (const TrackSample& x : os)
      if (x.time <= start.time + same_instant_s(def.clock_tolerance_s)) then = x.position;
    if (explains_swerve(start.position, h, turn, then, range, lat)) return true;
  }
  return false;
}

}  // namespace

Predictor::Predictor(const PredictorDef& def) : impl_(std::make_unique<Impl>()) {
  if (const auto problems = check(def); !problems.empty()) {
    std::string what = "PredictorDef:";
    for (std::size_t k = 0; k < problems.size(); ++k)
      what += (k ? "; " : " ") + problems[k].field + ": " + problems[k].message;
    throw std::invalid_argument(what);
  }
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
  diag.frame_status = FrameStatus::Ok;
  diag.scan_rejected = false;
  diag.scan_status = ScanStatus::Ok;
  diag.triggered_tracks = 0;
  diag.stages = {};

  // Whole-frame rejection: the state is left exactly as it was.
  if (!std::isfinite(time))
    diag.frame_status = FrameStatus::TimeNotFinite;
  else if (time <= s.last_time)
    diag.frame_status = FrameStatus::TimeNotAfterPrevious;
  else if (!std::isfinite(robot.x) || !std::isfinite(robot.y) || !std::isfinite(robot.yaw))
    diag.frame_status = FrameStatus::PoseNotFinite;
  if (diag.frame_status != FrameStatus::Ok) {
    diag.frame_rejected = true;
    return s.out();
  }
  const double frame_dt = s.started ? time - s.last_time : 0.0;
  s.last_time = time;
  s.started = true;

  const bool v2_visible = def.explain_visible || def.explain_visible_cause || def.persistent_clearing ||
                          def.explain_own_shadow || def.explain_supporter_overlap;
  const ScanStatus scan_status = s.scan_check(scan);
  diag.scan_status = scan_status;
  const auto& windowed = s.histories.update(time, tracks, def, diag.skipped_tracks);
  if (v2_visible) {
    s.accepted.clear();
    for (const WindowedTrack& wt : windowed) s.accepted.push_back(*wt.track);
    static const Scan kNoScan{};
    s.visible.build(scan_status == ScanStatus::Ok ? scan : kNoScan, robot, s.accepted);
  }

  // 1. Windows & trigger, 2./3. noisy estimates with their Gaussian shapes.
  for (const WindowedTrack& wt : windowed) {
    const WindowStats st = wt.window->stats();
    if (!trigger_fires(st, wt.track->velocity.norm(), def)) {
      if (def.ignore_recovery && wt.track->velocity.norm() >= def.min_speed_mps)
        wt.window->set_reference(wt.track->velocity);
      continue;
    }
    ReactionInput in;
    if (!make_reaction_input(*wt.window, wt.track->id, def, in)) continue;
    ++diag.triggered_tracks;
    // v2: turning back toward the pre-reaction heading is recovery, not avoidance.
    if (def.ignore_recovery && wt.window->has_reference() &&
        is_recovery(*wt.window, wt.window->reference(), def.recovery_tolerance_rad)) {
      ++diag.stages.recovery_turns;
      continue;
    }
    // v2: a swerve explained by a visible person or the robot reveals nothing hidden.
    if (def.explain_visible_cause &&
        explained_by_visible(s.visible, s.histories, s.near, *wt.track, *wt.window, st, robot, def)) {
      ++diag.stages.visible_causes;
      continue;
    }
    // v2: the robot alone as a visible cause (it is never hidden from itself).
    if (def.explain_robot_cause && !def.explain_visible_cause &&
        explained_by_robot(*wt.track, *wt.window, st, robot, def)) {
      ++diag.stages.visible_causes;
      continue;
    }
    noisy_estimates(in, def, diag.raw);
  }

  // 4. Sensor-based clearing.
  if (def.enable_clearing) {
    const ScanStatus status = scan_status;
    if (status != ScanStatus::Ok) {
      diag.scan_rejected = true;
      diag.stages.sector_cleared = static_cast<std::int64_t>(diag.raw.size());
    } else {
      compute_sector_thresholds(scan, def.sector_count, s.sectors);
      for (const Estimate& e : diag.raw)
        if (clearing_keeps(s.sectors, robot, e.mean)) diag.kept.push_back(e);
      diag.stages.sector_cleared = static_cast<std::int64_t>(diag.raw.size() - diag.kept.size());
    }
  } else {
    diag.kept = diag.raw;
  }
  // v2: explain away estimates in space the robot sees (a tracked person's footprint, LiDAR free space or
  // a visible return).
  if (def.explain_visible) {
    diag.stages.explained_visible =
        static_cast<std::int64_t>(std::erase_if(diag.kept, [&](const Estimate& e) {
          return s.visible.person_near(e.mean, def.explain_person_radius_m) >= 0 ||
                 s.visible.lidar_sees(e.mean, def.footprint_radius_m, def.explain_margin_m);
        }));
  }

  // v2: an estimate hidden by its own source person alone cannot be checked by the LiDAR.
  if (def.explain_own_shadow && scan_status == ScanStatus::Ok) {
    diag.stages.own_shadow = static_cast<std::int64_t>(std::erase_if(diag.kept, [&](const Estimate& e) {
      const TrackWindow* w = s.histories.find(e.source_track);
      if (w == nullptr || w->empty()) return false;
      return s.visible.hidden_by(e.mean, w->samples().back().position,
                                 def.footprint_radius_m + def.explain_margin_m, def.explain_margin_m);
    }));
  }

  // An estimate where a scan of the last window saw (free space or a return) is no static obstacle: dropped,
  // or an obstacle of its own (moved to the end of kept after fusion).
  s.alone.clear();
  const auto taken = static_cast<std::int64_t>(
      s.recent.sort_out(diag.kept, s.alone, time, scan, robot, scan_status == ScanStatus::Ok, def));
  (def.recently_seen == RecentlySeen::Alone ? diag.stages.fused_alone : diag.stages.recently_seen) = taken;

  // 5. Fusion, 6. decay & cost.
  s.fusion.predict(time, frame_dt, def);
  s.fusion.correct(diag.kept, time, def);
  if (!s.alone.empty()) {
    s.fusion.add_alone(s.alone, time, def);
    diag.kept.insert(diag.kept.end(), s.alone.begin(), s.alone.end());
  }
  diag.stages.expired = static_cast<std::int64_t>(s.fusion.decay(time, def));
  // Drops the fused obstacles `gone` says are not there and counts them (the two v2 re-checks below).
  const auto drop_where = [&](const auto& gone, std::int64_t& count) {
    const auto& preds = s.fusion.predictions();
    s.drop.assign(preds.size(), 0);
    std::int64_t n = 0;
    for (std::size_t i = 0; i < preds.size(); ++i)
      if (gone(preds[i])) {
        s.drop[i] = 1;
        ++n;
      }
    count += n;
    if (n > 0) s.fusion.drop(s.drop);
  };
  // v2: persistence is re-checked against the current scan every frame.
  if (def.persistent_clearing && scan_status == ScanStatus::Ok) {
    // v2 (ETH): the mean's own ray only (footprint 0, margin 0), or any ray within the footprint.
    const double footprint = def.persistent_clearing_mean_ray ? 0.0 : def.footprint_radius_m;
    const double margin = def.persistent_clearing_mean_ray ? 0.0 : def.explain_margin_m;
    drop_where([&](const Prediction& p) { return s.visible.lidar_sees(p.mean, footprint, margin); },
               diag.stages.persistent_cleared);
  }
  // v2: an obstacle one of its own supporters now stands on was that person's own motion.
  if (def.explain_supporter_overlap)
    drop_where(
        [&](const Prediction& p) { return s.visible.supporter_within(p, def.explain_person_radius_m); },
        diag.stages.supporter_overlap);
  // v2: only corroborated obstacles with recent support are output.
  s.refresh_output(time, diag.stages);
  return s.out();
}

const std::vector<Prediction>& Predictor::predictions() const {
  return impl_->out();
}
const std::vector<Prediction>& Predictor::candidates() const {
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
