// Recorded (real) people in the World: kinematic discs that follow their tracks, interpolated to
// the physics rate, present from their first sample to their last. Private to sim/.
#pragma once

#include <crowdsight/sim/world.hpp>

#include <cstddef>
#include <vector>

namespace crowdsight::sim::detail {

/// Where an absent replayed person is parked: far outside any LiDAR range and world.
inline Vec2 parked_position(int id) {
  return {1.0e6 + 10.0 * id, 1.0e6};
}

class Replay {
 public:
  /// Takes Scenario::recorded; replayed people get ids first_id, first_id + 1, ...
  void init(const Scenario& scenario, std::size_t first_id);
  std::size_t size() const { return tracks_.size(); }
  std::size_t first() const { return first_; }
  /// Initial states (at t = 0) to append to World's people.
  std::vector<PersonState> initial_states() const;
  /// Position a replayed person will have at time t (parked when absent).
  Vec2 position_at(std::size_t k, double t, bool* present = nullptr) const;
  /// Set the replayed people's states at time t and, if DatasetDef::label_reactions, the reaction
  /// label: turning faster than DatasetDef::reaction_turn_rate with an obstacle or present person's
  /// surface within DatasetDef::reaction_distance inside the walker.reaction_fov cone ahead (the
  /// nearest one is the cause). `people` is the World's full list.
  void update(double t, std::vector<PersonState>& people, const std::vector<Obstacle>& obstacles) const;

 private:
  std::vector<RecordedTrack> tracks_;
  std::size_t first_ = 0;
  bool label_ = true;
  double turn_rate_ = 0.5;
  double reaction_distance_ = 1.0;
  double cos_half_fov_ = 0.5;
  double robot_radius_ = 0.25;
  Vec2 robot_ = Vec2::Zero();
};

}  // namespace crowdsight::sim::detail
