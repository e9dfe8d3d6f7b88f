// Proof that the engines agree, part 2 (part 1: test_liggghts_engine.cpp): a sphere pile's angle
// of repose (the funnel rig: a moving funnel mesh, a lifted hopper, the plate) and the rigs on a
// cluster board (a fixed board under a turning gravity, and a static board under a rolling
// sphere), bundled solver against LIGGGHTS on the same scene, each with its tolerance and the
// measured values in comments. Tagged [liggghts]: each passes with a warning when `liggghts` is
// not on PATH.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "deck_builders.hpp"
#include "demcal/calib/liggghts_engine.hpp"
#include "liggghts_test_support.hpp"
#include "demcal/calib/virtual_test.hpp"

namespace {

using namespace demcal;
constexpr double kDeg = std::numbers::pi / 180.0;

using test::have_liggghts;

/// Soft beads (G = 1 MPa, rho 1000: a 20 % Rayleigh step of 86 us at r = 4 mm) of material
/// "Bead", a "PMMA" plate and a "Steel" funnel; every pair e = 0.3, mu = 0.5, mu_r = 0.3 with RVD
/// rolling friction in both chains (LIGGGHTS' cdt is its twin, between particles too: both use
/// R* and the relative spin). "Bead" is a 4 mm sphere, "Table" four 2 mm spheres at the corners
/// of a 10 mm square (it cannot roll).
io::Deck bead_deck() {
  io::Deck d;
  d.name = "liggghts agreement test";
  d.materials = {test::material("Bead", io::MaterialType::bulk, 0.3, 1e6, 1000.0),
                 test::material("PMMA", io::MaterialType::equipment, 0.35, 1.1e9, 1190.0),
                 test::material("Steel", io::MaterialType::equipment, 0.3, 8e10, 7800.0)};
  const char* names[] = {"Bead", "PMMA", "Steel"};
  for (int a = 0; a < 3; ++a)
    for (int b = a; b < 3; ++b) d.interactions.push_back(test::interaction(names[a], names[b], 0.3, 0.5, 0.3));
  test::use_hertz_mindlin_standard_rolling(d);
  for (auto* chain : {&d.physics.particle_particle, &d.physics.particle_geometry}) chain->models[1].type = "rvd";
  io::ParticleType bead = test::sphere_type("Bead", "Bead", 4e-3);
  // A narrow size spread (scale N(1, 0.05) capped at 0.9 and 1.1): each seed a different pile.
  bead.size.kind = io::SizeDistributionKind::normal;
  bead.size.std = 0.05;
  bead.size.min = 0.9;
  bead.size.max = 1.1;
  d.particle_types.push_back(bead);
  d.particle_types.push_back(test::table_type("Bead"));
  d.simulation.time_step = {true, 0.2};
  return d;
}

calib::Measurement run(const io::Deck& deck, const calib::TestSpec& spec, const std::string& engine,
                       int repeats = 1) {
  calib::TestOptions options;
  options.jobs = 1;
  options.repeats = repeats;
  options.engine = engine;
  return calib::run_virtual_test(deck, spec, options);
}

}  // namespace

TEST_CASE("liggghts: a sphere pile's angle of repose agrees with the bundled engine", "[liggghts][repose]") {
  if (!have_liggghts()) return;
  // 60 g of 8 mm beads (224 of them) from a 100 / 50 mm funnel lifted at 50 mm/s onto PMMA: the
  // moving funnel (fix move/mesh), its hopper (a lifted 64-facet cylinder) and the plate all run
  // on LIGGGHTS. Measured, seeds 1-3 (about 5 s of LIGGGHTS and 1.5 s bundled per pile):
  //   bundled   24.05 25.68 24.29 deg, mean 24.67, SD 0.88
  //   LIGGGHTS  22.23 22.94 22.83 deg, mean 22.67, SD 0.38
  // The difference, -2.0 deg, is 3.6 standard errors (0.55 deg): a real, small systematic one.
  // Before the export wrote cdt with `torsionTorque on` it was -4.95 deg (17.92 22.45 18.80 on
  // LIGGGHTS): cdt then ignored the spin about the contact normal, which demcal's RVD opposes.
  // What remains is most likely the stick branch of demcal's rolling friction (engine/rolling.cpp:
  // a sphere is held still while the torques on it stay within mu_r F_n R*, static rolling
  // resistance), which cdt lacks (it applies the full torque every step and chatters: the
  // LIGGGHTS pile of seed 1 still creeps at 1-2 mm/s and flattens by 0.1 deg per 0.1 s after
  // the collapse, the bundled one comes to rest). Tolerance 3 deg: the systematic 2 deg plus
  // about two standard errors; both piles must be real piles (more than two beads high, at most
  // 10 % strays).
  calib::TestSpec spec;
  spec.kind = "repose";
  spec.particle = "Bead";
  spec.surface = "PMMA";
  spec.setup = {{"mass", 0.06},
                {"lift_speed", 0.05},
                {"settle_time", 0.2},
                {"view_count", 4},
                {"funnel_top_diameter", 0.1},
                {"funnel_outlet_diameter", 0.05}};
  const io::Deck d = bead_deck();
  const int repeats = 3;
  const calib::Measurement b = run(d, spec, "bundled", repeats);
  const calib::Measurement l = run(d, spec, "liggghts", repeats);
  std::string each;
  for (const auto* m : {&b, &l})
    for (const auto& r : m->repeats)
      each += fmt::format("seed {}: {:.2f} deg, strays {}, {:.1f} s {}\n", r.seed, r.result.value / kDeg,
                          r.result.extras.count("stray_spheres") ? r.result.extras.at("stray_spheres") : -1.0,
                          r.wall_time, r.failure);
  INFO(b.text() << "\n" << l.text() << "\n" << each);
  REQUIRE(b.repeats_ok == repeats);
  REQUIRE(l.repeats_ok == repeats);
  for (const auto* m : {&b, &l}) {
    CHECK(m->extras.at("height") > 2 * 8e-3);
    CHECK(m->extras.at("stray_spheres") <= 22.0);  // 10 % of the ~224 beads
  }
  CHECK(std::abs(l.value - b.value) / kDeg < 3.0);
}

TEST_CASE("liggghts: a table slides on a tilting cluster board at nearly the same angle", "[liggghts][cluster]") {
  if (!have_liggghts()) return;
  calib::TestSpec spec;
  spec.kind = "sliding";
  spec.particle = "Table";
  spec.surface = "Bead";
  spec.setup["start_angle"] = 10 * kDeg;
  spec.setup["tilt_rate"] = 20 * kDeg;
  const io::Deck d = bead_deck();
  const calib::Measurement b = run(d, spec, "bundled", 3);
  const calib::Measurement l = run(d, spec, "liggghts", 3);
  std::string each;
  for (const auto* m : {&b, &l})
    for (const auto& r : m->repeats) each += fmt::format("seed {}: {:.3f} deg, {:.1f} s {}\n", r.seed, r.result.value / kDeg, r.wall_time, r.failure);
  INFO(b.text() << "\n" << l.text() << "\n" << each);
  REQUIRE(b.repeats_ok == 3);
  REQUIRE(l.repeats_ok == 3);
  // 8 mm beads of "Bead" (G = 1 MPa) as the board, fixed, the four-sphere table on it, mu = 0.5,
  // tilting at 20 deg/s from 10 deg: the board stays at 10 deg and gravity turns (LIGGGHTS: fix
  // gravity with equal-style variables). Seeds 1-3 (one board per seed; the table's yaw moves its
  // feet over the 8 mm bumps):
  //   bundled   30.32 28.79 30.14 deg, mean 29.75, SD 0.84
  //   LIGGGHTS  31.47 30.08 31.96 deg, mean 31.17, SD 0.98
  // (a board that turned, carrying its beads by fix move: 30.32 28.80 30.13 and 31.46 30.07 31.94;
  // without rolling friction nothing resists the table's turn with the board either way)
  // LIGGGHTS is steeper by 1.2 to 1.8 deg per seed, 1.41 deg on the means (1.9 standard errors
  // of the difference, 0.73 deg). Not traced to one cause; candidates: LIGGGHTS inserts the
  // multi-sphere table at a random point of a 0.5 mm cube above its deck position
  // (docs/liggghts.md), so its feet land up to 0.25 mm sideways on the bumps (a foot's contact
  // normal on a 4 mm board sphere turns by about 0.25 / 6 rad = 2.4 deg for that) and fall up to
  // 0.5 mm; and the rolling torque's stick branch in demcal against cdt's chatter at the feet.
  // Tolerance 2.5 deg: the systematic 1.4 deg plus 1.5 standard errors. Both above atan(0.5).
  CHECK(std::abs(l.value - b.value) / kDeg < 2.5);
  CHECK(b.value / kDeg > 26.57);  // above atan(0.5): the bumps and the 1 mm threshold add to it
  CHECK(l.value / kDeg > 26.57);
}
