// Sweep-fit-invert and the direct inverse against the closed form of a sphere's drop (h = e^2 H),
// the repeat cache that lets a campaign resume, and a known trend read from the monotone regression.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>

#include <fmt/format.h>

#include "demcal/calib/param_path.hpp"
#include "demcal/io/deck_xml.hpp"
#include "demcal/calib/repeat_cache.hpp"
#include "demcal/io/atomic_file.hpp"
#include "demcal/calib/solve.hpp"
#include "demcal/calib/sweep.hpp"
#include "deck_builders.hpp"
#include "refsolver/engine_decks.hpp"

namespace {

using namespace demcal;

constexpr double kH = 0.1;  // drop height, m

/// A 5 mm sphere (G = 10 MPa) over a plate. Step 1 us: the rebound of e >= 0.4 is then within
/// 0.3 % of e^2 H (the drop rig's test shows the step convergence), cheap enough for many drops.
io::Deck ball_deck() {
  io::Deck d = test::engine_deck(1e7, 0.3, 1000.0, 0.5, 0.5);
  d.simulation.time_step = {false, 1e-6};
  test::add_sphere_type(d, "Ball", 0.005);
  return d;
}

calib::TestSpec drop_spec() {
  calib::TestSpec s;
  s.kind = "drop";
  s.particle = "Ball";
  s.surface = "Steel";
  s.setup["drop_height"] = kH;
  return s;
}

const char* kRestitution = "interaction:Bulk:Steel:restitution";

std::string temp_dir(const std::string& name) {
  const auto p = std::filesystem::temp_directory_path() / ("demcal_test_" + name);
  std::filesystem::remove_all(p);
  return p.string();
}

}  // namespace

TEST_CASE("parse_value_range: inclusive ranges, units and lists", "[sweep]") {
  const auto v = calib::parse_value_range("0.1:0.5:0.05", io::Dimension::dimensionless);
  REQUIRE(v.size() == 9);
  CHECK(v.front() == 0.1);
  CHECK(v[7] == Approx(0.45).epsilon(1e-15));
  CHECK(v.back() == Approx(0.5).epsilon(1e-15));
  const auto a = calib::parse_value_range("10deg:30deg:10deg", io::Dimension::angle);
  REQUIRE(a.size() == 3);
  CHECK(a[2] == Approx(30 * M_PI / 180));
  CHECK(calib::parse_value_range("0.2, 0.4,0.9", io::Dimension::dimensionless) == std::vector<double>{0.2, 0.4, 0.9});
  CHECK_THROWS_WITH(calib::parse_value_range("0.5:0.1:0.1", io::Dimension::dimensionless), Catch::Contains("TO must be >= FROM"));
  CHECK_THROWS_WITH(calib::parse_value_range("0.1:0.5:0", io::Dimension::dimensionless), Catch::Contains("STEP must be > 0"));
  CHECK_THROWS_WITH(calib::parse_value_range("0.1:0.5", io::Dimension::dimensionless), Catch::Contains("FROM:TO:STEP"));
  CHECK_THROWS_WITH(calib::parse_value_range("1:2:1mm", io::Dimension::dimensionless), Catch::Contains("1mm"));
}

TEST_CASE("repeat cache: entries round-trip exactly, NaN included", "[sweep][cache]") {
  calib::RepeatResult r;
  r.seed = 7;
  r.ok = false;
  r.failure = "no rebound";
  r.result.value = std::nan("");
  r.result.extras["restitution"] = 0.1 + 0.2;  // a double with no short decimal form
  r.result.series["profile_h"] = {1.0 / 3.0, std::nan(""), 2e-300};
  r.wall_time = 0.25;
  r.simulated_time = 0.5;
  r.steps = 123456789012L;
  const calib::RepeatResult b = calib::repeat_from_json(calib::repeat_to_json(r));
  CHECK(b.seed == 7);
  CHECK(!b.ok);
  CHECK(b.failure == "no rebound");
  CHECK(std::isnan(b.result.value));
  CHECK(b.result.extras.at("restitution") == r.result.extras.at("restitution"));  // bitwise
  CHECK(b.result.series.at("profile_h")[0] == 1.0 / 3.0);
  CHECK(std::isnan(b.result.series.at("profile_h")[1]));
  CHECK(b.result.series.at("profile_h")[2] == 2e-300);
  CHECK(b.steps == 123456789012L);
  CHECK_THROWS(calib::repeat_from_json("{\"seed\": 1}"));
}

TEST_CASE("repeat cache: what the distinct repeats it served cost, each once", "[sweep][cache]") {
  const std::string dir = temp_dir("cache_seconds");
  calib::RepeatResult r;
  r.ok = true;
  r.result.value = 1.0;
  {
    calib::DirectoryRepeatCache store(dir);
    r.wall_time = 0.25;
    store.store("a", r);
    r.wall_time = 0.5;
    store.store("b", r);
    REQUIRE(store.find("a"));  // asked for again in the same run: counted once
    REQUIRE(store.find("a"));
    CHECK_FALSE(store.find("c"));
    CHECK(store.distinct_seconds() == 0.75);
  }
  // A later run that finds both counts the times they took when they ran.
  calib::DirectoryRepeatCache again(dir);
  CHECK(again.distinct_seconds() == 0.0);
  REQUIRE(again.find("b"));
  CHECK(again.distinct_seconds() == 0.5);
  REQUIRE(again.find("a"));
  CHECK(again.distinct_seconds() == 0.75);
  CHECK(again.hits() == 2);
}

TEST_CASE("repeat cache: keys follow every input that changes a result", "[sweep][cache]") {
  const io::Deck d = ball_deck();
  const calib::TestSpec s = drop_spec();
  const std::string k = calib::repeat_key(d, s, 1);
  CHECK(k.size() == 16);
  CHECK(calib::repeat_key(d, s, 1) == k);
  CHECK(calib::repeat_key(d, s, 2) != k);
  calib::TestSpec s2 = s;
  s2.setup["drop_height"] = 0.2;
  CHECK(calib::repeat_key(d, s2, 1) != k);
  io::Deck d2 = d;
  d2.interactions[0].restitution = 0.51;
  CHECK(calib::repeat_key(d2, s, 1) != k);
  // A pile's key carries the repose stop rules and the default view count (piles stored under an
  // earlier rule miss); pinned, so a change of the key text is a decision, not an accident.
  calib::TestSpec pile;
  pile.kind = "repose";
  pile.particle = "Ball";
  pile.surface = "Plate";
  CHECK(calib::repeat_key(d, pile, 1) == "8935466fbc718db1");
  // A view count given explicitly is in the key as a set-up value already.
  calib::TestSpec four = pile;
  four.setup["view_count"] = 4;
  CHECK(calib::repeat_key(d, four, 1) != calib::repeat_key(d, pile, 1));
}

namespace {

/// The ball deck with a second bulk material no drop of the Ball feels: its own type and its
/// pairs with both materials.
io::Deck ball_deck_with_other(double other_friction) {
  io::Deck d = ball_deck();
  d.materials.push_back(test::material("Other", io::MaterialType::bulk, 0.25, 2e7, 1500.0));
  d.interactions.push_back(test::interaction("Other", "Bulk", 0.4, other_friction, 0.1));
  d.interactions.push_back(test::interaction("Other", "Steel", 0.4, other_friction, 0.1));
  d.interactions.push_back(test::interaction("Other", "Other", 0.4, other_friction, 0.1));
  d.particle_types.push_back(test::sphere_type("Grain", "Other", 0.002));
  return d;
}

}  // namespace

TEST_CASE("repeat cache: a repeat's key follows what its scene feels, not the rest of the deck", "[sweep][cache]") {
  const calib::TestSpec s = drop_spec();
  const io::Deck d = ball_deck_with_other(0.5);
  const std::string k = calib::scene_repeat_key(d, s, 1, "bundled", 1);
  CHECK(k.size() == 16);
  CHECK(k != calib::repeat_key(d, s, 1));  // a key of its own, so old stores are read by fallback
  // Another pair's friction, the other material's stiffness, its type's size: the same key.
  CHECK(calib::scene_repeat_key(ball_deck_with_other(0.9), s, 1, "bundled", 1) == k);
  io::Deck stiffer = d;
  stiffer.materials.back().shear_modulus = 5e7;
  stiffer.particle_types.back().spheres[0].radius = 0.003;
  CHECK(calib::scene_repeat_key(stiffer, s, 1, "bundled", 1) == k);
  CHECK(calib::repeat_key(stiffer, s, 1) != calib::repeat_key(d, s, 1));  // the whole deck's did change
  // The tested pair, the ball's material, the plate's, the time step, the seed: a new key.
  io::Deck pair = d;
  pair.interactions[1].restitution = 0.51;  // Bulk:Steel, the drop's pair
  CHECK(calib::scene_repeat_key(pair, s, 1, "bundled", 1) != k);
  io::Deck ball = d;
  ball.materials[0].density = 1001.0;
  CHECK(calib::scene_repeat_key(ball, s, 1, "bundled", 1) != k);
  io::Deck plate = d;
  for (auto& m : plate.materials)
    if (m.name == "Steel") m.poisson = 0.31;
  CHECK(calib::scene_repeat_key(plate, s, 1, "bundled", 1) != k);
  io::Deck step = d;
  step.simulation.time_step = {false, 2e-6};
  CHECK(calib::scene_repeat_key(step, s, 1, "bundled", 1) != k);
  CHECK(calib::scene_repeat_key(d, s, 2, "bundled", 1) != k);
  // In play: the Ball's and the plate's materials, every equipment material, their types and pairs.
  const io::Deck kept = calib::deck_in_play(d, s);
  CHECK(kept.materials.size() == d.materials.size() - 1);
  CHECK(kept.particle_types.size() == d.particle_types.size() - 1);
  CHECK(kept.interactions.size() == d.interactions.size() - 3);
  // LIGGGHTS exports every material: its key stays the whole deck's.
  CHECK(calib::scene_repeat_key(d, s, 1, "liggghts", 1) == calib::repeat_key(d, s, 1, "liggghts", 1));
  // The per-case keys (the deck's text written once) are these keys, seed by seed.
  for (const char* engine : {"bundled", "liggghts"}) {
    const calib::RepeatKeys keys(d, s, engine, 2);
    for (unsigned long seed : {1UL, 7UL}) {
      CHECK(keys.scene(seed) == calib::scene_repeat_key(d, s, seed, engine, 2));
      CHECK(keys.whole(seed) == calib::repeat_key(d, s, seed, engine, 2));
    }
  }
  // What no rig's scene has: the deck's geometry (a mesh's path, which a calibrated deck writes
  // relative to its folder), its particles, its name. The same key without them.
  io::Deck staged = d;
  staged.name = "another name";
  io::Geometry board;
  board.name = "board";
  board.kind = io::Geometry::Kind::mesh;
  board.material = "Steel";
  board.file = "meshes/board.stl";
  staged.geometries.push_back(board);
  io::ExplicitParticle p;
  p.type = "Ball";
  p.position = {0, 0, 0.1};
  staged.particles.push_back(p);
  CHECK(calib::scene_repeat_key(staged, s, 1, "bundled", 1) == k);
  CHECK(calib::repeat_key(staged, s, 1) != calib::repeat_key(d, s, 1));
  io::Deck moved = staged;  // the same deck written into a run's folder
  moved.geometries[0].file = "../../meshes/board.stl";
  CHECK(calib::scene_repeat_key(moved, s, 1, "bundled", 1) == k);
  CHECK(calib::repeat_key(moved, s, 1) != calib::repeat_key(staged, s, 1));
  // Stores written before answer under their keys, in order: the deck reduced to its materials
  // with the rest kept (these two pinned from 8622b37, which wrote them), then the whole deck's.
  const calib::RepeatKeys keys(d, s, "bundled", 1);
  const std::vector<std::string> seed1 = keys.earlier(1), seed7 = keys.earlier(7);
  REQUIRE(seed1.size() == 2);
  CHECK(seed1[0] == "4e905d4ea43a1251");
  CHECK(seed1[1] == calib::repeat_key(d, s, 1));
  CHECK(seed7[0] == "b8c20406fe0c72e7");
  CHECK(seed1[0] != k);
  CHECK(calib::RepeatKeys(d, s, "liggghts", 1).earlier(1).empty());
}

TEST_CASE("repeat cache: repeats of symmetric tops miss since their rotation is exact; others keep their keys",
          "[sweep][cache]") {
  // Two clumps of the Bulk material: a Pod (three spheres on a line: a symmetric top) and a Wedge
  // (three spheres off a line: three distinct moments). The pinned keys are what e4968fc, whose
  // engine turned every clump by NO_SQUISH's splitting, wrote (computed by this code without the
  // rotation line): the Pod's must have changed, the Wedge's not.
  io::Deck pod = ball_deck();
  io::ParticleType t;
  t.name = "Pod";
  t.material = "Bulk";
  t.spheres = {io::Sphere{{-0.004, 0, 0}, 0.003, 0.003}, io::Sphere{{0, 0, 0}, 0.004, 0.004},
               io::Sphere{{0.004, 0, 0}, 0.003, 0.003}};
  pod.particle_types = {t};
  io::Deck wedge = pod;
  wedge.particle_types[0].name = "Wedge";
  wedge.particle_types[0].spheres[2].position = {0.002, 0.004, 0.001};
  calib::TestSpec s = drop_spec();
  s.particle = "Pod";
  const std::string pod_key = calib::scene_repeat_key(pod, s, 1, "bundled", 1);
  // The scene key, the materials-only key and the whole deck's, as e4968fc wrote them.
  CHECK(pod_key != "68678d0a3afc6ab0");
  CHECK(calib::RepeatKeys(pod, s, "bundled", 1).earlier(1)[0] != "94095a8610d443db");
  CHECK(calib::repeat_key(pod, s, 1) != "de18beae18c3c51b");
  s.particle = "Wedge";
  CHECK(calib::scene_repeat_key(wedge, s, 1, "bundled", 1) == "5728775f710d7af1");
  // LIGGGHTS turns the Pod as it did: its key is the same with and without the line.
  s.particle = "Pod";
  CHECK(calib::repeat_key(pod, s, 1, "liggghts", 1) == "3ce0e39bc86358f7");
  // A blend with the Pod in it turns a top; a Wedge on a board of fixed Pods does not (board
  // pieces never turn).
  io::Deck both = pod;
  both.particle_types.push_back(wedge.particle_types[0]);
  calib::TestSpec mix;
  mix.kind = "repose";
  mix.surface = "Steel";
  mix.blend = {{"Wedge", 0.5}, {"Pod", 0.5}};
  CHECK(calib::scene_repeat_key(both, mix, 1, "bundled", 1) != "80a5fdca0c687757");
  io::Deck board = both;
  board.materials.push_back(test::material("Shell", io::MaterialType::bulk, 0.25, 2e7, 1500.0));
  board.interactions.push_back(test::interaction("Shell", "Bulk", 0.4, 0.5, 0.1));
  board.interactions.push_back(test::interaction("Shell", "Steel", 0.4, 0.5, 0.1));
  board.interactions.push_back(test::interaction("Shell", "Shell", 0.4, 0.5, 0.1));
  board.particle_types[0].material = "Shell";  // the Pod: the Shell board's pieces
  calib::TestSpec on_board = drop_spec();
  on_board.particle = "Wedge";
  on_board.surface = "Shell";
  CHECK(calib::scene_repeat_key(board, on_board, 1, "bundled", 1) == "7e123d7666599c77");
}

TEST_CASE("repeat cache: what the key leaves out does not change a repeat, bit for bit", "[sweep][cache]") {
  // The premise of scene_repeat_key, on the engine: the Ball's drop with the other material's
  // pairs at 0.5 and at 0.9 gives the same rebound to the last bit.
  calib::TestOptions o;
  o.jobs = 1;
  const calib::Measurement a = calib::run_virtual_test(ball_deck_with_other(0.5), drop_spec(), o);
  const calib::Measurement b = calib::run_virtual_test(ball_deck_with_other(0.9), drop_spec(), o);
  REQUIRE(a.repeats_ok == 1);
  CHECK(a.value == b.value);
  CHECK(a.value == Approx(0.25 * kH).epsilon(0.01));  // e^2 H, so the drop did run
}

TEST_CASE("repeat cache: a store written under the whole deck's key still answers", "[sweep][cache]") {
  const std::string dir = temp_dir("legacy-key");
  std::filesystem::remove_all(dir);
  auto store = std::make_shared<calib::DirectoryRepeatCache>(dir);
  calib::RepeatResult r;
  r.seed = 1;
  r.ok = true;
  r.result.value = 0.0123;
  store->store(calib::repeat_key(ball_deck(), drop_spec(), 1), r);
  calib::TestOptions o;
  o.jobs = 1;
  o.cache = store;
  const calib::Measurement m = calib::run_virtual_test(ball_deck(), drop_spec(), o);
  CHECK(m.value == 0.0123);  // not simulated: a drop rebounds about 25 mm here
  CHECK(store->hits() == 1);
  // And under the key of the deck reduced to its materials alone (stores of 366dd50 .. 8622b37).
  std::filesystem::remove_all(dir);
  auto again = std::make_shared<calib::DirectoryRepeatCache>(dir);
  again->store(calib::RepeatKeys(ball_deck(), drop_spec(), "bundled", 1).earlier(1).at(0), r);
  o.cache = again;
  CHECK(calib::run_virtual_test(ball_deck(), drop_spec(), o).value == 0.0123);
  CHECK(again->hits() == 1);
  std::filesystem::remove_all(dir);
}

TEST_CASE("repeat cache: another run's store answers as a fallback, copied into this one", "[sweep][cache]") {
  const std::string mine = temp_dir("fallback-mine"), theirs = temp_dir("fallback-theirs");
  std::filesystem::remove_all(mine);
  std::filesystem::remove_all(theirs);
  calib::RepeatResult r;
  r.seed = 1;
  r.ok = true;
  r.result.value = 0.0456;
  const std::string key = calib::scene_repeat_key(ball_deck(), drop_spec(), 1, "bundled", 1);
  calib::DirectoryRepeatCache(theirs).store(key, r);
  auto store = std::make_shared<calib::DirectoryRepeatCache>(mine);
  CHECK_THROWS_AS(store->add_fallback(mine + "/none"), std::invalid_argument);
  store->add_fallback(theirs);
  calib::TestOptions o;
  o.jobs = 1;
  o.cache = store;
  CHECK(calib::run_virtual_test(ball_deck(), drop_spec(), o).value == 0.0456);
  CHECK(store->hits() == 1);
  CHECK(std::filesystem::exists(std::filesystem::path(mine) / (key + ".json")));  // copied here
  CHECK(store->failed_copies() == 0);
  // A copy that cannot be written (a folder stands where the entry goes) is still a hit, recorded.
  std::filesystem::remove(std::filesystem::path(mine) / (key + ".json"));
  std::filesystem::create_directory(std::filesystem::path(mine) / (key + ".json"));
  CHECK(calib::run_virtual_test(ball_deck(), drop_spec(), o).value == 0.0456);
  CHECK(store->hits() == 2);
  CHECK(store->failed_copies() == 1);
  CHECK_FALSE(store->failed_copy_reason().empty());
  CHECK(calib::run_virtual_test(ball_deck(), drop_spec(), o).value == 0.0456);  // asked again: one entry
  CHECK(store->failed_copies() == 1);
  std::filesystem::remove(std::filesystem::path(mine) / (key + ".json"));
  CHECK(calib::run_virtual_test(ball_deck(), drop_spec(), o).value == 0.0456);  // copied now: none left
  CHECK(store->failed_copies() == 0);
  // A damaged entry there is a miss: the repeat is simulated and kept here, theirs untouched.
  std::filesystem::remove(std::filesystem::path(mine) / (key + ".json"));
  io::write_file_atomic((std::filesystem::path(theirs) / (key + ".json")).string(), "{broken");
  const double simulated = calib::run_virtual_test(ball_deck(), drop_spec(), o).value;
  CHECK(simulated > 0.01);  // a real rebound (about 25 mm), not the stored 0.0456
  CHECK(simulated != 0.0456);
  CHECK(io::read_file((std::filesystem::path(theirs) / (key + ".json")).string()) == "{broken");
  CHECK(calib::repeat_from_json(io::read_file((std::filesystem::path(mine) / (key + ".json")).string())).result.value ==
        simulated);
  std::filesystem::remove_all(mine);
  std::filesystem::remove_all(theirs);
}

TEST_CASE("sweep: the drop's restitution read off at a rebound height (h = e^2 H)", "[sweep][slow]") {
  calib::SweepOptions o;
  o.parameter = kRestitution;
  o.values = calib::parse_value_range("0.4:0.8:0.1", io::Dimension::fraction);
  o.model = calib::CurveModel::quadratic;
  o.direction = calib::SweepOptions::Direction::measurement_of_parameter;
  const double e_true = 0.63;
  o.target = e_true * e_true * kH;
  o.test.cache = std::make_shared<calib::DirectoryRepeatCache>(temp_dir("sweep_cache"));
  const calib::SweepResult s = calib::run_sweep(ball_deck(), drop_spec(), o);
  INFO(s.text());
  REQUIRE(s.points.size() == 5);
  CHECK(s.simulations == 5);
  for (const auto& p : s.points) CHECK(p.measurement.value == Approx(p.parameter * p.parameter * kH).epsilon(0.006));
  // h(e) is a parabola through the origin: the quadratic fits it to the engine's accuracy.
  CHECK(s.fit.r_squared > 0.9999);
  REQUIRE(s.estimate_si);
  CHECK(*s.estimate_si == Approx(e_true).epsilon(0.01));
  CHECK(s.estimate_inside_range);
  CHECK(s.estimate_interval_si.first < *s.estimate_si);
  CHECK(s.estimate_interval_si.second > *s.estimate_si);

  // The paper's way round (e as a function of h) on the same simulations: all from the cache.
  o.direction = calib::SweepOptions::Direction::parameter_of_measurement;
  const int hits_before = o.test.cache->hits();
  const calib::SweepResult p = calib::run_sweep(ball_deck(), drop_spec(), o);
  CHECK(o.test.cache->hits() - hits_before == 5);
  for (std::size_t i = 0; i < 5; ++i) CHECK(p.points[i].measurement.value == s.points[i].measurement.value);
  REQUIRE(p.estimate_si);
  // e = sqrt(h / H) is not a quadratic in h; over this range the quadratic is within 1 %.
  CHECK(*p.estimate_si == Approx(e_true).epsilon(0.01));
  CHECK(p.plot().svg().find("target") != std::string::npos);
}

TEST_CASE("sweep: bad options fail before anything runs", "[sweep]") {
  calib::SweepOptions o;
  o.parameter = "interaction:Bulk:Steel:restitutio";
  o.values = {0.3, 0.5};
  CHECK_THROWS_WITH(calib::run_sweep(ball_deck(), drop_spec(), o), Catch::Contains("restitution"));
  o.parameter = kRestitution;
  o.values = {0.3, 1.5};
  CHECK_THROWS_WITH(calib::run_sweep(ball_deck(), drop_spec(), o), Catch::Contains("1.5"));
  o.values = {0.3, 0.3};
  CHECK_THROWS_WITH(calib::run_sweep(ball_deck(), drop_spec(), o), Catch::Contains("2 distinct"));
}

TEST_CASE("solve: the restitution that gives a rebound height, and what it cost", "[solve][slow]") {
  calib::SolveOptions o;
  o.parameter = kRestitution;
  o.lower = 0.2;
  o.upper = 0.95;
  const double e_true = 0.55;
  o.target = e_true * e_true * kH;
  o.tolerance = 0.002 * o.target;
  const calib::SolveResult r = calib::solve_parameter(ball_deck(), drop_spec(), o);
  INFO(r.text());
  REQUIRE(r.converged);
  // h is within 0.3 % of e^2 H, so e within 0.15 % plus the 0.1 % the tolerance allows.
  CHECK(r.estimate == Approx(e_true).epsilon(0.003));
  CHECK(std::abs(r.residual) <= o.tolerance);
  CHECK(r.simulations == static_cast<int>(r.evaluations.size()));
  // Regula falsi on a smooth response: a handful of evaluations, far below a 0.1 % grid.
  CHECK(r.evaluations.size() <= 10);
  CHECK(r.bracket.first <= r.estimate);
  CHECK(r.bracket.second >= r.estimate);
  CHECK_THAT(r.message, !Catch::Contains("know the mean"));  // one exact repeat: nothing to say
}

TEST_CASE("solve: a tolerance met on the seeds' mean but finer than the repeats know it says so",
          "[solve]") {
  // A Kung Pao chicken die dropped on PMMA bounces 50 +- 25 mm from one orientation to the next:
  // 10 repeats know the mean to about +- 16 mm, yet on common seeds the search meets 0.5 mm.
  const io::Deck deck = io::read_deck_or_throw(std::string(DEMCAL_SOURCE_DIR) + "/samples/kung-pao/deck.xml");
  calib::TestSpec spec;
  spec.kind = "drop";
  spec.particle = "Chicken";
  spec.surface = "PMMA";
  spec.setup["drop_height"] = 0.3;
  calib::SolveOptions o;
  o.parameter = "interaction:Chicken:PMMA:restitution";
  o.lower = 0.2;
  o.upper = 0.8;
  o.target = 0.0505;
  o.tolerance = 0.0005;
  o.test.repeats = 10;
  o.test.jobs = 1;
  const calib::SolveResult r = calib::solve_parameter(deck, spec, o);
  INFO(r.text());
  REQUIRE(r.converged);
  REQUIRE(std::abs(r.residual) <= o.tolerance);
  const auto at = std::find_if(r.evaluations.begin(), r.evaluations.end(),
                               [&](const auto& e) { return e.parameter == r.estimate; });
  REQUIRE(at != r.evaluations.end());
  const double u95 = 1.959963984540054 * at->measurement.std_error;
  REQUIRE(u95 > 10 * o.tolerance);  // the case is what it claims
  CHECK_THAT(r.message, Catch::Contains("but its 10 repeats know the mean only to +- ") &&
                            Catch::Contains(fmt::format("about {} repeats would know the mean to the tolerance",
                                                        static_cast<long>(std::ceil(10 * std::pow(u95 / o.tolerance, 2))))));
  // A tolerance wider than that: no such remark.
  o.tolerance = 1.5 * u95;
  CHECK_THAT(calib::solve_parameter(deck, spec, o).message, !Catch::Contains("know the mean"));
}

TEST_CASE("solve: bounds that do not bracket the target say which way to widen", "[solve][slow]") {
  calib::SolveOptions o;
  o.parameter = kRestitution;
  o.lower = 0.3;
  o.upper = 0.4;
  o.target = 0.7 * 0.7 * kH;
  const calib::SolveResult r = calib::solve_parameter(ball_deck(), drop_spec(), o);
  CHECK(!r.converged);
  CHECK_THAT(r.message, Catch::Contains("do not bracket") && Catch::Contains("upper bound"));
  CHECK(r.estimate == 0.4);
  CHECK(r.simulations == 2);
  o.upper = 0.3;
  CHECK_THROWS_WITH(calib::solve_parameter(ball_deck(), drop_spec(), o), Catch::Contains("lower < upper"));
}

TEST_CASE("solve: the result does not depend on the number of jobs", "[solve][slow]") {
  calib::SolveOptions o;
  o.parameter = kRestitution;
  o.lower = 0.2;
  o.upper = 0.95;
  o.target = 0.6 * 0.6 * kH;
  o.test.repeats = 2;
  o.test.jobs = 1;
  const calib::SolveResult one = calib::solve_parameter(ball_deck(), drop_spec(), o);
  o.test.jobs = 4;
  const calib::SolveResult four = calib::solve_parameter(ball_deck(), drop_spec(), o);
  REQUIRE(one.evaluations.size() == four.evaluations.size());
  for (std::size_t i = 0; i < one.evaluations.size(); ++i) CHECK(one.evaluations[i].parameter == four.evaluations[i].parameter);
  CHECK(one.estimate == four.estimate);
  // More points per round take another path to the same root.
  o.points_per_round = 3;
  const calib::SolveResult three = calib::solve_parameter(ball_deck(), drop_spec(), o);
  CHECK(three.converged);
  CHECK(three.estimate == Approx(0.6).epsilon(0.01));
}

namespace {

/// A store that knows one failed repeat (as a pile that stayed in the funnel) and nothing else.
class OneFailure : public calib::RepeatCache {
 public:
  explicit OneFailure(std::string key) : key_(std::move(key)) {}
  std::optional<calib::RepeatResult> find(const std::string& key) override {
    if (key != key_) return std::nullopt;
    ++hits_;
    calib::RepeatResult r;
    r.seed = 2;
    r.failure = "stored failure";
    return r;
  }
  void store(const std::string&, const calib::RepeatResult&) override {}

 private:
  std::string key_;
};

}  // namespace

TEST_CASE("sweep: complete_points fits only the values where every repeat succeeded", "[sweep]") {
  // Two repeats (seeds 1, 2) at e = 0.4 .. 0.7; the second repeat at 0.6 failed. Its point is a
  // mean over seed 1 alone: fitted by default, shown but not fitted with complete_points.
  calib::SweepOptions o;
  o.parameter = kRestitution;
  o.values = calib::parse_value_range("0.4:0.7:0.1", io::Dimension::fraction);
  o.model = calib::CurveModel::linear;
  o.direction = calib::SweepOptions::Direction::measurement_of_parameter;
  o.test.repeats = 2;
  o.test.jobs = 1;
  io::Deck at = ball_deck();
  calib::set_parameter(at, kRestitution, o.values[2]);
  o.test.cache = std::make_shared<OneFailure>(calib::repeat_key(at, drop_spec(), 2));
  const calib::SweepResult all = calib::run_sweep(ball_deck(), drop_spec(), o);
  REQUIRE(o.test.cache->hits() == 1);
  REQUIRE(all.points.size() == 4);
  CHECK(all.points[2].measurement.repeats_failed == 1);
  CHECK(all.points[2].fitted);
  CHECK(all.fit.n == 4);
  o.complete_points = true;
  const calib::SweepResult complete = calib::run_sweep(ball_deck(), drop_spec(), o);
  CHECK_FALSE(complete.points[2].fitted);
  CHECK(complete.points[1].fitted);
  CHECK(complete.points[3].fitted);
  CHECK(complete.fit.n == 3);
  CHECK(complete.points[2].measurement.value == all.points[2].measurement.value);  // still shown
}

namespace {

/// A store that answers every repeat from a table (key -> value): the sweep simulates nothing.
class Scripted : public calib::RepeatCache {
 public:
  std::map<std::string, double> values;
  std::optional<calib::RepeatResult> find(const std::string& key) override {
    const auto it = values.find(key);
    if (it == values.end()) return std::nullopt;
    ++hits_;
    calib::RepeatResult r;
    r.ok = true;
    r.result.value = it->second;
    return r;
  }
  void store(const std::string&, const calib::RepeatResult&) override {}
};

/// A sweep of restitution 0.1 .. 0.7 whose rebounds come from `means` (mm, one per value): three
/// repeats per value at the mean -1, 0 and +1 mm (a standard deviation of 1 mm).
calib::SweepResult scripted_sweep(const std::vector<double>& means, calib::SweepOptions::Trend trend,
                                  double target = 35.89e-3) {
  calib::SweepOptions o;
  o.parameter = kRestitution;
  o.values = calib::parse_value_range("0.1:0.7:0.1", io::Dimension::fraction);
  o.model = calib::CurveModel::linear;
  o.direction = calib::SweepOptions::Direction::measurement_of_parameter;
  o.trend = trend;
  o.target = target;
  o.test.repeats = 3;
  o.test.jobs = 1;
  auto store = std::make_shared<Scripted>();
  for (std::size_t i = 0; i < o.values.size(); ++i) {
    io::Deck at = ball_deck();
    calib::set_parameter(at, kRestitution, o.values[i]);
    for (unsigned long seed = 1; seed <= 3; ++seed)
      store->values[calib::repeat_key(at, drop_spec(), seed)] = (means.at(i) + double(seed) - 2.0) * 1e-3;
  }
  o.test.cache = store;
  calib::SweepResult r = calib::run_sweep(ball_deck(), drop_spec(), o);
  REQUIRE(store->hits() == 21);  // nothing simulated
  return r;
}

}  // namespace

TEST_CASE("sweep: a fitted line against the known trend is read from the monotone regression", "[sweep]") {
  // The Kung Pao scallion pile's means over surface energy 0 .. 1.2 J/m2 (session 7, 3 piles per
  // value, lab 35.89 deg): the least-squares line falls, though a pile cannot flatten as cohesion
  // grows. Pooled: 35.8 at the first value, 38.75 at every other (232.5 / 6).
  const std::vector<double> scallion{35.8, 40.0, 41.0, 36.0, 41.6, 40.5, 33.4};
  const calib::SweepResult r = scripted_sweep(scallion, calib::SweepOptions::Trend::rising);
  REQUIRE(r.fit.parameters[1] < 0);  // the line falls
  REQUIRE(r.monotone.size() == 7);
  CHECK(r.monotone[0].second == Approx(35.8));
  for (std::size_t i = 1; i < 7; ++i) CHECK(r.monotone[i].second == Approx(38.75));
  REQUIRE(r.estimate_si);
  const double t = (35.89 - 35.8) / (38.75 - 35.8);
  CHECK(*r.estimate_si == Approx(0.1 + 0.1 * t).epsilon(1e-9));
  // Pooled repeat variance 1 mm2; the segment's ends are means of 3 and of 18 repeats.
  const double se = std::sqrt(std::pow(1 - t, 2) / 3 + t * t / 18) / ((38.75 - 35.8) / 0.1);
  CHECK(r.estimate_std_error_si == Approx(se).epsilon(1e-9));
  CHECK(r.estimate_message.find("the fitted linear falls") == 0);
  CHECK(r.response(0.15) == Approx((35.8 + 38.75) / 2));  // straight between the values
  CHECK(r.response(0.45) == Approx(38.75));
  CHECK(r.json().find("\"monotone\"") != std::string::npos);

  // A lab value below every pooled mean: no estimate, and the message says why once.
  const calib::SweepResult below = scripted_sweep(scallion, calib::SweepOptions::Trend::rising, 30e-3);
  CHECK_FALSE(below.estimate_si);
  CHECK(below.estimate_message.find("no estimate: the fitted linear falls") == 0);
  CHECK(below.estimate_message.find("runs from 35.8 to 38.75, not reaching the target 30") != std::string::npos);

  // Without the trend, the falling line is inverted where it reaches the lab value, far from it.
  const calib::SweepResult plain = scripted_sweep(scallion, calib::SweepOptions::Trend::none);
  CHECK(plain.monotone.empty());
  if (plain.estimate_si) CHECK(std::abs(*plain.estimate_si - *r.estimate_si) > 0.3);

  // A line that runs the trend's way is read as without a trend.
  const std::vector<double> rising{34.0, 35.0, 35.5, 37.0, 37.2, 38.9, 40.0};
  const calib::SweepResult with = scripted_sweep(rising, calib::SweepOptions::Trend::rising);
  const calib::SweepResult without = scripted_sweep(rising, calib::SweepOptions::Trend::none);
  CHECK(with.monotone.empty());
  REQUIRE(with.estimate_si);
  CHECK(*with.estimate_si == *without.estimate_si);
}

TEST_CASE("sweep: a trend needs the response curve", "[sweep]") {
  calib::SweepOptions o;
  o.parameter = kRestitution;
  o.values = {0.2, 0.4};
  o.trend = calib::SweepOptions::Trend::rising;
  std::string why;
  CHECK_FALSE(o.IsValid(&why));
  CHECK(why == "a trend needs the response curve (measurement as a function of the parameter)");
  o.direction = calib::SweepOptions::Direction::measurement_of_parameter;
  CHECK(o.IsValid(&why));
}

TEST_CASE("repeat cache: on the Kung Pao deck, a peanut pile's key ignores the chicken-scallion pair", "[sweep][cache]") {
  // What a campaign changes stage by stage: another pair's friction or surface energy leaves a
  // peanut pile's key alone, the peanut's own pair and its pairs with the plate and funnel do not.
  const auto read = io::read_deck(std::string(DEMCAL_SOURCE_DIR) + "/samples/kung-pao/deck.xml");
  REQUIRE(read.deck);
  const io::Deck& d = *read.deck;
  calib::TestSpec pile;
  pile.kind = "repose";
  pile.particle = "Peanut";
  pile.surface = "PMMA";
  pile.funnel = "Steel304";
  const std::string k = calib::scene_repeat_key(d, pile, 1, "bundled", 1);
  const auto key_with = [&](const std::string& path, double value) {
    io::Deck changed = d;
    calib::set_parameter(changed, path, value);
    return calib::scene_repeat_key(changed, pile, 1, "bundled", 1);
  };
  CHECK(key_with("interaction:Chicken:Scallion:rolling_friction", 0.123) == k);
  CHECK(key_with("jkr:Chicken:Scallion:surface_energy", 0.456) == k);
  CHECK(key_with("jkr:Chicken:Peanut:surface_energy", 0.456) == k);
  CHECK(key_with("interaction:Peanut:Peanut:rolling_friction", 0.123) != k);
  CHECK(key_with("jkr:Peanut:Peanut:surface_energy", 0.456) != k);
  CHECK(key_with("interaction:Peanut:PMMA:static_friction", 0.5) != k);
  CHECK(key_with("interaction:Peanut:Steel304:static_friction", 0.5) != k);
  // A mixture pile feels every food pair.
  calib::TestSpec mix = pile;
  mix.particle.clear();
  mix.blend = {{"Chicken", 0.5}, {"Peanut", 0.25}, {"Scallion", 0.25}};
  const std::string km = calib::scene_repeat_key(d, mix, 1, "bundled", 1);
  io::Deck changed = d;
  calib::set_parameter(changed, "jkr:Chicken:Scallion:surface_energy", 0.456);
  CHECK(calib::scene_repeat_key(changed, mix, 1, "bundled", 1) != km);
}
