// Random draws for particle creation, from raw std::mt19937_64 outputs with our own transforms:
// the standard library's distributions may differ between implementations, these do not.
#pragma once

#include <cmath>
#include <numbers>
#include <random>

#include "demcal/refsolver/state.hpp"

namespace demcal::refsolver {

/// Uniform in [0, 1): the top 53 bits of one draw.
inline double uniform01(std::mt19937_64& g) {
  return static_cast<double>(g() >> 11) * 0x1.0p-53;
}

/// Uniformly distributed rotation (Shoemake, "Uniform random rotations", Graphics Gems III, 1992):
/// three uniforms u1, u2, u3 give q = (sqrt(1-u1) sin 2pi u2, sqrt(1-u1) cos 2pi u2,
/// sqrt(u1) sin 2pi u3, sqrt(u1) cos 2pi u3), uniform on the unit 3-sphere.
inline Quat random_orientation(std::mt19937_64& g) {
  const double u1 = uniform01(g), u2 = uniform01(g), u3 = uniform01(g);
  const double a = std::sqrt(1.0 - u1), b = std::sqrt(u1);
  const double t2 = 2.0 * std::numbers::pi * u2, t3 = 2.0 * std::numbers::pi * u3;
  Quat q(b * std::cos(t3), a * std::sin(t2), a * std::cos(t2), b * std::sin(t3));
  q.normalize();
  return q;
}

}  // namespace demcal::refsolver
