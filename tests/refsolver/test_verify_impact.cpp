// Verification through the engine: binary impacts against closed-form Hertz theory.
//
// Every test builds a deck in code, steps a System by hand and reads the state through the public
// API. The overlap is computed here from the body positions (not read from the engine), and the
// contact's start and end times are interpolated linearly between the steps where the overlap
// changes sign, so the time resolution is far finer than the 1 % tolerances.
#include <catch2/catch.hpp>
#include <cmath>
#include <functional>
#include <string>

#include "demcal/refsolver/solver.hpp"
#include "test_verify_report.hpp"
#include "test_verify_scene.hpp"

using namespace demcal;
using demcal::verify::rel_error;

namespace {

struct Impact {
  bool touched = false, ended = false;
  double t_in = 0, t_out = 0;  // s
  double max_overlap = 0;      // m
  double max_force = 0;        // N, |total force on the watched body|
  refsolver::Vec3 v_after = refsolver::Vec3::Zero(), w_after = refsolver::Vec3::Zero();
};

/// Step until the contact measured by `overlap` has begun and ended (or t_max), watching `body`.
Impact run_impact(refsolver::System& s, const std::function<double(const refsolver::System&)>& overlap,
                  std::size_t body, double t_max) {
  Impact r;
  double d_prev = overlap(s), t_prev = s.time();
  while (s.time() < t_max) {
    s.step();
    const double d = overlap(s), t = s.time();
    if (!r.touched && d > 0) {
      r.touched = true;
      r.t_in = t_prev + (0 - d_prev) / (d - d_prev) * (t - t_prev);
    }
    if (r.touched) {
      r.max_overlap = std::max(r.max_overlap, d);
      r.max_force = std::max(r.max_force, s.state().bodies.force[body].norm());
      if (d <= 0) {
        r.ended = true;
        r.t_out = t_prev + (0 - d_prev) / (d - d_prev) * (t - t_prev);
        for (int k = 0; k < 5; ++k) s.step();  // free flight: velocities are final
        r.v_after = s.velocity(body);
        r.w_after = s.angular_velocity(body);
        return r;
      }
    }
    d_prev = d;
    t_prev = t;
  }
  return r;
}

const verify::SceneSpec kSpec{};  // R 5 mm, 1000 kg/m3, G 4 MPa, nu 0.25 (E 10 MPa)

/// A sphere falling at speed v onto the plane z = 0 from a gap of 1 % of R.
refsolver::System plane_drop(verify::SceneSpec spec, double v, double dt) {
  spec.time_step = dt;
  io::Deck d = verify::make_deck(spec);
  verify::add_plane(d, {0, 0, 0}, {0, 0, 1});
  verify::add_particle(d, {0, 0, spec.radius * 1.01}, {0, 0, -v});
  return refsolver::System(d);
}

/// Two equal spheres approaching along x at relative speed v, gap 1 % of R.
refsolver::System head_on(verify::SceneSpec spec, double v, double dt) {
  spec.time_step = dt;
  io::Deck d = verify::make_deck(spec);
  const double x = spec.radius * 1.005;
  verify::add_particle(d, {-x, 0, 0}, {0.5 * v, 0, 0});
  verify::add_particle(d, {x, 0, 0}, {-0.5 * v, 0, 0});
  return refsolver::System(d);
}

double plane_overlap(const refsolver::System& s) { return kSpec.radius - s.position(0).z(); }
double pair_overlap(const refsolver::System& s) {
  return 2 * kSpec.radius - (s.position(1) - s.position(0)).norm();
}

}  // namespace

TEST_CASE("verify: elastic Hertz impact, sphere on plane and sphere on sphere", "[verify][hertz]") {
  // Closed forms (Johnson 1985, 11.2), elastic impact at normal speed v:
  //   T   = 2.8683 (m*^2 / (R* E*^2 v))^(1/5)
  //   d_m = (15 m* v^2 / (16 E* sqrt R*))^(2/5),   F_m = 4/3 E* sqrt(R*) d_m^(3/2)
  // sphere-plane: m* = m, R* = R; sphere-sphere: m* = m/2, R* = R/2; E* = E / (2 (1 - nu^2)) for
  // like materials. Tolerance 1 % (the brief); the step is T/2000, so the discretisation error is
  // far below it.
  verify::SceneSpec spec = kSpec;
  spec.restitution = 1.0;
  const double v = 1.0;
  const double m = verify::sphere_mass(spec.radius, spec.density);
  const double E = verify::like_modulus(spec.shear_modulus, spec.poisson);
  struct Case {
    const char* name;
    double m_star, R_star;
    bool pair;
  };
  for (const Case c : {Case{"sphere-plane", m, spec.radius, false},
                       Case{"sphere-sphere", 0.5 * m, 0.5 * spec.radius, true}}) {
    const double T = verify::hertz_duration(c.m_star, c.R_star, E, v);
    const double dm = verify::hertz_max_overlap(c.m_star, c.R_star, E, v);
    const double Fm = verify::hertz_force(c.R_star, E, dm);
    auto sys = c.pair ? head_on(spec, v, T / 2000) : plane_drop(spec, v, T / 2000);
    const Impact r = run_impact(sys, c.pair ? pair_overlap : plane_overlap, 0, 10 * T);
    REQUIRE(r.ended);
    const std::string n = c.name;
    CHECK(rel_error(n + " contact duration", r.t_out - r.t_in, T) < 0.01);
    CHECK(rel_error(n + " max overlap", r.max_overlap, dm) < 0.01);
    CHECK(rel_error(n + " max force", r.max_force, Fm) < 0.01);
    // e = 1: the rebound speed equals the impact speed (to the 1 % of the restitution test).
    const double rebound = c.pair ? 2 * std::abs(r.v_after.x()) : r.v_after.z();
    CHECK(rel_error(n + " elastic rebound speed", rebound, v) < 0.01);
  }
}

TEST_CASE("verify: restitution in = restitution out, e = 0.1 ... 1.0", "[verify][restitution]") {
  // EDEM's damping -2 sqrt(5/6) beta sqrt(S_n m*) v_n, beta = ln e / sqrt(ln^2 e + pi^2), applied
  // without clipping the total normal force at zero, gives a rebound normal speed of exactly e times
  // the impact speed for a Hertz contact (the damped Hertz oscillator is self-similar in v).
  // Tolerance 1 %.
  const double v = 1.0;
  const double m = verify::sphere_mass(kSpec.radius, kSpec.density);
  const double E = verify::like_modulus(kSpec.shear_modulus, kSpec.poisson);
  for (int k = 1; k <= 10; ++k) {
    verify::SceneSpec spec = kSpec;
    spec.restitution = 0.1 * k;
    // Damping lengthens the contact; T/1000 of the elastic duration still resolves it well.
    const double T_plane = verify::hertz_duration(m, spec.radius, E, v);
    auto plane = plane_drop(spec, v, T_plane / 1000);
    const Impact rp = run_impact(plane, plane_overlap, 0, 20 * T_plane);
    REQUIRE(rp.ended);
    CHECK(rel_error("restitution sphere-plane e=" + std::to_string(spec.restitution),
                    rp.v_after.z() / v, spec.restitution) < 0.01);

    const double T_pair = verify::hertz_duration(0.5 * m, 0.5 * spec.radius, E, v);
    auto pair = head_on(spec, v, T_pair / 1000);
    const Impact rs = run_impact(pair, pair_overlap, 0, 20 * T_pair);
    REQUIRE(rs.ended);
    const double rebound = pair.velocity(1).x() - pair.velocity(0).x();
    CHECK(rel_error("restitution sphere-sphere e=" + std::to_string(spec.restitution), rebound / v,
                    spec.restitution) < 0.01);
  }
}

TEST_CASE("verify: oblique impact in full sliding on a plane", "[verify][oblique]") {
  // Rigid-body impulse theory with Coulomb friction sliding throughout the contact: the normal
  // impulse is J = m (1 + e) v_n and the friction impulse mu J, so
  //   v_t' / v_t = 1 - mu (1 + e) cot(theta),   omega' = mu J R / I = 2.5 mu (1 + e) v_n / R,
  // theta = angle between the incoming velocity and the normal. The Coulomb limit here uses the
  // elastic normal force; the damping impulse integrates to zero over a contact that starts and
  // ends at zero overlap (it is -c d/dt of a function of the overlap), so the elastic impulse is
  // m (1 + e) v_n as well. Sliding holds throughout when the contact point still slips at the end:
  // tan(theta) > 3.5 mu (1 + e); at the start the spring S_t v_t dt exceeds mu F_n by
  // 6 (G*/E*) tan(theta) / mu >> 1. Tolerance 2 %.
  struct Case {
    double e, mu, theta_deg;
  };
  const double m = verify::sphere_mass(kSpec.radius, kSpec.density);
  const double E = verify::like_modulus(kSpec.shear_modulus, kSpec.poisson);
  for (const Case c : {Case{0.5, 0.1, 60.0}, Case{0.9, 0.2, 65.0}, Case{1.0, 0.05, 45.0}}) {
    const double theta = c.theta_deg * verify::pi / 180.0;
    REQUIRE(std::tan(theta) > 3.5 * c.mu * (1 + c.e));  // premise: sliding throughout
    verify::SceneSpec spec = kSpec;
    spec.restitution = c.e;
    spec.friction = c.mu;
    const double v = 1.0, vn = v * std::cos(theta), vt = v * std::sin(theta);
    const double T = verify::hertz_duration(m, spec.radius, E, vn);
    spec.time_step = T / 2000;
    io::Deck d = verify::make_deck(spec);
    verify::add_plane(d, {0, 0, 0}, {0, 0, 1});
    verify::add_particle(d, {0, 0, spec.radius * 1.01}, {vt, 0, -vn});
    refsolver::System sys(d);
    const Impact r = run_impact(sys, plane_overlap, 0, 20 * T);
    REQUIRE(r.ended);
    const std::string tag = "e=" + std::to_string(c.e) + " mu=" + std::to_string(c.mu) +
                            " theta=" + std::to_string(c.theta_deg);
    CHECK(rel_error("oblique tangential restitution " + tag, r.v_after.x() / vt,
                    1 - c.mu * (1 + c.e) / std::tan(theta)) < 0.02);
    CHECK(rel_error("oblique rebound spin " + tag, r.w_after.y(),
                    2.5 * c.mu * (1 + c.e) * vn / spec.radius) < 0.02);
    CHECK(rel_error("oblique normal restitution " + tag, r.v_after.z() / vn, c.e) < 0.01);
  }
}

TEST_CASE("verify: a plane moving at constant velocity hits a sphere at rest", "[verify][walls]") {
  // In the wall's frame (an inertial frame: constant velocity, infinitely heavy) the sphere
  // approaches at V and rebounds at e V, so in the world frame it leaves at (1 + e) V. For
  // e -> small the sphere almost rides with the wall (the "plastic" limit). Tolerance 1 %.
  const double V = 0.2;
  const double m = verify::sphere_mass(kSpec.radius, kSpec.density);
  const double E = verify::like_modulus(kSpec.shear_modulus, kSpec.poisson);
  for (double e : {0.05, 0.5, 1.0}) {
    verify::SceneSpec spec = kSpec;
    spec.restitution = e;
    const double T = verify::hertz_duration(m, spec.radius, E, V);
    spec.time_step = T / 1000;
    io::Deck d = verify::make_deck(spec);
    io::Geometry& wall = verify::add_plane(d, {0, 0, 0}, {0, 0, 1}, "piston");
    io::Kinematic k;
    k.kind = io::Kinematic::Kind::translation;
    k.velocity = {0, 0, V};
    wall.kinematics.push_back(k);
    verify::add_particle(d, {0, 0, spec.radius * 1.01});
    refsolver::System sys(d);
    auto overlap = [&](const refsolver::System& s) {
      return spec.radius - (s.position(0).z() - V * s.time());
    };
    const Impact r = run_impact(sys, overlap, 0, 30 * T + 0.01 * spec.radius / V);
    REQUIRE(r.ended);
    CHECK(rel_error("moving wall: rebound relative to wall / approach, e=" + std::to_string(e),
                    (r.v_after.z() - V) / V, e) < 0.01);
  }
}
