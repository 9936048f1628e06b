// Replaying recorded people (a scenario with a `dataset:`) through the virtual robot: one episode
// per robot pose, every predictor variant scored with the batch protocol (eval/README.md), the same
// outputs as `crowdsight batch` with "seed" = pose index. See eval/README.md "Replaying real pedestrians".
#pragma once

#include <crowdsight/eval/batch.hpp>
#include <crowdsight/eval/experiment.hpp>
#include <crowdsight/sim/scenario.hpp>

#include <iosfwd>
#include <string>
#include <vector>

namespace crowdsight::eval {

struct ReplayPose {
  double x = 0.0, y = 0.0, yaw = 0.0;  ///< m, m, rad
};

/// The default robot poses for BIWI seq_eth (reasons in eval/README.md).
std::vector<ReplayPose> default_eth_poses();

struct ReplayOptions {
  Experiment experiment;      ///< scenario with its dataset loaded (load_experiment does it), predictor, eval
  std::string scenario_text;  ///< bytes describing the scenario, for the config hash
  std::vector<ReplayPose> poses;  ///< empty: the scenario's own robot pose
  bool ablations = true;
  int jobs = 0;  ///< 0 = all cores
  std::string out_dir;
  std::string command_line;
};

struct ReplayReport {
  std::vector<SeedResult> per_pose;
  double wall_s = 0.0;
  std::string result_hash;
};

/// Run every pose and write DIR/{summary.json,table.md,ablations.md,predictions.csv,scatter.csv,
/// cost_bins.csv,poses.csv} (all poses together) and DIR/poses/pose_<k>/{summary.json,table.md}.
/// Throws sim::InputError for a pose inside an obstacle or outside the world.
ReplayReport run_replay(const ReplayOptions& options, std::ostream& log);

}  // namespace crowdsight::eval
