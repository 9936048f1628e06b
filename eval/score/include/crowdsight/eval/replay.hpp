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

/// How robot poses are chosen for a recording when none is given (eval/README.md "Choosing poses").
struct PoseChoiceDef {
  int count = 3;               ///< poses wanted
  double grid = 0.5;           ///< m, spacing of the candidate grid over the tracks' bounding box + 1 m
  double margin = 0.1;         ///< m, clearance kept beyond robot radius + person radius
  double near_obstacle = 1.0;  ///< m, a person this close to a mapped obstacle's surface can be hidden by it
  double separation = 0.0;     ///< m, chosen poses at least this far apart (0: the LiDAR range)
};

/// One candidate pose and its score terms.
struct PoseCandidate {
  ReplayPose pose;
  /// recorded people with a sample within the LiDAR range of the pose
  int people_in_range = 0;
  /// ... of whom, while in range, within near_obstacle of a mapped obstacle in range
  int near_obstacles = 0;
  int samples_in_range = 0;       ///< recorded samples within the LiDAR range of the pose (exposure)
  double people_clearance = 0;    ///< m, nearest approach of any track (its centre) to the pose
  double obstacle_clearance = 0;  ///< m, distance to the nearest mapped obstacle's surface (1e300: none)
};

struct PoseChoice {
  std::vector<PoseCandidate> chosen;
  int candidates = 0;             ///< grid points inside the bounds
  int walked_through = 0;         ///< rejected: a track passes within robot + person radius + margin
  int in_obstacle = 0;            ///< rejected: within robot radius + margin of a mapped obstacle
  bool map = false;               ///< the scenario has obstacles (else only people can hide people)
  double required_clearance = 0;  ///< m, robot radius + person radius + margin
  double near_obstacle = 0;       ///< m, PoseChoiceDef::near_obstacle
  int requested = 0;              ///< PoseChoiceDef::count
  double separation = 0;          ///< m, the separation used (PoseChoiceDef::separation, or the range)
};

/// Candidate poses on a grid over the walkable area (the recorded tracks' bounding box + 1 m), without
/// anyone walking through the robot's disc, ranked by (near_obstacles, people_in_range,
/// samples_in_range) — occlusion
/// opportunities: people within LiDAR range next to mapped obstacles, or, without a map, people in range
/// (people hide people) — and picked greedily at least `separation` apart. Yaw faces the mean of the
/// counted samples. Uses the first `scenario.duration` seconds of the recording.
PoseChoice choose_poses(const sim::Scenario& scenario, const PoseChoiceDef& def = {});

/// One line per chosen pose, saying why (the score terms), for the log.
std::string describe_pose_choice(const PoseChoice& choice, double range_max);

/// Where a robot pose sits among the recording's first `scenario.duration` seconds: how close the nearest
/// recorded person's centre comes (along their path between samples), who and when, and the nearest map
/// obstacle's surface. What run_replay checks a given --robot pose against.
struct PoseSurroundings {
  double nearest_person_m = 1e300;    ///< m, closest approach of a recorded person's centre
  int person_id = -1;                 ///< that person's id in the recording (-1: nobody)
  double person_t = 0.0;              ///< s, scenario clock, the sample nearest that approach
  double nearest_obstacle_m = 1e300;  ///< m, to the nearest map obstacle's surface
};
PoseSurroundings pose_surroundings(const sim::Scenario& scenario, const ReplayPose& pose);

struct ReplayOptions {
  Experiment experiment;      ///< scenario with its dataset loaded (load_experiment does it), predictor, eval
  std::string scenario_text;  ///< bytes describing the scenario, for the config hash
  std::vector<ReplayPose> poses;  ///< empty: auto_poses chosen poses, or the scenario's own robot pose
  int auto_poses = 0;             ///< > 0 and no poses: choose this many (choose_poses)
  PoseChoiceDef pose_choice;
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
/// Throws sim::InputError for a pose inside an obstacle or outside the world, or when no pose can be
/// chosen.
ReplayReport run_replay(const ReplayOptions& options, std::ostream& log);

}  // namespace crowdsight::eval
