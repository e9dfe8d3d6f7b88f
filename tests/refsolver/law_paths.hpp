// Shared check of the diagnosis' laws (kinetic friction, viscous rolling, viscoelastic damping):
// the engine's inline sphere-sphere kernel (engine/pairs.cpp) against ContactTable::compute.
//
// The scene: spheres of radius 1 mm dropped into an open box 8 mm wide (the factory fits 21 of the
// 30 asked for), 0.04 s: they land, collide, slide and roll on each other (up to 12 contacts at a
// time). Not longer: the contacts amplify rounding differences about 30-fold every 0.01 s, so by
// 0.07 s the two paths differ by 1e-8 m for reasons that have nothing to do with the laws. A model "jkr" without rows changes nothing physically (surface energy 0 = plain
// Hertz) but sends every sphere-sphere pair through ContactTable::compute instead of the inline
// kernel; the two runs then differ only by rounding, which the contacts amplify. The test compares
// that difference with the law's own effect (the run with the law against the run without it).
// Also the bodies' state after a run (state_after), which each law's "bit for bit" test compares
// between the law at 0 and no law at all.
#pragma once

#include <algorithm>
#include <vector>

#include "demcal/io/deck.hpp"
#include "demcal/refsolver/solver.hpp"
#include "engine_decks.hpp"

namespace demcal::test {

/// Sphere positions after `duration` (s) of the pour; `law` is added to the particle-particle chain when
/// its name is not empty, `general` adds the row-less jkr model.
inline std::vector<refsolver::Vec3> pour_positions(const io::Model& law, bool general,
                                                   double duration = 0.04) {
  io::Deck d = engine_deck(1e7, 0.3, 1000.0, 0.5, 0.5);
  for (auto& in : d.interactions) in.rolling_friction = 0.05;
  io::Model rolling{"rolling-friction", "standard", {}, {}, {}};
  d.physics.particle_particle.models.push_back(rolling);
  if (!law.name.empty()) d.physics.particle_particle.models.push_back(law);
  if (general) d.physics.particle_particle.models.push_back(io::Model{"jkr", "", {}, {}, {}});
  add_sphere_type(d, "s", 1e-3);
  add_open_box(d, 0.004);
  add_box_factory(d, "s", 30, {-0.0035, -0.0035, 0.001}, {0.0035, 0.0035, 0.009}, 7);
  d.simulation.time_step = {false, 2e-6};
  refsolver::System s(d);
  while (s.time() < duration) s.step();
  std::vector<refsolver::Vec3> x;
  for (std::size_t b = 0; b < s.body_count(); ++b) x.push_back(s.position(b));
  return x;
}

/// Largest distance between corresponding bodies of two runs, m.
inline double max_distance(const std::vector<refsolver::Vec3>& a,
                           const std::vector<refsolver::Vec3>& b) {
  double m = 0.0;
  for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i)
    m = std::max(m, (a[i] - b[i]).norm());
  return m;
}

/// Every body's position, velocity and angular velocity (x, y, z each, in body order) after
/// stepping a System of `d` to `t` (s, within half a step).
inline std::vector<double> state_after(const io::Deck& d, double t) {
  refsolver::System s(d);
  while (s.time() < t - 0.5 * s.time_step()) s.step();
  std::vector<double> out;
  for (std::size_t b = 0; b < s.body_count(); ++b)
    for (const auto& v : {s.position(b), s.velocity(b), s.angular_velocity(b)})
      out.insert(out.end(), {v.x(), v.y(), v.z()});
  return out;
}

}  // namespace demcal::test
