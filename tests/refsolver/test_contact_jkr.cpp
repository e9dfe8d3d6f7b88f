// JKR cohesion (EDEM's documented form): the force-overlap curve, d_c, pull-off, hysteresis.
#include <catch2/catch.hpp>
#include <cmath>

#include "contact/jkr_cohesion.hpp"
#include "contact_test_util.hpp"

using namespace demcal;
using namespace refsolver::contact;
using refsolver::ContactTable;

namespace {
constexpr double kE = 2e6, kR = 2.5e-3, kGamma = 0.5;  // soft, sticky food-like pair
std::vector<io::Model> jkr_chain(double gamma) {
  auto jkr = test::model("jkr");
  io::ModelPair row;
  row.a = "A";
  row.b = "A";
  row.values["surface_energy"] = gamma;
  jkr.pairs.push_back(row);
  return {test::model("hertz-mindlin"), jkr};
}
}  // namespace

TEST_CASE("JKR: force at overlap d(a) equals the parametric law F(a)", "[contact][jkr]") {
  const double a_c = jkr_critical_radius(kE, kR, kGamma);
  const double scale = M_PI * kGamma * kR;  // natural force unit
  // Points from just above a_c's stable twin up to a well-loaded contact (stable branch:
  // a >= (pi gamma R^2 / (4 E*))^(1/3), the minimum of d(a)).
  const double a_fold = std::cbrt(M_PI * kGamma * kR * kR / (4 * kE));
  REQUIRE(a_c < a_fold);  // EDEM's a_c lies on the unstable branch (see jkr_cohesion.hpp)
  for (double f : {1.001, 1.05, 1.3, 2.0, 3.0, 5.0, 10.0, 30.0}) {
    const double a = f * a_fold;
    const double d = jkr_overlap(kE, kR, kGamma, a);
    if (d < jkr_critical_overlap(kE, kR, kGamma)) continue;
    double flag = 1.0;
    const Patch p = jkr_patch(kE, kR, kGamma, d, &flag);
    REQUIRE(p.touching);
    const double F = jkr_force(kE, kR, kGamma, a);
    CAPTURE(f, a, d, F, p.f_elastic);
    CHECK(std::abs(p.f_elastic - F) <= 1e-6 * std::max(std::abs(F), scale));
    CHECK(p.a == Approx(a).epsilon(1e-9));
    CHECK(p.S_n == Approx(2 * kE * a).epsilon(1e-9));
    CHECK(p.load == Approx(F + 3 * scale).epsilon(1e-9));
    CHECK(p.load >= 0.0);
  }
}

TEST_CASE("JKR: zero below d_c, continuous above it, pull-off 3 pi gamma R*", "[contact][jkr]") {
  const double dc = jkr_critical_overlap(kE, kR, kGamma);
  const double a_c = jkr_critical_radius(kE, kR, kGamma);
  REQUIRE(dc < 0.0);
  // EDEM's a_c is where F = -1.5 pi gamma R* (its stated pull-out force).
  CHECK(jkr_force(kE, kR, kGamma, a_c) == Approx(-1.5 * M_PI * kGamma * kR).epsilon(1e-3));
  double flag = 1.0;
  CHECK_FALSE(jkr_patch(kE, kR, kGamma, dc * (1 + 1e-12), &flag).touching);
  CHECK(flag == 0.0);  // hysteresis flag cleared: contact ended
  flag = 1.0;
  const Patch at = jkr_patch(kE, kR, kGamma, dc * (1 - 1e-12), &flag);  // just above d_c
  const Patch near = jkr_patch(kE, kR, kGamma, dc * (1 - 1e-6), &flag);
  REQUIRE(at.touching);
  REQUIRE(near.touching);
  CHECK(near.f_elastic == Approx(at.f_elastic).epsilon(1e-2));  // continuous from above
  CHECK(at.f_elastic < -1.5 * M_PI * kGamma * kR);  // snap-off jumps from there to 0
  // Maximum tension over d in [d_c, 0]: the law's analytic maximum 3 pi gamma R*.
  double fmin = 0.0;
  for (int i = 0; i <= 20000; ++i) {
    const double d = dc + (0.5 * std::abs(dc) - dc) * i / 20000.0;
    flag = 1.0;
    fmin = std::min(fmin, jkr_patch(kE, kR, kGamma, d, &flag).f_elastic);
  }
  CHECK(-fmin == Approx(3 * M_PI * kGamma * kR).epsilon(1e-6));
}

TEST_CASE("JKR hysteresis: no force at a gap on approach, attraction on retreat", "[contact][jkr]") {
  const auto deck = test::contact_deck(jkr_chain(kGamma));
  const auto table = ContactTable::build(deck, deck.physics.particle_particle);
  REQUIRE(table.history_layout().jkr >= 0);
  refsolver::ContactKinematics k;
  k.normal = Eigen::Vector3d::UnitZ();
  k.r_i = k.r_j = 2 * kR;  // R* = kR
  k.m_i = k.m_j = 1e-4;
  k.dt = 1e-6;
  std::vector<double> h(table.history_size(), 0.0);
  const double E = table.pair(0, 0).E_star;
  const double dc = jkr_critical_overlap(E, kR, kGamma);
  CHECK(table.interaction_range(0, 0, 2 * kR, 2 * kR) == Approx(-dc).epsilon(1e-14));
  k.overlap = 0.5 * dc;  // approaching, gap: nothing yet
  auto res = table.compute(0, 0, k, h.data());
  CHECK_FALSE(res.active);
  CHECK(res.force.norm() == 0.0);
  k.overlap = 1e-7;  // touch
  res = table.compute(0, 0, k, h.data());
  CHECK(res.active);
  k.overlap = 0.5 * dc;  // retreat to the same gap: attractive now
  res = table.compute(0, 0, k, h.data());
  CHECK(res.active);
  CHECK(res.normal_force < 0.0);
  k.overlap = 1.01 * dc;  // past d_c: ends, history cleared
  res = table.compute(0, 0, k, h.data());
  CHECK_FALSE(res.active);
  CHECK(res.force.norm() == 0.0);
  k.overlap = 0.5 * dc;  // and no force at the gap again until the next touch
  CHECK_FALSE(table.compute(0, 0, k, h.data()).active);
}

TEST_CASE("JKR reduces to Hertz at gamma = 0 and for pairs without a row", "[contact][jkr]") {
  for (double d : {1e-7, 1e-5, 1e-4}) {
    double flag = 0.0;
    const Patch j = jkr_patch(kE, kR, 0.0, d, &flag);
    const Patch h = hertz_patch(kE, kR, d);
    CHECK(j.f_elastic == h.f_elastic);
    CHECK(j.S_n == h.S_n);
    // A tiny gamma converges to Hertz too (the Newton branch, not the shortcut).
    const Patch t = jkr_patch(kE, kR, 1e-12, d, &flag);
    CHECK(t.f_elastic == Approx(h.f_elastic).epsilon(1e-3));
  }
  const auto deck = test::contact_deck(jkr_chain(kGamma));
  const auto table = ContactTable::build(deck, deck.physics.particle_particle);
  CHECK(table.pair(0, 0).jkr_gamma == kGamma);
  CHECK(table.pair(0, 1).jkr_gamma == 0.0);  // no row for A-B
  CHECK(table.interaction_range(0, 1, 1e-3, 1e-3) == 0.0);
}

TEST_CASE("JKR friction load: mu_s (F_JKR + 2 F_pullout)", "[contact][jkr]") {
  const auto deck = test::contact_deck(jkr_chain(kGamma), 0.5, 0.4);
  const auto table = ContactTable::build(deck, deck.physics.particle_particle);
  refsolver::ContactKinematics k;
  k.normal = Eigen::Vector3d::UnitZ();
  k.r_i = k.r_j = 2 * kR;
  k.m_i = k.m_j = 1e-4;
  k.dt = 1e-6;
  k.overlap = 2e-6;
  k.v_rel = Eigen::Vector3d(1.0, 0, 0);  // sliding from the first step
  std::vector<double> h(table.history_size(), 0.0);
  const auto res = table.compute(0, 0, k, h.data());
  REQUIRE(res.sliding);
  const double E = table.pair(0, 0).E_star;
  const double a = jkr_contact_radius(E, kR, kGamma, 2e-6);
  const double L = jkr_force(E, kR, kGamma, a) + 3 * M_PI * kGamma * kR;
  const Eigen::Vector3d ft = res.force - res.normal_force * k.normal;
  CHECK(ft.norm() == Approx(0.4 * L).epsilon(1e-9));
}
