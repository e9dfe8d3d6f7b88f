// Rigid-body rotation: NO_SQUISH conserves energy and world angular momentum of a free
// asymmetric body, shows the intermediate-axis flip, a symmetric top follows its closed form, and a
// template is taken to its principal frame.
#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <string>

#include "demcal/io/mass_properties.hpp"
#include "demcal/refsolver/solver.hpp"
#include "refsolver/engine_decks.hpp"

using namespace demcal;
using namespace demcal::refsolver;

namespace {
/// A free body with the given principal moments (kg m^2) and mass 1 kg, no gravity, no walls.
io::Deck free_body(io::Vec3 inertia, io::Vec3 omega) {
  io::Deck d = test::engine_deck(1e7, 0.3, 1000, 0.5, 0.5, 0.0);
  io::ParticleType t;
  t.name = "Brick";
  t.material = "Bulk";
  t.spheres = {io::Sphere{{0, 0, 0}, 0.01, 0.01}};
  io::MassProperties m;
  m.mass = 1.0;
  m.principal_inertia = inertia;
  t.mass_properties = m;
  d.particle_types.push_back(t);
  test::add_particle(d, "Brick", {0.1, -0.2, 0.3}, {0.5, 0, -0.25}, omega);
  return d;
}
}  // namespace

TEST_CASE("torque-free asymmetric body conserves energy and angular momentum", "[rigid_body]") {
  // omega dt = 2e-3 per step; 1e5 steps = many tumbling periods.
  io::Deck d = free_body({1.0, 2.0, 3.0}, {3.0, 1.0, -2.0});
  Options o;
  o.time_step = 5e-4;
  System s(d, o);
  const double e0 = s.kinetic_energy();
  const Vec3 L0 = s.angular_momentum();
  double worst_e = 0.0, worst_L = 0.0;
  for (int n = 0; n < 100000; ++n) {
    s.step();
    if (n % 1000 == 999) {
      worst_e = std::max(worst_e, std::abs(s.kinetic_energy() - e0) / e0);
      worst_L = std::max(worst_L, (s.angular_momentum() - L0).norm() / L0.norm());
    }
  }
  INFO("energy drift " << worst_e << ", angular momentum drift " << worst_L);
  CHECK(worst_e < 1e-6);
  CHECK(worst_L < 1e-6);
  // Translation is free flight: x = x0 + v t.
  CHECK(s.position(0).x() == Approx(0.1 + 0.5 * s.time()).epsilon(1e-10));
  CHECK(s.position(0).z() == Approx(0.3 - 0.25 * s.time()).epsilon(1e-10));
  // And the body really tumbled: its orientation moved far from the start.
  CHECK(std::abs(s.orientation(0).w()) < 0.999);
}

TEST_CASE("spin about the intermediate axis flips (Dzhanibekov effect)", "[rigid_body]") {
  // Spin 10 rad/s about body axis 2 (I2 is the middle moment), perturbation 1e-3 on the others.
  // Linear instability rate w sqrt((I2-I1)(I3-I2)/(I1 I3)) = 5.8 /s: the first flip comes after
  // about ln(1e4)/5.8 ~ 1.6 s; 6 s of simulated time are plenty.
  io::Deck d = free_body({1.0, 2.0, 3.0}, {1e-3, 10.0, 1e-3});
  Options o;
  o.time_step = 2e-4;
  System s(d, o);
  const auto body_omega = [&] {
    const State& st = s.state();
    return Vec3(st.bodies.angular_momentum[0].cwiseProduct(st.body_constants.inv_inertia[0]));
  };
  REQUIRE(body_omega().y() == Approx(10.0));
  double t_flip = -1.0;
  while (s.time() < 6.0) {
    s.step();
    if (body_omega().y() < -9.0) {
      t_flip = s.time();
      break;
    }
  }
  INFO("flip at t = " << t_flip);
  CHECK(t_flip > 0.5);
  CHECK(t_flip < 6.0);
}

TEST_CASE("a torque-free symmetric top precesses as the closed form says, at any step",
          "[rigid_body]") {
  // Two equal moments I about the axes other than k: the symmetry axis turns about the constant
  // world angular momentum L at |L| / I (the space cone), and in the body frame L turns about
  // e_k at -kappa, kappa = (1/I_k - 1/I) L_k (the body cone). 2000 steps of |w| dt = 0.04 turn
  // the body by about 80 rad: NO_SQUISH's splitting drifts from this by O((w dt)^2) a step, its
  // axis 3e-4 to 1e-2 off at the end (measured); the exact top rotation keeps it to round-off.
  for (int k = 0; k < 3; ++k) {
    for (const double I_k : {0.5, 5.0}) {  // prolate and oblate
      io::Vec3 inertia{2.0, 2.0, 2.0};
      inertia[k] = I_k;
      io::Deck d = free_body(inertia, {3.0, -1.0, 2.0});
      Options o;
      o.time_step = 1e-2;
      System s(d, o);
      const State& st = s.state();
      const Quat q0 = st.bodies.orientation[0];
      const Vec3 Lb0 = st.bodies.angular_momentum[0];
      const Vec3 Lw = q0 * Lb0;  // the spin's; s.angular_momentum() adds the orbital m x x v
      const Vec3 L_total = s.angular_momentum();
      const Vec3 e_k = Vec3::Unit(k);
      const double I = 2.0, kappa = (1.0 / I_k - 1.0 / I) * Lb0[k];
      for (int n = 0; n < 2000; ++n) s.step();
      const double t = s.time();
      const Vec3 axis = Eigen::AngleAxisd(Lw.norm() / I * t, Lw.normalized()) * (q0 * e_k);
      const Vec3 Lb = Eigen::AngleAxisd(-kappa * t, e_k) * Lb0;
      INFO("axis k = " << k << ", I_k = " << I_k);
      CHECK((st.bodies.orientation[0] * e_k - axis).norm() < 1e-9);
      CHECK((st.bodies.angular_momentum[0] - Lb).norm() < 1e-9 * Lb0.norm());
      CHECK((st.bodies.orientation[0] * st.bodies.angular_momentum[0] - Lw).norm() <
            1e-12 * Lw.norm());
      CHECK((s.angular_momentum() - L_total).norm() < 1e-12 * L_total.norm());
    }
  }
}

TEST_CASE("symmetric tops turned four at a time are the same bits as one at a time",
          "[rigid_body]") {
  // Five tops (axes 0, 1, 2, 0, 1) in one deck: the engine turns the first four side by side and
  // the fifth alone; each alone in its own deck is turned alone.
  const std::array<io::Vec3, 5> inertia{{{1, 2, 2}, {2, 1, 2}, {2, 2, 1}, {3, 1, 1}, {1, 3, 1}}};
  const std::array<io::Vec3, 5> omega{{{3, -1, 2}, {0.5, 4, -1}, {-2, 1, 1}, {1, 1, 5}, {2, -3, 0}}};
  io::Deck all = free_body(inertia[0], omega[0]);
  for (int b = 1; b < 5; ++b) {
    io::Deck one = free_body(inertia[b], omega[b]);
    one.particle_types[0].name = all.particle_types[0].name + std::to_string(b);
    one.particles[0].type = one.particle_types[0].name;
    one.particles[0].position[0] += 0.1 * b;
    all.particle_types.push_back(one.particle_types[0]);
    all.particles.push_back(one.particles[0]);
  }
  Options o;
  o.time_step = 1e-3;
  System s(all, o);
  for (int n = 0; n < 500; ++n) s.step();
  for (int b = 0; b < 5; ++b) {
    io::Deck one = free_body(inertia[b], omega[b]);
    System t(one, o);
    for (int n = 0; n < 500; ++n) t.step();
    INFO("body " << b);
    CHECK(s.state().bodies.orientation[b].coeffs() == t.state().bodies.orientation[0].coeffs());
    CHECK(s.state().bodies.angular_momentum[b] == t.state().bodies.angular_momentum[0]);
  }
}

TEST_CASE("moments a symmetric template's integration leaves 1e-12 apart are made equal",
          "[rigid_body]") {
  System s(free_body({2.0, 1.0, 2.0 * (1 + 1e-12)}, {1, 2, 3}));
  const Vec3 I = s.state().body_constants.inertia[0];
  CHECK(I[0] == I[2]);
  CHECK(I[0] == Approx(2.0).epsilon(1e-11));
  CHECK(I[1] == 1.0);
  // 1e-6 apart is a real asymmetry: left as it is.
  System t(free_body({2.0, 1.0, 2.0 * (1 + 1e-6)}, {1, 2, 3}));
  CHECK(t.state().body_constants.inertia[0][2] == 2.0 * (1 + 1e-6));
}

TEST_CASE("a single sphere is the one-sphere case: free flight with constant spin",
          "[rigid_body]") {
  io::Deck d = test::engine_deck(1e7, 0.3, 1000, 0.5, 0.5, 0.0);
  test::add_sphere_type(d, "Ball", 0.005);
  test::add_particle(d, "Ball", {0, 0, 0}, {1, 2, 3}, {10, -20, 30});
  Options o;
  o.time_step = 1e-4;
  System s(d, o);
  for (int n = 0; n < 1000; ++n) s.step();
  CHECK(s.position(0).x() == Approx(0.1).epsilon(1e-12));
  CHECK(s.position(0).y() == Approx(0.2).epsilon(1e-12));
  CHECK((s.angular_velocity(0) - Vec3(10, -20, 30)).norm() < 1e-9);
  // Rotated by |w| t = 3.74 rad about w: check through the rotation angle of the quaternion.
  const double angle = 2 * std::acos(std::min(1.0, std::abs(s.orientation(0).w())));
  CHECK(angle == Approx(2 * 3.14159265358979 - std::sqrt(1400.0) * 0.1).epsilon(1e-9));
}

TEST_CASE("a template is moved to its centre of mass and principal axes", "[rigid_body]") {
  io::Deck d = test::engine_deck(1e7, 0.3, 1000, 0.5, 0.5, 0.0);
  io::ParticleType t;
  t.name = "Peanut";
  t.material = "Bulk";
  // Off-centre, tilted two-sphere template: its principal long axis is along (1, 1, 0).
  t.spheres = {io::Sphere{{0.001, 0.001, 0.002}, 0.002, 0.002},
               io::Sphere{{0.004, 0.004, 0.002}, 0.0015, 0.0015}};
  d.particle_types.push_back(t);
  test::add_particle(d, "Peanut", {1.0, 2.0, 3.0}, {0, 0, 0}, {0, 0, 0}, {1, 0, 0, 0}, 2.0);
  System s(d);
  const io::MassProperties m = io::scaled(io::effective_mass_properties(t, 1000.0), 2.0);
  const State& st = s.state();
  REQUIRE(st.sphere_count() == 2);
  CHECK(st.body_constants.mass[0] == Approx(m.mass));
  // Sphere centres = particle position + 2 (template position - com), whatever the principal frame.
  for (int k = 0; k < 2; ++k)
    for (int a = 0; a < 3; ++a)
      CHECK(st.spheres.position[k][a] ==
            Approx(std::array{1.0, 2.0, 3.0}[a] + 2.0 * t.spheres[k].position[a] - m.centre_of_mass[a])
                .margin(1e-12));
  // In the body frame the spheres lie on one principal axis: two offset components vanish.
  const Vec3 off = st.sphere_constants.offset[0];
  int zeros = 0;
  for (int a = 0; a < 3; ++a) zeros += std::abs(off[a]) < 1e-9 * off.norm();
  CHECK(zeros == 2);
  // The reported orientation is the template's (identity as placed).
  CHECK(std::abs(s.orientation(0).w()) == Approx(1.0).margin(1e-12));
  CHECK(st.sphere_constants.radius[1] == Approx(0.003));
}
