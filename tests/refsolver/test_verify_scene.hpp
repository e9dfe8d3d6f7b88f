// Decks built in code for the verification tests (tests/refsolver/test_verify_*.cpp): one bulk
// material "Ball" and one equipment material "Wall", one interaction per pair, Hertz-Mindlin in
// both chains (plus optional standard rolling friction or JKR), and helpers to add spheres,
// multi-sphere bodies, planes and meshes. Also the closed-form Hertz quantities the tests compare
// against, written out here from the textbook formulas (Johnson, Contact Mechanics, ch. 4 and 11),
// independently of the engine's own code.
#pragma once

#include <cmath>
#include <numbers>
#include <string>

#include "demcal/io/deck.hpp"

namespace demcal::verify {

struct SceneSpec {
  double radius = 5e-3;          ///< m, of the "ball" type's single sphere
  double density = 1000.0;       ///< kg/m^3
  double shear_modulus = 4e6;    ///< Pa, particles and walls alike
  double poisson = 0.25;
  double restitution = 0.5;
  double friction = 0.5;
  double rolling_friction = 0.0;
  bool rolling = false;           ///< add the standard rolling-friction model to both chains
  double surface_energy = 0.0;    ///< J/m^2; > 0 adds JKR to the particle-particle chain
  io::Vec3 gravity{0, 0, 0};      ///< m/s^2
  double time_step = 1e-6;        ///< s (fixed)
  double duration = 1.0;          ///< s
  double save_interval = 1e-3;    ///< s
};

inline io::Deck make_deck(const SceneSpec& s) {
  io::Deck d;
  d.name = "verification";
  for (auto [name, type] : {std::pair{"Ball", io::MaterialType::bulk},
                            std::pair{"Wall", io::MaterialType::equipment}}) {
    io::Material m;
    m.name = name;
    m.type = type;
    m.poisson = s.poisson;
    m.shear_modulus = s.shear_modulus;
    m.density = s.density;
    d.materials.push_back(m);
  }
  for (auto [a, b] : {std::pair{"Ball", "Ball"}, std::pair{"Ball", "Wall"}, std::pair{"Wall", "Wall"}}) {
    io::Interaction i;
    i.a = a;
    i.b = b;
    i.restitution = s.restitution;
    i.static_friction = s.friction;
    i.rolling_friction = s.rolling_friction;
    d.interactions.push_back(i);
  }
  for (auto* chain : {&d.physics.particle_particle, &d.physics.particle_geometry}) {
    chain->models.push_back(io::Model{"hertz-mindlin", "", {}, {}, {}});
    if (s.rolling) chain->models.push_back(io::Model{"rolling-friction", "standard", {}, {}, {}});
  }
  if (s.surface_energy > 0) {
    io::Model jkr{"jkr", "", {}, {}, {}};
    jkr.pairs.push_back(io::ModelPair{"Ball", "Ball", {{"surface_energy", s.surface_energy}}, {}});
    d.physics.particle_particle.models.push_back(jkr);
  }
  io::ParticleType ball;
  ball.name = "ball";
  ball.material = "Ball";
  ball.spheres.push_back(io::Sphere{{0, 0, 0}, s.radius, s.radius});
  d.particle_types.push_back(ball);
  d.simulation.gravity = s.gravity;
  d.simulation.time_step = io::TimeStep{false, s.time_step};
  d.simulation.duration = s.duration;
  d.simulation.save_interval = s.save_interval;
  return d;
}

inline void add_particle(io::Deck& d, io::Vec3 x, io::Vec3 v = {0, 0, 0}, io::Vec3 w = {0, 0, 0},
                         const std::string& type = "ball") {
  io::ExplicitParticle p;
  p.type = type;
  p.position = x;
  p.velocity = v;
  p.angular_velocity = w;
  d.particles.push_back(p);
}

inline io::Geometry& add_plane(io::Deck& d, io::Vec3 point, io::Vec3 normal,
                               const std::string& name = "") {
  io::Geometry g;
  g.name = name.empty() ? "plane" + std::to_string(d.geometries.size()) : name;
  g.material = "Wall";
  g.kind = io::Geometry::Kind::plane;
  g.point = point;
  g.normal = normal;
  d.geometries.push_back(g);
  return d.geometries.back();
}

// --- closed forms --------------------------------------------------------------------------------

constexpr double pi = std::numbers::pi;

inline double sphere_mass(double radius, double density) {
  return density * 4.0 / 3.0 * pi * radius * radius * radius;
}
/// E* of two like materials (or a sphere on a wall of its own material): 1/E* = 2 (1 - nu^2)/E.
inline double like_modulus(double shear_modulus, double poisson) {
  const double E = 2.0 * (1.0 + poisson) * shear_modulus;
  return E / (2.0 * (1.0 - poisson * poisson));
}
/// Hertz contact duration of an elastic impact at normal speed v: 2.8683 (m*^2/(R* E*^2 v))^(1/5).
inline double hertz_duration(double m, double R, double E, double v) {
  return 2.8683 * std::pow(m * m / (R * E * E * v), 0.2);
}
/// Maximum overlap of an elastic impact: (15 m* v^2 / (16 E* sqrt R*))^(2/5).
inline double hertz_max_overlap(double m, double R, double E, double v) {
  return std::pow(15.0 * m * v * v / (16.0 * E * std::sqrt(R)), 0.4);
}
/// Hertz force 4/3 E* sqrt(R*) d^(3/2).
inline double hertz_force(double R, double E, double d) {
  return 4.0 / 3.0 * E * std::sqrt(R) * std::pow(d, 1.5);
}
/// Overlap at which the Hertz force carries `load`: (3 load / (4 E* sqrt R*))^(2/3).
inline double hertz_overlap_for(double R, double E, double load) {
  return std::pow(3.0 * load / (4.0 * E * std::sqrt(R)), 2.0 / 3.0);
}

}  // namespace demcal::verify
