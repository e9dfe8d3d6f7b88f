// The squeeze-film law (model "squeeze-film"): F = -6 pi mu R*^2 v_n / max(h, min_gap) while the
// surface gap h < film_thickness, in and out of contact; checked against Reynolds' closed forms in
// the engine (plane, mesh and sphere-sphere), on the kernel inside contact, and for viscosity 0
// against the base model bit for bit.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "contact_test_util.hpp"
#include "contact/contact_law.hpp"
#include "demcal/refsolver/solver.hpp"
#include "refsolver/engine_decks.hpp"

using namespace demcal;
using namespace demcal::refsolver;

namespace {

constexpr double kPi = std::numbers::pi;

// A squeeze-film model with one pair row.
io::Model film(const std::string& a, const std::string& b, double mu, double thickness) {
  io::Model m;
  m.name = "squeeze-film";
  io::ModelPair row;
  row.a = a;
  row.b = b;
  row.values = {{"viscosity", mu}, {"film_thickness", thickness}};
  m.pairs = {row};
  return m;
}

// The floor as a two-triangle square mesh z = 0 (normal +z), Steel.
void add_mesh_floor(io::Deck& d, double half) {
  io::Geometry g;
  g.name = "mesh floor";
  g.material = "Steel";
  g.kind = io::Geometry::Kind::mesh;
  g.mesh.vertices = {{-half, -half, 0}, {half, -half, 0}, {half, half, 0}, {-half, half, 0}};
  g.mesh.triangles = {{0, 1, 2}, {0, 2, 3}};
  d.geometries.push_back(g);
}

}  // namespace

TEST_CASE("squeeze film: a sphere pressed towards a wall follows Reynolds' h(t)", "[law][film]") {
  // Lubrication regime: the inertial relaxation time m h / (6 pi mu R^2) ~ 1e-5 s is 1e-5 of the
  // approach time, so the sphere moves at the speed where the film balances the force F:
  //   dh/dt = -F h / (6 pi mu R^2)  =>  h(t) = h0 exp(-F t / (6 pi mu R^2)).
  const double R = 1e-3, rho = 1000.0, mu = 1.0, F = 4e-5, h0 = 1.5e-4, H = 2e-4;
  const double c = 6.0 * kPi * mu * R * R;  // N s (times 1/h: N s/m)
  for (const bool mesh : {false, true}) {
    io::Deck d = test::engine_deck(1e7, 0.3, rho, 0.5, 0.5, 0.0);  // no gravity
    d.physics.particle_geometry.models.push_back(film("Bulk", "Steel", mu, H));
    test::add_sphere_type(d, "Ball", R);
    if (mesh)
      add_mesh_floor(d, 0.01);
    else
      test::add_plane(d, "floor", {0, 0, 0}, {0, 0, 1});
    test::add_particle(d, "Ball", {0, 0, R + h0});
    Options o;
    o.time_step = 1e-6;
    o.external_forces = [F](double, State& s) { s.bodies.force[0].z() -= F; };
    System sys(d, o);
    for (double t_check : {0.1, 0.2, 0.3, 0.4, 0.5}) {
      while (sys.time() < t_check - 0.5e-6) sys.step();
      const double h = sys.position(0).z() - R;
      const double expected = h0 * std::exp(-F * sys.time() / c);
      INFO((mesh ? "mesh" : "plane") << ": t = " << sys.time() << " s, h = " << h
                                     << " m, Reynolds " << expected << " m");
      CHECK(h == Approx(expected).epsilon(0.001));  // the brief asks 2 %; inertia costs ~1e-5
      CHECK(sys.contact_count() == 1);  // the film, no touch
    }
    // Without the film the same force would have closed the gap in sqrt(2 h0 m / F) = 5.6 ms.
    CHECK(sys.position(0).z() - R > 0.3 * h0);
  }
}

TEST_CASE("squeeze film: pulled off a wall, the force is -6 pi mu R^2 v / h until h = "
          "film_thickness, then none", "[law][film]") {
  // Per step the engine's force must be the formula at the step's gap and velocity (the force is
  // evaluated with the half-kicked velocity v - dt/2 F/m); over the whole exit the impulse is
  // int c v / h dt = c ln(H / h0), whatever the velocity history (v = dh/dt).
  const double R = 1e-3, rho = 1e6, mu = 1.0, h0 = 1e-5, H = 2e-4, v0 = 0.1, dt = 1e-6;
  const double c = 6.0 * kPi * mu * R * R;
  io::Deck d = test::engine_deck(1e7, 0.3, rho, 0.5, 0.5, 0.0);
  d.physics.particle_geometry.models.push_back(film("Bulk", "Steel", mu, H));
  test::add_sphere_type(d, "Ball", R);
  test::add_plane(d, "floor", {0, 0, 0}, {0, 0, 1});
  test::add_particle(d, "Ball", {0, 0, R + h0}, {0, 0, v0});
  Options o;
  o.time_step = dt;
  System sys(d, o);
  const double m = sys.state().body_constants.mass[0];
  long in_film = 0, outside = 0;
  double v_exit = 0.0;
  while (sys.position(0).z() - R < 1.5 * H) {
    sys.step();
    const double h = sys.position(0).z() - R;
    const double f = sys.state().bodies.force[0].z();
    const double v_half = sys.velocity(0).z() - 0.5 * dt * f / m;
    if (h < H) {
      ++in_film;
      REQUIRE(f == Approx(-c * v_half / h).epsilon(1e-12));
    } else {
      // The first step out still gets the second half of the last film force's kick.
      if (outside++ == 0) v_exit = sys.velocity(0).z();
      REQUIRE(f == 0.0);
      REQUIRE(sys.velocity(0).z() == v_exit);  // no force at all beyond the film
      REQUIRE(sys.contact_count() == 0);
    }
  }
  CHECK(in_film > 1000);
  CHECK(outside > 500);
  const double impulse = m * (v0 - v_exit);
  INFO("impulse " << impulse << " N s, Reynolds c ln(H/h0) = " << c * std::log(H / h0));
  CHECK(impulse == Approx(c * std::log(H / h0)).epsilon(0.005));
}

TEST_CASE("squeeze film between two spheres: R* = R/2, a film thicker than the skin is found",
          "[law][film]") {
  // Skin = 0.5 r_min = 0.5 mm, film 1.5 mm: the neighbour list must reach beyond the skin.
  const double R = 1e-3, rho = 1e6, mu = 0.5, h0 = 2e-5, H = 1.5e-3, v0 = 0.05;
  const double Rs = R / 2, c = 6.0 * kPi * mu * Rs * Rs;
  io::Deck d = test::engine_deck(1e7, 0.3, rho, 0.5, 0.5, 0.0);
  d.physics.particle_particle.models.push_back(film("Bulk", "Bulk", mu, H));
  test::add_sphere_type(d, "Ball", R);
  test::add_particle(d, "Ball", {0, 0, 0}, {0, 0, -v0});
  test::add_particle(d, "Ball", {0, 0, 2 * R + h0}, {0, 0, v0});
  Options o;
  o.time_step = 1e-6;
  System sys(d, o);
  const double m = sys.state().body_constants.mass[0];
  auto gap = [&] { return sys.position(1).z() - sys.position(0).z() - 2 * R; };
  while (gap() < H) sys.step();
  const double v_exit = sys.velocity(1).z();
  for (int i = 0; i < 200; ++i) sys.step();
  CHECK(sys.velocity(1).z() == v_exit);  // out of the film: free flight
  CHECK(sys.velocity(0).z() == -v_exit);
  // Relative velocity 2 v: impulse on each sphere c ln(H / h0) (momentum is conserved).
  const double impulse = m * (v0 - v_exit);
  INFO("impulse " << impulse << " N s, Reynolds " << c * std::log(H / h0));
  CHECK(impulse == Approx(c * std::log(H / h0)).epsilon(0.005));
}

TEST_CASE("squeeze film in contact uses min_gap and adds to the base force", "[law][film]") {
  const double mu = 0.2, min_gap = 3e-6;
  io::Model f = film("A", "A", mu, 2e-4);
  f.params["min_gap"] = min_gap;
  const io::Deck base = test::contact_deck({test::model("hertz-mindlin")});
  const io::Deck with = test::contact_deck({test::model("hertz-mindlin"), f});
  const ContactTable tb = ContactTable::build(base, base.physics.particle_particle);
  const ContactTable tw = ContactTable::build(with, with.physics.particle_particle);
  CHECK(tw.pair(0, 0).extra == ExtraKind::squeeze_film);
  CHECK(tw.pair(0, 1).extra == ExtraKind::none);  // no row, no model-wide viscosity: base
  ContactKinematics k;
  k.r_i = 2e-3;
  k.r_j = 1e-3;
  k.m_i = k.m_j = 1e-4;
  k.dt = 1e-6;
  k.v_rel = Eigen::Vector3d(0.01, 0, -0.3);  // approaching, and sliding
  const double Rs = 2e-3 * 1e-3 / 3e-3;
  for (const double overlap : {1e-5, 1e-7}) {
    k.overlap = overlap;
    std::vector<double> hb(tb.history_size(), 0.0), hw(tw.history_size(), 0.0);
    const ContactResult rb = tb.compute(0, 0, k, hb.data());
    const ContactResult rw = tw.compute(0, 0, k, hw.data());
    const double expected = -6.0 * kPi * mu * Rs * Rs * (-0.3) / min_gap;  // h = min_gap
    CHECK(rw.active);
    CHECK(rw.normal_force - rb.normal_force == Approx(expected).epsilon(1e-12));
    CHECK((rw.force - rb.force).z() == Approx(expected).epsilon(1e-12));
    CHECK((rw.force - rb.force).head<2>().norm() == 0.0);  // normal only
  }
  // At a gap: the film alone, with the real gap; beyond the thickness nothing.
  k.overlap = -5e-5;
  std::vector<double> h(tw.history_size(), 0.0);
  const ContactResult gap = tw.compute(0, 0, k, h.data());
  CHECK(gap.active);
  CHECK(gap.force.z() == Approx(-6.0 * kPi * mu * Rs * Rs * (-0.3) / 5e-5).epsilon(1e-12));
  k.overlap = -2.5e-4;
  CHECK_FALSE(tw.compute(0, 0, k, h.data()).active);
  CHECK(tw.interaction_range(0, 0, 2e-3, 1e-3) == 2e-4);
  CHECK(tw.interaction_range(0, 1, 2e-3, 1e-3) == 0.0);
}

TEST_CASE("squeeze film: defaults, model-wide values, bad values", "[law][film]") {
  io::Model wide;
  wide.name = "squeeze-film";
  wide.params["viscosity"] = 0.05;
  const io::Deck d = test::contact_deck({test::model("hertz-mindlin"), wide});
  const ContactTable t = ContactTable::build(d, d.physics.particle_particle);
  CHECK(t.pair(0, 1).film_viscosity == 0.05);  // every pair takes the model-wide value
  CHECK(t.pair(0, 1).film_thickness == 2e-4);   // default 0.2 mm
  CHECK(t.pair(0, 1).film_min_gap == 1e-6);     // default 1 um
  io::Model bad = film("A", "A", 0.1, 0.0);
  const io::Deck b = test::contact_deck({test::model("hertz-mindlin"), bad});
  CHECK_THROWS_WITH(ContactTable::build(b, b.physics.particle_particle),
                    Catch::Contains("film_thickness 0 m of pair 'A'-'A'"));
  bad = film("A", "A", -1.0, 1e-4);
  const io::Deck n = test::contact_deck({test::model("hertz-mindlin"), bad});
  CHECK_THROWS_WITH(ContactTable::build(n, n.physics.particle_particle),
                    Catch::Contains("viscosity -1 Pa s"));
}

TEST_CASE("squeeze film with viscosity 0 is bit-identical to the base model", "[law][film]") {
  auto make = [](bool with_film) {
    io::Deck d = test::engine_deck(1e6, 0.3, 1000.0, 0.5, 0.5, -9.81);
    test::add_sphere_type(d, "Ball", 2e-3);
    test::add_open_box(d, 0.012);
    test::add_box_factory(d, "Ball", 30, {-0.01, -0.01, 0.003}, {0.01, 0.01, 0.03});
    if (with_film) {
      io::Model pp = film("Bulk", "Bulk", 0.0, 1e-3);  // a thick film, but no viscosity
      io::Model pg;
      pg.name = "squeeze-film";
      pg.params = {{"viscosity", 0.0}, {"film_thickness", 5e-3}};
      d.physics.particle_particle.models.push_back(pp);
      d.physics.particle_geometry.models.push_back(pg);
    }
    return d;
  };
  auto hash_after = [](const io::Deck& d) {
    System s(d);
    for (int i = 0; i < 3000; ++i) s.step();
    return state_hash(s.state());
  };
  const io::Deck base = make(false), zero = make(true);
  CHECK(hash_after(base) == hash_after(zero));
  // The same deck with a viscosity does change the result (the test would notice a no-op).
  io::Deck wet = zero;
  wet.physics.particle_particle.models.back().pairs[0].values["viscosity"] = 1e-3;
  CHECK(hash_after(base) != hash_after(wet));
}

TEST_CASE("squeeze film: the bridge's capillary pull 2 pi gamma R holds a resting sphere down", "[law][film]") {
  // A sphere resting on a plane with a bridge of surface tension gamma (no viscosity): the Hertz
  // force balances m g + 2 pi gamma R, so the overlap is delta = ((m g + 2 pi gamma R) / k)^(2/3)
  // with k = 4/3 E* sqrt(R).
  const double R = 5e-3, rho = 1000.0, gamma = 0.05, G = 1e7, nu = 0.3;
  io::Deck d = test::engine_deck(G, nu, rho, 0.3, 0.5, -9.81);
  io::Model m = film("Bulk", "Steel", 0.0, 3e-4);
  m.pairs[0].values["surface_tension"] = gamma;
  d.physics.particle_geometry.models.push_back(m);
  test::add_sphere_type(d, "Ball", R);
  test::add_plane(d, "floor", {0, 0, 0}, {0, 0, 1});
  test::add_particle(d, "Ball", {0, 0, R});
  Options o;
  o.time_step = 1e-6;
  System sys(d, o);
  while (sys.time() < 0.2) sys.step();
  const double mass = rho * 4.0 / 3.0 * kPi * R * R * R;
  const double E = 2.0 * (1.0 + nu) * G, E_steel = 2.0 * 1.3 * 80e9;  // engine_deck's materials
  const double E_star = 1.0 / ((1 - nu * nu) / E + (1 - 0.3 * 0.3) / E_steel);
  const double k = 4.0 / 3.0 * E_star * std::sqrt(R);
  const double load = mass * 9.81 + 2.0 * kPi * gamma * R;
  const double delta = std::pow(load / k, 2.0 / 3.0);
  CHECK(R - sys.position(0).z() == Approx(delta).epsilon(0.01));
  // Without the bridge the overlap is that of the weight alone: the pull is 31 % of the weight
  // here, so the overlap is 1.31^(2/3) = 1.197 times larger.
  CHECK(R - sys.position(0).z() > 1.15 * std::pow(mass * 9.81 / k, 2.0 / 3.0));
}
