// The closed-loop navigation benchmark (issue 12): a robot drives from robot.start to robot.goal with the
// local planner of crowdsight::nav, once per seed and variant (lidar_only, predictor, oracle, memory),
// scored by the metrics of nav_metrics.hpp. Protocol: eval/README.md "Navigation".
#pragma once

#include <crowdsight/eval/experiment.hpp>
#include <crowdsight/eval/nav_metrics.hpp>
#include <crowdsight/nav/planner.hpp>
#include <crowdsight/predictor/costmap.hpp>
#include <crowdsight/sim/episode.hpp>
#include <crowdsight/sim/scenario.hpp>

#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace crowdsight::eval {

/// The layer the planner gets (eval/README.md, Navigation → Variants). Memory = the LiDAR-memory baseline.
enum class NavVariant { LidarOnly = 0, Predictor = 1, Oracle = 2, Memory = 3 };
inline constexpr int kNavVariantCount = 4;
inline constexpr std::array<std::string_view, kNavVariantCount> kNavVariantNames{"lidar_only", "predictor",
                                                                                 "oracle", "memory"};

/// The planner settings for a scenario: the robot's limits and the LiDAR period, default weights.
nav::PlannerDef planner_def_for(const sim::Scenario& scenario);

/// The local costmap window around the robot used for the layer (10 cm cells, 7 x 7 m), drawn as `style`
/// (the scenario's `costmap:` section: footprint, error sigma, support confidence, unconfirmed obstacles).
predictor::CostmapDef layer_def_at(const predictor::CostmapDef& style, const predictor::Pose2& robot);

/// The oracle's layer: what the robot cannot see this frame, from ground truth (eval/README.md).
predictor::Costmap oracle_layer(const sim::Frame& frame, std::span<const sim::Obstacle> obstacles,
                                const predictor::CostmapDef& def);

/// The global route: the goal's navigation function over the static obstacles (the robot's prior map,
/// inflated by its radius + 5 cm, 10 cm cells). People and the hidden/seen distinction play no part in it.
nav::GoalField route_for(const sim::Scenario& scenario, std::span<const sim::Obstacle> obstacles);

/// Called once per planned frame (for videos): the frame, the planner after planning, its command, the
/// layer (nullptr for lidar_only) and the robot's path so far; then once more with `last` for the frame
/// that ends the episode at a contact or the goal (nothing is planned there: the command is a default
/// Command, the layer nullptr), so a recording holds every frame the metrics count. A timeout ends after
/// a planned frame and has no `last` call.
struct NavFrameView {
  const sim::Frame& frame;
  const nav::Planner& planner;
  const nav::Command& command;
  const predictor::Costmap* layer;
  const std::vector<Eigen::Vector2d>& path;
  const std::vector<predictor::Prediction>* predictions;  ///< predictor variant only
  bool last = false;  ///< the episode's final frame (contact or goal), not planned
};
using NavObserver = std::function<void(const NavFrameView&)>;

struct NavEpisodeResult {
  std::uint64_t seed = 0;
  NavVariant variant = NavVariant::LidarOnly;
  NavTrace trace;
  EpisodeMetrics metrics;
  bool goal_reachable = true;  ///< the robot's prior map (static obstacles) has a path from start to goal
  sim::WalkerStats walkers;    ///< what the episode's walkers did (goals reached, stuck events)
};

NavEpisodeResult run_nav_episode(const Experiment& experiment, std::uint64_t seed, NavVariant variant,
                                 const nav::PlannerDef& def, const NavObserver* observer = nullptr);

struct NavResults {
  std::vector<std::uint64_t> seeds;
  std::array<std::vector<NavEpisodeResult>, kNavVariantCount> episodes;  ///< [variant][seed index]
};

/// Every variant on every seed (TBB, `jobs` threads; results do not depend on it).
NavResults run_navigation(const Experiment& experiment, const std::vector<std::uint64_t>& seeds, int jobs,
                          const nav::PlannerDef& def);

/// Version of the per-seed navigation file (DIR/seeds/nav_<seed>.txt of a batch).
inline constexpr int kNavSeedFormatVersion = 3;  // 2: the memory variant; 3: the robot's speed per frame

/// The episodes of seed r.seeds[i], every variant, as the text of its navigation file: what `merge`
/// needs to write the navigation outputs exactly as one run would (metrics, contact id, touches and the
/// robot's path; numbers as %.17g, which read back exactly; ends with a checksum line).
std::string serialize_nav_seed(const NavResults& r, std::size_t i, const std::string& config_hash);
/// Parse a navigation file; nullopt if it is truncated, corrupt, of another format/config or another
/// seed. Of each trace only what the outputs use is restored (time, position, speed, contact_id, touches).
std::optional<std::array<NavEpisodeResult, kNavVariantCount>> parse_nav_seed(const std::string& text,
                                                                             const std::string& config_hash,
                                                                             std::uint64_t seed);

/// navigation.md, the `navigation` object of summary.json (its JSON text) and navigation.csv.
std::string navigation_markdown(const NavResults& r, const std::string& scenario_name);
std::string navigation_json(const NavResults& r);
std::string navigation_csv(const NavResults& r);
/// Every episode's robot path, one row per frame: seed,variant,t,x,y,v (v: the robot's speed, m/s, from which
/// freezing_s is computed; for the report's overlays).
std::string navigation_paths_csv(const NavResults& r);

}  // namespace crowdsight::eval
