// Optimal reciprocal collision avoidance (private to sim/), after J. van den Berg, S.J. Guy,
// M. Lin, D. Manocha, "Reciprocal n-body collision avoidance", Robotics Research (ISRR 2009),
// Springer 2011. Written from the paper; the 2D linear programs are our own code.
//
// For walker A and each of its max_neighbors nearest people B (centres within neighbor_distance):
//   VO^tau_{A|B} = { v : exists t in [0, tau], t v in D(p_B - p_A, r_A + r_B) }   (truncated cone)
//   u = (point of dVO nearest to v_A - v_B) - (v_A - v_B);  n = outward normal there
//   ORCA^tau_{A|B} = { v : (v - (v_A + u/2)) . n >= 0 }       (each side takes half the avoidance)
// Already overlapping: the cone is replaced by the disc D((p_B - p_A)/dt, (r_A + r_B)/dt).
// Static obstacles (all convex, given as their nearest surface point s at distance d, unit
// direction m = (s - p_A)/d): the half-plane  v . m <= (d - r_A) / tau_obs  (or (d - r_A)/dt when
// overlapping) — the walker does not reach the obstacle's tangent line at s within tau_obs. It is a
// conservative subset of the segment velocity obstacles of the RVO2 library (it also forbids
// grazing past a corner at full speed), and it takes the whole avoidance (obstacles do not move).
// The new velocity is the point of the intersection of all half-planes and the disc of radius
// v_max = max_speed_factor * v0 closest to the preferred velocity v0 e (e: unit vector to the
// target): an incremental 2D linear program; when infeasible, the velocity that minimises the
// largest violation of the people's half-planes while keeping the obstacles' (the paper's 3D LP,
// solved by projection). Finally |v_new - v_A| <= accel_max dt.
#pragma once

#include "local_model.hpp"

namespace crowdsight::sim::detail {

/// A half-plane of permitted velocities: those on the left of `direction` through `point`.
struct OrcaLine {
  Vec2 point = Vec2::Zero();  ///< m/s
  Vec2 direction{1.0, 0.0};   ///< unit
};

/// The ORCA half-plane of A induced by B (relative position p = p_B - p_A, velocities, radii).
OrcaLine orca_line(const Vec2& rel_position, const Vec2& v_a, const Vec2& v_b, double combined_radius,
                   double time_horizon, double dt);

/// The velocity in all half-planes and |v| <= max_speed nearest to `preferred`; lines[0, hard) are
/// obstacle lines kept even when the rest is infeasible. Returns the number of lines satisfied
/// in the first pass (== lines.size() when feasible).
std::size_t orca_solve(const std::vector<OrcaLine>& lines, std::size_t hard, double max_speed,
                       const Vec2& preferred, Vec2& result);

/// New velocity (m/s) of the walker after one step (scratch: reused line buffer).
Vec2 orca_step(const OrcaDef& def, const AgentInput& me, const std::vector<Neighbor>& people,
               const std::vector<ObstaclePoint>& obstacles, std::vector<OrcaLine>& scratch);

}  // namespace crowdsight::sim::detail
