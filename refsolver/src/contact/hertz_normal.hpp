// Hertz normal force (EDEM "Hertz-Mindlin (no slip)", normal part).
//
//   F_n = 4/3 E* sqrt(R*) d^(3/2)          (elastic, repulsive, d = overlap > 0)
//   S_n = dF_n/dd = 2 E* sqrt(R* d) = 2 E* a,   a = sqrt(R* d) the Hertz contact radius
//   1/E* = (1 - nu_i^2)/E_i + (1 - nu_j^2)/E_j  (mixing rule of unlike materials)
//
// Reference: Hertz (1882); Johnson, Contact Mechanics (1985) ch. 4; EDEM Hertz-Mindlin help page.
// The friction and rolling load of a Hertz contact is the elastic force (EDEM's API sample uses the
// elastic, not the damped, normal force for the Coulomb limit; see docs/contact-laws.md).
#pragma once

#include <cmath>

#include "contact/patch.hpp"

namespace demcal::refsolver::contact {

/// Mixing rule: equivalent Young's modulus of two materials, Pa.
inline double equivalent_youngs_modulus(double E_i, double nu_i, double E_j, double nu_j) {
  return 1.0 / ((1.0 - nu_i * nu_i) / E_i + (1.0 - nu_j * nu_j) / E_j);
}

/// Hertz elastic normal force, N, for overlap d >= 0 (d^1.5 as d sqrt(d): no pow).
inline double hertz_force(double E_star, double R_star, double d) {
  return 4.0 / 3.0 * E_star * std::sqrt(R_star) * d * std::sqrt(d);
}

/// Hertz normal stiffness S_n = 2 E* sqrt(R* d), N/m.
inline double hertz_stiffness(double E_star, double R_star, double d) {
  return 2.0 * E_star * std::sqrt(R_star * d);
}

/// The Hertz patch: touching iff d > 0.
inline Patch hertz_patch(double E_star, double R_star, double d) {
  Patch p;
  if (!(d > 0.0)) return p;
  p.touching = true;
  p.a = std::sqrt(R_star * d);
  p.f_elastic = 4.0 / 3.0 * E_star * p.a * d;  // = 4/3 E* sqrt(R*) d^1.5
  p.S_n = 2.0 * E_star * p.a;
  p.load = p.f_elastic;
  return p;
}

}  // namespace demcal::refsolver::contact
