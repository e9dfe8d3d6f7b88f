// Hertz normal force, EDEM damping and their composition: closed forms and 1-D impacts.
#include <catch2/catch.hpp>
#include <cmath>

#include "contact/edem_damping.hpp"
#include "contact/hertz_normal.hpp"
#include "contact/mindlin_tangential.hpp"
#include "contact_test_util.hpp"

using namespace demcal;
using refsolver::ContactTable;

TEST_CASE("mixing rules for E* and G* follow EDEM", "[contact][hertz]") {
  // Materials A (nu 0.25, G 4 MPa) and B (nu 0.4, G 9 MPa): E = 2 (1 + nu) G.
  const double EA = 2 * 1.25 * 4e6, EB = 2 * 1.4 * 9e6;
  const double E_expected = 1.0 / ((1 - 0.0625) / EA + (1 - 0.16) / EB);
  const double G_expected = 1.0 / ((2 - 0.25) / 4e6 + (2 - 0.4) / 9e6);
  const auto deck = test::contact_deck({test::model("hertz-mindlin")});
  const auto table = ContactTable::build(deck, deck.physics.particle_particle);
  CHECK(table.pair(0, 1).E_star == Approx(E_expected).epsilon(1e-14));
  CHECK(table.pair(1, 0).E_star == Approx(E_expected).epsilon(1e-14));
  CHECK(table.pair(0, 1).G_star == Approx(G_expected).epsilon(1e-14));
  // A with itself: E* = E / (2 (1 - nu^2)), G* = G / (2 (2 - nu)).
  CHECK(table.pair(0, 0).E_star == Approx(EA / (2 * (1 - 0.0625))).epsilon(1e-14));
  CHECK(table.pair(0, 0).G_star == Approx(4e6 / (2 * 1.75)).epsilon(1e-14));
}

TEST_CASE("Hertz force, stiffness and damping constants", "[contact][hertz]") {
  const double E = 3e7, R = 2e-3;
  for (double d : {1e-7, 1e-5, 3e-4}) {
    const auto p = refsolver::contact::hertz_patch(E, R, d);
    REQUIRE(p.touching);
    CHECK(p.f_elastic == Approx(4.0 / 3.0 * E * std::sqrt(R) * std::pow(d, 1.5)).epsilon(1e-13));
    // S_n is the derivative of F_n (central difference, relative step 1e-5: error ~1e-10).
    const double h = d * 1e-5;
    const double dF = (refsolver::contact::hertz_force(E, R, d + h) -
                       refsolver::contact::hertz_force(E, R, d - h)) / (2 * h);
    CHECK(p.S_n == Approx(dF).epsilon(1e-8));
    CHECK(p.a == Approx(std::sqrt(R * d)).epsilon(1e-14));
  }
  CHECK_FALSE(refsolver::contact::hertz_patch(E, R, 0.0).touching);
  CHECK_FALSE(refsolver::contact::hertz_patch(E, R, -1e-6).touching);
  // beta = ln e / sqrt(ln^2 e + pi^2): e = 1 -> 0; e = exp(-pi) -> -1/sqrt 2.
  CHECK(refsolver::contact::damping_beta(1.0) == 0.0);
  CHECK(refsolver::contact::damping_beta(std::exp(-M_PI)) == Approx(-1 / std::sqrt(2.0)));
  CHECK(refsolver::contact::damping_factor(std::exp(-M_PI)) ==
        Approx(2 * std::sqrt(5.0 / 6.0) / std::sqrt(2.0)));
}

TEST_CASE("composed normal force = Hertz + EDEM damping, not clipped", "[contact][hertz]") {
  const auto deck = test::contact_deck({test::model("hertz-mindlin")}, 0.3);
  const auto table = ContactTable::build(deck, deck.physics.particle_particle);
  refsolver::ContactKinematics k;
  k.normal = Eigen::Vector3d(0, 0.6, 0.8);
  k.overlap = 2e-6;
  k.r_i = 4e-3; k.r_j = 6e-3; k.m_i = 2e-4; k.m_j = 6e-4; k.dt = 1e-6;
  k.v_rel = 0.5 * k.normal;  // separating fast: damping pulls the spheres together
  std::vector<double> h(table.history_size(), 0.0);
  const auto res = table.compute(0, 1, k, h.data());
  const double R = 4e-3 * 6e-3 / 10e-3, m = 2e-4 * 6e-4 / 8e-4;
  const auto& p = table.pair(0, 1);
  const double Fe = 4.0 / 3.0 * p.E_star * std::sqrt(R) * std::pow(2e-6, 1.5);
  const double Sn = 2 * p.E_star * std::sqrt(R * 2e-6);
  const double beta = std::log(0.3) / std::sqrt(std::log(0.3) * std::log(0.3) + M_PI * M_PI);
  const double Fd = -2 * std::sqrt(5.0 / 6.0) * -beta * std::sqrt(Sn * m) * 0.5;
  REQUIRE(res.active);
  CHECK(res.normal_force == Approx(Fe + Fd).epsilon(1e-12));
  CHECK(res.normal_force < 0.0);  // attractive: the total is deliberately not clipped at 0
  CHECK((res.force - (Fe + Fd) * k.normal).norm() < 1e-12 * std::abs(Fe));
}

TEST_CASE("Hertz impact: duration, maximum overlap and force within 1 %", "[contact][hertz]") {
  // Elastic impact (e = 1) at closing speed v, closed forms (Johnson 1985, sec. 11.4):
  //   T     = 2.8683 (m*^2 / (R* E*^2 v))^(1/5)
  //   d_max = (15 m* v^2 / (16 E* sqrt(R*)))^(2/5)
  //   F_max = 4/3 E* sqrt(R*) d_max^(3/2)
  const auto deck = test::contact_deck({test::model("hertz-mindlin")}, 1.0);
  const auto pp = ContactTable::build(deck, deck.physics.particle_particle);
  const auto pg = ContactTable::build(deck, deck.physics.particle_geometry);
  struct Case { const ContactTable* t; int mi, mj; double ri, mi_, rj, mj_, v; };
  const double ma = 1000 * 4.0 / 3.0 * M_PI * std::pow(5e-3, 3);
  const double mb = 1200 * 4.0 / 3.0 * M_PI * std::pow(3e-3, 3);
  for (const Case c : {Case{&pg, 0, 2, 5e-3, ma, 0, 0, 1.0}, Case{&pp, 0, 1, 5e-3, ma, 3e-3, mb, 2.0},
                       Case{&pp, 0, 0, 5e-3, ma, 5e-3, ma, 0.3}}) {
    const double R = c.rj > 0 ? c.ri * c.rj / (c.ri + c.rj) : c.ri;
    const double m = c.mj_ > 0 ? c.mi_ * c.mj_ / (c.mi_ + c.mj_) : c.mi_;
    const double E = c.t->pair(c.mi, c.mj).E_star;
    const double T = 2.8683 * std::pow(m * m / (R * E * E * c.v), 0.2);
    const double dmax = std::pow(15 * m * c.v * c.v / (16 * E * std::sqrt(R)), 0.4);
    const double Fmax = 4.0 / 3.0 * E * std::sqrt(R) * std::pow(dmax, 1.5);
    const auto imp = test::impact(*c.t, c.mi, c.mj, c.ri, c.mi_, c.rj, c.mj_, c.v);
    CAPTURE(c.mi, c.mj, c.v, T, imp.duration, dmax, imp.max_overlap, Fmax, imp.max_force);
    CHECK(std::abs(imp.duration / T - 1) < 0.01);
    CHECK(std::abs(imp.max_overlap / dmax - 1) < 0.01);
    CHECK(std::abs(imp.max_force / Fmax - 1) < 0.01);
    CHECK(std::abs(imp.restitution - 1) < 0.01);
  }
}

TEST_CASE("restitution entered is reproduced within 1 % for e in [0.1, 1]", "[contact][hertz]") {
  const double ma = 1000 * 4.0 / 3.0 * M_PI * std::pow(5e-3, 3);
  const double mb = 1200 * 4.0 / 3.0 * M_PI * std::pow(3e-3, 3);
  for (int i = 1; i <= 10; ++i) {
    const double e = 0.1 * i;
    const auto deck = test::contact_deck({test::model("hertz-mindlin")}, e);
    const auto pp = ContactTable::build(deck, deck.physics.particle_particle);
    const auto pg = ContactTable::build(deck, deck.physics.particle_geometry);
    const auto wall = test::impact(pg, 0, 2, 5e-3, ma, 0, 0, 1.5);
    const auto pair = test::impact(pp, 0, 1, 5e-3, ma, 3e-3, mb, 0.7);
    CAPTURE(e, wall.restitution, pair.restitution);
    CHECK(std::abs(wall.restitution - e) / e < 0.01);
    CHECK(std::abs(pair.restitution - e) / e < 0.01);
  }
}
