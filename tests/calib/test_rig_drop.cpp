// The drop rig and the scene helpers it uses: placement against independent geometry, the
// measurement against a synthetic ballistic trajectory, and the whole test against h = e^2 H.
#include <catch2/catch.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <random>

#include "demcal/calib/virtual_test.hpp"
#include "demcal/io/deck_xml.hpp"
#include "refsolver/engine_decks.hpp"
#include "rigs/rig_list.hpp"
#include "rigs/scene_util.hpp"

namespace {

using namespace demcal;
namespace ru = demcal::calib::rig_util;

/// "Bulk" spheres of radius 5 mm (G = 10 MPa) over a "Steel" plate with restitution e. Time step
/// 0.5 us: the Hertz contact at 2.4 m/s (0.35 ms) takes 700 steps. The engine's rebound for
/// e = 0.2 converges slowly in the step: 0.178 at 20 % of the Rayleigh time (34 us, 10 steps per
/// contact), 0.195 at 8.5 us, 0.1978 at 2 us, 0.199 at 0.5 us; that is the integration of the
/// damped contact, not the rig, so the rig test takes a step fine enough for its 2 % on h.
io::Deck ball_deck(double e) {
  io::Deck d = test::engine_deck(1e7, 0.3, 1000.0, e, 0.5);
  d.simulation.time_step = {false, 5e-7};
  test::add_sphere_type(d, "Ball", 0.005);
  return d;
}

/// A rigid dumbbell of two spheres 6 mm apart (radius 4 mm): its lowest point depends on the
/// orientation, so placement and the lowest-point search are tested off the trivial case.
io::ParticleType dumbbell() {
  io::ParticleType t;
  t.name = "Dumbbell";
  t.material = "Bulk";
  t.spheres = {io::Sphere{{-0.003, 0, 0}, 0.004, 0.004}, io::Sphere{{0.003, 0, 0}, 0.004, 0.004}};
  t.size.kind = io::SizeDistributionKind::normal;
  t.size.mean = 1.0;
  t.size.std = 0.1;
  t.size.min = 0.8;
  t.size.max = 1.2;
  return t;
}

/// The ball deck with a dumbbell type first, so that a "Bulk" surface is a board of dumbbells.
io::Deck dumbbell_board_deck() {
  io::Deck d = ball_deck(0.5);
  d.particle_types.insert(d.particle_types.begin(), dumbbell());
  return d;
}

/// The Ball tested on that board.
calib::TestSpec ball_on_board(const char* kind) {
  calib::TestSpec spec;
  spec.kind = kind;
  spec.particle = "Ball";
  spec.surface = "Bulk";
  return spec;
}

}  // namespace

TEST_CASE("rig_util: random orientations are unit and uniform over rotations", "[rigs][scene]") {
  std::mt19937_64 rng(7);
  const int n = 20000;
  double mean_z = 0, mean_z2 = 0;
  for (int i = 0; i < n; ++i) {
    const io::Quat q = ru::random_orientation(rng);
    REQUIRE(std::abs(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3] - 1.0) < 1e-12);
    const double z = ru::rotate(q, {0, 0, 1})[2];  // uniform on [-1, 1] for a uniform rotation
    mean_z += z / n;
    mean_z2 += z * z / n;
  }
  CHECK(std::abs(mean_z) < 0.02);             // 0 +- 4.5 sigma (sigma = 1/sqrt(3n) = 0.004)
  CHECK(std::abs(mean_z2 - 1.0 / 3.0) < 0.01);  // E[z^2] = 1/3, sigma = 0.002
}

TEST_CASE("rig_util: rotate agrees with the axis-angle rotation", "[rigs][scene]") {
  const io::Quat q = ru::axis_angle({0, 0, 1}, M_PI / 2);
  const io::Vec3 v = ru::rotate(q, {1, 0, 0});
  CHECK(v[0] == Approx(0).margin(1e-15));
  CHECK(v[1] == Approx(1));
  const io::Quat qq = ru::quat_multiply(q, q);  // 180 deg about z
  CHECK(ru::rotate(qq, {1, 2, 3})[0] == Approx(-1));
  CHECK(ru::rotate(qq, {1, 2, 3})[2] == Approx(3));
}

TEST_CASE("rig_util: scene deck keeps the physics and drops what the user placed", "[rigs][scene]") {
  io::Deck d = ball_deck(0.5);
  test::add_plane(d, "floor", {0, 0, 0}, {0, 0, 1});
  d.particles.push_back({});
  d.factories.push_back({});
  const io::Deck s = ru::scene_deck(d, "scene");
  CHECK(s.name == "scene");
  CHECK(s.geometries.empty());
  CHECK(s.particles.empty());
  CHECK(s.factories.empty());
  CHECK(s.materials == d.materials);
  CHECK(s.interactions == d.interactions);
  CHECK(s.particle_types == d.particle_types);
  CHECK_THROWS_AS(ru::require_material(d, "Wood"), std::invalid_argument);
  CHECK_THROWS_WITH(ru::require_particle_type(d, "Pea"), Catch::Contains("Ball"));
}

TEST_CASE("rig_util: a placed particle's lowest point is at the height asked", "[rigs][scene]") {
  io::Deck d = ball_deck(0.5);
  d.particle_types.push_back(dumbbell());
  std::mt19937_64 rng(3);
  const io::Vec3 n = ru::normalized({0, -std::sin(0.3), std::cos(0.3)});  // a ramp
  for (int k = 0; k < 50; ++k) {
    const io::ExplicitParticle p = ru::place_on_surface(d, "Dumbbell", rng, {0.1, 0.2, 0.3}, n, 0.05);
    REQUIRE(p.scale >= 0.8);
    REQUIRE(p.scale <= 1.2);
    // Independent: the two sphere centres are at x +- R(q) (3 mm * s, 0, 0); radius 4 mm * s.
    const io::Vec3 a = ru::rotate(p.orientation, {0.003 * p.scale, 0, 0});
    const double low = std::min(ru::dot(n, ru::add(p.position, a)), ru::dot(n, ru::sub(p.position, a))) -
                       0.004 * p.scale;
    CHECK(low - ru::dot(n, {0.1, 0.2, 0.3}) == Approx(0.05).margin(1e-12));
    // The centre of mass projects onto the surface point.
    const io::Vec3 rel = ru::sub(p.position, {0.1, 0.2, 0.3});
    CHECK(ru::norm(ru::sub(rel, ru::mul(n, ru::dot(rel, n)))) < 1e-12);
  }
}

TEST_CASE("rig_util: lowest point in a trajectory frame", "[rigs][scene]") {
  refsolver::Trajectory tr;
  refsolver::BodyShape s;
  s.id = 0;
  s.spheres = {{{-0.003, 0, 0}, 0.004, 0.004}, {{0.003, 0, 0}, 0.004, 0.004}};
  tr.shapes = {s};
  refsolver::Frame f;
  refsolver::BodySample b;
  b.id = 0;
  b.position = {0, 0, 0.1};
  const io::Quat q = ru::axis_angle({0, 1, 0}, M_PI / 2);  // long axis now vertical
  b.orientation = q;
  f.bodies = {b};
  CHECK(ru::lowest_point(tr, f, 0) == Approx(0.1 - 0.003 - 0.004).margin(1e-15));
  CHECK_THROWS_AS(ru::lowest_point(tr, f, 4), std::runtime_error);
}

TEST_CASE("rig_util: cluster boards", "[rigs][scene]") {
  io::Deck d = ball_deck(0.5);
  d.particle_types.push_back(dumbbell());
  std::mt19937_64 rng(11);
  ru::ClusterBoardOptions o;
  o.half_size = 0.03;
  const ru::ClusterBoard hex = ru::make_cluster_board(d, "Bulk", o, rng);
  CHECK(hex.type == "Ball");  // the first type of the material
  CHECK(hex.spacing == Approx(0.010));
  // Hexagonal: rows 8.66 mm apart, j = -3..3; 7 sites on even rows (-30..30 mm), 6 on odd rows.
  CHECK(hex.particles.size() == 3 * 7 + 4 * 6);
  for (const auto& p : hex.particles) {
    CHECK(p.fixed);
    CHECK(p.position[2] == Approx(0.005));  // a ball resting on the plate
  }
  CHECK(hex.top_height == Approx(0.010));
  o.packing = ru::ClusterBoardOptions::Packing::square;
  o.follow = "board";
  const ru::ClusterBoard sq = ru::make_cluster_board(d, "Bulk", o, rng);
  CHECK(sq.particles.size() == 7 * 7);
  CHECK(sq.particles.front().follow == "board");
  // No two board particles overlap (pitch = bounding diameter).
  for (std::size_t i = 0; i < sq.particles.size(); ++i)
    for (std::size_t j = i + 1; j < sq.particles.size(); ++j)
      CHECK(ru::norm(ru::sub(sq.particles[i].position, sq.particles[j].position)) >= 0.010 - 1e-12);
  // An explicit pitch: the volume-equivalent diameter of a sphere is its diameter.
  CHECK(ru::equivalent_diameter(d, d.particle_types[0]) == Approx(0.010).epsilon(1e-9));
  o.spacing = 0.006;
  o.packing = ru::ClusterBoardOptions::Packing::square;
  CHECK(ru::make_cluster_board(d, "Bulk", o, rng).particles.size() == 11 * 11);
  o.spacing = 0;
  CHECK_THROWS_WITH(ru::make_cluster_board(d, "Steel", o, rng), Catch::Contains("equipment"));
  d.particle_types.clear();
  CHECK_THROWS_WITH(ru::make_cluster_board(d, "Bulk", o, rng), Catch::Contains("no particle type"));
}

TEST_CASE("rig_util: the lab board's pieces lie flat at the equivalent-diameter pitch", "[rigs][scene]") {
  io::Deck d = ball_deck(0.5);
  d.particle_types.insert(d.particle_types.begin(), dumbbell());  // the board's type: the first of Bulk
  // A dumbbell of two 4 mm spheres 6 mm apart: 14 mm long, 8 mm across either other way.
  const ru::ClusterBoardOptions o = ru::lab_board_options(d, "Bulk");
  CHECK(o.pose == ru::ClusterBoardOptions::Pose::flat);
  CHECK(o.packing == ru::ClusterBoardOptions::Packing::hexagonal);
  CHECK(o.spacing == ru::equivalent_diameter(d, d.particle_types[0]));
  CHECK(o.spacing > 0.008);  // more than the spheres, less than the bounding 14 mm
  CHECK(o.spacing < 0.014);
  std::mt19937_64 rng(5);
  ru::ClusterBoardOptions tilted = o;
  tilted.normal = {0, -std::sin(0.3), std::cos(0.3)};
  tilted.row_direction = {1, 0, 0};
  const ru::ClusterBoard b = ru::make_cluster_board(d, "Bulk", tilted, rng);
  REQUIRE(b.particles.size() > 10);
  // Every piece on its 8 mm side: the same height, its long axis in the board's plane, its
  // centre 4 mm above it; turned about the normal at random (the long axes differ).
  CHECK(b.top_height == Approx(0.008).epsilon(1e-9));
  CHECK(b.mean_top_height == Approx(0.008).epsilon(1e-9));
  double min_dot = 1.0;
  const io::Vec3 first_axis = ru::rotate(b.particles[0].orientation, {1, 0, 0});
  for (const auto& p : b.particles) {
    const io::Vec3 axis = ru::rotate(p.orientation, {1, 0, 0});
    CHECK(std::abs(ru::dot(axis, tilted.normal)) < 1e-9);
    CHECK(ru::dot(p.position, tilted.normal) == Approx(0.004).epsilon(1e-9));
    min_dot = std::min(min_dot, std::abs(ru::dot(axis, first_axis)));
  }
  CHECK(min_dot < 0.5);
  // The random pose stands pieces on end or askew: their heights differ.
  ru::ClusterBoardOptions random = tilted;
  random.pose = ru::ClusterBoardOptions::Pose::random;
  const ru::ClusterBoard r = ru::make_cluster_board(d, "Bulk", random, rng);
  CHECK(r.top_height > r.mean_top_height + 1e-4);
}

TEST_CASE("rig_util: a lab's board layout from the set-up values board_pitch, board_random_share",
          "[rigs][scene]") {
  const io::Deck d = dumbbell_board_deck();
  const calib::Rig& rig = calib::rolling_rig();
  calib::TestSpec spec = ball_on_board("rolling");
  // No set-up values: exactly the lab board (same pitch, every piece flat).
  const ru::ClusterBoardOptions plain = ru::lab_board_options(d, "Bulk");
  ru::ClusterBoardOptions o = ru::lab_board_options(d, rig, spec);
  CHECK(o.spacing == plain.spacing);
  CHECK(o.random_share == 0.0);
  o.half_size = 0.08;
  std::mt19937_64 rng_a(9), rng_b(9);
  ru::ClusterBoardOptions flat = plain;
  flat.half_size = 0.08;
  const ru::ClusterBoard a = ru::make_cluster_board(d, "Bulk", o, rng_a);
  const ru::ClusterBoard b = ru::make_cluster_board(d, "Bulk", flat, rng_b);
  REQUIRE(a.particles.size() == b.particles.size());
  for (std::size_t i = 0; i < a.particles.size(); ++i)
    CHECK(a.particles[i].orientation == b.particles[i].orientation);  // the same draws

  // Half the pieces turned at random: a flat dumbbell's centre is 4 mm above the plate, a turned
  // one's higher (3 mm |sin| more, tilt angle of its axis). The count of turned pieces is
  // binomial(N, 1/2): within 4 standard deviations.
  spec.setup = {{"board_pitch", 1.0}, {"board_random_share", 0.5}};
  o = ru::lab_board_options(d, rig, spec);
  o.half_size = 0.08;
  std::mt19937_64 rng_c(9);
  const ru::ClusterBoard half = ru::make_cluster_board(d, "Bulk", o, rng_c);
  const double n = static_cast<double>(half.particles.size());
  REQUIRE(n > 300);
  int turned = 0;
  for (const auto& p : half.particles) turned += std::abs(p.position[2] - 0.004) > 1e-7 ? 1 : 0;
  CHECK(std::abs(turned - 0.5 * n) < 4.0 * std::sqrt(0.25 * n));
  CHECK(half.mean_top_height > b.mean_top_height + 1e-4);

  // A pitch 1.5 times the equivalent diameter: 1.5 times the spacing, about 1 / 1.5^2 the sites.
  spec.setup = {{"board_pitch", 1.5}};
  o = ru::lab_board_options(d, rig, spec);
  CHECK(o.spacing == Approx(1.5 * plain.spacing).epsilon(1e-12));
  o.half_size = 0.08;
  std::mt19937_64 rng_d(9);
  const double sparse = static_cast<double>(ru::make_cluster_board(d, "Bulk", o, rng_d).particles.size());
  CHECK(sparse / static_cast<double>(b.particles.size()) == Approx(1.0 / 2.25).epsilon(0.1));

  spec.setup = {{"board_random_share", 1.5}};
  CHECK_THROWS_WITH(ru::lab_board_options(d, rig, spec), Catch::Contains("board_random_share must be in 0 .. 100 %, got 150 %"));
  spec.setup = {{"board_pitch", 0.0}};
  CHECK_THROWS_WITH(ru::lab_board_options(d, rig, spec), Catch::Contains("rolling: board_pitch must be in 0.5 .. 4"));
  spec.setup = {{"board_pitch", 0.01}};  // would lay 10^4 times the pieces
  CHECK_THROWS_WITH(ru::lab_board_options(d, rig, spec), Catch::Contains("got 0.01"));
  spec.setup = {{"board_pitch", 4.0}};
  CHECK_NOTHROW(ru::lab_board_options(d, rig, spec));
  // Every rig that lays a board takes them; the pile's does not.
  for (const calib::Rig* r : {&calib::sliding_rig(), &calib::rolling_rig(), &calib::drop_rig()}) {
    int found = 0;
    for (const auto& p : r->setup) found += (p.name == "board_pitch" || p.name == "board_random_share");
    CHECK(found == 2);
  }
}

TEST_CASE("drop: a board with askew pieces is laid afresh for each repeat, a flat one is not", "[rigs][drop]") {
  // The drop lands within one lattice cell of the board's centre, so with one board for every
  // seed the few pieces under it would be askew for all drops or for none.
  const io::Deck d = dumbbell_board_deck();
  const calib::Rig& rig = calib::drop_rig();
  calib::TestSpec spec = ball_on_board("drop");
  const auto board = [&](unsigned long seed) {
    std::vector<io::Quat> q;
    const calib::RigScene scene = rig.build(d, spec, seed);
    for (std::size_t i = 1; i < scene.deck.particles.size(); ++i) q.push_back(scene.deck.particles[i].orientation);
    return q;
  };
  const auto askew = [&](unsigned long seed) {  // pieces whose centre is off the flat height
    const calib::RigScene scene = rig.build(d, spec, seed);
    int n = 0;
    for (std::size_t i = 1; i < scene.deck.particles.size(); ++i)
      n += std::abs(scene.deck.particles[i].position[2] - 0.004) > 1e-7 ? 1 : 0;
    return n;
  };
  REQUIRE(board(1).size() > 4);
  CHECK(board(1) == board(2));  // flat: one board
  CHECK(askew(1) == 0);
  spec.setup = {{"board_random_share", 0.5}};
  CHECK(board(1) == board(1));  // a seed lays its board again
  int differing = 0, total = 0;
  for (unsigned long seed = 1; seed <= 10; ++seed) {
    differing += board(seed) != board(seed + 1) ? 1 : 0;
    total += askew(seed);
  }
  CHECK(differing == 10);
  // Half of the pieces askew on average over the boards of 10 seeds (binomial, 4 SD).
  const double n = 10.0 * static_cast<double>(board(1).size());
  CHECK(std::abs(total - 0.5 * n) < 4.0 * std::sqrt(0.25 * n));
}

TEST_CASE("drop: measure takes the apex of a ballistic rebound between frames", "[rigs][drop]") {
  // A ball (radius 5 mm) falls from lowest point 0.3 m, bounces at t_i with speed e v and rises;
  // frames every 2 ms, the apex between two frames. measure() must find the apex to < 1 um.
  const calib::Rig& rig = calib::drop_rig();
  calib::RigScene scene;
  scene.context = {{"body", 0}, {"drop_height", 0.3}, {"board_z", 0.0}, {"gravity", 9.81}};
  refsolver::Trajectory tr;
  tr.shapes = {refsolver::BodyShape{0, 0, 1.0, 1.0, {{{0, 0, 0}, 0.005, 0.005}}}};
  const double g = 9.81, H = 0.3, e = 0.6, r = 0.005;
  const double ti = std::sqrt(2 * H / g), v = std::sqrt(2 * g * H);
  for (int k = 0; k * 0.002 < ti + 1.05 * e * v / g; ++k) {
    const double t = k * 0.002 + 0.0007;  // offset so that no frame hits the apex
    refsolver::Frame f;
    f.t = t;
    refsolver::BodySample b;
    b.id = 0;
    if (t < ti) {
      b.position = {0, 0, r + H - 0.5 * g * t * t};
      b.velocity = {0, 0, -g * t};
    } else {
      const double s = t - ti;
      b.position = {0, 0, r + e * v * s - 0.5 * g * s * s};
      b.velocity = {0, 0, e * v - g * s};
    }
    f.bodies = {b};
    tr.frames.push_back(f);
  }
  const calib::RepeatValue m = rig.measure(scene, tr);
  CHECK(m.value == Approx(e * e * H).margin(1e-6));
  CHECK(m.extras.at("restitution") == Approx(e).epsilon(1e-5));
  CHECK(m.extras.at("impact_speed") == Approx(v).epsilon(1e-9));
  // Cut just before the apex: the last frame's ballistic rise completes the height.
  while (tr.frames.back().bodies[0].velocity[2] < 0) tr.frames.pop_back();
  CHECK(rig.measure(scene, tr).value == Approx(e * e * H).margin(1e-6));
  // Cut half way up: still rising fast at the end is a failure, not a value.
  while (tr.frames.back().t > ti + 0.5 * e * v / g) tr.frames.pop_back();
  CHECK_THROWS_WITH(rig.measure(scene, tr), Catch::Contains("still rising"));
  // Cut before the impact: no rebound.
  while (tr.frames.back().t > ti) tr.frames.pop_back();
  CHECK_THROWS_WITH(rig.measure(scene, tr), Catch::Contains("no rebound"));
}

TEST_CASE("drop: a sphere on a plate rebounds to e^2 H", "[rigs][drop][slow]") {
  for (double e : {0.2, 0.5, 0.8}) {
    const io::Deck d = ball_deck(e);
    calib::TestSpec spec;
    spec.kind = "drop";
    spec.particle = "Ball";
    spec.surface = "Steel";
    const calib::Measurement m = calib::run_virtual_test(d, spec);
    INFO("e = " << e << ": " << m.text());
    REQUIRE(m.repeats_ok == 1);
    CHECK(m.value == Approx(e * e * 0.3).epsilon(0.02));
    CHECK(m.extras.at("restitution") == Approx(e).epsilon(0.01));
    CHECK(m.extras.at("impact_speed") == Approx(std::sqrt(2 * 9.81 * 0.3)).epsilon(0.005));
    // Stopped just after the apex: fall + rise = (1 + e) t_f, not the whole duration.
    const double tf = std::sqrt(2 * 0.3 / 9.81);
    CHECK(m.simulated_time < (1 + e) * tf + 0.003);
  }
}

TEST_CASE("drop: a non-default drop height", "[rigs][drop][slow]") {
  const io::Deck d = ball_deck(0.5);
  calib::TestSpec spec{"drop", "Ball", {}, "Steel", {{"drop_height", 0.1}}, ""};
  const calib::Measurement m = calib::run_virtual_test(d, spec);
  CHECK(m.value == Approx(0.25 * 0.1).epsilon(0.02));
}

TEST_CASE("drop: repeats give a spread and seeds reproduce", "[rigs][drop][slow]") {
  io::Deck d = ball_deck(0.5);
  d.particle_types.push_back(dumbbell());
  calib::TestSpec spec{"drop", "Dumbbell", {}, "Steel", {}, ""};
  calib::TestOptions o;
  o.repeats = 4;
  o.seed = 5;
  o.jobs = 2;
  const calib::Measurement a = calib::run_virtual_test(d, spec, o);
  REQUIRE(a.repeats_ok == 4);
  CHECK(a.std_dev > 0);
  CHECK(a.std_error == Approx(a.std_dev / 2));
  o.jobs = 1;
  const calib::Measurement b = calib::run_virtual_test(d, spec, o);
  for (int k = 0; k < 4; ++k) {
    CHECK(a.repeats[k].seed == 5u + k);
    CHECK(a.repeats[k].result.value == b.repeats[k].result.value);  // bitwise, any job count
  }
  o.seed = 6;  // repeats 0..2 of seed 6 are repeats 1..3 of seed 5
  o.repeats = 3;
  const calib::Measurement c = calib::run_virtual_test(d, spec, o);
  for (int k = 0; k < 3; ++k) CHECK(c.repeats[k].result.value == a.repeats[k + 1].result.value);
}

TEST_CASE("drop: an unstable run is a failed repeat, not an exception", "[rigs][drop]") {
  io::Deck d = ball_deck(0.5);
  d.simulation.time_step = {false, 2e-3};  // a fixed step far above the Rayleigh time
  calib::TestSpec spec{"drop", "Ball", {}, "Steel", {}, ""};
  calib::Measurement m;
  REQUIRE_NOTHROW(m = calib::run_virtual_test(d, spec));
  CHECK(m.repeats_ok == 0);
  CHECK(m.repeats_failed == 1);
  CHECK(std::isnan(m.value));
  CHECK(m.repeats[0].failure.find("unstable") != std::string::npos);
}

TEST_CASE("drop: Kung Pao chicken on PMMA", "[rigs][drop][slow][kungpao]") {
  const io::Deck d = io::read_deck_or_throw(std::string(DEMCAL_SOURCE_DIR) + "/samples/kung-pao/deck.xml");
  calib::TestSpec spec{"drop", "Chicken", {}, "PMMA", {}, ""};
  calib::TestOptions o;
  o.jobs = 1;
  o.repeats = 10;
  const auto t0 = std::chrono::steady_clock::now();
  const calib::Measurement m = calib::run_virtual_test(d, spec, o);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("drop Chicken on PMMA: %s  wall %.3f s for %d repeats on one core\n", m.text().c_str(), wall,
              o.repeats);
  REQUIRE(m.repeats_ok == 10);
  // Input e = 0.417 is the normal restitution of each sphere contact. A nine-sphere dice landing
  // on an edge or a corner turns part of the impact into spin and rebounds lower: every repeat
  // below the input (5 % slack), the mean well above nothing. (Seeds 1-10 give e = 0.14-0.38.)
  for (const auto& r : m.repeats) CHECK(r.result.extras.at("restitution") < 0.417 * 1.05);
  CHECK(m.extras.at("restitution") > 0.2);
  CHECK(m.std_dev > 0);
}
