// Sim-to-real check of walker motion (issue 13, eval/README.md "Walkers against recorded people"):
// distributions of speed, turning angle per step, nearest-neighbour distance and the distance to the
// nearest obstacle when a swerve begins, for simulated episodes and recorded tracks, and the
// two-sample Kolmogorov-Smirnov statistic and Wasserstein-1 distance between them. No OpenCV.
#pragma once

#include <crowdsight/sim/scenario.hpp>
#include <crowdsight/sim/world.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace crowdsight::eval {

struct MotionDef {
  double step_s = 0.4;       ///< s, resampling step (seq_eth's annotation step)
  double min_step_m = 0.04;  ///< m, displacements shorter than this (0.1 m/s) have no heading
  double swerve_deg = 15.0;  ///< deg, a turn of at least this per step is a swerve
};

/// One person's positions at t0 + k * step_s; present[k] false where the person is absent.
struct TrackSeries {
  int id = 0;
  bool mobile = true;  ///< false: a standing person (only a neighbour, no speed/turning samples)
  std::vector<sim::Vec2> position;
  std::vector<std::uint8_t> present;
};

/// The samples of the four distributions.
struct MotionSamples {
  std::vector<double> speed;              ///< m/s, |x_{k+1} - x_k| / step, mobile people
  std::vector<double> turning_deg;        ///< deg, |angle(x_k - x_{k-1}, x_{k+1} - x_k)|, both >= min_step_m
  std::vector<double> nn_distance;        ///< m, centre distance to the nearest other present person
  std::vector<double> swerve_obstacle_m;  ///< m, distance to the nearest obstacle surface at swerve onsets
  void append(const MotionSamples& o);
};

/// Add the samples of a set of tracks sharing one time grid, among static `obstacles`.
void collect_motion(const std::vector<TrackSeries>& tracks, const std::vector<sim::Obstacle>& obstacles,
                    const MotionDef& def, MotionSamples& out);

/// Recorded tracks on a common grid of def.step_s from the earliest sample (linear interpolation).
std::vector<TrackSeries> series_from_recorded(const std::vector<sim::RecordedTrack>& tracks,
                                              const MotionDef& def);

/// Simulate one seed of `scenario` for its duration, sampling every def.step_s (a whole number of
/// dt). Replayed people, if any, are excluded. `stats` receives the walkers' episode statistics.
MotionSamples simulate_motion(const sim::Scenario& scenario, std::uint64_t seed, const MotionDef& def,
                              sim::WalkerStats* stats = nullptr);

/// Static obstacles of a scenario built in a World (generated obstacles of seed 0, walls).
std::vector<sim::Obstacle> scenario_obstacles(const sim::Scenario& scenario);

/// Two-sample Kolmogorov-Smirnov statistic sup_x |F_a(x) - F_b(x)| (0 if either is empty).
double ks_statistic(std::vector<double> a, std::vector<double> b);
/// Wasserstein-1 (earth mover's) distance between the empirical distributions: the integral of
/// |F_a - F_b| over x (0 if either is empty).
double wasserstein1(std::vector<double> a, std::vector<double> b);
/// Fractions of `v` in `bins` equal bins over [lo, hi) (values outside are clamped into the end bins).
std::vector<double> histogram(const std::vector<double>& v, double lo, double hi, int bins);

}  // namespace crowdsight::eval
