// Viscoelastic damping (model "viscoelastic-damping", type "kuwabara-kono", per pair "time" A):
// F = -2 A E* a v_n (a = sqrt(R* d)), added to EDEM's damping.
//
// Closed form: with EDEM's damping off (restitution 1) a head-on impact at speed v solves
//   m* d'' + k_n (d^(3/2) + (3/2) A d^(1/2) d') = 0,   k_n = 4/3 E* sqrt(R*),
// whose restitution is the series of Ramirez, Poeschel, Brilliantov & Schwager, Phys. Rev. E 60
// (1999) 4465 (collision ending at d = 0, as here; Schwager & Poeschel, PRE 78 (2008) 051304):
//   1 - e = C1 b v^(1/5) - C2 b^2 v^(2/5) + O(b^3),  b = (3/2) A rho^(2/5),  rho = k_n / m*,
//   C1 = 1.15344, C2 = 0.79826.
// The leading term is also, independently, the energy the force dissipates along the elastic
// Hertz trajectory: 1 - e = Delta E / (2 E0) = 3 (5/4)^(3/5) (2/5) B(3/5, 3/2) A rho^(2/5) v^(1/5),
// which the first test checks equals (3/2) C1 (the convention of b above).
#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>
#include <string>

#include "contact_test_util.hpp"
#include "law_paths.hpp"
#include "demcal/refsolver/solver.hpp"
#include "test_verify_report.hpp"
#include "test_verify_scene.hpp"

using namespace demcal;
using demcal::verify::rel_error;

namespace {

constexpr double C1 = 1.15344, C2 = 0.79826;

/// 1 - e of the series for time A, rho = k_n / m* (1/(s^2 m^(1/2))) and speed v (m/s).
double series_loss(double A, double rho, double v) {
  const double x = 1.5 * A * std::pow(rho, 0.4) * std::pow(v, 0.2);
  return C1 * x - C2 * x * x;
}

io::Model kk_model(double A) {
  io::Model m{"viscoelastic-damping", "kuwabara-kono", {{"time", A}}, {}, {}};
  return m;
}

void step_to(refsolver::System& s, double t) {
  while (s.time() < t - 0.5 * s.time_step()) s.step();
}

/// Restitution of a ball (radius 5 mm, the verification scene's material) hitting a plane
/// (pair = false) or an equal ball at rest (pair = true) at speed v through the engine, without
/// gravity; A < 0: no viscoelastic model.
double engine_restitution(double A, double v, double restitution, bool pair, bool mesh = false) {
  verify::SceneSpec s;
  s.restitution = restitution;
  s.friction = 0.0;
  s.time_step = 5e-7;  // ~ 1/1000 of the contact duration
  io::Deck d = verify::make_deck(s);
  if (A >= 0)
    for (auto* chain : {&d.physics.particle_particle, &d.physics.particle_geometry})
      chain->models.push_back(kk_model(A));
  const double gap = 1e-5;
  if (pair) {
    verify::add_particle(d, {0, 0, 0}, {0, 0, 0});
    verify::add_particle(d, {0, 0, 2 * s.radius + gap}, {0, 0, -v});
  } else {
    if (mesh) {
      io::Geometry f;  // a two-triangle square z = 0, normal +z
      f.name = "mesh floor";
      f.material = "Wall";
      f.kind = io::Geometry::Kind::mesh;
      f.mesh.vertices = {{-0.1, -0.1, 0}, {0.1, -0.1, 0}, {0.1, 0.1, 0}, {-0.1, 0.1, 0}};
      f.mesh.triangles = {{0, 1, 2}, {0, 2, 3}};
      d.geometries.push_back(f);
    } else {
      verify::add_plane(d, {0, 0, 0}, {0, 0, 1});
    }
    verify::add_particle(d, {0.01, 0.02, s.radius + gap}, {0, 0, -v});
  }
  refsolver::System sys(d);
  // Long enough for approach plus contact (< 1 ms at these speeds) and to separate.
  step_to(sys, gap / v + 2e-3);
  const double rel = pair ? sys.velocity(1).z() - sys.velocity(0).z() : sys.velocity(0).z();
  return rel / v;
}

}  // namespace

TEST_CASE("viscoelastic damping: the leading coefficient's convention", "[law][viscoelastic]") {
  // 3 (5/4)^(3/5) (2/5) B(3/5, 3/2) = (3/2) C1 (the energy integral of the top comment).
  const double beta = std::tgamma(0.6) * std::tgamma(1.5) / std::tgamma(2.1);
  CHECK(3.0 * std::pow(1.25, 0.6) * 0.4 * beta == Approx(1.5 * C1).epsilon(1e-4));
}

TEST_CASE("viscoelastic damping: 1 - e follows the Kuwabara-Kono series, e falls with v",
          "[law][viscoelastic]") {
  // Sphere of material A on the wall W (ContactTable::compute, 1-D integrator with 2000 steps per
  // Hertz time). EDEM damping off (restitution 1). A gives b v^(1/5) = 0.05 at 1 m/s; speeds
  // 0.2 and 5 m/s. Tolerance 5 % of 1 - e (the series' omitted O(b^3) term is ~ 0.5 %).
  const auto deck = test::contact_deck({test::model("hertz-mindlin")}, 1.0, 0.5, 0.0);
  const double r = 5e-3, m = 1000.0 * 4.0 / 3.0 * verify::pi * r * r * r;
  const auto base = refsolver::ContactTable::build(deck, deck.physics.particle_geometry);
  const double E = base.pair(0, 2).E_star;
  const double rho = 4.0 / 3.0 * E * std::sqrt(r) / m;
  const double A = 0.05 / (1.5 * std::pow(rho, 0.4));
  auto d2 = deck;
  d2.physics.particle_geometry.models.push_back(kk_model(A));
  const auto table = refsolver::ContactTable::build(d2, d2.physics.particle_geometry);
  REQUIRE(table.pair(0, 2).viscoelastic == refsolver::ViscoelasticKind::kuwabara_kono);
  REQUIRE(table.pair(0, 2).damping_factor == 0.0);

  CHECK(test::impact(base, 0, 2, r, m, 0, 0, 1.0, 2000).restitution == Approx(1.0).margin(1e-4));
  double e_prev = 1.0;
  for (const double v : {0.2, 1.0, 5.0}) {
    const double e = test::impact(table, 0, 2, r, m, 0, 0, v, 2000).restitution;
    CHECK(rel_error("viscoelastic: 1 - e at v = " + std::to_string(v), 1 - e,
                    series_loss(A, rho, v)) < 0.05);
    CHECK(e < e_prev);  // falls with the impact speed
    e_prev = e;
  }
}

TEST_CASE("viscoelastic damping through the engine: plane and sphere-sphere impacts",
          "[law][viscoelastic]") {
  // The same series for a ball on a plane (R* = R, m* = m) and two equal balls, one at rest
  // (R* = R/2, m* = m/2), within 5 % of 1 - e, at 0.5 and 3 m/s; e decreases with v. The same
  // restitution on a mesh floor.
  verify::SceneSpec s;
  const double m = verify::sphere_mass(s.radius, s.density);
  const double E = verify::like_modulus(s.shear_modulus, s.poisson);
  const double A = 5e-6;  // b v^(1/5) ~ 0.03
  for (const bool pair : {false, true}) {
    const double R = pair ? s.radius / 2 : s.radius, ms = pair ? m / 2 : m;
    const double rho = 4.0 / 3.0 * E * std::sqrt(R) / ms;
    double e_prev = 1.0;
    for (const double v : {0.5, 3.0}) {
      const double e = engine_restitution(A, v, 1.0, pair);
      CHECK(rel_error(std::string("viscoelastic engine: 1 - e, ") + (pair ? "pair" : "plane") +
                          " v = " + std::to_string(v),
                      1 - e, series_loss(A, rho, v)) < 0.05);
      CHECK(e < e_prev);
      e_prev = e;
    }
  }
  // A mesh floor gives the plane's restitution (the same contact, found through the triangles).
  CHECK(engine_restitution(A, 3.0, 1.0, false, true) ==
        Approx(engine_restitution(A, 3.0, 1.0, false)).epsilon(1e-12));
}

TEST_CASE("viscoelastic damping adds to EDEM's damping", "[law][viscoelastic]") {
  // EDEM's damping with restitution 0.5 alone gives e = 0.5 (within 2 %); with A > 0 as well the
  // ball keeps less: e below 0.5 by more than a quarter of the viscoelastic loss 1 - e_kk that A
  // gives alone (if A replaced EDEM's damping, e would be e_kk = 0.875 instead). Measured:
  // e_edem = 0.49996, e_kk = 0.875, e_both = 0.436.
  const double v = 1.0, A = 2e-5;
  const double e_edem = engine_restitution(-1.0, v, 0.5, false);
  const double e_both = engine_restitution(A, v, 0.5, false);
  const double e_kk = engine_restitution(A, v, 1.0, false);
  CHECK(e_edem == Approx(0.5).epsilon(0.02));
  CHECK(e_both < e_edem - 0.25 * (1 - e_kk));
}

TEST_CASE("viscoelastic damping with time 0 gives the base model's trajectory bit for bit",
          "[law][viscoelastic]") {
  auto run = [](double A) {
    verify::SceneSpec s;
    s.gravity = {0, 0, -9.81};
    s.time_step = 2e-6;
    io::Deck d = verify::make_deck(s);
    if (A >= 0)
      for (auto* chain : {&d.physics.particle_particle, &d.physics.particle_geometry})
        chain->models.push_back(kk_model(A));
    verify::add_plane(d, {0, 0, 0}, {0, 0, 1});
    verify::add_particle(d, {0, 0, 0.006}, {0.1, 0, -0.5}, {1, 2, 3});
    verify::add_particle(d, {0.002, 0, 0.02}, {0, 0, -1.5});
    return test::state_after(d, 0.02);
  };
  const auto base = run(-1.0), zero = run(0.0);
  REQUIRE(base.size() == zero.size());
  CHECK(std::memcmp(base.data(), zero.data(), base.size() * sizeof(double)) == 0);
}

TEST_CASE("viscoelastic damping: the engine's inline kernel agrees with ContactTable::compute",
          "[law][viscoelastic]") {
  // law_paths.hpp: the two paths differ by rounding only; the law itself moves the spheres by
  // much more (eight to ten orders of magnitude here).
  // Measured: kernel vs compute 8.0e-13 m, law on vs off 4.8e-4 m.
  const io::Model law{"viscoelastic-damping", "kuwabara-kono", {{"time", 1e-5}}, {}, {}};
  const auto fast = test::pour_positions(law, false), general = test::pour_positions(law, true);
  const auto off = test::pour_positions(io::Model{}, false);
  const double paths = verify::report_value("viscoelastic: kernel vs compute, m",
                                            test::max_distance(fast, general));
  const double effect =
      verify::report_value("viscoelastic: law on vs off, m", test::max_distance(fast, off));
  CHECK(paths < 1e-6 * effect);
}
