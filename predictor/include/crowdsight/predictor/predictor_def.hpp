// Every tunable of the people-as-sensors pipeline, with its default and unit.
// See predictor/README.md for which values the paper fixes and which are our choices.
#pragma once

#include <span>
#include <string>
#include <utility>
#include <vector>

namespace crowdsight::predictor {

/// Which velocity the direction formulas (alpha, beta) use; the gradient m always uses v_t and v_{t-1}.
/// (Current = v_t, Previous = v_{t-1}, WindowMean = mean velocity vector of the window, WindowStart = the
/// window's oldest sample, i.e. the heading before the reaction.)
enum class VelocitySource { Current, Previous, WindowMean, WindowStart };

/// Which turning angle the front formula's tan(turning_angle) uses.
/// (Step = the last step's signed turning angle, Window = the net signed turn over the window.)
enum class TurnSource { Step, Window };

/// How the Gaussian patch is oriented (issue 11).
/// (Paper = theta from m = dv_y/dv_x as written, which is the slope of the velocity *change*;
///  Motion = the paper's prose: side patches elongate along the moving direction, front patches across it.)
enum class ShapeOrientation { Paper, Motion };

/// Which of the two side estimates (v2 window radius, issue 11) are made.
/// (Both = the paper: the centre of curvature of the turn and its mirror across the path;
///  TurnedAway = only the mirror, on the side the person turned away from;
///  TurnCentre = only the centre of curvature, on the side the person turned toward — measurement only.)
enum class SideEstimates { Both, TurnedAway, TurnCentre };
/// What becomes of a new estimate whose place one of the scans of the last window_s saw
/// (PredictorDef::recently_seen).
/// (Fuse = the paper: like any other estimate;
///  Alone = it is fused into nothing and nothing of this frame into it: an obstacle of its own;
///  Drop = it is dropped.)
enum class RecentlySeen { Fuse, Alone, Drop };

/// Checked when a Predictor is built: check() (below) lists every value outside its range (real_fields(),
/// int_fields(): e.g. window_s in (0, 60], sector_count in [3, 3600], max_predictions >= 1, c1 > 1), and
/// the constructor throws std::invalid_argument naming them. The scenario loader reads with the same ranges.
struct PredictorDef {
  // --- 1. window & trigger -------------------------------------------------------------------
  // A step is reference_step_s (v2: 0.1 s, the 10 Hz the thresholds were tuned at): each window is read one
  // step at a time (TrackWindow: a 20 Hz tracker's every other report), so the same swerve gives the same
  // angles from a 10, 20 or 50 Hz tracker. Below 1 / reference_step_s a step is one report. With
  // reference_step_s = 0 (the paper preset) a step is always one update() call.
  double window_s = 1.0;                ///< s, length of the per-track trajectory window (paper: 1 s)
  double trigger_mean_turn_rad = 0.05;  ///< rad/step, mean |turning angle| over the window to fire
  double trigger_max_turn_rad = 0.15;   ///< rad/step, max |turning angle| over the window to fire
  double reference_step_s = 0.1;        ///< s, step of the turn angles and frame counts (0 = per report)
  double min_speed_mps = 0.15;          ///< m/s, tracks slower than this never fire
  double max_sample_gap_s = 0.5;  ///< s, a longer gap between two samples of a track restarts its window
  /// The trigger's "at least 2 steps in the window" counts time, not reports: a window whose read samples
  /// span two reference steps (at_least_steps(span, 2, reference_step_s)) may fire on one turning angle, so a
  /// 5 Hz tracker's person is judged after 0.2 s of track as a 10 Hz one is, not after 0.4 s. At 10 and 20 Hz
  /// two steps are two angles, as before, but for a missed report (one 0.2 s lag is two steps). Off in the
  /// paper preset (a step is a report there).
  bool trigger_span_steps = true;
  /// s, the rounding of the caller's clock: a duration within it of a window, gap or retention equals it
  /// (longer_than()), so the output does not depend on where the clock starts or how the stamps were
  /// printed (a ROS stamp, ~1.7e9 s of Unix time, is good to 2.4e-7 s as a double; a log printed to
  /// microseconds differs from the exact durations by up to 1e-6 s). 0.1 ms is far below any tracker's
  /// step. 0 = exact comparisons (the paper preset, as it was pinned).
  double clock_tolerance_s = 1e-4;
  // --- 2. noisy estimates ---------------------------------------------------------------------
  double obstacle_clearance_m = 0.4;  ///< m, social distance kept from the front obstacle (tuned)
  double epsilon = 1e-3;              ///< the paper's epsilon in denominators
  VelocitySource velocity_source =
      VelocitySource::WindowStart;  ///< velocity for alpha (front) and beta (side)
  /// The window's start (velocity_source window_start, and where a visible cause is looked for) is its
  /// oldest sample at least min_speed_mps fast, not its oldest: a person who was standing, or who has just
  /// set off, has no heading there, and atan2(0, 0) (the paper's atan(0 / eps) too) aims the front estimate
  /// along world +x whatever the person did (tests/predictor_equivariance_test.cpp). Off in the paper preset.
  bool moving_window_start = true;
  TurnSource front_turn_source = TurnSource::Window;  ///< turning angle in relative_position
  double max_reaction_range_m = 1.0;  ///< m, drop front estimates farther ahead / side radii larger (0 = off)
  bool enable_front = true;           ///< ablation: front estimates
  bool enable_side = true;            ///< ablation: side estimates
  // --- 3. Gaussian shape ---------------------------------------------------------------------
  double shape_floor_m2 = 1e-3;  ///< m^2, lower bound of the paper's `thresh` (keeps C positive definite)
  // --- 4. sensor-based clearing ---------------------------------------------------------------
  bool enable_clearing = true;  ///< ablation
  int sector_count = 72;        ///< sectors over 360 deg (5 deg: a person at 3 m hides a whole sector)
  /// Expected rays per scan; any other size is rejected (that frame's estimates dropped). 0 = learn: the
  /// first usable scan sets the size, and a new size is learned from its second scan in a row (one odd
  /// sweep is rejected; a short first sweep is not the size for good).
  int scan_rays = 0;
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
  double retention_s = 3.0;     ///< s, a prediction lives this long after its last support (unless
                                ///< retain_until_cleared)
  double cost_horizon_s = 3.0;  ///< s, time-to-occupancy at which cost reaches its floor
  double cost_min = 0.1;        ///< cost floor (paper's scatter saturates at 0.1)
  double cost_decay_s = 2.0;    ///< s, after the occupancy time has passed, cost falls to cost_min over this
  int max_predictions = 4096;   ///< hard cap on live predictions (oldest support dropped first)

  // --- v2 (issue 11): rules beyond the paper. All off / paper values in paper(). -----------------
  /// Explain away: drop an estimate that lies in space the robot sees — within `explain_person_radius_m`
  /// of any tracked person (the source included), or not behind the scan (some ray within the estimate's
  /// angular footprint `footprint_radius_m` ends farther than d - `explain_margin_m`: LiDAR free space or a
  /// visible return).
  bool explain_visible = false;          // measured: removes more correct than wrong estimates (README)
  double explain_person_radius_m = 0.2;  ///< m, a visible person's footprint (0.2 m) + tracking noise
  double explain_margin_m = 0.1;         ///< m, how far behind the returns an estimate must lie
  double footprint_radius_m = 0.2;       ///< m, angular footprint of an estimate for the ray test
  /// Side radius over the dynamic window: d_S = path length over the window, turn = net turn over it,
  /// centre perpendicular to the current velocity (false = the paper's one step).
  bool side_over_window = true;
  /// A swerve with a visible cause yields nothing: another tracked person, or the robot, ahead of the
  /// person (window-start heading) within `cause_range_m`, on the side the person turned away from (or
  /// within `cause_lateral_m` of their path).
  bool explain_visible_cause = false;  // measured: halves the predictions, accuracy unchanged (README)
  /// The robot alone as a visible cause (the robot always knows where it is): a swerve with the robot ahead
  /// within `cause_range_m`, on the side turned away from or within `cause_lateral_m` of the path, yields
  /// nothing. Implied by explain_visible_cause.
  bool explain_robot_cause = false;
  double cause_range_m = 2.0;    ///< m
  double cause_lateral_m = 0.4;  ///< m
  /// Recovery turns (turning back toward the heading held before the trigger fired) yield nothing.
  bool ignore_recovery = true;
  double recovery_tolerance_rad = 0.1;  ///< rad, how far below its peak deviation a heading must be back
  /// Reaction range relative to speed: > 0 replaces max_reaction_range_m by avg_speed * reaction_time_s.
  double reaction_time_s = 0.0;  ///< s
  /// Every frame, a fused prediction whose mean the current scan sees (ray test above) is dropped.
  bool persistent_clearing = true;
  ShapeOrientation shape_orientation = ShapeOrientation::Motion;  ///< patch orientation
  /// Corroboration: a fused obstacle is output only once it is confirmed — supported by estimates of at
  /// least `confirm_min_people` distinct people, or by estimates made in at least `confirm_min_frames`
  /// distinct frames (one person's reaction seen consistently). Confirmation is sticky. 0 disables a
  /// condition; both 0 = every obstacle is output at birth (the paper). Unconfirmed obstacles are fused,
  /// gated, decayed and cleared like the others; they are only not output.
  int confirm_min_people = 2;  ///< distinct supporting people (0 = condition off; tuned, README)
  int confirm_min_frames = 2;  ///< frames with support, reference_step_s apart (0 = off; tuned, README)
  /// Side estimates (with side_over_window): the paper makes the turn's centre of curvature and its mirror.
  /// The centre lies on the side the person turns toward — the person's own path curves round it, so on a
  /// steady turn it stays put frame after frame and corroborates itself; an avoider turns *away* from what
  /// it avoids. TurnedAway keeps the mirror only. No unit, no constant.
  SideEstimates side_estimates = SideEstimates::Both;
  /// Own shadow: an estimate hidden from the LiDAR by its own source person alone (the scan ray through it
  /// ends on that person: within footprint_radius_m + explain_margin_m of their tracked position) is
  /// dropped. Clearing can never check it, and a person near the robot hides a wide sector: their side and
  /// front estimates 0.6-1 m beyond them land there. Uses the existing footprint and margin, no new constant.
  /// On by default: hidden-space AP up or equal in all eight shipped scenarios (predictor/README.md).
  bool explain_own_shadow = true;
  /// Retention by support: a *front* obstacle (created by a front estimate: the paper's dynamic occlusion,
  /// "the time taken by the agent to reach the avoided regions") that only one person supports expires
  /// `window_s` after its last support — once that person's reaction has left their dynamic window nothing
  /// supports it, and a hidden person it may have been has walked on. Side obstacles (the paper: "mostly
  /// static") and obstacles two or more people support keep `retention_s`. Uses window_s (the paper's 1 s)
  /// and retention_s, no new constant. On by default with explain_own_shadow: per-frame incorrect <= 15 % in
  /// three of the four measured scenarios, for ~4 % of AP on static obstacles (predictor/README.md).
  bool single_support_window_retention = true;
  /// Persistent clearing by the mean's own ray (issue 11, ETH): with persistent_clearing, a fused prediction
  /// is dropped only when the scan ray nearest its mean's bearing reaches the mean (ends at or beyond it:
  /// free space through the mean, or a return at it) — the shadow test the evaluator calls visible
  /// (eval/README.md section 3) — instead of when any ray within footprint_radius_m of it ends beyond
  /// d - explain_margin_m. A prediction is correct within correct_radius (0.4 m) of what it predicts, so a
  /// ray grazing its footprint past an occluder does not show the predicted thing absent. Drops the two
  /// constants from this test, adds none. Off by default (measured, eval/README.md "Replaying real
  /// pedestrians").
  bool persistent_clearing_mean_ray = false;
  /// Occupancy time of a fused obstacle (issue 11, "fusion loses recall"): the earliest occupancy time
  /// among the estimates of its latest support frame — what its freshest witnesses say — instead of the
  /// Kalman-fused absolute timestamp. Absolute times made at different frames are not repeated measurements
  /// of one quantity: a person still swerving round a hidden obstacle re-predicts "occupied now" each frame,
  /// and the filter's gain (P shrinks to ~R/n, Q adds 1e-4 s^2 a frame) lets the fused time fall ~1–2 s
  /// behind (measured 0.6-0.7 s for right obstacles supported in the frame, predictor/README.md). Mean,
  /// covariance, gating, corroboration and retention are unchanged: only Prediction::timestamp and ::cost
  /// move. No constant. Off by default: measured, hidden-space AP does not improve (README).
  bool fresh_occupancy_time = false;
  /// Output by recent support (issue 11, "persistence"): a fused obstacle is *output*
  /// (Predictor::predictions(), what a planner reads as "something is there") only while its last support
  /// is at most `window_s` old — while the reaction that supports it is still inside its person's dynamic
  /// window. It stays fused (gated, corroborated, cleared, decayed) and in Predictor::candidates(), which
  /// the costmap draws at its time-decayed cost, until `retention_s` after that support. So the list claims
  /// what current evidence supports and the costmap remembers. Changes only what is output and when, not
  /// what is fused or drawn. Uses window_s, no new constant. On: per-frame incorrect <= 15 % in every
  /// shipped scenario on seeds 0-79 and 80-159 (predictor/README.md's choices table).
  bool output_recent_support = true;
  /// Retain until cleared (issue 11, "persistence"): a fused obstacle that would keep `retention_s` (a side
  /// obstacle, or one that two or more people support; single_support_window_retention still lets one
  /// person's front obstacle go `window_s` after its support) is never dropped for its age: it goes when
  /// persistent clearing sees its place free, or when the max_predictions cap drops the oldest support. The
  /// LiDAR memory's rule (what was seen occupied stays until seen free) for what the swerves revealed: no
  /// evidence says a hidden obstacle left until the LiDAR sees its place. The costmap still draws it at its
  /// time-decayed cost (cost_min once cost_decay_s has passed), and output_recent_support keeps it off the
  /// list once its support is older than a window. No constant (it replaces retention_s's 3 s). On:
  /// hidden-space AP up in four or five of the eight shipped scenarios and within 0.0001 in the others on
  /// both seed halves (the corner 2.27x -> 3.58x the memory), per-frame incorrect down in six
  /// (predictor/README.md's choices table).
  bool retain_until_cleared = true;
  /// Supporter overlap (issue 11, "self-explained estimates"): every frame, a fused obstacle whose mean lies
  /// inside the footprint of one of its own supporting people, tracked this frame (closer than
  /// explain_person_radius_m to their position), is dropped. The person who revealed it stands where it
  /// would be, so what they swerved from is not there: the mark was their own motion (a centre of
  /// curvature they walk round, a front estimate they walk onto). Another person standing on a mark does
  /// not drop it: the mark may be that person, hidden a moment ago. Uses the existing radius, no new
  /// constant. On (predictor/README.md's choices table).
  bool explain_supporter_overlap = true;
  /// Statistical gate (issue 11, "check the gate"): of the fused obstacles within gate_radius_m, an
  /// estimate goes to the one nearest in Mahalanobis distance, d^2 = dz^T (P + R)^-1 dz over the position
  /// block (P the obstacle's, R the estimate's, both at the start of the frame), and only if d^2 is within
  /// the chi-square gate of 2 degrees of freedom for gate_probability (-2 ln(1 - p)); unmatched estimates
  /// cluster with each other under the same test (P + R = R_seed + R). Off: the nearest mean within
  /// gate_radius_m (the paper's "nearest-neighbour search within ~1 m").
  bool gate_mahalanobis = false;
  double gate_probability = 0.99;  ///< probability mass inside the gate (0 < p < 1)
  /// Recently seen (issue 11, measured; Fuse, the paper's, by default): a new estimate whose place one of
  /// the scans of the last window_s saw (persistent clearing's test: footprint_radius_m, explain_margin_m)
  /// holds no static obstacle — the LiDAR saw free there a moment ago — so it is a person who has walked
  /// there since, or nothing. Alone: it starts an obstacle of its own (a person does not stay put, so it must
  /// not move a mark of something that does); Drop: it is dropped. The LiDAR memory's rule (seen free is
  /// free) over one window; no new constant (predictor/README.md's choices table).
  RecentlySeen recently_seen = RecentlySeen::Fuse;

  /// Today's reproduction of the paper's pipeline (every v2 rule off, the pre-v2 defaults). Pinned by
  /// tests/predictor_paper_preset_test.cpp. Unlike the defaults (v2), it has no corroboration and no
  /// persistent clearing: every fused obstacle is output at birth and never re-checked against later scans,
  /// so it stays where the LiDAR now sees free space until retention_s after its last support.
  static PredictorDef paper() {
    PredictorDef d;
    d.window_s = 1.0;
    d.trigger_mean_turn_rad = 0.05;
    d.trigger_max_turn_rad = 0.15;
    d.reference_step_s = 0.0;
    d.min_speed_mps = 0.15;
    d.max_sample_gap_s = 0.5;
    d.clock_tolerance_s = 0.0;
    d.obstacle_clearance_m = 0.4;
    d.epsilon = 1e-3;
    d.velocity_source = VelocitySource::WindowStart;
    d.moving_window_start = false;
    d.trigger_span_steps = false;
    d.front_turn_source = TurnSource::Window;
    d.max_reaction_range_m = 1.0;
    d.shape_floor_m2 = 1e-3;
    d.sector_count = 72;
    d.gate_radius_m = 1.0;
    d.c1 = 1.1;
    d.c2 = 0.3;
    d.process_noise = 0.01;
    d.measurement_time_var_s2 = 0.25;
    d.measurement_shape_var = 0.01;
    d.retention_s = 3.0;
    d.cost_horizon_s = 3.0;
    d.cost_min = 0.1;
    d.cost_decay_s = 2.0;
    d.explain_visible = false;
    d.side_over_window = false;
    d.explain_visible_cause = false;
    d.ignore_recovery = false;
    d.reaction_time_s = 0.0;
    d.persistent_clearing = false;
    d.shape_orientation = ShapeOrientation::Paper;
    d.confirm_min_people = 0;
    d.confirm_min_frames = 0;
    d.explain_robot_cause = false;
    d.side_estimates = SideEstimates::Both;
    d.explain_own_shadow = false;
    d.single_support_window_retention = false;
    d.persistent_clearing_mean_ray = false;
    d.fresh_occupancy_time = false;
    d.output_recent_support = false;
    d.retain_until_cleared = false;
    d.explain_supporter_overlap = false;
    d.gate_mahalanobis = false;
    d.recently_seen = RecentlySeen::Fuse;
    return d;
  }
};

/// The valid range of one numeric PredictorDef field, in the field's unit: lo <= value (lo < value when
/// strict_lo) and value <= hi. NaN is never in range.
struct RealField {
  const char* key;  ///< the field's name, as in YAML (`predictor:` section)
  double PredictorDef::*member;
  double lo, hi;
  bool strict_lo = false;
};
struct IntField {
  const char* key;
  int PredictorDef::*member;
  int lo, hi;
};
/// Every numeric field with its range: the one list that check() and the scenario loader use.
std::span<const RealField> real_fields();
std::span<const IntField> int_fields();

/// True if `dt` seconds is longer than `limit` by more than `tolerance` (PredictorDef::clock_tolerance_s):
/// the one comparison of a duration with a window, a gap or a retention. Durations are differences of the
/// caller's stamps and carry their rounding (sums of a 0.05 s step land either side of the exact value), so
/// without a tolerance a duration that equals its limit is decided by where the clock starts
/// (tests/predictor_equivariance_test.cpp).
inline bool longer_than(double dt, double limit, double tolerance) {
  return dt > limit + tolerance;
}

/// s, how far apart two stamps may be and still be the same instant (a sample exactly window_s old, the
/// sample at a window's start): the clock tolerance, but at least the 1e-9 s the paper preset was pinned
/// with.
inline double same_instant_s(double clock_tolerance_s) {
  return clock_tolerance_s > 1e-9 ? clock_tolerance_s : 1e-9;
}

/// True if `dt` seconds (a span between two stamps) are at least `n` reference steps, a quarter step of
/// jitter allowed: dt >= (n - 1/4) * step. The allowance does not grow with n: a span has the jitter of its
/// two ends whatever lies between them. Always true for step <= 0 and dt >= 0.
inline bool at_least_steps(double dt, int n, double step) {
  return dt >= (static_cast<double>(n) - 0.25) * step;
}

/// True if `dt` seconds are at least one reference step (PredictorDef::reference_step_s): the one rule of
/// the window's reading and of support-frame counting. Three quarters of a step qualify: a real tracker's
/// reports jitter by milliseconds, and one that comes a little early is still a step after the one before
/// (at a strict step, a jittery 10 Hz tracker would be read at 5 Hz wherever a report came early), while a
/// 20 Hz tracker is still read every other report. Always true for step <= 0 (per report).
inline bool at_least_one_step(double dt, double step) {
  return at_least_steps(dt, 1, step);  // dt >= 0.75 * step
}

/// The names of an enum field's values, as in YAML (`velocity_source: window_start`): the one list that
/// check() and the scenario loader use, so a new value is added in one place.
template <class E>
using EnumNames = std::span<const std::pair<const char*, E>>;
EnumNames<VelocitySource> velocity_source_names();
EnumNames<TurnSource> turn_source_names();
EnumNames<ShapeOrientation> shape_orientation_names();
EnumNames<SideEstimates> side_estimates_names();
EnumNames<RecentlySeen> recently_seen_names();

/// One thing wrong with a PredictorDef.
struct DefProblem {
  std::string field;    ///< e.g. "window_s"
  std::string message;  ///< e.g. "value -1 is out of range (0, 60]"
};
/// What is wrong with `def`: every numeric field outside its range, an enum outside its values, and
/// trigger_max_turn_rad < trigger_mean_turn_rad. Empty = usable. Predictor's constructor refuses a def with
/// any problem (std::invalid_argument naming them all), so an update() never runs on one.
std::vector<DefProblem> check(const PredictorDef& def);

}  // namespace crowdsight::predictor
