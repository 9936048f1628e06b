// The simulated world: static obstacles, reactive pedestrians and a fixed robot in Box2D 2.4.
// Box2D stays behind this header (pimpl): users of sim/ never include box2d.
#pragma once

#include <crowdsight/sensor_types.hpp>
#include <crowdsight/sim/random.hpp>
#include <crowdsight/sim/scenario.hpp>

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

namespace crowdsight::sim {

/// A static obstacle after random generation: authored and generated ones alike.
struct Obstacle {
  int id = 0;         ///< index in World::obstacles()
  int entity = -1;    ///< id of the first part of its ObstacleDef::group (World sets it; == id when
                      ///< ungrouped, -1 = id): the ground-truth obstacle this part belongs to
  ObstacleDef shape;  ///< polygon vertices are world-frame; boxes keep center/half_extents/angle
  bool generated = false;
  bool boundary = false;                                       ///< one of the world's bounding walls
  int entity_id() const { return entity >= 0 ? entity : id; }  ///< parts of one entity are consecutive
  std::vector<Vec2> outline;  ///< m, world-frame corners counter-clockwise (box, polygon); empty for circles
  Vec2 bound_center = Vec2::Zero();  ///< m, centre of a circle enclosing the obstacle
  double bound_radius = 0.0;         ///< m, radius of that circle
};

/// Ground-truth state of one person.
struct PersonState {
  int id = 0;                    ///< index in World::people(), also the track id
  Vec2 position = Vec2::Zero();  ///< m
  Vec2 velocity = Vec2::Zero();  ///< m/s
  double radius = 0.2;           ///< m
  double preferred_speed = 1.0;  ///< m/s (0 = stationary)
  Vec2 goal = Vec2::Zero();      ///< m, current goal
  bool stationary = false;
  bool reacting = false;  ///< the walker's repulsion was active this step (ground truth for "swerving")
  int reacting_to_obstacle = -1;  ///< obstacle id dominating the repulsion, or -1
  int reacting_to_person = -1;    ///< person id dominating the repulsion, or -1
  bool present = true;            ///< false: a replayed person outside their recording (parked far away)
};

/// What a moving robot touched first (RobotDef::has_goal): its disc within 1 cm of a person's disc or of
/// an obstacle while it moves at >= 0.05 m/s. Recorded, not resolved: the robot is a kinematic body —
/// people are blocked and pushed by it, nothing pushes it back, and it passes through obstacles.
struct RobotContact {
  double time = 0.0;    ///< s, world time of the first step that ended in contact
  bool person = false;  ///< true: a person (id = person id); false: an obstacle (id = obstacle id)
  int id = -1;
  double speed = 0.0;  ///< m/s, the robot's speed at that step
};

/// Kinematic state of the robot (fixed robot: v = omega = 0 forever).
struct RobotState {
  Pose2 pose;
  double v = 0.0;      ///< m/s, forward speed
  double omega = 0.0;  ///< rad/s, turn rate
};

/// Episode statistics of the walkers (printed by `crowdsight run`).
struct WalkerStats {
  std::int64_t goals_reached = 0;  ///< goals (random or waypoints) reached
  std::int64_t stuck_events = 0;   ///< times a walker made no progress (or stayed within 0.5 m) for
                                   ///< WalkerDef::stuck_time (=> an escape goal or detour)
  double max_stuck_s = 0.0;        ///< s, longest time any walker stayed within 0.5 m of one spot
};

class World {
 public:
  /// Build the world for one seed: draws random obstacles, people and goals from Rng(seed).
  /// Throws InputError if the random generators cannot place what was asked.
  World(const Scenario& scenario, std::uint64_t seed);
  ~World();
  World(World&&) noexcept;
  World& operator=(World&&) noexcept;

  /// Advance one physics step of scenario().dt seconds.
  void step();

  double time() const;
  std::int64_t step_index() const;
  const Scenario& scenario() const;
  std::uint64_t seed() const;
  const std::vector<Obstacle>& obstacles() const;
  const std::vector<PersonState>& people() const;
  Pose2 robot_pose() const;

  // --- the moving robot (RobotDef::has_goal; no-ops / defaults for a fixed robot) ---
  /// Commanded speed and turn rate, held until the next call. Each step the robot's (v, omega) move
  /// towards the command by at most accel_max*dt / alpha_max*dt, clamped to [0, v_max] and
  /// [-omega_max, omega_max]; then pose += (v cos(yaw + omega dt/2), v sin(...), omega) dt.
  void set_robot_command(double v, double omega);
  const RobotState& robot_state() const;
  bool robot_moving() const;
  /// The first contact of the moving robot's disc with a person or an obstacle (surface distance < 0).
  const std::optional<RobotContact>& robot_contact() const;
  /// Steps that ended with the robot in contact while (nearly) stopped (< 0.05 m/s): people walking or
  /// being pushed into a stopped robot. Not collisions; reported separately.
  std::int64_t robot_touches() const;
  const WalkerStats& walker_stats() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace crowdsight::sim
