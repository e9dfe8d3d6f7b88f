// Kinetic friction (model "kinetic-friction", per pair "reduction" r): the Coulomb limit is
// mu_k = (1 - r) mu_s while a contact slides and mu_s again once it sticks.
//
// Closed forms (a rigid block that cannot roll or tip, on the plane z = 0; the incline is gravity
// tilted by theta, g = 9.81 (sin theta, 0, -cos theta), so "down the slope" is +x):
//  - placed at rest with tan(theta) < mu_s it stays at rest, even when tan(theta) > mu_k: the
//    contacts never slide, so the limit stays mu_s (static friction holds);
//  - given an initial slide it keeps sliding with a = g (sin theta - mu_k cos theta);
//  - on the flat, a pushed block decelerates at mu_k g.
// The block is a flat "table" of four spheres (radius r, centres (+-2r, +-2r, 0)): it cannot roll,
// and tipping would need a friction coefficient above 2.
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
using demcal::verify::report_value;

namespace {

constexpr double g = 9.81;

/// The kinetic-friction model with reduction r for the pair Ball-Wall (a row) and, model-wide,
/// for every other pair (Ball-Ball).
io::Model kinetic_model(double r) {
  io::Model m{"kinetic-friction", "", {{"reduction", r}}, {}, {}};
  m.pairs.push_back(io::ModelPair{"Ball", "Wall", {{"reduction", r}}, {}});
  return m;
}

/// A two-triangle square mesh z = 0 (normal +z), material Wall, half-width `half`.
void add_mesh_floor(io::Deck& d, double half) {
  io::Geometry g;
  g.name = "mesh floor";
  g.material = "Wall";
  g.kind = io::Geometry::Kind::mesh;
  g.mesh.vertices = {{-half, -half, 0}, {half, -half, 0}, {half, half, 0}, {-half, half, 0}};
  g.mesh.triangles = {{0, 1, 2}, {0, 2, 3}};
  d.geometries.push_back(g);
}

/// The table on the plane z = 0 (or a mesh floor), at its static overlap, with velocity (v0, 0, 0).
/// r_kin < 0: no kinetic-friction model at all.
io::Deck table_deck(double theta, double mu_s, double r_kin, double v0, bool mesh = false) {
  verify::SceneSpec s;
  s.restitution = 0.5;
  s.friction = mu_s;
  s.gravity = {g * std::sin(theta), 0, -g * std::cos(theta)};
  s.time_step = 2e-5;  // ~ 12 % of the Rayleigh time of a 3 mm, 4 MPa sphere
  io::Deck d = verify::make_deck(s);
  if (r_kin >= 0)
    for (auto* chain : {&d.physics.particle_particle, &d.physics.particle_geometry})
      chain->models.push_back(kinetic_model(r_kin));
  const double r = 3e-3;
  io::ParticleType t;
  t.name = "table";
  t.material = "Ball";
  for (double x : {-2 * r, 2 * r})
    for (double y : {-2 * r, 2 * r}) t.spheres.push_back(io::Sphere{{x, y, 0}, r, r});
  d.particle_types.push_back(t);
  if (mesh)
    add_mesh_floor(d, 0.2);
  else
    verify::add_plane(d, {0, 0, 0}, {0, 0, 1});
  const double m = 4 * verify::sphere_mass(r, s.density);
  const double E = verify::like_modulus(s.shear_modulus, s.poisson);
  const double d0 = verify::hertz_overlap_for(r, E, -0.25 * m * s.gravity[2]);
  verify::add_particle(d, {0, 0, r - d0}, {v0, 0, 0}, {0, 0, 0}, "table");
  return d;
}

void step_to(refsolver::System& s, double t) {
  while (s.time() < t - 0.5 * s.time_step()) s.step();
}

/// Acceleration along x from the velocity change between t1 and t2.
double acceleration(refsolver::System& s, double t1, double t2) {
  step_to(s, t1);
  const double v1 = s.velocity(0).x(), a1 = s.time();
  step_to(s, t2);
  return (s.velocity(0).x() - v1) / (s.time() - a1);
}

}  // namespace

TEST_CASE("kinetic friction: the limit is mu_k while sliding, mu_s again after sticking",
          "[law][kinetic]") {
  // One contact driven directly: a first large tangential step slides at mu_s L (the contact was
  // sticking), the next at mu_k L; a small step back unloads the spring (it sticks, the flag
  // clears), and the next large step slides at mu_s L again. Exact up to rounding (1e-12).
  const double mu_s = 0.5, red = 0.4;
  io::Model kin{"kinetic-friction", "", {{"reduction", red}}, {}, {}};
  const auto deck = test::contact_deck({test::model("hertz-mindlin"), kin}, 0.5, mu_s, 0.0);
  const auto table = refsolver::ContactTable::build(deck, deck.physics.particle_particle);
  REQUIRE(table.history_layout().kinetic >= 0);
  REQUIRE(table.pair(0, 1).mu_k == Approx((1 - red) * mu_s).epsilon(1e-15));
  refsolver::ContactKinematics k;
  k.normal = Eigen::Vector3d::UnitZ();
  k.overlap = 1e-5;
  k.r_i = 5e-3; k.r_j = 3e-3; k.m_i = 5e-4; k.m_j = 1.4e-4; k.dt = 1e-4;
  std::vector<double> h(table.history_size(), 0.0);
  const double R = 15e-3 / 8, L = 4.0 / 3.0 * table.pair(0, 1).E_star * std::sqrt(R) *
                                   std::pow(k.overlap, 1.5);
  auto step = [&](double v) {
    k.v_rel = Eigen::Vector3d(v, 0, 0);
    return table.compute(0, 1, k, h.data());
  };
  auto r1 = step(1.0);  // d_t = 1e-4 m: ten times the overlap, far beyond any limit
  CHECK(r1.sliding);
  CHECK(std::hypot(r1.force.x(), r1.force.y()) == Approx(mu_s * L).epsilon(1e-12));
  auto r2 = step(1.0);
  CHECK(r2.sliding);
  CHECK(std::hypot(r2.force.x(), r2.force.y()) == Approx((1 - red) * mu_s * L).epsilon(1e-12));
  auto r3 = step(-1e-3);  // unloads the spring by 1e-7 m: below the limit, sticks
  CHECK_FALSE(r3.sliding);
  CHECK(h[table.history_layout().kinetic] == 0.0);
  auto r4 = step(1.0);
  CHECK(r4.sliding);
  CHECK(std::hypot(r4.force.x(), r4.force.y()) == Approx(mu_s * L).epsilon(1e-12));
}

TEST_CASE("kinetic friction: a pair's row, else the model-wide value, else 0; range errors",
          "[law][kinetic]") {
  // Materials A (0), B (1), W (2). Rows: A-B 0.3, and A-A without a value (takes the model-wide
  // 0.1, like a pair without a row, B-B); without a model-wide value a pair without a row is 0.
  const double mu_s = 0.5;
  io::Model kin{"kinetic-friction", "", {{"reduction", 0.1}}, {}, {}};
  kin.pairs = {io::ModelPair{"B", "A", {{"reduction", 0.3}}, {}}, io::ModelPair{"A", "A", {}, {}}};
  auto deck = test::contact_deck({test::model("hertz-mindlin"), kin}, 0.5, mu_s, 0.0);
  auto t = refsolver::ContactTable::build(deck, deck.physics.particle_particle);
  CHECK(t.pair(0, 1).mu_k == Approx(0.7 * mu_s).epsilon(1e-15));
  CHECK(t.pair(1, 0).mu_k == Approx(0.7 * mu_s).epsilon(1e-15));
  CHECK(t.pair(0, 0).mu_k == Approx(0.9 * mu_s).epsilon(1e-15));
  CHECK(t.pair(1, 1).mu_k == Approx(0.9 * mu_s).epsilon(1e-15));
  kin.params.clear();
  deck.physics.particle_particle.models[1] = kin;
  t = refsolver::ContactTable::build(deck, deck.physics.particle_particle);
  CHECK(t.pair(1, 1).kinetic_friction == refsolver::KineticFrictionKind::none);
  CHECK(t.pair(0, 1).kinetic_friction == refsolver::KineticFrictionKind::reduced);

  for (const double bad : {1.0, -0.2, std::nan("")}) {
    deck.physics.particle_particle.models[1].params["reduction"] = bad;
    CHECK_THROWS_WITH(refsolver::ContactTable::build(deck, deck.physics.particle_particle),
                      Catch::Contains("is not in [0, 1)"));
  }
  // The two time parameters: >= 0 and finite.
  for (const char* name : {"viscous-rolling", "viscoelastic-damping"}) {
    deck.physics.particle_particle.models = {test::model("hertz-mindlin"),
                                             io::Model{name, "", {{"time", -1e-6}}, {}, {}}};
    CHECK_THROWS_WITH(refsolver::ContactTable::build(deck, deck.physics.particle_particle),
                      Catch::Contains("is not finite and >= 0"));
  }
}

TEST_CASE("kinetic friction on an incline between atan(mu_k) and atan(mu_s)", "[law][kinetic]") {
  // mu_s = 0.6, r = 0.6 => mu_k = 0.24; tan(theta) = 0.35: above mu_k, below mu_s (the start-up
  // overshoot of the tangential springs would need +70 % to break a contact loose).
  const double mu_s = 0.6, red = 0.6, mu_k = (1 - red) * mu_s, theta = std::atan(0.35);
  {
    // Placed at rest: static friction holds. At rest = displacement below 1e-6 m over 0.5 s (the
    // tangential springs take up F_t / S_t ~ 5e-7 m while loading), and no creep: below 1e-9 m
    // between 0.25 s and 0.5 s (sliding at mu_k would cover 3 cm in that time).
    refsolver::System s(table_deck(theta, mu_s, red, 0.0));
    const refsolver::Vec3 x0 = s.position(0);
    step_to(s, 0.25);
    const refsolver::Vec3 x1 = s.position(0);
    step_to(s, 0.5);
    CHECK(report_value("kinetic: table at rest on 19.3 deg, displacement over 0.5 s",
                       (s.position(0) - x0).norm()) < 1e-6);
    CHECK(report_value("kinetic: table at rest on 19.3 deg, creep 0.25-0.5 s",
                       (s.position(0) - x1).norm()) < 1e-9);
  }
  {
    // Given an initial slide of 0.05 m/s it keeps sliding: a = g (sin - mu_k cos), within 1 %.
    refsolver::System s(table_deck(theta, mu_s, red, 0.05));
    const double a = acceleration(s, 0.05, 0.35);
    CHECK(rel_error("kinetic: sliding table acceleration on 19.3 deg", a,
                    g * (std::sin(theta) - mu_k * std::cos(theta))) < 0.01);
    CHECK(s.angular_velocity(0).norm() < 1e-2);  // it slides, it does not tumble
  }
  {
    // Control: without the model the same slide stops (a = g (sin - mu_s cos) < 0).
    refsolver::System s(table_deck(theta, mu_s, -1.0, 0.05));
    step_to(s, 0.1);
    CHECK(std::abs(s.velocity(0).x()) < 1e-3);
  }
}

TEST_CASE("kinetic friction: a block pushed on the flat decelerates at mu_k g", "[law][kinetic]") {
  // v0 = 0.3 m/s, mu_k = 0.3: stops after v0 / (mu_k g) = 0.102 s. Deceleration from the velocity
  // change between 0.01 s and 0.08 s, within 1 %, on a plane and on a mesh floor; once stopped
  // the contacts stick (limit mu_s again) and the block stays put.
  const double mu_s = 0.6, red = 0.5, mu_k = (1 - red) * mu_s, v0 = 0.3;
  for (const bool mesh : {false, true}) {
    refsolver::System s(table_deck(0.0, mu_s, red, v0, mesh));
    const double a = acceleration(s, 0.01, 0.08);
    CHECK(rel_error(std::string("kinetic: deceleration on the flat, ") + (mesh ? "mesh" : "plane"),
                    -a, mu_k * g) < 0.01);
    step_to(s, 0.2);
    CHECK(std::abs(s.velocity(0).x()) < 1e-4);
    const double x_stop = s.position(0).x();
    CHECK(rel_error("kinetic: stopping distance", x_stop, v0 * v0 / (2 * mu_k * g)) < 0.02);
    step_to(s, 0.3);
    CHECK(std::abs(s.position(0).x() - x_stop) < 1e-6);
  }
}

TEST_CASE("kinetic friction with reduction 0 gives the base model's trajectory bit for bit",
          "[law][kinetic]") {
  // A sliding block (plane chain) and two colliding spheres (particle-particle chain): the deck
  // with the model at r = 0 and the deck without it give the same positions and velocities.
  auto run = [](double r_kin) {
    io::Deck d = table_deck(std::atan(0.35), 0.3, r_kin, 0.05);
    verify::add_particle(d, {0.05, 0, 0.01}, {0, 0, -0.5});
    verify::add_particle(d, {0.05, 0.002, 0.03}, {0, 0, -1.5});
    return test::state_after(d, 0.05);
  };
  const auto base = run(-1.0), zero = run(0.0);
  REQUIRE(base.size() == zero.size());
  CHECK(std::memcmp(base.data(), zero.data(), base.size() * sizeof(double)) == 0);
}

TEST_CASE("kinetic friction: the engine's inline kernel agrees with ContactTable::compute",
          "[law][kinetic]") {
  // law_paths.hpp: the two paths differ by rounding only; the law itself moves the spheres by
  // much more (eight to ten orders of magnitude here).
  // Measured: kernel vs compute 2.6e-14 m, law on vs off 6.4e-4 m.
  const io::Model law{"kinetic-friction", "", {{"reduction", 0.5}}, {}, {}};
  const auto fast = test::pour_positions(law, false), general = test::pour_positions(law, true);
  const auto off = test::pour_positions(io::Model{}, false);
  const double paths = verify::report_value("kinetic: kernel vs compute, m",
                                            test::max_distance(fast, general));
  const double effect =
      verify::report_value("kinetic: law on vs off, m", test::max_distance(fast, off));
  CHECK(paths < 1e-6 * effect);
}
