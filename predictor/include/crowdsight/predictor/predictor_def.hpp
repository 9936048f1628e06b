// Every tunable of the people-as-sensors pipeline, with its default and unit.
// See predictor/README.md for which values the paper fixes and which are our choices.
#pragma once

namespace crowdsight::predictor {

/// Which velocity the direction formulas (alpha, beta) use; the gradient m always uses v_t and v_{t-1}.
/// (Current = v_t, Previous = v_{t-1}, WindowMean = mean velocity vector of the window, WindowStart = the
/// window's oldest sample, i.e. the heading before the reaction.)
enum class VelocitySource { Current, Previous, WindowMean, WindowStart };

/// Which turning angle the front formula's tan(turning_angle) uses.
/// (Step = the last step's signed turning angle, Window = the net signed turn over the window.)
enum class TurnSource { Step, Window };

struct PredictorDef {
  // --- 1. window & trigger -------------------------------------------------------------------
  double window_s = 1.0;                ///< s, length of the per-track trajectory window (paper: 1 s)
  double trigger_mean_turn_rad = 0.05;  ///< rad/step, mean |turning angle| over the window to fire
  double trigger_max_turn_rad = 0.15;   ///< rad/step, max |turning angle| over the window to fire
  double min_speed_mps = 0.15;          ///< m/s, tracks slower than this never fire
  double max_sample_gap_s = 0.5;  ///< s, a longer gap between two samples of a track restarts its window
  // --- 2. noisy estimates ---------------------------------------------------------------------
  double obstacle_clearance_m = 0.4;  ///< m, social distance kept from the front obstacle (tuned)
  double epsilon = 1e-3;              ///< the paper's epsilon in denominators
  VelocitySource velocity_source =
      VelocitySource::WindowStart;                    ///< velocity for alpha (front) and beta (side)
  TurnSource front_turn_source = TurnSource::Window;  ///< turning angle in relative_position
  double max_reaction_range_m = 1.0;  ///< m, drop front estimates farther ahead / side radii larger (0 = off)
  bool enable_front = true;           ///< ablation: front estimates
  bool enable_side = true;            ///< ablation: side estimates
  // --- 3. Gaussian shape ---------------------------------------------------------------------
  double shape_floor_m2 = 1e-3;  ///< m^2, lower bound of the paper's `thresh` (keeps C positive definite)
  // --- 4. sensor-based clearing ---------------------------------------------------------------
  bool enable_clearing = true;  ///< ablation
  int sector_count = 72;        ///< sectors over 360 deg (5 deg: a person at 3 m hides a whole sector)
  int scan_rays = 0;            ///< expected rays per scan; 0 = learn from the first valid scan
  // --- 5. Kalman fusion -----------------------------------------------------------------------
  bool enable_fusion = true;              ///< ablation: off = every estimate is its own prediction
  double gate_radius_m = 1.0;             ///< m, KD-tree search radius for the correction step
  double c1 = 1.1;                        ///< paper's scale = C1 - exp(-C2 dt^2)
  double c2 = 0.3;                        ///< 1/s^2
  double process_noise = 0.01;            ///< state-variance growth per second, scaled by timestamp
  double measurement_time_var_s2 = 0.25;  ///< s^2, measurement variance of the timestamp (before scaling)
  double measurement_shape_var = 0.01;    ///< variance of each measured shape term (before scaling)
  // --- 6. decay, memory and cost --------------------------------------------------------------
  bool enable_decay = true;     ///< ablation: off = predictions never expire, cost fixed
  double retention_s = 3.0;     ///< s, a prediction lives this long after its last support
  double cost_horizon_s = 3.0;  ///< s, time-to-occupancy at which cost reaches its floor
  double cost_min = 0.1;        ///< cost floor (paper's scatter saturates at 0.1)
  double cost_decay_s = 2.0;    ///< s, after the occupancy time has passed, cost falls to cost_min over this
  int max_predictions = 4096;   ///< hard cap on live predictions (oldest support dropped first)
};

}  // namespace crowdsight::predictor
