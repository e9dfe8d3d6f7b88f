// EDEM's standard rolling friction (constant directional torque, EDEM's default).
//
//   tau_i = -mu_r L R_i w_i/|w_i|     applied to each body with its own angular velocity w_i and
//                                     its contact distance R_i (here: the sphere's contact radius)
//
// L is the patch's load (elastic Hertz force or JKR's repulsive reading). Against a wall only the
// particle gets the torque. Reference: EDEM "Rolling Friction" help page (standard model);
// Zhou et al., Physica A 269 (1999) 536.
//
// demcal choice (not EDEM): the torque is capped so that it cannot reverse w within one step,
// |tau| dt <= I |w|, with I the body's scalar moment of inertia. EDEM applies the full torque, so a
// body at rest chatters (w flips sign every step) and a sphere on an incline with tan(theta) <= mu_r
// creeps; with the cap it comes to rest and stays. The cap is per contact; I <= 0 disables it.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <limits>

namespace demcal::refsolver::contact {

/// Torque magnitude that would stop angular speed w (rad/s) of inertia I (kg m^2) in one step dt;
/// +inf when the cap is disabled (I <= 0 or dt <= 0).
inline double stopping_torque(double I, double w, double dt) {
  return (I > 0.0 && dt > 0.0) ? I * w / dt : std::numeric_limits<double>::infinity();
}

/// A rolling torque of at most `limit` (N m) opposing w, capped by stopping_torque(I, |w|, dt) so
/// that it cannot reverse w within one step: -min(limit, I |w| / dt) w / |w|; 0 for w = 0. Every
/// capped rolling law (standard, RVD, and the engine's stick-slip constraint) is this function.
inline Eigen::Vector3d capped_rolling_torque(const Eigen::Vector3d& w, double limit, double I,
                                             double dt) {
  const double w2 = w.squaredNorm();
  if (w2 == 0.0) return Eigen::Vector3d::Zero();
  // Capped (the stopping torque I |w| / dt is within the limit): -(I / dt) w, compared squared so
  // that the common case of a body held at rest needs no square root or division by |w|.
  if (I > 0.0 && dt > 0.0) {
    const double k = I / dt;
    if (k * k * w2 <= limit * limit) return -k * w;
  }
  return (-limit / std::sqrt(w2)) * w;
}

/// Standard rolling torque on one body, N m: mu_r load arm opposing w, capped by stopping_torque.
inline Eigen::Vector3d rolling_standard_torque(const Eigen::Vector3d& w, double mu_r, double load,
                                               double arm, double I, double dt) {
  return capped_rolling_torque(w, mu_r * load * arm, I, dt);
}

}  // namespace demcal::refsolver::contact
