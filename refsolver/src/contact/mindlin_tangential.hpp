// Mindlin no-slip tangential force with EDEM's damping and a Coulomb limit.
//
//   S_t   = 8 G* sqrt(R* d) = 8 G* a       (a: the patch's contact radius; JKR's a under JKR)
//   d_t  += v_t dt                          (incremental spring, v_t = tangential part of v_rel)
//   F_t   = -S_t d_t - 2 sqrt(5/6) beta sqrt(S_t m*) v_t     (stick)
//   |S_t d_t| > mu_s L  ->  F_t = -mu_s L d_t/|d_t|, d_t = -F_t/S_t, no damping   (slide)
//   1/G* = (2 - nu_i)/G_i + (2 - nu_j)/G_j (mixing rule)
//
// L is the patch's load (elastic Hertz force, or JKR F + 2 F_pullout). Sliding follows EDEM's API
// sample: the spring force alone is tested against the limit; when sliding the spring is scaled
// to the limit (so it holds exactly mu_s L) and the damping is dropped; when sticking the damping
// is added on top (so the total may exceed mu_s L for one step, as in EDEM).
//
// The spring is stored in the world frame. The engine does not rotate it, so each step it is first
// projected onto the current tangent plane (normal component removed, magnitude kept): this is the
// "rotated with the contact" rule of Mindlin springs (LIGGGHTS tangential_model_history does the
// same). Reference: Mindlin & Deresiewicz (1953); EDEM Hertz-Mindlin help page and API sample.
#pragma once

#include <Eigen/Core>
#include <cmath>

namespace demcal::refsolver::contact {

/// Mixing rule: equivalent shear modulus of two materials, Pa.
inline double equivalent_shear_modulus(double G_i, double nu_i, double G_j, double nu_j) {
  return 1.0 / ((2.0 - nu_i) / G_i + (2.0 - nu_j) / G_j);
}

/// Remove the normal component of a stored tangential vector, keeping its magnitude. A vector
/// (almost) along the normal has no tangential direction left and is zeroed.
inline void project_to_tangent_plane(const Eigen::Vector3d& n, Eigen::Vector3d& s) {
  const double mag2 = s.squaredNorm();
  if (mag2 == 0.0) return;
  s -= s.dot(n) * n;
  const double proj2 = s.squaredNorm();
  if (proj2 > 1e-24 * mag2)
    s *= std::sqrt(mag2 / proj2);
  else
    s.setZero();
}

struct TangentialForce {
  Eigen::Vector3d force = Eigen::Vector3d::Zero();  ///< on i, N
  bool sliding = false;
};

/// One step of the Mindlin tangential law. spring: 3 doubles of history (d_t, m), updated.
/// n: unit normal towards i; v_rel: velocity of i relative to j at the contact, m/s; a: contact
/// radius, m; limit: mu_s * load, N; factor: damping factor 2 sqrt(5/6)(-beta).
inline TangentialForce mindlin_tangential(const Eigen::Vector3d& n, const Eigen::Vector3d& v_rel,
                                          double dt, double G_star, double a, double m_star,
                                          double factor, double limit, double* spring) {
  Eigen::Map<Eigen::Vector3d> d_t(spring);
  Eigen::Vector3d s = d_t;
  project_to_tangent_plane(n, s);
  const Eigen::Vector3d v_t = v_rel - v_rel.dot(n) * n;
  s += v_t * dt;

  TangentialForce out;
  const double S_t = 8.0 * G_star * a;
  const Eigen::Vector3d f_spring = -S_t * s;
  const double f_mag = f_spring.norm();
  if (f_mag > limit) {
    // Slide: spring force scaled to the limit, spring reset to hold it, no damping.
    out.sliding = true;
    out.force = f_spring * (limit / f_mag);
    s = S_t > 0.0 ? Eigen::Vector3d(-out.force / S_t) : Eigen::Vector3d::Zero();
  } else {
    out.force = f_spring - factor * std::sqrt(S_t * m_star) * v_t;
  }
  d_t = s;
  return out;
}

}  // namespace demcal::refsolver::contact
