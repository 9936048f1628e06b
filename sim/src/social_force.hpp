// The social force model (private to sim/): Helbing & Molnar, Phys. Rev. E 51, 4282 (1995), in the
// circular specification of Helbing, Farkas & Vicsek, Nature 407, 487 (2000), with its body force
// and sliding friction; all terms per unit mass (accelerations, m/s^2). For walker i:
//
//   dv_i/dt = (v0_i e_i - v_i) / tau                                    driving term
//           + sum_j [ A exp((r_ij - d_ij)/B) w(phi_ij) + k g(r_ij - d_ij) ] n_ij
//           + sum_j kappa g(r_ij - d_ij) ((v_j - v_i) . t_ij) t_ij      (people j)
//           + sum_W [ A_w exp((r_i - d_iW)/B_w) + k g(r_i - d_iW) ] n_iW
//           - sum_W kappa g(r_i - d_iW) (v_i . t_iW) t_iW              (obstacles W)
//
//   e_i: unit vector to the target; d_ij: centre distance, r_ij = r_i + r_j, n_ij = (x_i - x_j)/d_ij,
//   t_ij = n_ij rotated +90 deg; d_iW, n_iW: distance and unit vector from the obstacle's nearest
//   surface point to x_i; g(x) = max(x, 0) (contact only);
//   w(phi) = lambda + (1 - lambda) (1 + cos phi) / 2, phi the angle between i's direction of motion
//   and -n_ij (the anisotropy: people ahead matter more than people behind).
// Semi-implicit Euler with the step dt; |v| is capped at max_speed_factor * v0. Only the
// max_neighbors nearest people (centre distance) and surfaces within `range` take part.
#pragma once

#include "local_model.hpp"

namespace crowdsight::sim::detail {

/// New velocity (m/s) of the walker after one step of dt.
Vec2 social_force_step(const SocialForceDef& def, const AgentInput& me, const std::vector<Neighbor>& people,
                       const std::vector<ObstaclePoint>& obstacles);

}  // namespace crowdsight::sim::detail
