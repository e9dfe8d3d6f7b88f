// EDEM's RVD rolling friction (relative velocity dependent; 3-D form of Ai et al. 2011 type A).
//
//   tau_i = -mu_r L R* w_rel/|w_rel|,  w_rel = w_i - w_j,   tau_j = -tau_i
//
// L is the patch's load. R* is the equivalent radius (R_i against a wall). Reference: EDEM "Rolling
// Friction" help page (RVD); Ai, Chen, Rotter, Ooi, Powder Technol. 206 (2011) 269, model A.
//
// demcal choice: the torque is capped so that it cannot reverse w_rel within one step:
// |tau| dt (1/I_i + 1/I_j) <= |w_rel|, i.e. |tau| <= I_red |w_rel| / dt with 1/I_red = 1/I_i + 1/I_j
// (an inertia of 0 = a wall or unknown counts as infinite). See rolling_standard.hpp for why.
#pragma once

#include <Eigen/Core>
#include <algorithm>

#include "contact/rolling_standard.hpp"

namespace demcal::refsolver::contact {

/// Reduced inertia 1/I_red = 1/I_i + 1/I_j, where 0 means infinite; 0 if both are infinite.
inline double reduced_inertia(double I_i, double I_j) {
  const double inv = (I_i > 0.0 ? 1.0 / I_i : 0.0) + (I_j > 0.0 ? 1.0 / I_j : 0.0);
  return inv > 0.0 ? 1.0 / inv : 0.0;
}

/// RVD rolling torque on body i, N m (body j gets the opposite).
inline Eigen::Vector3d rolling_rvd_torque(const Eigen::Vector3d& w_rel, double mu_r, double load,
                                          double R_star, double I_red, double dt) {
  return capped_rolling_torque(w_rel, mu_r * load * R_star, I_red, dt);
}

}  // namespace demcal::refsolver::contact
