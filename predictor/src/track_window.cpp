#include <crowdsight/predictor/track_window.hpp>

#include <algorithm>
#include <cmath>

namespace crowdsight::predictor {

double turning_angle(const Eigen::Vector2d& v_prev, const Eigen::Vector2d& v_cur) {
  const double cross = v_prev.x() * v_cur.y() - v_prev.y() * v_cur.x();
  const double dot = v_prev.dot(v_cur);
  if (cross == 0.0 && dot == 0.0) return 0.0;
  return std::atan2(cross, dot);
}

void TrackWindow::push(double time, const Eigen::Vector2d& position, const Eigen::Vector2d& velocity,
                       double max_gap_s, double reference_step_s, double clock_tolerance_s) {
  step_ = reference_step_s;
  if (!samples_.empty() && longer_than(time - samples_.back().time, max_gap_s, clock_tolerance_s)) {
    samples_.clear();
    has_reference_ = false;
  }
  TrackSample s{time, position, velocity, 0.0};
  if (!samples_.empty()) s.turn = turning_angle(samples_.back().velocity, velocity);
  samples_.push_back(s);
}

void TrackWindow::prune(double now, double window_s, double clock_tolerance_s) {
  const double oldest = now - window_s - same_instant_s(clock_tolerance_s);
  auto it =
      std::find_if(samples_.begin(), samples_.end(), [&](const TrackSample& s) { return s.time >= oldest; });
  samples_.erase(samples_.begin(), it);
}

bool TrackWindow::reads_every_sample() const {
  if (step_ <= 0.0) return true;
  for (std::size_t i = 1; i < samples_.size(); ++i)
    if (!at_least_one_step(samples_[i].time - samples_[i - 1].time, step_)) return false;
  return true;
}

std::span<const std::size_t> TrackWindow::read_indices() const {
  read_.clear();
  if (samples_.empty()) return read_;
  if (reads_every_sample()) {
    for (std::size_t i = 0; i < samples_.size(); ++i) read_.push_back(i);
    return read_;
  }
  // Walking back from the newest: the latest sample at least one step older than the last one read.
  const auto older = [&](std::size_t j, std::size_t i) {
    return at_least_one_step(samples_[i].time - samples_[j].time, step_);
  };
  std::size_t i = samples_.size() - 1;
  read_.push_back(i);
  while (i > 0) {
    std::size_t j = i - 1;
    while (j > 0 && !older(j, i)) --j;
    if (!older(j, i)) break;  // nothing a step older left
    read_.push_back(j);
    i = j;
  }
  std::reverse(read_.begin(), read_.end());
  return read_;
}

WindowStats TrackWindow::stats() const {
  WindowStats st;
  if (samples_.empty()) return st;
  // A tracker at or below the reference rate (the common case) reads every sample: no index list.
  const bool every = reads_every_sample();
  const auto idx = every ? std::span<const std::size_t>{} : read_indices();
  const std::size_t n = every ? samples_.size() : idx.size();
  const auto at = [&](std::size_t k) { return every ? k : idx[k]; };
  for (std::size_t k = 0; k < n; ++k) {
    const TrackSample& cur = samples_[at(k)];
    st.avg_speed += cur.velocity.norm();
    st.mean_velocity += cur.velocity;
    if (k == 0) continue;  // its turn refers to a sample outside the window
    const TrackSample& prev = samples_[at(k - 1)];
    st.path_length += (cur.position - prev.position).norm();
    // Consecutive reports: the angle computed at push (bit-identical to a step-0 read).
    const double turn = at(k) == at(k - 1) + 1 ? cur.turn : turning_angle(prev.velocity, cur.velocity);
    const double a = std::fabs(turn);
    st.mean_abs_turn += a;
    st.max_abs_turn = std::max(st.max_abs_turn, a);
    st.net_turn += turn;
    ++st.steps;
  }
  st.span_s = samples_[at(n - 1)].time - samples_[at(0)].time;
  st.avg_speed /= static_cast<double>(n);
  st.mean_velocity /= static_cast<double>(n);
  if (st.steps > 0) st.mean_abs_turn /= st.steps;
  return st;
}

bool trigger_fires(const WindowStats& st, double current_speed, const PredictorDef& def) {
  const bool two_steps =
      st.steps >= 2 || (st.steps >= 1 && def.trigger_span_steps && def.reference_step_s > 0.0 &&
                        at_least_steps(st.span_s, 2, def.reference_step_s));
  return two_steps && st.mean_abs_turn > def.trigger_mean_turn_rad &&
         st.max_abs_turn > def.trigger_max_turn_rad && st.avg_speed >= def.min_speed_mps &&
         current_speed >= def.min_speed_mps;
}

bool is_recovery(const TrackWindow& window, const Eigen::Vector2d& reference, double tolerance) {
  const auto s = window.samples();
  if (s.empty()) return false;
  double peak = 0.0;
  const auto dev = [&](const TrackSample& x) { return std::fabs(turning_angle(reference, x.velocity)); };
  if (window.reads_every_sample())
    for (const TrackSample& x : s) peak = std::max(peak, dev(x));
  else
    for (std::size_t i : window.read_indices()) peak = std::max(peak, dev(s[i]));
  return std::fabs(turning_angle(reference, s.back().velocity)) < peak - tolerance;
}

const TrackSample& window_start(const TrackWindow& window, bool moving_only, double min_speed) {
  const auto s = window.samples();
  if (!moving_only) return s.front();
  for (const TrackSample& x : s)
    if (x.velocity.norm() >= min_speed && x.velocity.norm() > 0.0) return x;
  return s.back();
}

bool track_is_finite(const Track& t) {
  return t.position.allFinite() && t.velocity.allFinite();
}

const std::vector<WindowedTrack>& TrackHistories::update(double time, std::span<const Track> tracks,
                                                         const PredictorDef& def, std::vector<int>& skipped) {
  updated_.clear();
  // Duplicate ids: sort a copy of the ids once (O(P log P)), no per-frame hash set.
  ids_scratch_.clear();
  for (const Track& t : tracks) ids_scratch_.push_back(t.id);
  std::sort(ids_scratch_.begin(), ids_scratch_.end());
  auto is_duplicate = [&](int id) {
    auto r = std::equal_range(ids_scratch_.begin(), ids_scratch_.end(), id);
    return r.second - r.first > 1;
  };
  const std::size_t first_skipped = skipped.size();
  for (const Track& t : tracks) {
    if (!track_is_finite(t) || is_duplicate(t.id)) {
      skipped.push_back(t.id);
      continue;
    }
    TrackWindow& w = windows_[t.id];
    w.push(time, t.position, t.velocity, def.max_sample_gap_s, def.reference_step_s, def.clock_tolerance_s);
    w.prune(time, def.window_s, def.clock_tolerance_s);
    updated_.push_back({&t, &w});
  }
  std::sort(skipped.begin() + static_cast<std::ptrdiff_t>(first_skipped), skipped.end());
  skipped.erase(std::unique(skipped.begin() + static_cast<std::ptrdiff_t>(first_skipped), skipped.end()),
                skipped.end());
  // Drop histories not refreshed within the window (people who left the view): bounded memory.
  std::erase_if(windows_, [&](const auto& kv) {
    return kv.second.empty() ||
           longer_than(time - kv.second.last_time(), def.window_s, def.clock_tolerance_s);
  });
  return updated_;
}

const TrackWindow* TrackHistories::find(int id) const {
  auto it = windows_.find(id);
  return it == windows_.end() ? nullptr : &it->second;
}

}  // namespace crowdsight::predictor
