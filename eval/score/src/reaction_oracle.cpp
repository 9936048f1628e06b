#include <crowdsight/eval/occupancy.hpp>
#include <crowdsight/eval/reaction_oracle.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace crowdsight::eval {

namespace {

/// A point inside a convex part: the centre of a box or circle, the vertex mean of a polygon.
Vec2 inner_point(const sim::ObstacleDef& shape) {
  if (shape.type != sim::ShapeType::Polygon || shape.vertices.empty()) return shape.center;
  Vec2 m = Vec2::Zero();
  for (const auto& v : shape.vertices) m += v;
  return m / static_cast<double>(shape.vertices.size());
}

void insert_sorted(std::vector<int>& v, int x) {
  if (const auto it = std::lower_bound(v.begin(), v.end(), x); it == v.end() || *it != x) v.insert(it, x);
}

}  // namespace

ReactionOracle::ReactionOracle(std::span<const sim::Obstacle> obstacles, const EvalDef& def,
                               const Def& oracle)
    : obstacles_(obstacles.begin(), obstacles.end()),
      def_(def),
      oracle_(oracle),
      contacts_(obstacles.size()),
      obstacle_reactions_(obstacles.size()),
      obstacle_witnesses_(obstacles.size()),
      obstacle_since_(obstacles.size(), -1.0) {
  if (oracle_.static_hold_s < 0.0) oracle_.static_hold_s = oracle_.window_s;
  // The reader's posterior over the entity's true place: u_k = (cos 2 pi k / K, sin 2 pi k / K).
  const int ring = oracle_.displacement_m > 0.0 ? std::max(oracle_.ring_directions, 0) : 0;
  for (int k = 0; k < ring; ++k) {
    const double a = 2.0 * std::numbers::pi * k / ring;
    ring_.push_back(oracle_.displacement_m * Vec2{std::cos(a), std::sin(a)});
  }
}

Vec2 ReactionOracle::offset(std::uint64_t id, double displacement) {
  if (displacement == 0.0) return Vec2::Zero();
  const double golden = std::numbers::pi * (3.0 - std::sqrt(5.0));
  const double a = std::remainder(static_cast<double>(id) * golden, 2.0 * std::numbers::pi);
  return displacement * Vec2{std::cos(a), std::sin(a)};
}

bool ReactionOracle::revealed_obstacle(std::size_t group) const {
  return oracle_.memory == Memory::Remember ? obstacle_since_[group] >= 0.0
                                            : !obstacle_reactions_[group].empty();
}

Vec2 ReactionOracle::contact(std::size_t group, const Vec2& witness) const {
  // The centre of the world-aligned def.cell cell inside a part of the group that is nearest to the witness.
  const double c = def_.cell;
  Vec2 best = obstacles_[group].bound_center;
  double best_d = 1e300;
  for (std::size_t j = group; j < obstacles_.size() && obstacles_[j].entity_id() == static_cast<int>(group);
       ++j) {
    const auto& o = obstacles_[j];
    const auto lo = [c](double v) { return static_cast<long>(std::floor(v / c)); };
    for (long iy = lo(o.bound_center.y() - o.bound_radius); iy <= lo(o.bound_center.y() + o.bound_radius);
         ++iy)
      for (long ix = lo(o.bound_center.x() - o.bound_radius); ix <= lo(o.bound_center.x() + o.bound_radius);
           ++ix) {
        const Vec2 q{(static_cast<double>(ix) + 0.5) * c, (static_cast<double>(iy) + 0.5) * c};
        const double d = (q - witness).squaredNorm();
        if (d < best_d && distance_to_obstacle(o.shape, q) <= 0.0) {
          best_d = d;
          best = q;
        }
      }
  }
  return best;
}

const std::vector<predictor::Prediction>& ReactionOracle::update(const sim::Frame& frame,
                                                                 std::span<const char> witnesses) {
  if (person_reactions_.size() < frame.people.size()) person_reactions_.resize(frame.people.size());
  const auto older = [&](double limit) {
    return [&frame, limit](const Reaction& r) { return !(frame.time - r.time < limit); };
  };
  for (auto& log : person_reactions_) std::erase_if(log, older(oracle_.window_s));
  for (auto& log : obstacle_reactions_) std::erase_if(log, older(oracle_.static_hold_s));
  if (oracle_.memory == Memory::Window)
    for (auto& list : contacts_)
      std::erase_if(list, [&](const Contact& k) { return !(frame.time - k.time < oracle_.static_hold_s); });
  // This frame's reactions of tracked people (eval/README.md 4's eligibility rule).
  for (std::size_t p = 0; p < frame.people.size(); ++p) {
    if (p >= frame.person_visible.size() || !frame.person_visible[p]) continue;
    const auto& ps = frame.people[p];
    if (!ps.reacting || (!witnesses.empty() && (p >= witnesses.size() || !witnesses[p]))) continue;
    const Reaction r{frame.time, static_cast<int>(p)};
    const int o = ps.reacting_to_obstacle;
    if (o >= 0 && static_cast<std::size_t>(o) < obstacles_.size()) {
      const auto& part = obstacles_[static_cast<std::size_t>(o)];
      if (is_scored_obstacle(part, def_)) {
        const auto g = static_cast<std::size_t>(part.entity_id());
        obstacle_reactions_[g].push_back(r);
        insert_sorted(obstacle_witnesses_[g], r.witness);
        if (obstacle_since_[g] < 0.0) obstacle_since_[g] = frame.time;
        if (oracle_.contact_radius_m > 0.0) {
          const Vec2 at = contact(g, ps.position);
          auto& list = contacts_[g];
          const auto same = std::find_if(list.begin(), list.end(), [&](const Contact& k) {
            return (k.point - at).norm() < 0.5 * def_.cell;
          });
          if (same == list.end())
            list.push_back({frame.time, at});
          else
            same->time = frame.time;
        }
      }
    }
    const int q = ps.reacting_to_person;
    if (q >= 0 && q != r.witness && static_cast<std::size_t>(q) < person_reactions_.size())
      person_reactions_[static_cast<std::size_t>(q)].push_back(r);
  }
  out_.clear();
  // One prediction per revealed entity: at it, cost 1, supported by the people who reacted to it.
  auto emit = [&](std::uint64_t id, const Vec2& mean, std::vector<int> supporters,
                  const std::vector<Reaction>& log, double since) {
    predictor::Prediction pr;
    pr.id = id;
    pr.mean = mean + offset(id, oracle_.displacement_m);
    pr.cov = Eigen::Matrix2d::Identity() * 1e-4;
    pr.shape = pr.cov;
    pr.timestamp = frame.time;
    pr.cost = 1.0;
    pr.supporting_tracks = std::move(supporters);
    pr.fused_count = std::max<int>(1, static_cast<int>(log.size()));
    pr.first_seen = since;
    pr.last_support = log.empty() ? since : log.back().time;
    out_.push_back(std::move(pr));
  };
  for (std::size_t k = 0; k < obstacle_reactions_.size(); ++k)
    if (revealed_obstacle(k))
      emit(2 * k + 1, inner_point(obstacles_[k].shape), obstacle_witnesses_[k], obstacle_reactions_[k],
           oracle_.memory == Memory::Remember ? obstacle_since_[k] : obstacle_reactions_[k].front().time);
  for (std::size_t k = 0; k < person_reactions_.size() && k < frame.people.size(); ++k) {
    const auto& log = person_reactions_[k];
    if (log.empty() || !frame.people[k].present) continue;
    std::vector<int> w;
    for (const auto& r : log) insert_sorted(w, r.witness);
    emit(2 * k + 2, frame.people[k].position, std::move(w), log, log.front().time);
  }
  return out_;
}

void ReactionOracle::scores(const predictor::CostmapDef& w, const sim::Frame& frame,
                            std::vector<std::uint8_t>& out) const {
  out.assign(static_cast<std::size_t>(w.width) * static_cast<std::size_t>(w.height), 0);
  const double c = w.resolution;
  // The reader's posterior over the entity's true place (Def::ring_directions): the K translations
  // off - ring_[k] (the constructor's); K = 0: the one translation off.
  const int ring = static_cast<int>(ring_.size());
  // `inside` is the undisplaced rule; the picture is translated by `off` (Def::displacement_m), or scored
  // 254 n / K for the n of the K ring translations under which the cell satisfies it (the max is kept).
  auto mark = [&](const Vec2& at, double radius, const Vec2& off, auto&& inside) {
    const auto [q0, q1, r0, r1] =
        window_cells(w, at + off, radius + (ring > 0 ? oracle_.displacement_m : 0.0));
    for (int r = r0; r <= r1; ++r)
      for (int q = q0; q <= q1; ++q) {
        const Vec2 p{w.origin_x + (q + 0.5) * c, w.origin_y + (r + 0.5) * c};
        int n = 0;
        if (ring == 0)
          n = inside(p - off) ? 1 : 0;
        else
          for (const Vec2& b : ring_) n += inside(p - off + b) ? 1 : 0;
        if (n == 0) continue;
        auto& cell = out[static_cast<std::size_t>(r) * static_cast<std::size_t>(w.width) +
                         static_cast<std::size_t>(q)];
        const auto v = static_cast<std::uint8_t>(ring == 0 ? 254 : std::lround(254.0 * n / ring));
        cell = std::max(cell, v);
      }
  };
  const double contact_r = oracle_.contact_radius_m;
  for (const auto& o : obstacles_) {
    const auto g = static_cast<std::size_t>(o.entity_id());
    if (!revealed_obstacle(g)) continue;
    const Vec2 off = offset(2 * g + 1, oracle_.displacement_m);
    if (contact_r <= 0.0) {
      mark(o.bound_center, o.bound_radius, off,
           [&](const Vec2& p) { return distance_to_obstacle(o.shape, p) <= 0.0; });
      continue;
    }
    for (const auto& k : contacts_[g])
      mark(k.point, contact_r, off, [&](const Vec2& p) {
        return (p - k.point).norm() <= contact_r && distance_to_obstacle(o.shape, p) <= 0.0;
      });
  }
  for (std::size_t k = 0; k < person_reactions_.size() && k < frame.people.size(); ++k) {
    const auto& ps = frame.people[k];
    if (person_reactions_[k].empty() || !ps.present) continue;
    mark(ps.position, def_.person_radius, offset(2 * k + 2, oracle_.displacement_m),
         [&](const Vec2& p) { return (p - ps.position).norm() <= def_.person_radius; });
  }
}

}  // namespace crowdsight::eval
