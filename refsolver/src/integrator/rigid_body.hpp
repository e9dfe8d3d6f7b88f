// Rigid-body time integration: velocity Verlet for translation, NO_SQUISH for rotation.
//
// Rotation (Miller, Eleftheriou, Pattnaik, Ndirango, Newns & Martyna, J. Chem. Phys. 116, 8649
// (2002), "NO_SQUISH"; the same splitting as Dullweber, Leimkuhler & McLachlan 1997): the free
// rigid body Hamiltonian H = sum_k L_k^2 / (2 I_k) (L = body-frame angular momentum) is split into
// its three terms; each term alone is a rotation about one principal axis at constant rate, which
// is integrated exactly. The symmetric sequence
//     R_3(h/2) R_2(h/2) R_1(h) R_2(h/2) R_3(h/2)
// is symplectic, time-reversible and second order. Each sub-rotation turns the body by phi about
// its axis k and the body-frame momentum by -phi about the same axis, so the world angular momentum
// is conserved to round-off and the quaternion stays unit length. Torques enter as half kicks of
// the world angular momentum around the free rotation (the Verlet "kick-drift-kick" pattern).
#pragma once

#include <cmath>

#include "demcal/refsolver/state.hpp"

namespace demcal::refsolver::integrator {

/// Exact free rotation about body axis k for time h: q <- q (cos phi/2, sin phi/2 e_k) and
/// L <- rot_k(-phi) L, phi = L_k / I_k h.
inline void rotate_about_axis(Quat& q, Vec3& L, const Vec3& inv_inertia, int k, double h) {
  const double phi = L[k] * inv_inertia[k] * h;
  const double c = std::cos(phi), s = std::sin(phi);
  const int a = (k + 1) % 3, b = (k + 2) % 3;  // the two other axes, right-handed (a, b, k)
  const double La = L[a], Lb = L[b];
  L[a] = La * c + Lb * s;
  L[b] = Lb * c - La * s;
  const double ch = std::cos(0.5 * phi), sh = std::sin(0.5 * phi);
  Quat r(ch, 0, 0, 0);
  r.vec()[k] = sh;
  q = q * r;
}

/// NO_SQUISH free rotation for time h (the drift of the rotational Verlet step). Renormalises q
/// to remove round-off growth (the exact map keeps it unit).
///
/// A body with equal principal moments (every single sphere) rotates at constant omega about a
/// fixed axis, and L stays constant in the body frame: that is done exactly, in one rotation (the
/// splitting would add an O(h^2) phase error and cost five).
inline void free_rotation(Quat& q, Vec3& L, const Vec3& inv_inertia, double h) {
  if (inv_inertia[0] == inv_inertia[1] && inv_inertia[1] == inv_inertia[2]) {
    const Vec3 w = L * inv_inertia[0];
    const double rate = w.norm();
    if (rate == 0.0) return;
    const double half = 0.5 * rate * h;
    const Vec3 axis = w / rate;
    q = q * Quat(std::cos(half), std::sin(half) * axis.x(), std::sin(half) * axis.y(),
                 std::sin(half) * axis.z());
    q.normalize();
    return;
  }
  rotate_about_axis(q, L, inv_inertia, 2, 0.5 * h);
  rotate_about_axis(q, L, inv_inertia, 1, 0.5 * h);
  rotate_about_axis(q, L, inv_inertia, 0, h);
  rotate_about_axis(q, L, inv_inertia, 1, 0.5 * h);
  rotate_about_axis(q, L, inv_inertia, 2, 0.5 * h);
  q.normalize();
}

/// World angular velocity from body-frame angular momentum: omega = R(q) I^-1 L.
inline Vec3 world_angular_velocity(const Quat& q, const Vec3& L, const Vec3& inv_inertia) {
  return q * L.cwiseProduct(inv_inertia);
}

/// Half kick of the body-frame angular momentum by a world torque: L += R(q)^T tau h.
inline void angular_kick(const Quat& q, Vec3& L, const Vec3& torque_world, double h) {
  L += q.conjugate() * (torque_world * h);
}

}  // namespace demcal::refsolver::integrator
