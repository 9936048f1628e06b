// An episode: the world stepped at dt, sampled at the LiDAR rate into Frames carrying both what
// the robot perceives (scan, tracks) and the ground truth needed to score predictions.
#pragma once

#include <crowdsight/sensor_types.hpp>
#include <crowdsight/sim/lidar.hpp>
#include <crowdsight/sim/world.hpp>

#include <cstdint>
#include <vector>

namespace crowdsight::sim {

struct Frame {
  std::int64_t index = 0;  ///< LiDAR frame number, from 0
  double time = 0.0;       ///< s
  Pose2 robot;
  LidarScan lidar;            ///< scan + per-ray ground-truth hits
  std::vector<Track> tracks;  ///< what the tracker reports (visible people only)
  // --- ground truth ---
  std::vector<PersonState> people;   ///< every person, index = id
  std::vector<int> person_hits;      ///< rays hitting each person
  std::vector<bool> person_visible;  ///< person_hits >= tracker.min_hits (== tracked)
  std::vector<bool> obstacle_seen;   ///< any ray reaches the obstacle this frame
};

class Episode {
 public:
  Episode(const Scenario& scenario, std::uint64_t seed);

  /// Step the world to the next LiDAR frame and fill `out`. Returns false once the scenario's
  /// duration is over. The first frame is at t = 0.
  bool next(Frame& out);

  const World& world() const { return world_; }
  World& world() { return world_; }

 private:
  World world_;
  Rng lidar_noise_;
  Rng tracker_noise_;
  std::int64_t frame_ = 0;
  int steps_per_frame_ = 1;
  std::int64_t total_frames_ = 0;
};

}  // namespace crowdsight::sim
