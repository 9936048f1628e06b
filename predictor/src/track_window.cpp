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
                       double max_gap_s) {
  if (!samples_.empty() && time - samples_.back().time > max_gap_s) {
    samples_.clear();
    has_reference_ = false;
  }
  TrackSample s{time, position, velocity, 0.0};
  if (!samples_.empty()) s.turn = turning_angle(samples_.back().velocity, velocity);
  samples_.push_back(s);
}

void TrackWindow::prune(double now, double window_s) {
  const double oldest = now - window_s - 1e-9;
  auto it =
      std::find_if(samples_.begin(), samples_.end(), [&](const TrackSample& s) { return s.time >= oldest; });
  samples_.erase(samples_.begin(), it);
}

WindowStats TrackWindow::stats() const {
  WindowStats st;
  if (samples_.empty()) return st;
  for (std::size_t i = 0; i < samples_.size(); ++i) {
    st.avg_speed += samples_[i].velocity.norm();
    st.mean_velocity += samples_[i].velocity;
    if (i == 0) continue;  // its turn refers to a sample outside the window
    st.path_length += (samples_[i].position - samples_[i - 1].position).norm();
    const double a = std::fabs(samples_[i].turn);
    st.mean_abs_turn += a;
    st.max_abs_turn = std::max(st.max_abs_turn, a);
    st.net_turn += samples_[i].turn;
    ++st.steps;
  }
  const double n = static_cast<double>(samples_.size());
  st.avg_speed /= n;
  st.mean_velocity /= n;
  if (st.steps > 0) st.mean_abs_turn /= st.steps;
  return st;
}

bool trigger_fires(const WindowStats& st, double current_speed, const PredictorDef& def) {
  return st.steps >= 2 && st.mean_abs_turn > def.trigger_mean_turn_rad &&
         st.max_abs_turn > def.trigger_max_turn_rad && st.avg_speed >= def.min_speed_mps &&
         current_speed >= def.min_speed_mps;
}

bool is_recovery(const TrackWindow& window, const Eigen::Vector2d& reference, double tolerance) {
  const auto s = window.samples();
  if (s.empty()) return false;
  double peak = 0.0;
  for (const TrackSample& x : s) peak = std::max(peak, std::fabs(turning_angle(reference, x.velocity)));
  return std::fabs(turning_angle(reference, s.back().velocity)) < peak - tolerance;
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
    w.push(time, t.position, t.velocity, def.max_sample_gap_s);
    w.prune(time, def.window_s);
    updated_.push_back({&t, &w});
  }
  std::sort(skipped.begin() + static_cast<std::ptrdiff_t>(first_skipped), skipped.end());
  skipped.erase(std::unique(skipped.begin() + static_cast<std::ptrdiff_t>(first_skipped), skipped.end()),
                skipped.end());
  // Drop histories not refreshed within the window (people who left the view): bounded memory.
  std::erase_if(windows_, [&](const auto& kv) {
    return kv.second.empty() || time - kv.second.last_time() > def.window_s;
  });
  return updated_;
}

const TrackWindow* TrackHistories::find(int id) const {
  auto it = windows_.find(id);
  return it == windows_.end() ? nullptr : &it->second;
}

}  // namespace crowdsight::predictor
