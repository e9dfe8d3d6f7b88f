// Small builders for decks made in code by the tests: a material, an interaction, a sphere.
#pragma once

#include <string>

#include "demcal/io/deck.hpp"

namespace demcal::test {

inline io::Material material(const std::string& name, io::MaterialType type, double nu, double G,
                             double rho) {
  io::Material m;
  m.name = name;
  m.type = type;
  m.poisson = nu;
  m.shear_modulus = G;
  m.density = rho;
  return m;
}

inline io::Interaction interaction(const std::string& a, const std::string& b, double e, double mu,
                                   double mu_r) {
  io::Interaction i;
  i.a = a;
  i.b = b;
  i.restitution = e;
  i.static_friction = mu;
  i.rolling_friction = mu_r;
  return i;
}

/// A sphere whose contact radius equals its radius.
inline io::Sphere sphere(const io::Vec3& x, double r) {
  io::Sphere s;
  s.position = x;
  s.radius = s.contact_radius = r;
  return s;
}

}  // namespace demcal::test
