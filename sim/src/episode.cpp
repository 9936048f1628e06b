#include <crowdsight/sim/episode.hpp>
#include <crowdsight/sim/tracker.hpp>

#include <algorithm>
#include <cmath>

namespace crowdsight::sim {

// Rng streams of one seed: 0 = world (layout, goals), 1 = LiDAR range noise, 2 = tracker noise.
Episode::Episode(const Scenario& scenario, std::uint64_t seed)
    : world_(scenario, seed), lidar_noise_(Rng::stream(seed, 1)), tracker_noise_(Rng::stream(seed, 2)) {
  steps_per_frame_ = std::max(1, static_cast<int>(std::lround(1.0 / (scenario.lidar.rate_hz * scenario.dt))));
  const double frame_dt = steps_per_frame_ * scenario.dt;
  // Frames at t = 0, frame_dt, ... strictly before `duration` (at least one).
  total_frames_ =
      std::max<std::int64_t>(1, static_cast<std::int64_t>(std::ceil(scenario.duration / frame_dt - 1e-9)));
}

bool Episode::next(Frame& out) {
  if (frame_ >= total_frames_) return false;
  if (frame_ > 0)
    for (int s = 0; s < steps_per_frame_; ++s) world_.step();
  const Scenario& sc = world_.scenario();
  out.index = frame_;
  out.time = world_.time();
  out.robot = world_.robot_pose();
  cast_scan(world_, sc.lidar, lidar_noise_, out.lidar);
  out.tracks = track_people(world_, out.lidar, sc.tracker, tracker_noise_);
  out.people = world_.people();
  out.person_hits = count_person_hits(out.lidar, out.people.size());
  out.person_visible.assign(out.people.size(), false);
  for (std::size_t i = 0; i < out.people.size(); ++i)
    out.person_visible[i] = out.person_hits[i] >= sc.tracker.min_hits;
  out.obstacle_seen.assign(world_.obstacles().size(), false);
  for (const RayHit& h : out.lidar.hits)
    if (h.kind == HitKind::Obstacle && h.id >= 0 && static_cast<std::size_t>(h.id) < out.obstacle_seen.size())
      out.obstacle_seen[static_cast<std::size_t>(h.id)] = true;
  // A grouped obstacle (one map object in convex parts) is seen when any part is: OR into the first
  // part, then copy back to every part.
  const auto& obs = world_.obstacles();
  for (std::size_t i = 0; i < obs.size(); ++i)
    if (obs[i].entity_id() != obs[i].id && out.obstacle_seen[i])
      out.obstacle_seen[static_cast<std::size_t>(obs[i].entity_id())] = true;
  for (std::size_t i = 0; i < obs.size(); ++i)
    if (obs[i].entity_id() != obs[i].id)
      out.obstacle_seen[i] = out.obstacle_seen[static_cast<std::size_t>(obs[i].entity_id())];
  ++frame_;
  return true;
}

}  // namespace crowdsight::sim
