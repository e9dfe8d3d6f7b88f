// The sliding rig against closed forms, through run_virtual_test:
//  - a body that cannot roll (a flat "table" of four spheres) on a plate with friction mu starts
//    to slide at atan(mu), within 0.5 deg (the rig's acceptance), for mu = 0.3 and 0.6;
//  - the angle is quasi-static: halving the tilt rate moves it by less than 0.2 deg;
//  - a sphere with standard rolling friction mu_r (and ample sliding friction) starts to roll at
//    atan(mu_r) (torque balance about the contact point: m g sin theta R = mu_r m g cos theta R)
//    and the rig says it rolled;
//  - both read the angle a little late, as a video does: past the critical angle theta_c the body
//    accelerates as a = k g rate (t - t_c) / cos theta_c (k = 1 sliding, 5/7 rolling), so it has
//    moved the 1 mm threshold T after (6 T cos theta_c / (k g rate))^(1/3); checked to 0.05 deg;
// plus the scene it builds (placement on a flat face, the tilting kinematic, a cluster board).
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "rigs/rig_list.hpp"
#include "deck_builders.hpp"
#include "rigs/scene_util.hpp"
#include "demcal/calib/virtual_test.hpp"

namespace {

using namespace demcal;
constexpr double kDeg = std::numbers::pi / 180.0;

using test::interaction;
using test::material;
using test::sphere;

/// A soft body material, a stiff plate and one interaction; "Table" = four spheres of 2 mm at the
/// corners of a 10 mm square (it lies on all four and cannot roll), "Ball" = one 5 mm sphere.
io::Deck table_deck(double mu, double mu_r) {
  io::Deck d;
  d.name = "sliding test";
  d.materials.push_back(material("Body", io::MaterialType::bulk, 0.3, 1e6, 1000.0));
  d.materials.push_back(material("Plate", io::MaterialType::equipment, 0.3, 1e9, 2000.0));
  d.interactions.push_back(interaction("Body", "Plate", 0.3, mu, mu_r));
  d.interactions.push_back(interaction("Body", "Body", 0.3, mu, mu_r));
  test::use_hertz_mindlin_standard_rolling(d);
  d.particle_types.push_back(test::table_type("Body"));
  d.particle_types.push_back(test::sphere_type("Ball", "Body", 5e-3));
  return d;
}

calib::Measurement slide(const io::Deck& deck, const std::string& type, double start_deg,
                         double rate_deg = 1.0) {
  calib::TestSpec spec;
  spec.kind = "sliding";
  spec.particle = type;
  spec.surface = "Plate";
  spec.setup["start_angle"] = start_deg * kDeg;
  spec.setup["tilt_rate"] = rate_deg * kDeg;
  calib::TestOptions options;
  options.repeats = 1;
  options.jobs = 1;
  return calib::run_virtual_test(deck, spec, options);
}

/// The board's turn (deg) while a body starting to move at theta_c covers 1 mm (see above).
double lag_deg(double theta_c, double rate_deg, double k) {
  const double rate = rate_deg * kDeg;
  return std::cbrt(6.0 * 1e-3 * std::cos(theta_c) / (k * 9.81 * rate)) * rate / kDeg;
}

}  // namespace

TEST_CASE("sliding: a table that cannot roll slides at atan(mu)", "[rigs][sliding]") {
  for (double mu : {0.3, 0.6}) {
    const double expected = std::atan(mu) / kDeg;
    // Start 4 deg below the critical angle: the same physics, 1/8 of the simulated time.
    const calib::Measurement m = slide(table_deck(mu, 0.0), "Table", expected - 4.0);
    INFO("mu " << mu << ": " << m.text());
    REQUIRE(m.repeats_ok == 1);
    CHECK(m.display_value() == Approx(expected).margin(0.5));
    CHECK(m.display_value() == Approx(expected + lag_deg(std::atan(mu), 1.0, 1.0)).margin(0.05));
    CHECK(m.extras.at("rolling") == 0.0);
    CHECK(m.extras.at("downhill") > 0.9e-3);  // it moved down the slope, not sideways
  }
}

TEST_CASE("sliding: a board started above the sliding angle is a failed repeat, not the start angle", "[rigs][sliding]") {
  // mu 0.3 slides at 16.7 deg: started at 25 deg the table slides while settling, before any tilt;
  // the start angle would only be an upper bound of its sliding angle.
  const calib::Measurement m = slide(table_deck(0.3, 0.0), "Table", 25.0);
  INFO(m.text());
  CHECK(m.repeats_ok == 0);
  REQUIRE(m.repeats_failed == 1);
  CHECK_THAT(m.repeats.at(0).failure, Catch::Contains("while settling at start_angle 25 deg, before any tilt"));
  // Started below it, the same table reads atan(0.3) as before.
  CHECK(slide(table_deck(0.3, 0.0), "Table", 12.0).display_value() == Approx(std::atan(0.3) / kDeg).margin(0.5));
}

TEST_CASE("sliding: the angle is quasi-static at the default tilt rate", "[rigs][sliding]") {
  const io::Deck deck = table_deck(0.6, 0.0);
  const double start = std::atan(0.6) / kDeg - 3.0;
  const calib::Measurement full = slide(deck, "Table", start, 1.0);
  const calib::Measurement half = slide(deck, "Table", start, 0.5);
  INFO(full.text() << half.text());
  REQUIRE(full.repeats_ok == 1);
  REQUIRE(half.repeats_ok == 1);
  CHECK(std::abs(full.display_value() - half.display_value()) < 0.2);
  // Lag past the critical angle grows with the rate: the slower tilt reads lower.
  CHECK(half.display_value() <= full.display_value());
}

TEST_CASE("sliding: a sphere with rolling friction rolls at atan(mu_r)", "[rigs][sliding]") {
  const double mu_r = 0.1;
  const double expected = std::atan(mu_r) / kDeg;
  const calib::Measurement m = slide(table_deck(0.8, mu_r), "Ball", expected - 3.0);
  INFO(m.text());
  REQUIRE(m.repeats_ok == 1);
  CHECK(m.display_value() == Approx(expected).margin(0.5));
  CHECK(m.display_value() == Approx(expected + lag_deg(std::atan(mu_r), 1.0, 5.0 / 7.0)).margin(0.05));
  CHECK(m.extras.at("rolling") == 1.0);
  CHECK(m.extras.at("rolling_ratio") == Approx(1.0).margin(0.1));
}

TEST_CASE("sliding: the scene lies the body flat and turns gravity about the hinge line",
          "[rigs][sliding]") {
  const io::Deck deck = table_deck(0.3, 0.0);
  calib::TestSpec spec;
  spec.kind = "sliding";
  spec.particle = "Table";
  spec.surface = "Plate";
  spec.setup["start_angle"] = 10 * kDeg;
  const calib::Rig& rig = calib::sliding_rig();
  const calib::RigScene scene = rig.build(deck, spec, 7);
  REQUIRE(scene.deck.geometries.size() == 1);
  const io::Geometry& board = scene.deck.geometries[0];
  CHECK(board.normal[0] == Approx(-std::sin(10 * kDeg)));
  CHECK(board.normal[2] == Approx(std::cos(10 * kDeg)));
  // The board stays at start_angle; gravity turns about +y (the board's turn about -y, seen from
  // the board) at the tilt rate after settling, up to a tilt of 85 deg, which bounds the run.
  CHECK(board.kinematics.empty());
  CHECK(scene.deck.simulation.gravity == io::Vec3{0, 0, -9.81});
  const io::GravityTurn& turn = scene.deck.simulation.gravity_turn;
  CHECK(turn.axis == io::Vec3{0, 1, 0});
  CHECK(turn.rate == Approx(1 * kDeg));  // the default rate
  CHECK(turn.start == Approx(0.3));      // after settling
  CHECK(turn.end == Approx(0.3 + 75.0));
  CHECK(scene.options.duration == Approx(0.3 + 75.0));

  REQUIRE(scene.deck.particles.size() == 1);
  const io::ExplicitParticle& p = scene.deck.particles[0];
  // Lying flat: the table's z axis (its thin axis) along +-normal, its lowest point on the board.
  const io::Vec3 z = calib::rig_util::rotate(p.orientation, {0, 0, 1});
  CHECK(std::abs(calib::rig_util::dot(z, board.normal)) == Approx(1.0).margin(1e-12));
  const auto shape = calib::rig_util::template_shape(scene.deck, *scene.deck.particle_type("Table"), p.scale);
  const double low = calib::rig_util::lowest_point(shape, p.position, p.orientation, board.normal) -
                     calib::rig_util::dot(board.point, board.normal);
  CHECK(low == Approx(0.0).margin(1e-12));
  // Same seed, same scene; another seed turns it differently about the normal.
  CHECK(rig.build(deck, spec, 7).deck == scene.deck);
  CHECK_FALSE(rig.build(deck, spec, 8).deck.particles[0].orientation == p.orientation);

  spec.setup["tilt_rate"] = -1.0;
  CHECK_THROWS_AS(rig.build(deck, spec, 1), std::invalid_argument);
  spec.setup.erase("tilt_rate");
  spec.particle = "Nothing";
  CHECK_THROWS_AS(rig.build(deck, spec, 1), std::invalid_argument);
}

TEST_CASE("sliding: a bulk surface is a cluster board that stays put with the plate", "[rigs][sliding]") {
  const io::Deck deck = table_deck(0.5, 0.0);
  calib::TestSpec spec;
  spec.kind = "sliding";
  spec.particle = "Table";
  spec.surface = "Body";  // bulk: a cluster board of the first type of that material (Table)
  const calib::RigScene scene = calib::sliding_rig().build(deck, spec, 3);
  REQUIRE(scene.deck.particles.size() > 5);
  CHECK_FALSE(scene.deck.particles[0].fixed);  // the test particle is id 0
  double top = 0.0;
  for (std::size_t i = 1; i < scene.deck.particles.size(); ++i) {
    const auto& b = scene.deck.particles[i];
    CHECK(b.fixed);
    CHECK(b.follow.empty());  // gravity turns, the board does not
    const auto shape = calib::rig_util::template_shape(scene.deck, *scene.deck.particle_type(b.type), 1.0);
    top = std::max(top, -calib::rig_util::lowest_point(shape, b.position, b.orientation, {0, 0, -1}));
  }
  // The test particle starts above every board particle.
  const auto& p = scene.deck.particles[0];
  const auto shape = calib::rig_util::template_shape(scene.deck, *scene.deck.particle_type("Table"), p.scale);
  CHECK(calib::rig_util::lowest_point(shape, p.position, p.orientation, {0, 0, 1}) >= top - 1e-12);
  CHECK(scene.context.at("cluster_board") == 1.0);
}

TEST_CASE("sliding: a body whose rolling friction stops it rolling turns with the board", "[rigs][sliding]") {
  // A 5 mm sphere with mu_r = 2 cannot roll below atan(2) = 63 deg; with mu = 0.6 it slides at
  // atan(mu) + lag. The standard rolling law opposes the body's own spin, so on a board that
  // turned, the ball kept its orientation in the world and rolled back up the board by R x the
  // turn: 0.35 mm over the 4 deg before it slid (the rig's old scene). With the board fixed and
  // gravity turning, the ball at rest on it has no spin to resist, and stays where it lies.
  const double mu = 0.6;
  const calib::Measurement m = slide(table_deck(mu, 2.0), "Ball", std::atan(mu) / kDeg - 4.0);
  INFO(m.text());
  REQUIRE(m.repeats_ok == 1);
  CHECK(m.display_value() == Approx(std::atan(mu) / kDeg + lag_deg(std::atan(mu), 1.0, 1.0)).margin(0.05));
  CHECK(m.extras.at("uphill_creep") < 1e-6);
  CHECK(m.extras.at("rolling") == 0.0);
}
