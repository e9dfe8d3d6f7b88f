// Type C rolling resistance (elastic-plastic spring-dashpot; EDEM "Rolling Friction" type C),
// after Ai, Chen, Rotter, Ooi, Powder Technol. 206 (2011) 269, model C.
//
//   k_r  = 2.25 S_n mu_r^2 R_r^2                    (S_n: the patch's normal stiffness, R_r = R*)
//   M_k += -k_r w_r dt,  |M_k| <= M_max = mu_r R_r L (spring torque, capped = full mobilisation)
//   M_d  = -eta 2 sqrt(I_r k_r) w_r   while |M_k| < M_max; 0 at the cap (Ai's f = 0)
//   1/I_r = 1/(I_i + m_i r_i^2) + 1/(I_j + m_j r_j^2)   (a wall, m_j = 0, adds nothing)
//   tau_i = M_k + M_d,  tau_j = -tau_i
//
// demcal choices: w_r is the rolling part of w_rel = w_i - w_j (its component in the tangent
// plane; twisting about the normal is not resisted by this law), and the stored spring torque is
// projected onto the current tangent plane each step, keeping its magnitude, exactly like the
// tangential spring. The spring torque is history (3 doubles, N m, world frame).
#pragma once

#include <Eigen/Core>
#include <cmath>

#include "contact/mindlin_tangential.hpp"

namespace demcal::refsolver::contact {

/// Rolling inertia of Ai et al.: 1/I_r = 1/(I_i + m_i r_i^2) + 1/(I_j + m_j r_j^2), m_j = 0 = wall.
inline double type_c_rolling_inertia(double I_i, double m_i, double r_i, double I_j, double m_j,
                                     double r_j) {
  double inv = 1.0 / (I_i + m_i * r_i * r_i);
  if (m_j > 0.0) inv += 1.0 / (I_j + m_j * r_j * r_j);
  return 1.0 / inv;
}

/// Type C rolling stiffness k_r = 2.25 S_n mu_r^2 R_r^2, N m/rad.
inline double type_c_stiffness(double S_n, double mu_r, double R_r) {
  return 2.25 * S_n * mu_r * mu_r * R_r * R_r;
}

/// One step of the type C law; returns the torque on i, N m. spring: 3 doubles of history (M_k).
inline Eigen::Vector3d rolling_type_c_torque(const Eigen::Vector3d& n, const Eigen::Vector3d& w_rel,
                                             double dt, double S_n, double mu_r, double R_r,
                                             double load, double I_r, double eta, double* spring) {
  Eigen::Map<Eigen::Vector3d> stored(spring);
  Eigen::Vector3d M_k = stored;
  project_to_tangent_plane(n, M_k);
  const Eigen::Vector3d w_r = w_rel - w_rel.dot(n) * n;
  const double k_r = type_c_stiffness(S_n, mu_r, R_r);
  M_k -= k_r * dt * w_r;
  const double M_max = mu_r * R_r * load;
  const double mag = M_k.norm();
  Eigen::Vector3d torque;
  if (mag >= M_max) {
    if (mag > 0.0) M_k *= M_max / mag;
    torque = M_k;
  } else {
    torque = M_k - eta * 2.0 * std::sqrt(I_r * k_r) * w_r;
  }
  stored = M_k;
  return torque;
}

}  // namespace demcal::refsolver::contact
