// Hertz-Mindlin with JKR cohesion, EDEM's documented form.
//
//   F_JKR(a) = -4 sqrt(pi gamma E*) a^(3/2) + 4 E* a^3 / (3 R*)     (> 0 repulsive)
//   d(a)     = a^2/R* - sqrt(4 pi gamma a / E*)
//   a_c      = [ (9 pi gamma R*^2 / (2 E*)) (3/4 - 1/sqrt 2) ]^(1/3),  d_c = d(a_c) < 0
//   loading and unloading on the same curve; for d < d_c no force.
//
// Given the overlap d we need a: with s = sqrt(a), d(a) = d is the quartic
//   f(s) = s^4 - c R* s - d R* = 0,  c = sqrt(4 pi gamma / E*),
// convex in s with its minimum at s_min = (c R*/4)^(1/3) (d's minimum over a, the displacement-
// controlled snap-off of classic JKR). We take the root on the stable branch s >= s_min, by Newton
// from s0 = max((2cR*)^(1/3), (2 max(d,0) R*)^(1/4)), where f(s0) >= 0: on a convex increasing
// function Newton from the right converges monotonically, with no bracket to lose.
//
// Consequences of the documented form (docs/contact-laws.md): it is classic JKR with work of
// adhesion w = 2 gamma, so the tensile maximum along the curve is 3 pi gamma R*, twice EDEM's
// stated pull-out force 1.5 pi gamma R*; and EDEM's a_c is the point where F = -1.5 pi gamma R*,
// which lies on the unstable branch (a_c < s_min^2). So d_c sits just above d's minimum, a root on
// the stable branch exists for all d >= d_c, and at d_c the force jumps from about -1.85 pi gamma R*
// to 0 (snap-off, as in any displacement-controlled JKR contact).
//
// Hysteresis: before first touch (flag 0) nothing acts at a gap; the flag is set when d > 0; the
// force then acts down to d_c, where the flag is cleared. Friction and rolling load (EDEM's text is
// cut off; the common reading): L = F_JKR + 2 F_pullout = F_JKR + 3 pi gamma R* >= 0.
// Reference: EDEM "Hertz-Mindlin with JKR" help page; Johnson, Kendall, Roberts (1971).
#pragma once

#include <algorithm>
#include <cmath>
#include <numbers>

#include "contact/hertz_normal.hpp"
#include "contact/patch.hpp"

namespace demcal::refsolver::contact {

/// F_JKR(a), N.
inline double jkr_force(double E_star, double R_star, double gamma, double a) {
  constexpr double pi = std::numbers::pi;
  return -4.0 * std::sqrt(pi * gamma * E_star) * a * std::sqrt(a) +
         4.0 * E_star * a * a * a / (3.0 * R_star);
}

/// d(a), m.
inline double jkr_overlap(double E_star, double R_star, double gamma, double a) {
  return a * a / R_star - std::sqrt(4.0 * std::numbers::pi * gamma * a / E_star);
}

/// EDEM's critical contact radius a_c, m.
inline double jkr_critical_radius(double E_star, double R_star, double gamma) {
  constexpr double pi = std::numbers::pi;
  return std::cbrt(9.0 * pi * gamma * R_star * R_star / (2.0 * E_star) *
                   (0.75 - 1.0 / std::numbers::sqrt2));
}

/// d_c = d(a_c) <= 0, m: below it no force acts.
inline double jkr_critical_overlap(double E_star, double R_star, double gamma) {
  return jkr_overlap(E_star, R_star, gamma, jkr_critical_radius(E_star, R_star, gamma));
}

/// EDEM's stated pull-out force magnitude, 1.5 pi gamma R*, N.
inline double jkr_pullout_force(double R_star, double gamma) {
  return 1.5 * std::numbers::pi * gamma * R_star;
}

/// The constants of a JKR contact that depend only on E*, R* and gamma (the engine computes them
/// once per neighbour-list rebuild instead of per contact per step; results are the same bits).
struct JkrConstants {
  double critical_overlap = 0.0;  ///< d_c = jkr_critical_overlap, m (<= 0)
  double cR = 0.0;                ///< sqrt(4 pi gamma / E*) R*, m^(3/2)
  double s_floor = 0.0;           ///< cbrt(2 cR): Newton's lowest starting point for sqrt(a), m^(1/2)
  double pullout2 = 0.0;          ///< 2 jkr_pullout_force(R*, gamma), N
  // jkr_force's factors, each the same first operations jkr_force does (so the same bits):
  double force_a32 = 0.0;         ///< -4 sqrt(pi gamma E*), N m^(-3/2)
  double force_e4 = 0.0;          ///< 4 E*, Pa
  double force_r3 = 0.0;          ///< 3 R*, m
};

/// JkrConstants for gamma > 0.
inline JkrConstants jkr_constants(double E_star, double R_star, double gamma) {
  JkrConstants c;
  c.critical_overlap = jkr_critical_overlap(E_star, R_star, gamma);
  c.cR = std::sqrt(4.0 * std::numbers::pi * gamma / E_star) * R_star;
  c.s_floor = std::cbrt(2.0 * c.cR);
  c.pullout2 = 2.0 * jkr_pullout_force(R_star, gamma);
  c.force_a32 = -4.0 * std::sqrt(std::numbers::pi * gamma * E_star);
  c.force_e4 = 4.0 * E_star;
  c.force_r3 = 3.0 * R_star;
  return c;
}

/// jkr_force(E*, R*, gamma, a) from the pair's constants, N: the same operations in the same
/// order, without recomputing sqrt(pi gamma E*).
inline double jkr_force(const JkrConstants& c, double a) {
  return c.force_a32 * a * std::sqrt(a) + c.force_e4 * a * a * a / c.force_r3;
}

/// Contact radius a on the stable branch for overlap d >= the minimum of d(a), m, with the pair's
/// constants precomputed.
inline double jkr_contact_radius(const JkrConstants& c, double R_star, double d) {
  const double cR = c.cR;
  const double dR = d * R_star;
  double s = std::max(c.s_floor, std::sqrt(std::sqrt(2.0 * std::max(dR, 0.0))));
  for (int it = 0; it < 100; ++it) {
    const double s2 = s * s;
    const double f = s2 * s2 - cR * s - dR;
    const double fp = 4.0 * s2 * s - cR;
    if (!(fp > 0.0)) break;  // reached the fold: d at its minimum
    const double step = f / fp;
    s -= step;
    if (!(step > 1e-15 * s)) break;  // monotone from the right: step >= 0 until converged
  }
  return s * s;
}

/// jkr_contact_radius for N contacts at once (lanes): lane b has constants *c[b], R*[b] and
/// overlap d[b]; its contact radius goes to a[b], m. Every lane runs exactly the iterations the
/// one-contact loop runs, with the same operations, so each result is the same bits; a lane that
/// has stopped keeps its iterate while the others go on. Why: one contact's Newton steps form a
/// single chain of dependent divisions, and its loop exit is hard to predict; N independent
/// chains in one loop keep the divider busy. A lane with `live` false is padding (no result).
template <int N>
inline void jkr_contact_radius_lanes(const JkrConstants* const c[N], const double R_star[N],
                                     const double d[N], const bool live[N], double a[N]) {
  double s[N], cR[N], dR[N];
  bool go[N];
  for (int b = 0; b < N; ++b) {
    go[b] = live[b];
    if (!live[b]) {
      s[b] = 1.0, cR[b] = 0.0, dR[b] = 0.0;
      continue;
    }
    cR[b] = c[b]->cR;
    dR[b] = d[b] * R_star[b];
    s[b] = std::max(c[b]->s_floor, std::sqrt(std::sqrt(2.0 * std::max(dR[b], 0.0))));
  }
  for (int it = 0; it < 100; ++it) {
    bool any = false;
    for (int b = 0; b < N; ++b) {
      const double s2 = s[b] * s[b];
      const double f = s2 * s2 - cR[b] * s[b] - dR[b];
      const double fp = 4.0 * s2 * s[b] - cR[b];
      const double step = f / fp;
      const double next = s[b] - step;
      // The one-contact loop: stop at the fold (fp <= 0) keeping s, else step, then stop once
      // the step is below 1e-15 s.
      const bool moves = go[b] && fp > 0.0;
      s[b] = moves ? next : s[b];
      go[b] = moves && step > 1e-15 * next;
      any = any || go[b];
    }
    if (!any) break;
  }
  for (int b = 0; b < N; ++b) a[b] = s[b] * s[b];
}

/// Contact radius a on the stable branch for overlap d >= the minimum of d(a), m.
inline double jkr_contact_radius(double E_star, double R_star, double gamma, double d) {
  return jkr_contact_radius(jkr_constants(E_star, R_star, gamma), R_star, d);
}

/// The JKR patch for overlap d with the pair's constants (gamma > 0); flag as below.
inline Patch jkr_patch(const JkrConstants& c, double E_star, double R_star, double gamma, double d,
                       double* flag) {
  if (d > 0.0) *flag = 1.0;
  Patch p;
  if (*flag == 0.0) return p;
  if (d < c.critical_overlap) {
    *flag = 0.0;
    return p;
  }
  p.touching = true;
  p.a = jkr_contact_radius(c, R_star, d);
  p.f_elastic = jkr_force(E_star, R_star, gamma, p.a);
  p.S_n = 2.0 * E_star * p.a;
  p.load = std::max(0.0, p.f_elastic + c.pullout2);
  return p;
}

/// The JKR patch for overlap d; flag: the pair's 1-double touch history (0 or 1), updated.
inline Patch jkr_patch(double E_star, double R_star, double gamma, double d, double* flag) {
  if (gamma <= 0.0) return hertz_patch(E_star, R_star, d);
  return jkr_patch(jkr_constants(E_star, R_star, gamma), E_star, R_star, gamma, d, flag);
}

}  // namespace demcal::refsolver::contact
