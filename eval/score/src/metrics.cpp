#include <crowdsight/eval/metrics.hpp>

#include <algorithm>
#include <cmath>

namespace crowdsight::eval {

void TableCounts::add(const Score& s, Reading r) {
  const auto b = static_cast<std::size_t>(std::clamp(s.band, 0, bands()));
  const auto c = static_cast<std::size_t>(s.in(r));
  ++counts[b][c];
  if (s.band < bands()) error_sum[c] += s.error;
}

std::int64_t TableCounts::band_total_paper(int band) const {
  return band_total(band) - counts[static_cast<std::size_t>(band)][static_cast<std::size_t>(PredClass::Self)];
}

std::optional<double> TableCounts::pct_paper(int band, PredClass c) const {
  const auto n = band_total_paper(band);
  if (n == 0 || c == PredClass::Self) return std::nullopt;
  return 100.0 * static_cast<double>(counts[static_cast<std::size_t>(band)][static_cast<std::size_t>(c)]) /
         static_cast<double>(n);
}

std::optional<double> TableCounts::overall_pct_paper(PredClass c) const {
  const auto n = in_range_paper();
  if (n == 0 || c == PredClass::Self) return std::nullopt;
  return 100.0 * static_cast<double>(in_range_class(c)) / static_cast<double>(n);
}

void TableCounts::merge(const TableCounts& o) {
  for (std::size_t b = 0; b < counts.size() && b < o.counts.size(); ++b)
    for (int c = 0; c < kClassCount; ++c) counts[b][c] += o.counts[b][c];
  for (int c = 0; c < kClassCount; ++c) error_sum[c] += o.error_sum[c];
}

std::int64_t TableCounts::band_total(int band) const {
  std::int64_t n = 0;
  for (auto v : counts[static_cast<std::size_t>(band)]) n += v;
  return n;
}

std::int64_t TableCounts::in_range() const {
  std::int64_t n = 0;
  for (int b = 0; b < bands(); ++b) n += band_total(b);
  return n;
}

std::int64_t TableCounts::in_range_class(PredClass c) const {
  std::int64_t n = 0;
  for (int b = 0; b < bands(); ++b) n += counts[static_cast<std::size_t>(b)][static_cast<std::size_t>(c)];
  return n;
}

std::optional<double> TableCounts::pct(int band, PredClass c) const {
  const auto n = band_total(band);
  if (n == 0) return std::nullopt;
  return 100.0 * static_cast<double>(counts[static_cast<std::size_t>(band)][static_cast<std::size_t>(c)]) /
         static_cast<double>(n);
}

std::optional<double> TableCounts::overall_pct(PredClass c) const {
  const auto n = in_range();
  if (n == 0) return std::nullopt;
  return 100.0 * static_cast<double>(in_range_class(c)) / static_cast<double>(n);
}

std::optional<double> TableCounts::mean_error(PredClass c) const {
  const auto n = in_range_class(c);
  if (n == 0) return std::nullopt;
  return error_sum[static_cast<std::size_t>(c)] / static_cast<double>(n);
}

void RecallStats::merge(const RecallStats& o) {
  eligible += o.eligible;
  recalled += o.recalled;
  censored += o.censored;
  eligible_obstacles += o.eligible_obstacles;
  recalled_obstacles += o.recalled_obstacles;
  lead_times.insert(lead_times.end(), o.lead_times.begin(), o.lead_times.end());
  intervals.insert(intervals.end(), o.intervals.begin(), o.intervals.end());
}

std::optional<double> RecallStats::recall() const {
  if (eligible == 0) return std::nullopt;
  return static_cast<double>(recalled) / static_cast<double>(eligible);
}

std::optional<double> RecallStats::recall_obstacles() const {
  if (eligible_obstacles == 0) return std::nullopt;
  return static_cast<double>(recalled_obstacles) / static_cast<double>(eligible_obstacles);
}

std::optional<double> RecallStats::recall_people() const {
  const auto e = eligible - eligible_obstacles;
  if (e == 0) return std::nullopt;
  return static_cast<double>(recalled - recalled_obstacles) / static_cast<double>(e);
}

void VariantStats::merge(const VariantStats& o) {
  for (int m = 0; m < 2; ++m) {
    table[m].merge(o.table[m]);
    table_location[m].merge(o.table_location[m]);
  }
  recall.merge(o.recall);
  occupancy.merge(o.occupancy);
}

std::optional<double> quantile(std::vector<double> v, double q) {
  if (v.empty()) return std::nullopt;
  std::sort(v.begin(), v.end());
  const double pos = std::clamp(q, 0.0, 1.0) * static_cast<double>(v.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(pos));
  const auto hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (pos - static_cast<double>(lo)) * (v[hi] - v[lo]);
}

HiddenRecallTracker::HiddenRecallTracker(std::span<const sim::Obstacle> obstacles, const EvalDef& def)
    : obstacles_(obstacles.begin(), obstacles.end()), def_(def), obstacle_iv_(obstacles.size()) {}

void HiddenRecallTracker::close(Interval& iv, bool sighted, double time, bool obstacle) {
  if (iv.eligible) {
    HiddenInterval h;
    h.obstacle = obstacle;
    h.sighted = sighted;
    h.start = iv.start;
    h.end = sighted ? time : iv.last;
    h.t_first = iv.predicted ? iv.t_first : -1.0;
    h.peak = iv.peak;
    stats_.intervals.push_back(h);
    ++stats_.eligible;
    if (obstacle) ++stats_.eligible_obstacles;
    if (iv.predicted) {
      ++stats_.recalled;
      if (obstacle) ++stats_.recalled_obstacles;
      if (sighted)
        stats_.lead_times.push_back(time - iv.t_first);
      else
        ++stats_.censored;
    }
  }
  const bool seen = iv.ever_seen || sighted;
  iv = Interval{};
  iv.ever_seen = seen;
}

void HiddenRecallTracker::step(Interval& iv, EntityRef e, const sim::Frame& frame,
                               std::span<const predictor::Prediction> preds, const HiddenGrid* grid,
                               std::span<const std::uint8_t> scores, std::span<const PersonScores> own) {
  const Vec2 robot{frame.robot.x, frame.robot.y};
  const bool hidden = entity_hidden(frame, e);
  if (e.kind == EntityKind::Obstacle && iv.ever_seen) return;  // static: once seen, known
  const bool in_range = distance_to_entity(frame, obstacles_, e, robot, def_) <= def_.max_range;
  if (!hidden && e.kind == EntityKind::Obstacle) iv.ever_seen = true;
  if (!(hidden && in_range)) {
    if (iv.open) close(iv, !hidden, frame.time, e.kind == EntityKind::Obstacle);
    return;
  }
  if (!iv.open) iv.start = frame.time;
  iv.open = true;
  iv.last = frame.time;
  if (grid && !scores.empty()) {
    const PersonScores* mine = e.kind == EntityKind::Person ? find_person(own, e.id) : nullptr;
    iv.peak = std::max(iv.peak, grid->peak(mine ? std::span<const std::uint8_t>(mine->scores) : scores, frame,
                                           obstacles_, e));
  }
  if (!iv.eligible) {
    for (std::size_t p = 0; p < frame.people.size(); ++p) {
      if (static_cast<int>(p) == e.id && e.kind == EntityKind::Person) continue;
      if (p >= frame.person_visible.size() || !frame.person_visible[p]) continue;
      const auto& ps = frame.people[p];
      if (!ps.reacting) continue;
      int target = e.kind == EntityKind::Obstacle ? ps.reacting_to_obstacle : ps.reacting_to_person;
      if (e.kind == EntityKind::Obstacle && target >= 0 &&
          static_cast<std::size_t>(target) < obstacles_.size())
        target = obstacles_[static_cast<std::size_t>(target)].entity_id();  // the part's whole obstacle
      if (target == e.id) {
        iv.eligible = true;
        break;
      }
    }
  }
  if (!iv.predicted) {
    for (const auto& pr : preds) {
      // A person is not recalled by a prediction their own swerve supports (section 4, like Self).
      if (e.kind == EntityKind::Person && std::find(pr.supporting_tracks.begin(), pr.supporting_tracks.end(),
                                                    e.id) != pr.supporting_tracks.end())
        continue;
      if (distance_to_entity(frame, obstacles_, e, pr.mean, def_) <= def_.correct_radius) {
        iv.predicted = true;
        iv.t_first = frame.time;
        break;
      }
    }
  }
}

void HiddenRecallTracker::observe(const sim::Frame& frame, std::span<const predictor::Prediction> predictions,
                                  const HiddenGrid* grid, std::span<const std::uint8_t> scores,
                                  std::span<const PersonScores> own) {
  if (person_iv_.size() < frame.people.size()) person_iv_.resize(frame.people.size());
  for (std::size_t i = 0; i < obstacle_iv_.size(); ++i) {
    if (!is_scored_obstacle(obstacles_[i], def_) || obstacles_[i].entity_id() != obstacles_[i].id) continue;
    step(obstacle_iv_[i], {EntityKind::Obstacle, static_cast<int>(i)}, frame, predictions, grid, scores, own);
  }
  for (std::size_t i = 0; i < frame.people.size(); ++i)
    step(person_iv_[i], {EntityKind::Person, static_cast<int>(i)}, frame, predictions, grid, scores, own);
}

void HiddenRecallTracker::finish() {
  for (auto& iv : obstacle_iv_)
    if (iv.open) close(iv, false, 0.0, true);
  for (auto& iv : person_iv_)
    if (iv.open) close(iv, false, 0.0, false);
}

}  // namespace crowdsight::eval
