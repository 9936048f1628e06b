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

  struct Def {
    double window_s = 1.0;  ///< s, how long after a tracked person's reaction its cause counts as revealed
    Memory memory = Memory::Remember;  ///< Remember: a revealed static obstacle stays revealed to the end;
                                       ///< Window: only while a reaction to it is < static_hold_s old
    double static_hold_s = -1.0;       ///< s, Window's hold for static obstacles (< 0: window_s, like people)
    /// m, 0: a revealed obstacle is drawn whole; > 0: only its cells within this distance of a contact —
    /// the obstacle cell nearest to a witness at a reaction (held like the reaction) — the part of it a
    /// point prediction within this distance of its surface could claim (crowdsight-diag-ceiling).
    double contact_radius_m = 0.0;
    /// m, 0: drawn where it is; > 0: every revealed entity's picture (and prediction mean) translated by
    /// this distance, in a direction fixed per entity (offset()) — what a given placement error costs
    /// (crowdsight-diag-ceiling). The batch never sets it.
    double displacement_m = 0.0;
    /// With displacement_m > 0: 0 = the displaced picture at 254; K > 0 = what a reader that knows its
    /// error is displacement_m but not its direction would draw: each cell scored 254 n / K (rounded), n of
    /// the K translations offset() - displacement_m (cos 2 pi k / K, sin 2 pi k / K) under which it satisfies
    /// the undisplaced rule (the max over an entity's parts and contacts, and over entities).
    int ring_directions = 0;
  };

  /// The translation of the entity whose prediction id is `id` (2k + 1: obstacle group k, 2k + 2: person
  /// k): `displacement` m at angle id x the golden angle pi (3 - sqrt 5), directions spread evenly over the
  /// entities without a random generator.
  static Vec2 offset(std::uint64_t id, double displacement);

  /// Obstacles are the episode's (World::obstacles()); boundary walls follow `def`.
  ReactionOracle(std::span<const sim::Obstacle> obstacles, const EvalDef& def, const Def& oracle);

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
  Def oracle_;
  /// The posterior's K translations displacement_m u_k (Def::ring_directions; empty when off).
  std::vector<Vec2> ring_;
  struct Reaction {
    double time;
    int witness;
  };
  struct Contact {
    double time;  ///< s, latest reaction with this contact
    Vec2 point;   ///< m, centre of the obstacle cell nearest to the witness
  };
  std::vector<std::vector<Contact>> contacts_;  ///< per obstacle group id, with contact_radius_m > 0
  Vec2 contact(std::size_t group, const Vec2& witness) const;
  /// Per obstacle group id (entity_id()): its tracked reactions < window_s old, the people who ever reacted
  /// to it (sorted) and when it was first revealed (< 0: never).
  std::vector<std::vector<Reaction>> obstacle_reactions_;
  std::vector<std::vector<int>> obstacle_witnesses_;
  std::vector<double> obstacle_since_;
  bool revealed_obstacle(std::size_t group) const;
  std::vector<std::vector<Reaction>> person_reactions_;  ///< per person: tracked reactions < window_s old
  std::vector<predictor::Prediction> out_;
};

}  // namespace crowdsight::eval
