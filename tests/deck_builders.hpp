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

/// A particle type of one sphere of radius r at its centre of mass.
inline io::ParticleType sphere_type(const std::string& name, const std::string& material, double r) {
  io::ParticleType t;
  t.name = name;
  t.material = material;
  t.spheres.push_back(sphere({0, 0, 0}, r));
  return t;
}

/// "Table": four 2 mm spheres at the corners of a 10 mm square, so it lies on all four and cannot
/// roll: a body whose sliding angle is atan(mu).
inline io::ParticleType table_type(const std::string& material) {
  io::ParticleType t;
  t.name = "Table";
  t.material = material;
  for (double x : {-5e-3, 5e-3})
    for (double y : {-5e-3, 5e-3}) t.spheres.push_back(sphere({x, y, 0.0}, 2e-3));
  return t;
}

/// Both physics chains: Hertz-Mindlin with standard rolling friction (EDEM's default pair).
inline void use_hertz_mindlin_standard_rolling(io::Deck& d) {
  for (auto* chain : {&d.physics.particle_particle, &d.physics.particle_geometry}) {
    io::Model hm;
    hm.name = "hertz-mindlin";
    io::Model rolling;
    rolling.name = "rolling-friction";
    rolling.type = "standard";
    chain->models = {hm, rolling};
  }
}

}  // namespace demcal::test
