// Verification through the engine: static friction and standard rolling friction on an incline.
//
// The incline is the plane z = 0 with gravity tilted by theta: g = 9.81 (sin theta, 0, -cos theta),
// so "down the slope" is +x. Bodies start at their static Hertz overlap under the normal load
// (verify::hertz_overlap_for), so no normal bounce disturbs the measurements.
#include <catch2/catch.hpp>
#include <cmath>
#include <string>

#include "demcal/refsolver/solver.hpp"
#include "test_verify_report.hpp"
#include "test_verify_scene.hpp"

using namespace demcal;
using demcal::verify::rel_error;
using demcal::verify::report_value;

namespace {

constexpr double g = 9.81;

verify::SceneSpec incline_spec(double theta, double mu, double mu_r) {
  verify::SceneSpec s;
  s.restitution = 0.5;
  s.friction = mu;
  s.rolling_friction = mu_r;
  s.rolling = true;
  s.gravity = {g * std::sin(theta), 0, -g * std::cos(theta)};
  s.time_step = 2e-5;  // ~ 7 % of the Rayleigh time of a 5 mm, 4 MPa sphere
  return s;
}

/// A single sphere resting on the plane z = 0 at its static overlap, with velocity v and spin w.
refsolver::System sphere_on_incline(const verify::SceneSpec& s, double v0 = 0.0) {
  io::Deck d = verify::make_deck(s);
  verify::add_plane(d, {0, 0, 0}, {0, 0, 1});
  const double m = verify::sphere_mass(s.radius, s.density);
  const double E = verify::like_modulus(s.shear_modulus, s.poisson);
  const double d0 = verify::hertz_overlap_for(s.radius, E, -m * s.gravity[2]);
  // Rolling without slip: the contact point (0, 0, -R) has velocity v + w x (0, 0, -R) = 0.
  verify::add_particle(d, {0, 0, s.radius - d0}, {v0, 0, 0}, {0, v0 / s.radius, 0});
  // On an infinite incline the kinetic energy grows without bound, legitimately; the engine's
  // energy budget counts the work done by gravity, so its runaway check stays at its default.
  return refsolver::System(d);
}

void step_to(refsolver::System& s, double t) {
  while (s.time() < t - 0.5 * s.time_step()) s.step();
}

/// Acceleration along x from the velocity change between t1 and t2 (constant a expected there).
double acceleration(refsolver::System& s, double t1, double t2) {
  step_to(s, t1);
  const double v1 = s.velocity(0).x(), a1 = s.time();
  step_to(s, t2);
  return (s.velocity(0).x() - v1) / (s.time() - a1);
}

}  // namespace

TEST_CASE("verify: a sphere with rolling friction stays at rest when tan(theta) <= min(mu, mu_r)",
          "[verify][rolling]") {
  // Static equilibrium needs the friction force m g sin(theta) <= mu m g cos(theta) and its torque
  // about the centre R m g sin(theta) <= mu_r (m g cos(theta)) R. Both hold for
  // tan(theta) <= min(mu, mu_r). At rest: displacement below 1e-6 m (0.02 % of R) over 1 s; the
  // tangential spring itself stretches only F_t / S_t ~ 1e-7 m.
  struct Case {
    double mu, mu_r, tan_theta;
  };
  for (const Case c : {Case{0.5, 0.1, 0.09}, Case{0.1, 0.3, 0.09}}) {
    auto s = sphere_on_incline(incline_spec(std::atan(c.tan_theta), c.mu, c.mu_r));
    const refsolver::Vec3 x0 = s.position(0);
    step_to(s, 1.0);
    const double moved = report_value("rolling: at rest, displacement over 1 s (mu=" +
                                          std::to_string(c.mu) + " mu_r=" + std::to_string(c.mu_r) + ")",
                                      (s.position(0) - x0).norm());
    CHECK(moved < 1e-6);
    // And it has stopped, rather than creeping slowly (before the stick-slip rolling constraint,
    // engine/rolling.cpp, it crept at 4.5e-5 m/s): the whole displacement is the elastic settling
    // of the first 0.05 s (the tangential spring takes F_t / S_t ~ 3e-7 m, overshooting).
    CHECK(report_value("rolling: at rest, speed after 1 s", s.velocity(0).norm()) < 1e-9);
    CHECK(s.angular_velocity(0).norm() * s.state().body_constants.bounding_radius[0] < 1e-9);
  }
}

TEST_CASE("verify: pure rolling down an incline, a = 5/7 g (sin theta - mu_r cos theta)",
          "[verify][rolling]") {
  // Rolling without slip with the standard (constant) rolling torque mu_r N R:
  //   m a = m g sin(theta) - F,   (2/5) m R^2 (a / R) = F R - mu_r m g cos(theta) R
  //   => a = 5/7 g (sin(theta) - mu_r cos(theta)).
  // No slip needs F = 2/5 m a + mu_r m g cos(theta) <= mu m g cos(theta) (true here). Tolerance 2 %.
  const double mu = 0.5;
  for (auto [theta_deg, mu_r] : {std::pair{10.0, 0.05}, std::pair{20.0, 0.1}}) {
    const double theta = theta_deg * verify::pi / 180.0;
    auto s = sphere_on_incline(incline_spec(theta, mu, mu_r));
    const double a = acceleration(s, 0.1, 0.5);
    const double expected = 5.0 / 7.0 * g * (std::sin(theta) - mu_r * std::cos(theta));
    CHECK(rel_error("rolling: acceleration theta=" + std::to_string(theta_deg) +
                        " mu_r=" + std::to_string(mu_r),
                    a, expected) < 0.02);
  }
}

TEST_CASE("verify: a sphere launched rolling on a flat plane stops after 7 v0^2 / (10 mu_r g)",
          "[verify][rolling]") {
  // On the flat, the deceleration of a rolling sphere is 5/7 mu_r g (the incline formula at
  // theta = 0), so it stops after s = v0^2 / (2 a) = 7 v0^2 / (10 mu_r g). Tolerance 3 %.
  const double v0 = 0.5, mu_r = 0.05;
  auto s = sphere_on_incline(incline_spec(0.0, 0.5, mu_r), v0);
  const double x0 = s.position(0).x();
  double t_stop = -1;
  while (s.time() < 3.0) {
    s.step();
    if (s.velocity(0).x() < 1e-4) {
      t_stop = s.time();
      break;
    }
  }
  REQUIRE(t_stop > 0);
  step_to(s, t_stop + 0.2);  // stays stopped
  CHECK(std::abs(s.velocity(0).x()) < 1e-3);
  CHECK(rel_error("rolling: stopping distance", s.position(0).x() - x0,
                  7 * v0 * v0 / (10 * mu_r * g)) < 0.03);
  CHECK(rel_error("rolling: stopping time", t_stop, v0 / (5.0 / 7.0 * mu_r * g)) < 0.03);
}

namespace {

/// A flat "table" of four spheres (radius r, centres at (+-2r, +-2r, 0)) standing on the plane: it
/// cannot roll (tipping needs tan(theta) > 2).
refsolver::System table_on_incline(double theta, double mu) {
  verify::SceneSpec s = incline_spec(theta, mu, 0.0);
  s.rolling = false;
  io::Deck d = verify::make_deck(s);
  const double r = 3e-3;
  io::ParticleType t;
  t.name = "table";
  t.material = "Ball";
  for (double x : {-2 * r, 2 * r})
    for (double y : {-2 * r, 2 * r}) t.spheres.push_back(io::Sphere{{x, y, 0}, r, r});
  d.particle_types.push_back(t);
  verify::add_plane(d, {0, 0, 0}, {0, 0, 1});
  const double m = 4 * verify::sphere_mass(r, s.density);
  const double E = verify::like_modulus(s.shear_modulus, s.poisson);
  const double d0 = verify::hertz_overlap_for(r, E, -0.25 * m * s.gravity[2]);
  verify::add_particle(d, {0, 0, r - d0}, {0, 0, 0}, {0, 0, 0}, "table");
  return refsolver::System(d);
}

}  // namespace

TEST_CASE("verify: sliding threshold of a body that cannot roll", "[verify][friction]") {
  // Coulomb: at rest while tan(theta) < mu; above, a = g (sin(theta) - mu cos(theta)).
  // At rest: displacement below 1e-6 m over 1 s. Sliding: tolerance 2 %.
  const double mu = 0.3, critical = std::atan(mu);
  {
    auto s = table_on_incline(critical - 2.0 * verify::pi / 180.0, mu);
    const refsolver::Vec3 x0 = s.position(0);
    step_to(s, 1.0);
    CHECK(report_value("sliding: table 2 deg below atan(mu), displacement over 1 s",
                       (s.position(0) - x0).norm()) < 1e-6);
  }
  for (double theta_deg : {20.0, 30.0}) {
    const double theta = theta_deg * verify::pi / 180.0;
    REQUIRE(theta > critical);
    auto s = table_on_incline(theta, mu);
    const double a = acceleration(s, 0.05, 0.3);
    CHECK(rel_error("sliding: table acceleration theta=" + std::to_string(theta_deg), a,
                    g * (std::sin(theta) - mu * std::cos(theta))) < 0.02);
    CHECK(std::abs(s.angular_velocity(0).norm()) < 1e-2);  // it slides, it does not tumble
  }
}
