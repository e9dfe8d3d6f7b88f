// LIGGGHTS as a second engine: the same rig scenes on both engines, measured by the same
// measure(), agree within stated tolerances (measured values in the comments), plus the dump
// reader's mapping (ids, times, template-frame orientation of a multi-sphere body).
// Tagged [liggghts]: each test passes with a warning when `liggghts` is not on PATH (CI installs
// the Debian package `liggghts`).
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "deck_builders.hpp"
#include "demcal/calib/liggghts_engine.hpp"
#include "liggghts_test_support.hpp"
#include "demcal/calib/virtual_test.hpp"

namespace {

using namespace demcal;
constexpr double kDeg = std::numbers::pi / 180.0;

using test::have_liggghts;

/// A soft "Body" (G = 1 MPa or as given), a stiff "Plate", one interaction, RVD rolling friction
/// (LIGGGHTS' cdt is its twin) in both chains; "Ball" = a 5 mm sphere, "Table" = four 2 mm spheres
/// at the corners of a 10 mm square (it cannot roll).
io::Deck body_deck(double G, double e, double mu, double mu_r) {
  io::Deck d;
  d.name = "liggghts engine test";
  d.materials.push_back(test::material("Body", io::MaterialType::bulk, 0.3, G, 1000.0));
  d.materials.push_back(test::material("Plate", io::MaterialType::equipment, 0.3, 1e9, 2000.0));
  d.interactions.push_back(test::interaction("Body", "Plate", e, mu, mu_r));
  d.interactions.push_back(test::interaction("Body", "Body", e, mu, mu_r));
  d.interactions.push_back(test::interaction("Plate", "Plate", e, mu, mu_r));
  test::use_hertz_mindlin_standard_rolling(d);
  for (auto* chain : {&d.physics.particle_particle, &d.physics.particle_geometry}) chain->models[1].type = "rvd";
  d.particle_types.push_back(test::sphere_type("Ball", "Body", 5e-3));
  d.particle_types.push_back(test::table_type("Body"));
  return d;
}

calib::Measurement run(const io::Deck& deck, const calib::TestSpec& spec, const std::string& engine) {
  calib::TestOptions options;
  options.jobs = 1;
  options.engine = engine;
  return calib::run_virtual_test(deck, spec, options);
}

}  // namespace

TEST_CASE("liggghts: a sphere's drop rebound agrees with the bundled engine", "[liggghts]") {
  if (!have_liggghts()) return;
  // G = 10 MPa, e = 0.5, H = 0.3 m, a fixed 2 us step (the damped Hertz impact at 2.4 m/s lasts
  // 0.3 ms: 150 steps) on both engines. Measured: bundled 74.655 mm, LIGGGHTS 74.659 mm (e^2 H =
  // 75 mm); tolerance 0.1 % between engines.
  io::Deck d = body_deck(1e7, 0.5, 0.5, 0.0);
  d.simulation.time_step = {false, 2e-6};
  calib::TestSpec spec;
  spec.kind = "drop";
  spec.particle = "Ball";
  spec.surface = "Plate";
  const calib::Measurement b = run(d, spec, "bundled");
  const calib::Measurement l = run(d, spec, "liggghts");
  INFO(b.text() << l.text());
  REQUIRE(b.repeats_ok == 1);
  REQUIRE(l.repeats_ok == 1);
  CHECK(l.value == Approx(b.value).epsilon(0.001));
  CHECK(l.value == Approx(0.25 * 0.3).epsilon(0.02));
  CHECK(l.extras.at("impact_speed") == Approx(b.extras.at("impact_speed")).epsilon(0.002));
}

TEST_CASE("liggghts: a sphere rolling down a ramp with RVD / cdt rolling friction agrees", "[liggghts]") {
  if (!have_liggghts()) return;
  // Ramp 10 deg, release 0.2 m, mu_r = 0.1, e = 0.1: RVD and cdt are the same torque against a
  // wall (mu_r F_n R against the spin). Measured: bundled 143.37 mm, LIGGGHTS 142.28 mm (-0.76 %, not
  // traced to one cause: the ramp is a triangle mesh in LIGGGHTS, an analytic plane in demcal);
  // tolerance 1.5 %.
  const io::Deck d = body_deck(1e6, 0.1, 0.8, 0.1);
  calib::TestSpec spec;
  spec.kind = "rolling";
  spec.particle = "Ball";
  spec.surface = "Plate";
  spec.setup["ramp_angle"] = 10 * kDeg;
  spec.setup["release_distance"] = 0.2;
  const calib::Measurement b = run(d, spec, "bundled");
  const calib::Measurement l = run(d, spec, "liggghts");
  INFO(b.text() << l.text());
  REQUIRE(b.repeats_ok == 1);
  REQUIRE(l.repeats_ok == 1);
  CHECK(l.value == Approx(b.value).epsilon(0.015));
  CHECK(std::abs(l.extras.at("lateral")) < 1e-4);
}

TEST_CASE("liggghts: a body that cannot roll slides on a tilting board at the same angle", "[liggghts]") {
  if (!have_liggghts()) return;
  // The four-sphere table (a multi-sphere body: fix multisphere, board as a rotating mesh),
  // mu = 0.3, tilting at 10 deg/s from 10 deg. atan(0.3) = 16.70 deg; the 1 mm threshold at this
  // rate and the settling add ~1.5 deg. Measured: bundled 18.195 deg, LIGGGHTS 18.194 deg;
  // tolerance 0.1 deg.
  const io::Deck d = body_deck(1e6, 0.3, 0.3, 0.0);
  calib::TestSpec spec;
  spec.kind = "sliding";
  spec.particle = "Table";
  spec.surface = "Plate";
  spec.setup["start_angle"] = 10 * kDeg;
  spec.setup["tilt_rate"] = 10 * kDeg;
  const calib::Measurement b = run(d, spec, "bundled");
  const calib::Measurement l = run(d, spec, "liggghts");
  INFO(b.text() << l.text());
  REQUIRE(b.repeats_ok == 1);
  REQUIRE(l.repeats_ok == 1);
  CHECK(l.value / kDeg == Approx(b.value / kDeg).margin(0.1));
  CHECK(l.extras.at("rolling") == 0.0);
}

TEST_CASE("liggghts: the dump reader keeps ids, times and the template frame", "[liggghts]") {
  if (!have_liggghts()) return;
  // Two bodies in free fall without contact: a sphere (id 0) and the table (id 1) turned 30 deg
  // about x and spinning about z; no gravity so their states are known in closed form.
  io::Deck d = body_deck(1e6, 0.3, 0.3, 0.0);
  d.simulation.gravity = {0, 0, 0};
  io::ExplicitParticle ball;
  ball.type = "Ball";
  ball.position = {0, 0, 0.05};
  ball.velocity = {0.1, 0, 0};
  ball.angular_velocity = {0, 0, 2.0};
  io::ExplicitParticle table;
  table.type = "Table";
  table.position = {0.05, 0, 0.05};
  table.orientation = {std::cos(15 * kDeg), std::sin(15 * kDeg), 0, 0};
  d.particles = {ball, table};
  refsolver::Options options;
  options.duration = 0.1;
  options.save_interval = 0.01;
  options.time_step = 1e-5;
  const calib::LiggghtsRun r = calib::run_liggghts(d, options);
  const auto& frames = r.trajectory.frames;
  REQUIRE(frames.size() >= 10);
  REQUIRE(r.trajectory.shapes.size() == 2);
  CHECK(r.trajectory.shapes[1].spheres.size() == 4);
  const auto& last = frames.back();
  CHECK(last.t == Approx(0.1));
  REQUIRE(last.bodies.size() == 2);
  CHECK(last.bodies[0].id == 0);
  CHECK(last.bodies[0].position[0] == Approx(0.1 * 0.1).margin(1e-9));
  // The sphere's orientation integrated from its spin: 0.2 rad about z after 0.1 s.
  CHECK(last.bodies[0].orientation[0] == Approx(std::cos(0.1)).margin(1e-9));
  CHECK(last.bodies[0].orientation[3] == Approx(std::sin(0.1)).margin(1e-9));
  // The table at rest: its template frame as placed (within the 0.5 mm insertion cube).
  CHECK(last.bodies[1].id == 1);
  CHECK(std::abs(last.bodies[1].orientation[0]) == Approx(std::cos(15 * kDeg)).margin(1e-6));
  CHECK(std::abs(last.bodies[1].orientation[1]) == Approx(std::sin(15 * kDeg)).margin(1e-6));
  CHECK(std::abs(last.bodies[1].position[0] - 0.05) <= 2.5e-4 + 1e-5);
  CHECK(std::abs(last.bodies[1].position[2] - 0.05) <= 2.5e-4 + 1e-5);  // no gravity: a centred cube
}
