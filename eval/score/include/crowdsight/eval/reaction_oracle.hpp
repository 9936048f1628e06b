// The ceiling of people-as-sensors (`reaction_oracle`, eval/README.md section 10): every hidden entity a
// tracked person is swerving from, read from the simulator's reaction labels and drawn exactly where it
// is. Not a method: it bounds what any predictor that reads swerves could tell the robot.
#pragma once

#include <crowdsight/eval/ground_truth.hpp>
#include <crowdsight/predictor/costmap.hpp>
#include <crowdsight/predictor/types.hpp>

#include <cstdint>
#include <span>
#include <vector>

namespace crowdsight::eval {

class ReactionOracle {
 public:
  /// What the oracle remembers of a revealed static obstacle. None: not an oracle (batch::Variant).
  enum class Memory : std::uint8_t { None, Remember, Window };

  /// `window_s`: how long after a tracked person's reaction its cause counts as revealed (the predictor's
  /// dynamic window). Remember: a revealed static obstacle stays revealed to the end; Window: only while a
  /// reaction to it is < `static_hold_s` old (default, < 0: window_s, like a person). Obstacles are the
  /// episode's (World::obstacles()); boundary walls follow `def`.
  ReactionOracle(std::span<const sim::Obstacle> obstacles, const EvalDef& def, double window_s,
                 Memory memory = Memory::Remember, double static_hold_s = -1.0);

  /// Reads this frame's reactions (frames in time order) and returns one prediction per revealed entity:
  /// static obstacles from their first reveal on, people while a reaction to them is < window_s old.
  /// `witnesses` (indexed by person id; empty = everyone): only the reactions of people marked non-zero
  /// count — e.g. the people a predictor made estimates from (tools/diag/diag_ceiling.cpp).
  const std::vector<predictor::Prediction>& update(const sim::Frame& frame,
                                                   std::span<const char> witnesses = {});

  /// 254 on every cell of `window` (row-major) whose centre is inside a revealed obstacle or within
  /// def.person_radius of a revealed person at `frame` (the frame of the last update), else 0.
  void scores(const predictor::CostmapDef& window, const sim::Frame& frame,
              std::vector<std::uint8_t>& out) const;

 private:
  std::vector<sim::Obstacle> obstacles_;
  EvalDef def_;
  double window_s_;
  double static_hold_s_;
  struct Reaction {
    double time;
    int witness;
  };
  /// Per obstacle group id (entity_id()): its tracked reactions < window_s old, the people who ever reacted
  /// to it (sorted) and when it was first revealed (< 0: never).
  std::vector<std::vector<Reaction>> obstacle_reactions_;
  std::vector<std::vector<int>> obstacle_witnesses_;
  std::vector<double> obstacle_since_;
  bool revealed_obstacle(std::size_t group) const;
  std::vector<std::vector<Reaction>> person_reactions_;  ///< per person: tracked reactions < window_s old
  Memory memory_;
  std::vector<predictor::Prediction> out_;
};

}  // namespace crowdsight::eval
