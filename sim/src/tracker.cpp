#include <crowdsight/sim/tracker.hpp>
#include <crowdsight/sim/world.hpp>

namespace crowdsight::sim {

std::vector<int> count_person_hits(const LidarScan& scan, std::size_t people) {
  std::vector<int> hits(people, 0);
  for (const RayHit& h : scan.hits)
    if (h.kind == HitKind::Person && h.id >= 0 && static_cast<std::size_t>(h.id) < people)
      ++hits[static_cast<std::size_t>(h.id)];
  return hits;
}

std::vector<Track> track_people(const World& world, const LidarScan& scan, const TrackerDef& def,
                                Rng& noise) {
  const auto& people = world.people();
  const std::vector<int> hits = count_person_hits(scan, people.size());
  std::vector<Track> tracks;
  for (std::size_t i = 0; i < people.size(); ++i) {
    if (hits[i] < def.min_hits) continue;
    Track t;
    t.id = people[i].id;
    t.position = people[i].position;
    t.velocity = people[i].velocity;
    if (def.position_noise > 0)
      t.position +=
          Eigen::Vector2d(noise.normal(0.0, def.position_noise), noise.normal(0.0, def.position_noise));
    if (def.velocity_noise > 0)
      t.velocity +=
          Eigen::Vector2d(noise.normal(0.0, def.velocity_noise), noise.normal(0.0, def.velocity_noise));
    tracks.push_back(t);
  }
  return tracks;
}

}  // namespace crowdsight::sim
