// Every tunable of the people-as-sensors pipeline, with its default and unit.
// See predictor/README.md for which values the paper fixes and which are our choices.
#pragma once

namespace crowdsight::predictor {

/// Which velocity the direction formulas (alpha, beta, gradient m) use.
enum class VelocitySource { Current, Previous, WindowMean };

struct PredictorDef {
  // --- 1. window & trigger -------------------------------------------------------------------
  double window_s = 1.0;                 ///< s, length of the per-track trajectory window (paper: 1 s)
  double trigger_mean_turn_rad = 0.05;   ///< rad/step, mean |turning angle| over the window to fire
  double trigger_max_turn_rad = 0.15;    ///< rad/step, max |turning angle| over the window to fire
  double min_speed_mps = 0.15;           ///< m/s, tracks slower than this never fire
  // --- 2. noisy estimates ---------------------------------------------------------------------
  double obstacle_clearance_m = 0.5;     ///< m, social distance kept from the front obstacle
  double epsilon = 1e-3;                 ///< the paper's epsilon in denominators
  VelocitySource velocity_source = VelocitySource::Current;
  bool enable_front = true;              ///< ablation: front estimates
  bool enable_side = true;               ///< ablation: side estimates
  // --- 4. sensor-based clearing ---------------------------------------------------------------
  bool enable_clearing = true;           ///< ablation
  int sector_count = 36;                 ///< sectors over 360 deg (10 deg: >= 2 rays on a person at 3 m)
  // --- 5. Kalman fusion -----------------------------------------------------------------------
  bool enable_fusion = true;             ///< ablation: off = every estimate is its own prediction
  double gate_radius_m = 1.0;            ///< m, KD-tree search radius for the correction step
  double c1 = 1.1;                       ///< paper's scale = C1 - exp(-C2 dt^2)
  double c2 = 0.3;                       ///< 1/s^2
  double process_noise = 0.01;           ///< state-variance growth per second, scaled by timestamp
  // --- 6. decay, memory and cost --------------------------------------------------------------
  bool enable_decay = true;              ///< ablation: off = predictions never expire, cost fixed
  double retention_s = 3.0;              ///< s, a prediction lives this long after its last support
  double cost_horizon_s = 3.0;           ///< s, time-to-occupancy at which cost reaches its floor
  double cost_min = 0.1;                 ///< cost floor (paper's scatter saturates at 0.1)
};

}  // namespace crowdsight::predictor
