// Time-step estimates for Hertzian contacts: the Rayleigh time and the Hertz contact duration.
//
// EDEM chooses the time step as a percentage of the Rayleigh time of the smallest particle
// (20 % for dense packings, up to 40 % for sparse ones). The Hertz contact duration bounds the
// step from the other side: a collision must span many steps (demcal warns below 10).
#pragma once

#include "demcal/io/deck.hpp"

namespace demcal::refsolver {

/// Rayleigh time T_R = pi R sqrt(rho / G) / (0.1631 nu + 0.8766), in s: the time a Rayleigh
/// surface wave takes to cross a sphere of radius R (m) of density rho (kg/m^3), shear modulus G
/// (Pa) and Poisson's ratio nu.
double rayleigh_time(double radius, double density, double shear_modulus, double poisson);

/// rayleigh_time(radius, m.density, m.shear_modulus, m.poisson).
double rayleigh_time(double radius, const io::Material& m);

/// Hertz contact duration T_H = 2.8683 (m*^2 / (R* E*^2 v))^(1/5), in s, of an elastic impact at
/// normal speed v (m/s) with effective mass m* (kg), radius R* (m) and modulus E* (Pa). Infinite
/// when v <= 0 (a contact that never starts has no duration).
double hertz_contact_duration(double effective_mass, double effective_radius,
                              double effective_modulus, double impact_speed);

/// Effective modulus E* of two materials: 1/E* = (1 - nu_a^2)/E_a + (1 - nu_b^2)/E_b.
double effective_modulus(const io::Material& a, const io::Material& b);

}  // namespace demcal::refsolver
