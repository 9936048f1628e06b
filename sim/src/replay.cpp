#include "replay.hpp"

#include "geometry.hpp"

#include <crowdsight/sim/dataset.hpp>

#include <cmath>

namespace crowdsight::sim::detail {

void Replay::init(const Scenario& s, std::size_t first_id) {
  tracks_ = s.recorded;
  first_ = first_id;
  label_ = s.dataset.label_reactions;
  turn_rate_ = s.dataset.reaction_turn_rate;
  reaction_distance_ = s.dataset.reaction_distance;
  cos_half_fov_ = std::cos(0.5 * s.walker.reaction_fov);
  robot_ = {s.robot.x, s.robot.y};
  robot_radius_ = s.robot.radius;
}

std::vector<PersonState> Replay::initial_states() const {
  std::vector<PersonState> out;
  for (std::size_t k = 0; k < tracks_.size(); ++k) {
    const auto& tr = tracks_[k];
    PersonState p;
    p.id = static_cast<int>(first_ + k);
    p.radius = tr.radius;
    double len = 0.0;
    for (std::size_t i = 1; i < tr.samples.size(); ++i)
      len += (tr.samples[i].position - tr.samples[i - 1].position).norm();
    const double span = tr.samples.back().t - tr.samples.front().t;
    p.preferred_speed = span > 0 ? len / span : 0.0;  // mean speed along the track
    p.goal = tr.samples.back().position;
    p.position = position_at(k, 0.0, &p.present);
    out.push_back(p);
  }
  return out;
}

Vec2 Replay::position_at(std::size_t k, double t, bool* present) const {
  Vec2 pos, vel;
  const bool in = sample_track(tracks_[k], t, pos, vel);
  if (present) *present = in;
  return in ? pos : parked_position(static_cast<int>(first_ + k));
}

void Replay::update(double t, std::vector<PersonState>& people,
                    const std::vector<Obstacle>& obstacles) const {
  for (std::size_t k = 0; k < tracks_.size(); ++k) {
    PersonState& p = people[first_ + k];
    Vec2 pos, vel;
    p.present = sample_track(tracks_[k], t, pos, vel);
    p.position = p.present ? pos : parked_position(p.id);
    p.velocity = p.present ? vel : Vec2::Zero();
    p.reacting = false;
    p.reacting_to_obstacle = -1;
    p.reacting_to_person = -1;
  }
  if (!label_) return;
  constexpr double kHalfWindow = 0.4;  // s: one ewap annotation step either side
  for (std::size_t k = 0; k < tracks_.size(); ++k) {
    PersonState& p = people[first_ + k];
    if (!p.present) continue;
    Vec2 x0, v0, x1, v1;
    if (!sample_track(tracks_[k], std::max(t - kHalfWindow, tracks_[k].samples.front().t), x0, v0) ||
        !sample_track(tracks_[k], std::min(t + kHalfWindow, tracks_[k].samples.back().t), x1, v1))
      continue;
    const double s0 = v0.norm(), s1 = v1.norm();
    if (s0 < 0.2 || s1 < 0.2 || p.velocity.norm() < 0.2) continue;
    const double turn = std::atan2(v0.x() * v1.y() - v0.y() * v1.x(), v0.dot(v1));
    if (std::fabs(turn) < turn_rate_ * 2.0 * kHalfWindow) continue;
    const Vec2 heading = p.velocity.normalized();
    double best = 1e300;
    auto consider = [&](const Vec2& surface, int obstacle, int person) {
      const Vec2 d = surface - p.position;
      const double n = d.norm();
      if (n > reaction_distance_ || n >= best) return;
      if (n > 1e-9 && d.dot(heading) < cos_half_fov_ * n) return;
      best = n;
      p.reacting_to_obstacle = obstacle;
      p.reacting_to_person = person;
    };
    for (const auto& o : obstacles) {
      if ((o.bound_center - p.position).norm() > reaction_distance_ + o.bound_radius) continue;
      Vec2 surface = o.bound_center;
      surface_distance(o.shape, o.outline, p.position, &surface);
      consider(surface, o.id, -1);
    }
    for (const auto& q : people) {
      if (q.id == p.id || !q.present) continue;
      const Vec2 d = p.position - q.position;
      const double n = d.norm();
      if (n < 1e-9 || n > reaction_distance_ + q.radius) continue;
      consider(q.position + d * (q.radius / n), -1, q.id);
    }
    if (const double n = (p.position - robot_).norm(); n > 1e-9 && n < reaction_distance_ + robot_radius_)
      consider(robot_ + (p.position - robot_) * (robot_radius_ / n), -1, -1);
    p.reacting = best < 1e300;
  }
}

}  // namespace crowdsight::sim::detail
