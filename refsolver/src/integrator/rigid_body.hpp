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
// Bodies with three equal moments (spheres) and symmetric tops (two equal: the peanut, the scallion)
// have closed-form free rotations, used instead of the splitting: exact, and cheaper.
#pragma once

#include <cmath>

#include "demcal/refsolver/state.hpp"

namespace demcal::refsolver::integrator {

/// cos(x) and sin(x)/x from x^2. Below |x| = 0.02 (every DEM step: |x| = |w| dt / 2 is ~1e-3
/// and less) by their Taylor series to x^6: the first omitted terms are x^8/8! < 7e-19 and
/// x^8/9! < 8e-20, below double round-off, so this is as exact as std::cos/std::sin and about ten
/// times cheaper (the rotation was a third of the step time with libm's sincos).
inline void cos_sinc(double x2, double& c, double& sinc) {
  if (x2 < 4e-4) {
    c = 1.0 - x2 * (1.0 / 2 - x2 * (1.0 / 24 - x2 * (1.0 / 720)));
    sinc = 1.0 - x2 * (1.0 / 6 - x2 * (1.0 / 120 - x2 * (1.0 / 5040)));
    return;
  }
  const double x = std::sqrt(x2);
  c = std::cos(x);
  sinc = std::sin(x) / x;
}

/// L <- rot_k(-phi) L, from the half angle's sin sh and cos ch: cos phi = 1 - 2 sh^2 and
/// sin phi = 2 sh ch (one turn of the body-frame momentum for rotate_about_axis and the tops).
inline void turn_momentum_about_axis(Vec3& L, int k, double sh, double ch) {
  const double c = 1.0 - 2.0 * sh * sh, s = 2.0 * sh * ch;
  const int a = (k + 1) % 3, b = (k + 2) % 3;  // the two other axes, right-handed (a, b, k)
  const double La = L[a], Lb = L[b];
  L[a] = La * c + Lb * s;
  L[b] = Lb * c - La * s;
}

/// Exact free rotation about body axis k for time h: q <- q (cos phi/2, sin phi/2 e_k) and
/// L <- rot_k(-phi) L, phi = L_k / I_k h.
inline void rotate_about_axis(Quat& q, Vec3& L, const Vec3& inv_inertia, int k, double h) {
  const double half = 0.5 * L[k] * inv_inertia[k] * h;
  double ch, sinc;
  cos_sinc(half * half, ch, sinc);
  const double sh = sinc * half;
  turn_momentum_about_axis(L, k, sh, ch);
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
    // q <- q exp(w h / 2): (cos |x|, sin|x|/|x| x) with x = w h / 2; no square root on the
    // small-angle path.
    const Vec3 x = L * (inv_inertia[0] * 0.5 * h);
    const double x2 = x.squaredNorm();
    if (x2 == 0.0) return;
    double c, sinc;
    cos_sinc(x2, c, sinc);
    q = q * Quat(c, sinc * x.x(), sinc * x.y(), sinc * x.z());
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

/// Exact free rotation for time h of N symmetric tops side by side, body b with equal moments I
/// on the two axes other than k[b]. A top's body-frame angular velocity is w = L / I + kappa e_k,
/// kappa = (1/I_k - 1/I) L_k (L_k is constant), so its attitude is R(h) = R exp(h [L/I]x)
/// exp(h kappa [e_k]x) and L turns by -kappa h about e_k (Euler's equations: dL/dt = L x w =
/// -kappa e_k x L). Differentiating, dR/dt = R [exp(-kappa t [e_k]x) L / I + kappa e_k]x = R [w]x.
/// Two rotations instead of the splitting's five, and no splitting error: any step h gives the
/// exact motion. Each body's operations are one dependency chain, so N of them are issued phase
/// by phase (as free_rotation_split); N = 1 is the same operations, so the same bits.
template <int N>
inline void rotate_symmetric_tops(Quat* const q[N], Vec3* const L[N], const Vec3* const inv[N],
                                  const int k[N], double h) {
  double pw[N], px[N], py[N], pz[N];  // exp(h [L/I]x) = (cos |x|, sin|x|/|x| x), x = L h / (2 I)
  double ch[N], sh[N];                // exp(h kappa [e_k]x) = (cos(phi/2), sin(phi/2) e_k)
  for (int b = 0; b < N; ++b) {
    const Vec3& l = *L[b];
    const int kb = k[b], a = (kb + 1) % 3;
    const double s = inv[b]->coeff(a) * 0.5 * h;
    const double x0 = l.x() * s, x1 = l.y() * s, x2 = l.z() * s;
    double c, sinc;
    cos_sinc(x0 * x0 + x1 * x1 + x2 * x2, c, sinc);
    pw[b] = c;
    px[b] = sinc * x0;
    py[b] = sinc * x1;
    pz[b] = sinc * x2;
    const double half = 0.5 * (inv[b]->coeff(kb) - inv[b]->coeff(a)) * l[kb] * h;
    double c2, sinc2;
    cos_sinc(half * half, c2, sinc2);
    ch[b] = c2;
    sh[b] = sinc2 * half;
  }
  for (int b = 0; b < N; ++b) {
    // e = p r, r = (ch, sh e_k): with u = sh e_k, e = (pw ch - p.u, pw u + ch p + p x u).
    const double c = ch[b], t = sh[b];
    double ew = pw[b] * c, ex = px[b] * c, ey = py[b] * c, ez = pz[b] * c;
    switch (k[b]) {
      case 0:
        ew -= px[b] * t, ex += pw[b] * t, ey += pz[b] * t, ez -= py[b] * t;
        break;
      case 1:
        ew -= py[b] * t, ey += pw[b] * t, ez += px[b] * t, ex -= pz[b] * t;
        break;
      default:
        ew -= pz[b] * t, ez += pw[b] * t, ex += py[b] * t, ey -= px[b] * t;
        break;
    }
    // q <- q e, written out, then one Newton step for 1/sqrt(|q|^2) (the exact rotations keep
    // |q| = 1 up to round-off; rotate_isotropic says why that suffices).
    Quat& qb = *q[b];
    const double qw = qb.w(), qx = qb.x(), qy = qb.y(), qz = qb.z();
    const double nw = qw * ew - qx * ex - qy * ey - qz * ez;
    const double nx = qw * ex + qx * ew + (qy * ez - qz * ey);
    const double ny = qw * ey + qy * ew + (qz * ex - qx * ez);
    const double nz = qw * ez + qz * ew + (qx * ey - qy * ex);
    const double f = 0.5 * (3.0 - (nw * nw + nx * nx + ny * ny + nz * nz));
    qb = Quat(nw * f, nx * f, ny * f, nz * f);
    turn_momentum_about_axis(*L[b], k[b], t, c);  // L turns by -phi about e_k
  }
}

/// rotate_symmetric_tops for one body.
inline void rotate_symmetric_top(Quat& q, Vec3& L, const Vec3& inv_inertia, int k, double h) {
  Quat* qs[1] = {&q};
  Vec3* Ls[1] = {&L};
  const Vec3* is[1] = {&inv_inertia};
  const int ks[1] = {k};
  rotate_symmetric_tops<1>(qs, Ls, is, ks, h);
}

/// free_rotation of N bodies with unequal principal moments (the splitting branch) side by side:
/// the same operations on each body as free_rotation, so the same bits, but issued sub-rotation
/// by sub-rotation across the N bodies. One body's five sub-rotations and the renormalisation are
/// a single dependency chain (each needs the momentum the previous one turned) that leaves the
/// processor idle between its long-latency steps; N independent chains fill those gaps (the
/// rotation was a quarter of a peanut pile's step).
template <int N>
inline void free_rotation_split(Quat* const q[N], Vec3* const L[N], const Vec3* const inv[N],
                                double h) {
  Quat qq[N];
  Vec3 LL[N], ii[N];
  for (int b = 0; b < N; ++b) {
    qq[b] = *q[b];
    LL[b] = *L[b];
    ii[b] = *inv[b];
  }
  for (int b = 0; b < N; ++b) rotate_about_axis(qq[b], LL[b], ii[b], 2, 0.5 * h);
  for (int b = 0; b < N; ++b) rotate_about_axis(qq[b], LL[b], ii[b], 1, 0.5 * h);
  for (int b = 0; b < N; ++b) rotate_about_axis(qq[b], LL[b], ii[b], 0, h);
  for (int b = 0; b < N; ++b) rotate_about_axis(qq[b], LL[b], ii[b], 1, 0.5 * h);
  for (int b = 0; b < N; ++b) rotate_about_axis(qq[b], LL[b], ii[b], 2, 0.5 * h);
  for (int b = 0; b < N; ++b) {
    qq[b].normalize();
    *q[b] = qq[b];
    *L[b] = LL[b];
  }
}

/// Drift of a body with equal principal moments (a single sphere) from its world angular velocity
/// w: q <- exp(w h / 2) q, the exact rotation by |w| h about w (the world-frame form of
/// free_rotation's isotropic branch; w and the world angular momentum stay constant). The engine
/// uses it with the world angular momentum it keeps for such bodies, so a sphere's step needs one
/// quaternion rotation of a vector instead of four.
inline void rotate_isotropic(Quat& q, const Vec3 w, double h) {
  const double hx = 0.5 * h;
  const double x0 = w.x() * hx, x1 = w.y() * hx, x2 = w.z() * hx;
  const double r2 = x0 * x0 + x1 * x1 + x2 * x2;
  if (r2 == 0.0) return;
  double c, sinc;
  cos_sinc(r2, c, sinc);
  const double e1 = sinc * x0, e2 = sinc * x1, e3 = sinc * x2;  // e = (c, e1, e2, e3)
  // q <- e q, written out (plain scalars: this runs once per body per step).
  const double qw = q.w(), qx = q.x(), qy = q.y(), qz = q.z();
  double nw = c * qw - e1 * qx - e2 * qy - e3 * qz;
  double nx = c * qx + qw * e1 + (e2 * qz - e3 * qy);
  double ny = c * qy + qw * e2 + (e3 * qx - e1 * qz);
  double nz = c * qz + qw * e3 + (e1 * qy - e2 * qx);
  // The exact rotation keeps |q| = 1 up to round-off e = |q|^2 - 1 ~ 1e-16; one Newton step for
  // 1/sqrt(1 + e), (3 - |q|^2) / 2, removes it to O(e^2) without a square root or division.
  const double f = 0.5 * (3.0 - (nw * nw + nx * nx + ny * ny + nz * nz));
  q = Quat(nw * f, nx * f, ny * f, nz * f);
}

/// R(q)^T v for a unit quaternion q (world -> body), written out: t = 2 (v x u), v + w t - u x t.
inline Vec3 rotate_to_body(const Quat& q, const Vec3 v) {
  const double w = q.w(), ux = q.x(), uy = q.y(), uz = q.z();
  const double tx = 2.0 * (v.y() * uz - v.z() * uy);
  const double ty = 2.0 * (v.z() * ux - v.x() * uz);
  const double tz = 2.0 * (v.x() * uy - v.y() * ux);
  return Vec3(v.x() + w * tx - (uy * tz - uz * ty), v.y() + w * ty - (uz * tx - ux * tz),
              v.z() + w * tz - (ux * ty - uy * tx));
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
