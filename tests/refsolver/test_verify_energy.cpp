// Verification through the engine: energy conservation of elastic, frictionless collisions, and
// the smoothness of a mesh seam.
#include <catch2/catch.hpp>
#include <cmath>
#include <string>

#include "demcal/refsolver/solver.hpp"
#include "test_verify_report.hpp"
#include "test_verify_scene.hpp"

using namespace demcal;
using demcal::verify::report_value;

TEST_CASE("verify: e = 1, mu = 0 conserves energy over 1e5 steps in a box under gravity",
          "[verify][energy]") {
  // With e = 1 there is no damping and with mu = 0 no tangential force, so the total energy
  //   E = sum 1/2 m v^2 + 1/2 w.I.w  -  sum m g.x  +  sum over contacts 8/15 E* sqrt(R*) d^(5/2)
  // (the last term: the Hertz potential, integral of 4/3 E* sqrt(R*) d^(3/2)) is a constant of the
  // motion. Velocity Verlet keeps it up to an O(dt^2) oscillation during contacts, without drift.
  // Tolerance: max |E(t) - E(0)| / E(0) < 0.1 % over the run, the brief's bound.
  verify::SceneSpec spec;
  spec.restitution = 1.0;
  spec.friction = 0.0;
  spec.gravity = {0, 0, -9.81};
  spec.time_step = 5e-6;  // ~ T_H / 150 at 1 m/s
  io::Deck d = verify::make_deck(spec);
  const double L = 0.05, R = spec.radius;
  verify::add_plane(d, {0, 0, 0}, {0, 0, 1});
  verify::add_plane(d, {0, 0, L}, {0, 0, -1});
  verify::add_plane(d, {0, 0, 0}, {1, 0, 0});
  verify::add_plane(d, {L, 0, 0}, {-1, 0, 0});
  verify::add_plane(d, {0, 0, 0}, {0, 1, 0});
  verify::add_plane(d, {0, L, 0}, {0, -1, 0});
  verify::add_particle(d, {0.012, 0.013, 0.030}, {0.8, -0.3, 0.2});
  verify::add_particle(d, {0.035, 0.012, 0.020}, {-0.5, 0.6, -0.4});
  verify::add_particle(d, {0.025, 0.036, 0.038}, {0.1, -0.7, 0.5});
  verify::add_particle(d, {0.038, 0.037, 0.012}, {-0.6, -0.2, 0.7});
  verify::add_particle(d, {0.013, 0.034, 0.014}, {0.4, 0.5, -0.6});
  refsolver::System s(d);

  const double m = verify::sphere_mass(R, spec.density);
  const double E = verify::like_modulus(spec.shear_modulus, spec.poisson);
  auto potential = [&](double Rs, double dd) {
    return dd > 0 ? 8.0 / 15.0 * E * std::sqrt(Rs) * std::pow(dd, 2.5) : 0.0;
  };
  auto energy = [&] {
    double e = s.kinetic_energy();
    for (std::size_t b = 0; b < s.body_count(); ++b) {
      const refsolver::Vec3 x = s.position(b);
      e += m * 9.81 * x.z();
      for (int k = 0; k < 3; ++k) e += potential(R, R - x[k]) + potential(R, R - (L - x[k]));
      for (std::size_t c = b + 1; c < s.body_count(); ++c)
        e += potential(0.5 * R, 2 * R - (x - s.position(c)).norm());
    }
    return e;
  };
  const double e0 = energy();
  double worst = 0;
  long contact_steps = 0;
  for (long n = 0; n < 100000; ++n) {
    s.step();
    if (s.contact_count() > 0) ++contact_steps;
    if (n % 10 == 0) worst = std::max(worst, std::abs(energy() - e0) / e0);
  }
  report_value("energy: max |E - E0| / E0 over 1e5 steps", worst);
  report_value("energy: steps with a contact", static_cast<double>(contact_steps));
  CHECK(worst < 1e-3);
  CHECK(contact_steps > 1000);  // the test did exercise collisions
}

TEST_CASE("verify: a sphere rolling across the seam of a 2-triangle mesh feels no jump",
          "[verify][walls][mesh]") {
  // A square mesh z = 0, [-L, L]^2, cut along its diagonal into two triangles. A sphere rolls
  // without slip along y = 0.3 L and crosses the diagonal at x = 0.3 L. The flat seam is one smooth
  // patch (geometry/walls.hpp), so the normal force stays m g: between any two steps
  // |dF| / F < 1e-3 (the brief's bound), and over the run it stays within 1e-3 of m g.
  verify::SceneSpec spec;
  spec.gravity = {0, 0, -9.81};
  spec.time_step = 2e-5;
  io::Deck d = verify::make_deck(spec);
  const double L = 0.05, R = spec.radius, v0 = 0.3;
  io::Geometry g;
  g.name = "square";
  g.material = "Wall";
  g.kind = io::Geometry::Kind::mesh;
  g.mesh.vertices = {{-L, -L, 0}, {L, -L, 0}, {L, L, 0}, {-L, L, 0}};
  g.mesh.triangles = {{0, 1, 2}, {0, 2, 3}};
  d.geometries.push_back(g);
  const double m = verify::sphere_mass(R, spec.density);
  const double E = verify::like_modulus(spec.shear_modulus, spec.poisson);
  const double d0 = verify::hertz_overlap_for(R, E, m * 9.81);
  verify::add_particle(d, {-0.6 * L, 0.3 * L, R - d0}, {v0, 0, 0}, {0, v0 / R, 0});
  refsolver::System s(d);

  double prev = -1, worst_jump = 0, worst_dev = 0;
  bool crossed = false;
  while (s.time() < 0.25) {
    s.step();
    const double fz = s.state().bodies.force[0].z() + m * 9.81;  // contact force = total - gravity
    if (prev > 0) worst_jump = std::max(worst_jump, std::abs(fz - prev) / prev);
    worst_dev = std::max(worst_dev, std::abs(fz - m * 9.81) / (m * 9.81));
    prev = fz;
    if (s.position(0).x() > 0.3 * L + R) crossed = true;
  }
  REQUIRE(crossed);
  REQUIRE(s.contact_count() == 1);
  report_value("mesh seam: max |dF|/F between steps", worst_jump);
  report_value("mesh seam: max |F - m g| / (m g)", worst_dev);
  CHECK(worst_jump < 1e-3);
  CHECK(worst_dev < 1e-3);
}
