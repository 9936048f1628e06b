#include <crowdsight/eval/classify.hpp>
#include <crowdsight/eval/occupancy.hpp>
#include <crowdsight/eval/shadow.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace crowdsight::eval {

void OccupancyCounts::merge(const OccupancyCounts& o) {
  if (n.size() < o.n.size()) n.resize(o.n.size());
  for (std::size_t b = 0; b < o.n.size(); ++b)
    for (int t = 0; t < kTruthCount; ++t)
      for (int s = 0; s < kScoreLevels; ++s) n[b][t][s] += o.n[b][t][s];
}

namespace {

struct Levels {
  std::array<double, kScoreLevels> pos{}, neg{};
  double P = 0, N = 0;
};

Levels levels(const OccupancyCounts& c, OccupancySplit split, int band) {
  Levels l;
  for (int b = 0; b < c.bands(); ++b) {
    if (band >= 0 && b != band) continue;
    const auto& row = c.n[static_cast<std::size_t>(b)];
    for (int s = 0; s < kScoreLevels; ++s) {
      double p = 0;
      if (split != OccupancySplit::People) p += static_cast<double>(row[1][s]);
      if (split != OccupancySplit::Static) p += static_cast<double>(row[2][s]);
      l.pos[s] += p;
      l.neg[s] += static_cast<double>(row[0][s]);
    }
  }
  for (int s = 0; s < kScoreLevels; ++s) {
    l.P += l.pos[s];
    l.N += l.neg[s];
  }
  return l;
}

}  // namespace

OccupancyMetrics occupancy_metrics(const OccupancyCounts& c, OccupancySplit split, int band, double cell,
                                   std::int64_t frames, int threshold) {
  const Levels l = levels(c, split, band);
  OccupancyMetrics m;
  m.positives = static_cast<std::int64_t>(l.P);
  m.negatives = static_cast<std::int64_t>(l.N);
  double tp = 0, fp = 0, ap = 0;
  for (int t = kScoreLevels - 1; t >= 0; --t) {
    tp += l.pos[t];
    fp += l.neg[t];
    if (l.pos[t] > 0) ap += l.pos[t] / l.P * tp / (tp + fp);
    if (t == threshold) {
      if (tp + fp > 0) m.precision = tp / (tp + fp);
      if (l.P > 0) m.recall = tp / l.P;
      m.false_alarm_m2 = frames > 0 ? fp * cell * cell / static_cast<double>(frames) : 0.0;
    }
  }
  if (l.P > 0) m.ap = ap;
  if (l.P > 0 && l.N > 0) {
    double below = 0, auc = 0;
    for (int s = 0; s < kScoreLevels; ++s) {
      auc += l.pos[s] * (below + 0.5 * l.neg[s]);
      below += l.neg[s];
    }
    m.auroc = auc / (l.P * l.N);
  }
  if (l.P + l.N > 0) {
    double b = 0;
    for (int s = 0; s < kScoreLevels; ++s) {
      const double v = s / 254.0;
      b += l.pos[s] * (v - 1) * (v - 1) + l.neg[s] * v * v;
    }
    m.brier = b / (l.P + l.N);
  }
  return m;
}

OccupancyMetrics prior_metrics(const OccupancyCounts& c, OccupancySplit split, int band, double cell,
                               std::int64_t frames) {
  const Levels l = levels(c, split, band);
  OccupancyMetrics m;
  m.positives = static_cast<std::int64_t>(l.P);
  m.negatives = static_cast<std::int64_t>(l.N);
  if (l.P + l.N <= 0) return m;
  const double p = l.P / (l.P + l.N);
  if (l.P > 0) m.ap = p;
  if (l.P > 0 && l.N > 0) m.auroc = 0.5;
  m.brier = p * (1 - p);
  if (std::lround(p * 254.0) >= kOccupancyThreshold) {
    m.precision = p;
    m.recall = 1.0;
    m.false_alarm_m2 = frames > 0 ? l.N * cell * cell / static_cast<double>(frames) : 0.0;
  } else if (l.P > 0) {
    m.recall = 0.0;
  }
  return m;
}

double false_alarm_area(const OccupancyCounts& c, int t, double cell, std::int64_t frames) {
  if (frames <= 0) return 0.0;
  double fp = 0;
  for (const auto& row : c.n)
    for (int s = std::max(t, 0); s < kScoreLevels; ++s) fp += static_cast<double>(row[0][s]);
  return fp * cell * cell / static_cast<double>(frames);
}

int matched_threshold(const OccupancyCounts& c, double budget_m2, double cell, std::int64_t frames) {
  if (frames <= 0) return 1;
  std::array<double, kScoreLevels + 1> fp{};  // fp[t] = free cells with score >= t
  for (int s = kScoreLevels - 1; s >= 0; --s) {
    fp[s] = fp[s + 1];
    for (const auto& row : c.n) fp[s] += static_cast<double>(row[0][s]);
  }
  const double scale = cell * cell / static_cast<double>(frames);
  for (int t = 1; t < kScoreLevels; ++t)
    if (fp[t] * scale <= budget_m2 * (1 + 1e-12)) return t;
  return kScoreLevels;
}

MatchedPoint matched_point(const OccupancyCounts& c, double budget_m2, double cell, std::int64_t frames) {
  MatchedPoint m;
  m.threshold = matched_threshold(c, budget_m2, cell, frames);
  if (frames <= 0 || m.threshold <= 1) return m;
  const double fa_lo = false_alarm_area(c, m.threshold, cell, frames);  // 0 at t = 255
  const double fa_hi = false_alarm_area(c, m.threshold - 1, cell, frames);
  if (fa_hi > fa_lo) m.mix = std::clamp((budget_m2 - fa_lo) / (fa_hi - fa_lo), 0.0, 1.0);
  if (m.mix >= 1.0) m.mix = 0.0;  // FA(t - 1) within the budget cannot happen (t is the smallest); guard
  return m;
}

std::optional<double> matched_recall(std::span<const std::uint8_t> peaks, std::span<const char> include,
                                     const MatchedPoint& point) {
  double n = 0, hit = 0;
  for (std::size_t i = 0; i < peaks.size(); ++i) {
    if (!include.empty() && !include[i]) continue;
    n += 1;
    if (peaks[i] >= point.threshold)
      hit += 1;
    else if (peaks[i] == point.threshold - 1)
      hit += point.mix;
  }
  if (n <= 0) return std::nullopt;
  return hit / n;
}

void combine_scores(std::span<const std::uint8_t> a, std::span<const std::uint8_t> b,
                    std::vector<std::uint8_t>& out) {
  if (a.size() != b.size())
    throw std::invalid_argument("combine_scores: the two score windows differ in size");
  out.resize(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) out[i] = std::max(a[i], b[i]);
}

// ---- HiddenGrid ------------------------------------------------------------------------------

HiddenGrid::HiddenGrid(const EvalDef& def) : def_(def) {
  window_.resolution = def.cell;
  window_.fill = predictor::kCostFree;
}

std::array<int, 4> window_cells(const predictor::CostmapDef& w, const Vec2& centre, double radius) {
  const double c = w.resolution;
  auto cell = [c](double v, double origin) { return static_cast<int>(std::floor((v - origin) / c)); };
  return {std::max(0, cell(centre.x() - radius, w.origin_x)),
          std::min(w.width - 1, cell(centre.x() + radius, w.origin_x)),
          std::max(0, cell(centre.y() - radius, w.origin_y)),
          std::min(w.height - 1, cell(centre.y() + radius, w.origin_y))};
}

void HiddenGrid::build(const sim::Frame& frame, std::span<const sim::Obstacle> obstacles) {
  const double c = def_.cell, R = def_.max_range;
  const double rx = frame.robot.x, ry = frame.robot.y;
  const double i0 = std::floor((rx - R) / c), i1 = std::floor((rx + R) / c);
  const double j0 = std::floor((ry - R) / c), j1 = std::floor((ry + R) / c);
  window_.origin_x = i0 * c;
  window_.origin_y = j0 * c;
  window_.width = static_cast<int>(i1 - i0) + 1;
  window_.height = static_cast<int>(j1 - j0) + 1;
  const int W = window_.width, H = window_.height;
  const auto& scan = frame.lidar.scan;

  // Geometry of every in-range window cell: distance, band and ray; cached for a fixed robot.
  const std::array<double, 8> key{rx,
                                  ry,
                                  frame.robot.yaw,
                                  scan.angle_min,
                                  scan.angle_increment,
                                  static_cast<double>(scan.ranges.size()),
                                  scan.range_max,
                                  static_cast<double>(W * 65536 + H)};
  if (key != geo_key_ || geo_.empty()) {
    geo_key_ = key;
    geo_.clear();
    for (int r = 0; r < H; ++r)
      for (int q = 0; q < W; ++q) {
        const Vec2 p{window_.origin_x + (q + 0.5) * c, window_.origin_y + (r + 0.5) * c};
        const double d = std::hypot(p.x() - rx, p.y() - ry);
        if (d > R) continue;
        Geo g;
        g.index = r * W + q;
        g.distance = static_cast<float>(d);
        g.band = static_cast<std::uint8_t>(band_of(d, def_));
        g.ray = d == 0.0 ? -2 : ray_through(frame.robot, scan, p);
        geo_.push_back(g);
      }
  }

  // Truth over the window: static first, then people.
  truth_.assign(static_cast<std::size_t>(W) * static_cast<std::size_t>(H), CellTruth::Free);
  auto mark = [&](Vec2 centre, double radius, CellTruth t, auto&& inside) {
    const auto [q0, q1, r0, r1] = window_cells(window_, centre, radius);
    for (int r = r0; r <= r1; ++r)
      for (int q = q0; q <= q1; ++q) {
        auto& cell = truth_[static_cast<std::size_t>(r * W + q)];
        if (cell != CellTruth::Free) continue;
        const Vec2 p{window_.origin_x + (q + 0.5) * c, window_.origin_y + (r + 0.5) * c};
        if (inside(p)) cell = t;
      }
  };
  // Cells inside an entity the LiDAR sees this frame are known, not hidden: they are left out. A map
  // object in convex parts (sim::ObstacleDef::group) is one entity: seen when any part is.
  const auto known = static_cast<CellTruth>(kTruthCount);
  for (const auto& o : obstacles) {
    if (!is_scored_obstacle(o, def_)) continue;
    if ((o.bound_center - Vec2(rx, ry)).norm() > R + o.bound_radius + c) continue;
    const auto ent = static_cast<std::size_t>(o.entity_id());
    const bool seen = ent < frame.obstacle_seen.size() && frame.obstacle_seen[ent];
    mark(o.bound_center, o.bound_radius, seen ? known : CellTruth::Static,
         [&](const Vec2& p) { return distance_to_obstacle(o.shape, p) <= 0.0; });
  }
  for (std::size_t i = 0; i < frame.people.size(); ++i) {
    const auto& ps = frame.people[i];
    if (!ps.present) continue;
    const double pr = def_.person_radius;
    const bool seen = i < frame.person_visible.size() && frame.person_visible[i];
    mark(ps.position, pr, seen ? known : CellTruth::Person,
         [&](const Vec2& p) { return (p - ps.position).norm() <= pr; });
  }

  cells_.clear();
  evaluated_.assign(truth_.size(), 0);
  for (const auto& g : geo_) {
    bool hidden = g.ray != -2;  // -2: the robot's own cell centre, visible
    if (g.ray >= 0) {
      const double r = scan.ranges[static_cast<std::size_t>(g.ray)];
      hidden = !std::isfinite(r) || (r < scan.range_max && g.distance > r);
    }
    const CellTruth t = truth_[static_cast<std::size_t>(g.index)];
    if (!hidden || t == known) continue;
    cells_.push_back({g.index, t, g.band});
    evaluated_[static_cast<std::size_t>(g.index)] = 1;
  }
}

void HiddenGrid::accumulate(std::span<const std::uint8_t> scores, OccupancyCounts& out) const {
  for (const auto& c : cells_) {
    const std::uint8_t s =
        std::min<std::uint8_t>(scores[static_cast<std::size_t>(c.index)], kScoreLevels - 1);
    ++out.n[c.band][static_cast<std::size_t>(c.truth)][s];
  }
}

const PersonScores* find_person(std::span<const PersonScores> own, int person) {
  for (const auto& p : own)
    if (p.person == person) return &p;
  return nullptr;
}

std::vector<int> hidden_people(const sim::Frame& frame, double reach) {
  std::vector<int> ids;
  const Vec2 robot{frame.robot.x, frame.robot.y};
  for (std::size_t i = 0; i < frame.people.size(); ++i) {
    const int id = static_cast<int>(i);
    const auto& ps = frame.people[i];
    if (ps.present && entity_hidden(frame, {EntityKind::Person, id}) &&
        (reach <= 0.0 || (ps.position - robot).norm() <= reach))
      ids.push_back(id);
  }
  return ids;
}

void own_excluded_costmaps(std::span<const predictor::Prediction> drawn, const predictor::CostmapDef& style,
                           std::span<const int> people, std::vector<PersonScores>& out) {
  out.clear();
  thread_local std::vector<predictor::Prediction> others;
  thread_local predictor::Costmap without;
  for (const int id : people) {
    others.clear();
    for (const auto& p : drawn)
      if (std::find(p.supporting_tracks.begin(), p.supporting_tracks.end(), id) == p.supporting_tracks.end())
        others.push_back(p);
    if (others.size() == drawn.size()) continue;  // no obstacle of theirs: their cells keep the score
    predictor::rasterize_into(others, style, without);
    out.push_back({.person = id, .scores = without.cells});
  }
}

void HiddenGrid::exclude_own(std::span<const std::uint8_t> scores, const sim::Frame& frame,
                             std::span<const PersonScores> own, std::vector<std::uint8_t>& out) const {
  out.assign(scores.begin(), scores.end());
  if (own.empty()) return;
  const double c = def_.cell, pr = def_.person_radius;
  const int W = window_.width;
  for (const auto& o : own) {
    if (o.person < 0 || static_cast<std::size_t>(o.person) >= frame.people.size()) continue;
    const auto& ps = frame.people[static_cast<std::size_t>(o.person)];
    if (!ps.present) continue;
    const auto [q0, q1, r0, r1] = window_cells(window_, ps.position, pr);
    for (int r = r0; r <= r1; ++r)
      for (int q = q0; q <= q1; ++q) {
        const auto i = static_cast<std::size_t>(r * W + q);
        if (!evaluated_[i] || truth_[i] != CellTruth::Person) continue;
        const Vec2 p{window_.origin_x + (q + 0.5) * c, window_.origin_y + (r + 0.5) * c};
        if ((p - ps.position).norm() > pr) continue;
        // Max over every present person whose disc holds the centre (each at their own-excluded score).
        std::uint8_t best = 0;
        for (std::size_t k = 0; k < frame.people.size(); ++k) {
          const auto& pk = frame.people[k];
          if (!pk.present || (p - pk.position).norm() > pr) continue;
          const PersonScores* e = find_person(own, static_cast<int>(k));
          best = std::max(best, e ? e->scores[i] : scores[i]);
        }
        out[i] = best;
      }
  }
}

std::uint8_t HiddenGrid::peak(std::span<const std::uint8_t> scores, const sim::Frame& frame,
                              std::span<const sim::Obstacle> obstacles, EntityRef e) const {
  const double c = def_.cell;
  const int W = window_.width;
  std::uint8_t best = 0;
  // Max score over cells whose centre is within correct_radius of the shape `near` tests, inside the
  // box around a circle that encloses it.
  auto scan = [&](Vec2 centre, double radius, auto&& near) {
    radius += def_.correct_radius;
    const auto [q0, q1, r0, r1] = window_cells(window_, centre, radius);
    for (int r = r0; r <= r1; ++r)
      for (int q = q0; q <= q1; ++q) {
        const auto i = static_cast<std::size_t>(r * W + q);
        const std::uint8_t s = scores[i];
        if (s <= best || !evaluated_[i]) continue;
        const Vec2 p{window_.origin_x + (q + 0.5) * c, window_.origin_y + (r + 0.5) * c};
        if (near(p)) best = s;
      }
  };
  if (e.kind == EntityKind::Obstacle) {
    // Every part of the entity (consecutive, sim::Obstacle::entity_id): the entity's distance is the
    // nearest part's, so the union of the parts' neighbourhoods is the entity's.
    for (auto j = static_cast<std::size_t>(e.id); j < obstacles.size() && obstacles[j].entity_id() == e.id;
         ++j) {
      const auto& o = obstacles[j];
      scan(o.bound_center, o.bound_radius,
           [&](const Vec2& p) { return distance_to_obstacle(o.shape, p) <= def_.correct_radius; });
    }
  } else {
    scan(frame.people[static_cast<std::size_t>(e.id)].position, def_.person_radius, [&](const Vec2& p) {
      return distance_to_entity(frame, obstacles, e, p, def_) <= def_.correct_radius;
    });
  }
  return std::min<std::uint8_t>(best, kScoreLevels - 1);
}

}  // namespace crowdsight::eval
