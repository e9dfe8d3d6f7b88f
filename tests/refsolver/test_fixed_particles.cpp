// Fixed particles (io::ExplicitParticle::fixed / ::follow): never integrated, infinitely heavy in
// contacts, moving exactly with the geometry they follow. These make the "cluster boards" of the
// sliding, rolling and drop rigs.
#include <catch2/catch.hpp>
#include <cmath>

#include "demcal/refsolver/solver.hpp"
#include "test_verify_report.hpp"
#include "test_verify_scene.hpp"

using namespace demcal;
using demcal::verify::rel_error;

namespace {

void add_fixed(io::Deck& d, io::Vec3 x, const std::string& follow = "") {
  verify::add_particle(d, x);
  d.particles.back().fixed = true;
  d.particles.back().follow = follow;
}

}  // namespace

TEST_CASE("a sphere dropped on a layer of fixed spheres rebounds with the input restitution",
          "[fixed]") {
  // A 3 x 3 layer of fixed spheres at pitch 2.2 R; a sphere of the same radius falls onto the
  // middle one at v0 without gravity. Against an infinitely heavy sphere m* = m and R* = R/2, so
  //   rebound speed = e v0 and, at e = 1, the Hertz duration 2.8683 (m*^2 / (R* E*^2 v0))^(1/5).
  // Tolerances 1 % (as the sphere-wall and sphere-sphere impact tests); the fixed spheres must not
  // move at all (bitwise).
  const double v0 = 0.5;
  for (double e : {0.5, 1.0}) {
    verify::SceneSpec spec;
    spec.restitution = e;
    spec.time_step = 1e-6;
    io::Deck d = verify::make_deck(spec);
    const double R = spec.radius;
    for (int i = -1; i <= 1; ++i)
      for (int j = -1; j <= 1; ++j) add_fixed(d, {2.2 * R * i, 2.2 * R * j, 0});
    verify::add_particle(d, {0, 0, 2 * R + 1e-4}, {0, 0, -v0});
    refsolver::System s(d);
    const std::size_t ball = 9;
    REQUIRE(s.body_count() == 10);
    long contact_steps = 0;
    while (s.time() < 0.01) {
      s.step();
      if (s.contact_count() > 0) ++contact_steps;
    }
    CHECK(s.velocity(ball).z() > 0);
    CHECK(rel_error("fixed: rebound / impact speed, e=" + std::to_string(e), s.velocity(ball).z() / v0,
                    e) < 0.01);
    CHECK(std::abs(s.velocity(ball).x()) + std::abs(s.velocity(ball).y()) < 1e-12);
    if (e == 1.0) {
      const double m = verify::sphere_mass(R, spec.density);
      const double E = verify::like_modulus(spec.shear_modulus, spec.poisson);
      CHECK(rel_error("fixed: contact duration vs Hertz with m* = m, R* = R/2",
                      contact_steps * spec.time_step, verify::hertz_duration(m, 0.5 * R, E, v0)) <
            0.01);
    }
    for (std::size_t b = 0; b < 9; ++b) {
      CHECK(s.position(b) == refsolver::Vec3(d.particles[b].position[0], d.particles[b].position[1],
                                              d.particles[b].position[2]));
      CHECK(s.velocity(b) == refsolver::Vec3::Zero());
    }
    // Fixed particles carry no kinetic energy: the total is the ball's.
    const double m = verify::sphere_mass(R, spec.density);
    CHECK(s.kinetic_energy() ==
          Approx(0.5 * m * s.velocity(ball).squaredNorm()).epsilon(1e-9));
  }
}

TEST_CASE("fixed particles that follow a rotating box move exactly with it", "[fixed]") {
  // A box rotating about the y axis at w: a follower at x0 must be at R_y(w t) x0 with velocity
  // w e_y x x and angular velocity w e_y (1e-12 m and 1e-12 m/s: the walls' pose is exact).
  verify::SceneSpec spec;
  spec.time_step = 1e-4;
  io::Deck d = verify::make_deck(spec);
  io::Geometry box;
  box.name = "board";
  box.material = "Wall";
  box.kind = io::Geometry::Kind::box;
  box.min = {-0.02, -0.02, -0.01};
  box.max = {0.02, 0.02, -0.005};
  io::Kinematic rot;
  rot.kind = io::Kinematic::Kind::rotation;
  rot.axis_point = {0, 0, 0};
  rot.axis = {0, 1, 0};
  rot.angular_velocity = 2.0;
  box.kinematics.push_back(rot);
  d.geometries.push_back(box);
  add_fixed(d, {0.01, 0.003, 0}, "board");
  add_fixed(d, {-0.01, 0, 0});  // fixed in place
  refsolver::System s(d);
  while (s.time() < 0.3) s.step();
  const double a = 2.0 * s.time(), c = std::cos(a), sn = std::sin(a);
  const refsolver::Vec3 expected(0.01 * c, 0.003, -0.01 * sn);
  CHECK((s.position(0) - expected).norm() < 1e-12);
  CHECK((s.velocity(0) - refsolver::Vec3(0, 2.0, 0).cross(expected)).norm() < 1e-12);
  CHECK((s.angular_velocity(0) - refsolver::Vec3(0, 2.0, 0)).norm() < 1e-12);
  // The orientation turned with the box: the template x axis now points along R_y(a) e_x.
  CHECK((s.orientation(0) * refsolver::Vec3::UnitX() - refsolver::Vec3(c, 0, -sn)).norm() < 1e-12);
  CHECK(s.position(1) == refsolver::Vec3(-0.01, 0, 0));
  CHECK(s.kinetic_energy() == 0.0);
}

TEST_CASE("a sphere in a pocket of a tilting board of fixed spheres rolls out at atan(1/sqrt 2)",
          "[fixed]") {
  // Four fixed spheres of radius R touching in a square (centres (+-R, +-R, 0)) make a pocket; a
  // sphere of radius R rests in it with its centre at height sqrt(2) R. The board (a box the four
  // follow) tilts about the y axis at w. Without rolling friction, contact forces on the ball pass
  // through its centre at the threshold, so the ball stays while gravity points inside the wedge
  // of the support normals and rolls out over the two downhill spheres once gravity crosses the
  // plane through them and its centre: tan(theta_c) = R / (sqrt(2) R), theta_c = 35.26 deg,
  // whatever the friction (it rolls on both downhill contacts without slip).
  // Measured: the tilt at which the ball has moved 0.1 R from the pocket, in the board's frame.
  // That detection lags the onset by the time the ball takes to move 0.1 R as the tilt grows at
  // w = 0.2 rad/s; tolerance: within [theta_c - 0.2 deg, theta_c + 1.5 deg].
  verify::SceneSpec spec;
  spec.gravity = {0, 0, -9.81};
  spec.time_step = 2e-5;
  io::Deck d = verify::make_deck(spec);
  const double R = spec.radius, w = 0.2, t0 = 0.05;
  io::Geometry box;
  box.name = "board";
  box.material = "Wall";
  box.kind = io::Geometry::Kind::box;
  box.min = {-3 * R, -3 * R, -2 * R};
  box.max = {3 * R, 3 * R, -R};
  io::Kinematic rot;
  rot.kind = io::Kinematic::Kind::rotation;
  rot.axis = {0, 1, 0};
  rot.angular_velocity = w;
  rot.start = t0;  // let the ball settle first
  box.kinematics.push_back(rot);
  d.geometries.push_back(box);
  for (double x : {-R, R})
    for (double y : {-R, R}) add_fixed(d, {x, y, 0}, "board");
  // The ball at its static overlap: four contacts at 45 degrees carry m g / (4 cos 45).
  const double m = verify::sphere_mass(R, spec.density);
  const double E = verify::like_modulus(spec.shear_modulus, spec.poisson);
  const double delta = verify::hertz_overlap_for(0.5 * R, E, m * 9.81 / (4 * std::sqrt(0.5)));
  const double h = std::sqrt((2 * R - delta) * (2 * R - delta) - 2 * R * R);
  verify::add_particle(d, {0, 0, h});
  refsolver::System s(d);
  const double theta_c = std::atan(1 / std::sqrt(2.0));
  double theta_out = -1;
  while (s.time() < t0 + 1.2 * theta_c / w + 0.5) {
    s.step();
    const double theta = std::max(0.0, w * (s.time() - t0));
    // The ball's centre in the board's frame: rotate back by -theta about y.
    const refsolver::Vec3 x = s.position(4);
    const refsolver::Vec3 own(x.x() * std::cos(theta) - x.z() * std::sin(theta), x.y(),
                              x.x() * std::sin(theta) + x.z() * std::cos(theta));
    if ((own - refsolver::Vec3(0, 0, h)).norm() > 0.1 * R) {
      theta_out = theta;
      break;
    }
  }
  REQUIRE(theta_out > 0);
  const double deg = 180 / verify::pi;
  verify::report_value("fixed: tilt at roll-out - atan(1/sqrt 2), deg", (theta_out - theta_c) * deg);
  CHECK(theta_out > theta_c - 0.2 / deg);
  CHECK(theta_out < theta_c + 1.5 / deg);
  CHECK(s.position(4).x() > 0);  // it left downhill
}

TEST_CASE("rolling friction holds a sphere still in a pocket of fixed spheres on a tilted board",
          "[fixed][rolling]") {
  // The pocket of the test above, tilted by 20 degrees (gravity turned instead of the board),
  // with standard rolling friction mu_r = 0.3. Below the roll-out angle the ball settles; with
  // four rolling contacts sharing its inertia (engine/rolling.cpp) the stick-slip constraint must
  // hold its spin at zero, without the step-to-step reversal of EDEM's constant torque, whose
  // amplitude would be 4 mu_r L R dt / I ~ 1e-2 rad/s here. Bound: |w| < 1e-9 rad/s and
  // |v| < 1e-9 m/s after 0.3 s.
  verify::SceneSpec spec;
  const double theta = 20.0 * verify::pi / 180.0;
  spec.gravity = {9.81 * std::sin(theta), 0, -9.81 * std::cos(theta)};
  spec.rolling = true;
  spec.rolling_friction = 0.3;
  spec.time_step = 2e-5;
  io::Deck d = verify::make_deck(spec);
  const double R = spec.radius;
  for (double x : {-R, R})
    for (double y : {-R, R}) add_fixed(d, {x, y, 0});
  const double m = verify::sphere_mass(R, spec.density);
  const double E = verify::like_modulus(spec.shear_modulus, spec.poisson);
  const double delta = verify::hertz_overlap_for(0.5 * R, E, m * 9.81 / (4 * std::sqrt(0.5)));
  verify::add_particle(d, {0, 0, std::sqrt((2 * R - delta) * (2 * R - delta) - 2 * R * R)});
  refsolver::System s(d);
  while (s.time() < 0.3) s.step();
  CHECK(s.contact_count() >= 2);
  CHECK(verify::report_value("fixed: pocket with rolling friction, |w| after 0.3 s",
                             s.angular_velocity(4).norm()) < 1e-9);
  CHECK(s.velocity(4).norm() < 1e-9);
}
