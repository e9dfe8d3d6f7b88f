// Mindlin tangential law: spring projection, stick, slide, and the Coulomb load.
#include <catch2/catch.hpp>
#include <cmath>

#include "contact/mindlin_tangential.hpp"
#include "contact_test_util.hpp"

using namespace demcal;
using refsolver::contact::mindlin_tangential;

TEST_CASE("stored spring is projected onto the tangent plane keeping its magnitude",
          "[contact][tangential]") {
  // Rotate the normal by 90 degrees in 90 steps with no relative motion: the spring must stay
  // tangent and keep its length, i.e. turn with the contact.
  double spring[3] = {2e-5, 0, 0};
  const double G = 1e6, a = 1e-4, limit = 1e9;
  for (int step = 1; step <= 90; ++step) {
    const double th = step * M_PI / 180.0;
    const Eigen::Vector3d n(std::sin(th), 0, std::cos(th));
    const auto t = mindlin_tangential(n, Eigen::Vector3d::Zero(), 1e-6, G, a, 1e-3, 0.5, limit,
                                      spring);
    const Eigen::Map<Eigen::Vector3d> s(spring);
    CHECK(std::abs(s.dot(n)) < 1e-20);
    CHECK(s.norm() == Approx(2e-5).epsilon(1e-12));
    CHECK(t.force.norm() == Approx(8 * G * a * 2e-5).epsilon(1e-12));
    CHECK_FALSE(t.sliding);
  }
  // After the quarter turn (n = x) the spring points along -z (it turned with the contact).
  CHECK(spring[2] == Approx(-2e-5).epsilon(1e-9));
}

TEST_CASE("sticking: F_t = -S_t d_t - damping, spring accumulates v_t dt", "[contact][tangential]") {
  double spring[3] = {0, 0, 0};
  const Eigen::Vector3d n = Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d v(1e-3, 2e-3, 5.0);  // the normal part must not enter the spring
  const double G = 2e6, a = 5e-5, m = 1e-3, c = 0.7, dt = 1e-6;
  refsolver::contact::TangentialForce t;
  for (int i = 0; i < 10; ++i) t = mindlin_tangential(n, v, dt, G, a, m, c, 1e9, spring);
  const Eigen::Vector3d vt(1e-3, 2e-3, 0);
  const double St = 8 * G * a;
  const Eigen::Vector3d expected = -St * (10 * dt) * vt - c * std::sqrt(St * m) * vt;
  CHECK((t.force - expected).norm() < 1e-12 * expected.norm());
  CHECK(Eigen::Map<Eigen::Vector3d>(spring).isApprox(10 * dt * vt, 1e-12));
}

TEST_CASE("sliding: spring scaled to mu L, reset to -F/S_t, damping dropped",
          "[contact][tangential]") {
  double spring[3] = {3e-4, -4e-4, 0};  // |S_t d_t| far above the limit
  const Eigen::Vector3d n = Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d v(0.2, 0.1, 0);  // would add a large damping force if not dropped
  const double G = 2e6, a = 5e-5, limit = 0.01;
  const auto t = mindlin_tangential(n, v, 1e-6, G, a, 1e-3, 0.9, limit, spring);
  CHECK(t.sliding);
  CHECK(t.force.norm() == Approx(limit).epsilon(1e-12));
  const Eigen::Vector3d s = Eigen::Map<Eigen::Vector3d>(spring);
  CHECK((t.force + 8 * G * a * s).norm() < 1e-15);
  // The force points against the (updated) spring, not against the velocity: no damping part.
  const Eigen::Vector3d trial = Eigen::Vector3d(3e-4, -4e-4, 0) + 1e-6 * v;
  CHECK(t.force.normalized().isApprox(-trial.normalized(), 1e-12));
}

TEST_CASE("Coulomb limit uses the elastic normal force (EDEM), not the damped total",
          "[contact][tangential]") {
  const auto deck = test::contact_deck({test::model("hertz-mindlin")}, 0.2, 0.3);
  const auto table = refsolver::ContactTable::build(deck, deck.physics.particle_geometry);
  refsolver::ContactKinematics k;
  k.normal = Eigen::Vector3d::UnitZ();
  k.overlap = 1e-5;
  k.v_rel = Eigen::Vector3d(2.0, 0, -1.0);  // approaching fast (damping adds) and sliding
  k.r_i = 5e-3; k.m_i = 5e-4; k.dt = 1e-5;
  std::vector<double> h(table.history_size(), 0.0);
  const auto res = table.compute(0, 2, k, h.data());
  const double Fe = 4.0 / 3.0 * table.pair(0, 2).E_star * std::sqrt(5e-3) * std::pow(1e-5, 1.5);
  REQUIRE(res.sliding);
  CHECK(res.normal_force > 1.5 * Fe);  // damping is large here ...
  const Eigen::Vector3d ft = res.force - res.normal_force * k.normal;
  CHECK(ft.norm() == Approx(0.3 * Fe).epsilon(1e-12));  // ... but the limit uses Fe only
  CHECK(ft.x() < 0);  // opposing the sliding direction
}
