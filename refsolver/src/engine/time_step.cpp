// Rayleigh and Hertz times: the Rayleigh time as EDEM's help gives it,
// pi R sqrt(rho / G) / (0.1631 nu + 0.8766), and the Hertz contact duration of a normal impact.
#include "demcal/refsolver/time_step.hpp"

#include <cmath>
#include <limits>
#include <numbers>

namespace demcal::refsolver {

double rayleigh_time(double radius, double density, double shear_modulus, double poisson) {
  return std::numbers::pi * radius * std::sqrt(density / shear_modulus) /
         (0.1631 * poisson + 0.8766);
}

double rayleigh_time(double radius, const io::Material& m) {
  return rayleigh_time(radius, m.density, m.shear_modulus, m.poisson);
}

double hertz_contact_duration(double effective_mass, double effective_radius,
                              double effective_modulus, double impact_speed) {
  if (!(impact_speed > 0)) return std::numeric_limits<double>::infinity();
  // Exact constant of the Hertz impact integral (2.87 in EDEM's help, rounded).
  return 2.8683 * std::pow(effective_mass * effective_mass /
                               (effective_radius * effective_modulus * effective_modulus *
                                impact_speed),
                           0.2);
}

double effective_modulus(const io::Material& a, const io::Material& b) {
  return 1.0 / ((1.0 - a.poisson * a.poisson) / a.youngs_modulus() +
                (1.0 - b.poisson * b.poisson) / b.youngs_modulus());
}

}  // namespace demcal::refsolver
