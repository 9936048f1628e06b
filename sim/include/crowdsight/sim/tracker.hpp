// The robot's people tracker: a person is known only while enough LiDAR rays hit them.
#pragma once

#include <crowdsight/sensor_types.hpp>
#include <crowdsight/sim/lidar.hpp>
#include <crowdsight/sim/random.hpp>
#include <crowdsight/sim/scenario.hpp>

#include <vector>

namespace crowdsight::sim {

class World;

/// Count LiDAR hits per person (index = person id).
std::vector<int> count_person_hits(const LidarScan& scan, std::size_t people);

/// Tracks of the people with at least def.min_hits rays on them, in id order, with optional
/// Gaussian position/velocity noise drawn from `noise`.
std::vector<Track> track_people(const World& world, const LidarScan& scan, const TrackerDef& def, Rng& noise);

}  // namespace crowdsight::sim
