// --self-test: the hidden laws against closed forms, on the sample deck's pieces (self_test.hpp).
#include "self_test.hpp"

#include <cmath>
#include <numbers>

#include <fmt/core.h>

#include "demcal/calib/virtual_test.hpp"
#include "demcal/refsolver/solver.hpp"
#include "hidden_physics.hpp"
#include "pile_physics.hpp"

namespace demcal::recgen {

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

bool report(const char* what, double got, double expected, double tolerance) {
  const double rel = std::abs(got - expected) / std::abs(expected);
  const bool ok = rel <= tolerance;
  fmt::print("{} {}: {:.6g}, expected {:.6g} (relative error {:.2g}, tolerance {:.2g})\n", ok ? "ok  " : "FAIL",
             what, got, expected, rel, tolerance);
  return ok;
}

/// A puffed ball falling 5 s in air reaches the speed where weight minus buoyancy equals the drag:
/// m g (1 - rho_a / rho_p) = 1/2 rho_a Cd(Re) (pi d^2 / 4) v^2, solved by bisection. (Quadratic drag
/// approaches it as tanh(g t / v_t): after 5 s, 6 time constants, within 2e-5.)
bool terminal_speed(const io::Deck& deck) {
  const double rho_a = 1.204, mu_a = 1.81e-5;
  calib::TestSpec spec{"drop", "Puff", {}, "PMMA", {{"drop_height", 200.0}}, ""};
  calib::RigScene scene = calib::find_rig("drop")->build(deck, spec, 1);
  refsolver::Options o = scene.options;
  o.external_forces = make_hidden_force({"air-drag", {{"fluid_density", rho_a}, {"viscosity", mu_a}}}, {},
                                        scene.deck, "PMMA", scene.deck.simulation.gravity);
  refsolver::System sys(scene.deck, o);
  while (sys.time() < 5.0) sys.step();
  const double v = -sys.velocity(0).z();
  const double m = sys.state().body_constants.mass[0];
  const double rho_p = deck.material("Puff")->density;
  const double d = std::cbrt(6.0 * m / (rho_p * std::numbers::pi));
  const double g = 9.81, area = 0.25 * std::numbers::pi * d * d;
  auto excess = [&](double u) {
    return m * g * (1.0 - rho_a / rho_p) - 0.5 * rho_a * clift_gauvin_cd(rho_a * u * d / mu_a) * area * u * u;
  };
  double lo = 1e-3, hi = 100.0;
  for (int i = 0; i < 200; ++i) (excess(0.5 * (lo + hi)) > 0 ? lo : hi) = 0.5 * (lo + hi);
  return report("air-drag: terminal speed of the puffed ball (m/s)", v, 0.5 * (lo + hi), 1e-4);
}

/// A cracker on a fixed board at 35 deg slides with a = g (sin theta - mu(v) cos theta); fast
/// (v >> v_s) the Stribeck friction is mu_k, without the hidden law the engine's mu_s.
bool sliding_acceleration(const io::Deck& deck, bool hidden) {
  const double theta = 35.0 * kDeg, mu_k = 0.32;
  calib::TestSpec spec{"sliding", "Cracker", {}, "PMMA",
                       {{"start_angle", theta}, {"tilt_rate", 0.0}, {"settle_time", 0.0}}, ""};
  calib::RigScene scene = calib::find_rig("sliding")->build(deck, spec, 1);
  refsolver::Options o = scene.options;
  if (hidden)
    o.external_forces = make_hidden_force({"kinetic-friction", {{"kinetic_friction", mu_k}, {"stribeck_speed", 0.01}}},
                                          {theta, 0.0}, scene.deck, "PMMA", scene.deck.simulation.gravity);
  refsolver::System sys(scene.deck, o);
  const refsolver::Vec3 down(-std::cos(theta), 0.0, -std::sin(theta));
  double v1 = 0.0;
  while (sys.time() < 0.3) {
    sys.step();
    if (v1 == 0.0 && sys.time() >= 0.2) v1 = sys.velocity(0).dot(down);
  }
  const double a = (sys.velocity(0).dot(down) - v1) / 0.1;
  const double mu = hidden ? mu_k : deck.interaction("Cracker", "PMMA")->static_friction;
  return report(hidden ? "kinetic-friction: acceleration down a 35 deg board, Stribeck (m/s2)"
                       : "kinetic-friction: acceleration down a 35 deg board, base model (m/s2)",
                a, 9.81 * (std::sin(theta) - mu * std::cos(theta)), 2e-3);
}

/// The pile's neck (pile_physics.hpp) on two 2.5 mm spheres of two pieces, away from the plate:
/// touching, it pulls each towards the other with 2 pi R* w (R* = 1.25 mm); pulled 0.2 mm apart it
/// still does (the neck holds to the range, 0.3 mm); at 0.4 mm it is torn, and brought back to
/// 0.2 mm from there it does not pull (no neck on approach). A sphere touching the plate is pulled
/// down with 2 pi R w. Forces are read off the state the hook adds to.
bool pile_neck() {
  const double R = 2.5e-3, w = 0.4, range = 0.3e-3;
  refsolver::State s;
  s.sphere_constants.body = {0, 1};
  s.sphere_constants.contact_radius = {R, R};
  s.bodies.position = {refsolver::Vec3(0, 0, 0.05), refsolver::Vec3(0, 0, 0.05)};
  auto hook = make_pile_force({"adhesion", {{"surface_energy", w}, {"range", range}}});
  auto pull_at = [&](double gap, double z) {
    s.spheres.position = {refsolver::Vec3(0, 0, z), refsolver::Vec3(2 * R + gap, 0, z)};
    s.bodies.position = s.spheres.position;
    s.bodies.force.assign(2, refsolver::Vec3::Zero());
    s.bodies.torque.assign(2, refsolver::Vec3::Zero());
    hook(0.0, s);
    return s.bodies.force[0];
  };
  const double expected = 2.0 * std::numbers::pi * (0.5 * R) * w;
  bool ok = report("pile adhesion: pull of a neck at contact (N)", pull_at(-1e-6, 0.05).x(), expected, 1e-12);
  ok = report("pile adhesion: pull of the neck 0.2 mm apart (N)", pull_at(0.2e-3, 0.05).x(), expected, 1e-12) && ok;
  const double torn = pull_at(0.4e-3, 0.05).norm(), approach = pull_at(0.2e-3, 0.05).norm();
  const bool none = torn == 0.0 && approach == 0.0 && s.bodies.torque[0].norm() == 0.0;
  fmt::print("{} pile adhesion: no pull once torn ({:.3g} N) nor on approach ({:.3g} N)\n", none ? "ok  " : "FAIL", torn,
             approach);
  const refsolver::Vec3 down = pull_at(0.4e-3, R - 1e-6);  // both touch the plate, apart from each other
  ok = report("pile adhesion: pull towards the plate at contact (N)", -down.z(), 2.0 * std::numbers::pi * R * w, 1e-12) && ok;
  return ok && none;
}

}  // namespace

int run_self_test(const io::Deck& deck) {
  fmt::print("Clift-Gauvin Cd(1) = {:.6g} (24 x 1.15 + 0.42 / 42501 = 27.60001)\n", clift_gauvin_cd(1.0));
  int failures = std::abs(clift_gauvin_cd(1.0) - (27.6 + 0.42 / 42501.0)) < 1e-12 ? 0 : 1;
  failures += terminal_speed(deck) ? 0 : 1;
  failures += sliding_acceleration(deck, false) ? 0 : 1;
  failures += sliding_acceleration(deck, true) ? 0 : 1;
  failures += pile_neck() ? 0 : 1;
  fmt::print("{} failure(s)\n", failures);
  return failures;
}

}  // namespace demcal::recgen
