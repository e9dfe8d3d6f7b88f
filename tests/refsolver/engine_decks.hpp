// Small decks built in code for the engine tests (test_engine, test_rigid_body, test_neighbours,
// test_determinism): one bulk material, one equipment material, Hertz-Mindlin both ways.
#pragma once

#include <string>

#include "demcal/io/deck.hpp"

namespace demcal::test {

/// A deck with materials "Bulk" (G, nu, rho as given) and "Steel" (G = 80 GPa, nu = 0.3),
/// interactions for all pairs with restitution e and friction mu, Hertz-Mindlin chains, no
/// particles, no geometry, gravity g (z).
inline io::Deck engine_deck(double G = 1e7, double nu = 0.3, double rho = 1000.0, double e = 0.5,
                            double mu = 0.5, double g = -9.81) {
  io::Deck d;
  d.name = "engine test";
  io::Material bulk;
  bulk.name = "Bulk";
  bulk.shear_modulus = G;
  bulk.poisson = nu;
  bulk.density = rho;
  io::Material steel;
  steel.name = "Steel";
  steel.type = io::MaterialType::equipment;
  steel.shear_modulus = 8e10;
  steel.poisson = 0.3;
  steel.density = 7800;
  d.materials = {bulk, steel};
  for (auto [a, b] : {std::pair{"Bulk", "Bulk"}, std::pair{"Bulk", "Steel"},
                      std::pair{"Steel", "Steel"}}) {
    io::Interaction in;
    in.a = a;
    in.b = b;
    in.restitution = e;
    in.static_friction = mu;
    in.rolling_friction = 0.0;
    d.interactions.push_back(in);
  }
  io::Model hm;
  hm.name = "hertz-mindlin";
  d.physics.particle_particle.models = {hm};
  d.physics.particle_geometry.models = {hm};
  d.simulation.gravity = {0, 0, g};
  d.simulation.duration = 0.1;
  d.simulation.save_interval = 0.01;
  d.simulation.time_step = {true, 0.2};
  return d;
}

/// Add a one-sphere particle type of radius r (m).
inline void add_sphere_type(io::Deck& d, const std::string& name, double r) {
  io::ParticleType t;
  t.name = name;
  t.material = "Bulk";
  t.spheres = {io::Sphere{{0, 0, 0}, r, r}};
  d.particle_types.push_back(t);
}

/// Add a plane through p with normal n, material Steel.
inline void add_plane(io::Deck& d, const std::string& name, io::Vec3 p, io::Vec3 n) {
  io::Geometry g;
  g.name = name;
  g.material = "Steel";
  g.kind = io::Geometry::Kind::plane;
  g.point = p;
  g.normal = n;
  d.geometries.push_back(g);
}

/// An open box of planes: floor z = 0 and four walls at x, y = +-half (normals inward).
inline void add_open_box(io::Deck& d, double half) {
  add_plane(d, "floor", {0, 0, 0}, {0, 0, 1});
  add_plane(d, "x-", {-half, 0, 0}, {1, 0, 0});
  add_plane(d, "x+", {half, 0, 0}, {-1, 0, 0});
  add_plane(d, "y-", {0, -half, 0}, {0, 1, 0});
  add_plane(d, "y+", {0, half, 0}, {0, -1, 0});
}

/// Add an explicit particle.
inline void add_particle(io::Deck& d, const std::string& type, io::Vec3 x, io::Vec3 v = {0, 0, 0},
                         io::Vec3 w = {0, 0, 0}, io::Quat q = {1, 0, 0, 0}, double scale = 1.0) {
  io::ExplicitParticle p;
  p.type = type;
  p.position = x;
  p.velocity = v;
  p.angular_velocity = w;
  p.orientation = q;
  p.scale = scale;
  d.particles.push_back(p);
}

/// Add a factory of `count` particles in the box [lo, hi].
inline void add_box_factory(io::Deck& d, const std::string& type, long count, io::Vec3 lo,
                            io::Vec3 hi, unsigned long seed = 1) {
  io::Factory f;
  f.type = type;
  f.count = count;
  f.seed = seed;
  f.region.kind = io::Region::Kind::box;
  f.region.min = lo;
  f.region.max = hi;
  d.factories.push_back(f);
}

}  // namespace demcal::test
