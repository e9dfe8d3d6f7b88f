// The repose rig: the scene it builds (plate, funnel, fill inside the funnel, lift), and a small
// quick pile run through run_virtual_test, measured, and repeated for determinism.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "demcal/calib/virtual_test.hpp"
#include "refsolver/engine_decks.hpp"
#include "rigs/rig_list.hpp"
#include "rigs/scene_util.hpp"

namespace {

using namespace demcal;
namespace ru = demcal::calib::rig_util;

constexpr double kPi = 3.14159265358979323846;

/// Beads of radius 4 mm (G = 1 MPa, soft so the step is large: 86 us) and 3 mm, a "Steel" funnel
/// and a "PMMA" plate; friction 0.5 and standard rolling friction 0.3 everywhere, so the beads
/// heap rather than spread into a single layer.
io::Deck bead_deck() {
  io::Deck d = test::engine_deck(1e6, 0.3, 1000.0, 0.3, 0.5);
  io::Material pmma;
  pmma.name = "PMMA";
  pmma.type = io::MaterialType::equipment;
  pmma.shear_modulus = 1.1e9;
  pmma.poisson = 0.35;
  pmma.density = 1190;
  d.materials.push_back(pmma);
  for (const char* other : {"Bulk", "Steel", "PMMA"}) {
    io::Interaction in;
    in.a = "PMMA";
    in.b = other;
    in.restitution = 0.3;
    in.static_friction = 0.5;
    d.interactions.push_back(in);
  }
  for (auto& in : d.interactions) in.rolling_friction = 0.3;
  io::Model rolling;
  rolling.name = "rolling-friction";
  rolling.type = "standard";
  d.physics.particle_particle.models.push_back(rolling);
  d.physics.particle_geometry.models.push_back(rolling);
  test::add_sphere_type(d, "Bead", 0.004);
  test::add_sphere_type(d, "SmallBead", 0.003);
  return d;
}

calib::TestSpec quick_spec() {
  calib::TestSpec spec;
  spec.kind = "repose";
  spec.particle = "Bead";
  spec.surface = "PMMA";
  // A funnel sized for 75 beads (the default one, for 250 g of food, would spread them flat).
  spec.setup = {{"mass", 0.02},
                {"lift_speed", 0.05},
                {"settle_time", 0.2},
                {"funnel_top_diameter", 0.08},
                {"funnel_outlet_diameter", 0.03}};
  return spec;
}

/// quick_spec with an outlet of 6 bead diameters: through the 30 mm one (3.75 diameters) 61 of
/// the 75 beads arch and rise with the funnel, and only 14 reach the plate.
calib::TestSpec flowing_spec() {
  calib::TestSpec spec = quick_spec();
  spec.setup["funnel_outlet_diameter"] = 0.05;
  return spec;
}

const io::Geometry* find_geometry(const io::Deck& d, const std::string& name) {
  for (const auto& g : d.geometries)
    if (g.name == name) return &g;
  return nullptr;
}

double bead_mass(double r, double scale) { return 1000.0 * 4.0 / 3.0 * kPi * std::pow(r * scale, 3); }

/// One pile of seed 5, with the scene's duration cap and piece count.
struct PileRun {
  calib::Measurement m;
  double cap = 0.0;
  double pieces = 0.0;
};
PileRun run_pile(const io::Deck& deck, const calib::TestSpec& spec) {
  const calib::RigScene scene = calib::find_rig("repose")->build(deck, spec, 5);
  calib::TestOptions options;
  options.seed = 5;
  options.jobs = 1;
  return {calib::run_virtual_test(deck, spec, options), scene.options.duration,
          static_cast<double>(scene.deck.particles.size())};
}

}  // namespace

TEST_CASE("repose rig: plate, funnel on the plate, fill inside the funnel, lift", "[rigs][repose]") {
  const io::Deck deck = bead_deck();
  const calib::Rig* rig = calib::find_rig("repose");
  REQUIRE(rig != nullptr);
  const calib::TestSpec spec = quick_spec();
  const calib::RigScene scene = rig->build(deck, spec, 3);

  const io::Geometry* plate = find_geometry(scene.deck, "plate");
  REQUIRE(plate != nullptr);
  CHECK(plate->kind == io::Geometry::Kind::plane);
  CHECK(plate->material == "PMMA");
  CHECK(plate->point[2] == 0.0);

  const io::Geometry* funnel = find_geometry(scene.deck, "funnel");
  REQUIRE(funnel != nullptr);
  CHECK(funnel->kind == io::Geometry::Kind::mesh);
  CHECK(funnel->material == "Steel");  // the equipment material named like steel
  REQUIRE(funnel->kinematics.size() == 1);
  CHECK(funnel->kinematics[0].kind == io::Kinematic::Kind::translation);
  CHECK(funnel->kinematics[0].velocity[2] == 0.05);
  CHECK(funnel->kinematics[0].start == 0.2);
  double z_min = INFINITY, r_top = 0.0, z_top = -INFINITY;
  for (const auto& v : funnel->mesh.vertices) {
    z_min = std::min(z_min, v[2]);
    z_top = std::max(z_top, v[2]);
  }
  for (const auto& v : funnel->mesh.vertices)
    if (v[2] == z_top) r_top = std::max(r_top, std::hypot(v[0], v[1]));
  CHECK(z_min == Approx(0.0).margin(1e-12));  // the outlet stands on the plate
  CHECK(r_top == Approx(0.04).epsilon(1e-9));

  // Every bead wholly inside the funnel (its radius at the bead's lowest height, defaults: outlet
  // 30 mm, top 80 mm, default spout 10 mm and cone 50 mm) and above the plate, without overlaps;
  // the mass placed is the mass asked to within one bead.
  const double cone = scene.context.at("funnel_cone_height");
  auto funnel_radius = [&](double z) {
    return z <= 0.01 ? 0.015 : 0.015 + (0.04 - 0.015) * std::min(1.0, (z - 0.01) / cone);
  };
  double mass = 0.0;
  const auto& ps = scene.deck.particles;
  REQUIRE(ps.size() > 10);
  for (std::size_t i = 0; i < ps.size(); ++i) {
    const auto& p = ps[i];
    CHECK(p.type == "Bead");
    const double r = 0.004 * p.scale;
    CHECK(p.position[2] - r > 0.0);
    CHECK(p.position[2] + r < z_top);
    CHECK(std::hypot(p.position[0], p.position[1]) + r < funnel_radius(p.position[2] - r));
    for (std::size_t j = 0; j < i; ++j)
      CHECK(ru::norm(ru::sub(p.position, ps[j].position)) > r + 0.004 * ps[j].scale);
    mass += bead_mass(0.004, p.scale);
  }
  CHECK(mass >= 0.02);
  CHECK(mass < 0.02 + bead_mass(0.004, 1.0) * 1.001);
  CHECK(scene.context.at("mass") == Approx(mass).epsilon(1e-9));
  CHECK(scene.context.at("hopper_height") == 0.0);  // 20 g fit in the cone (97 mL)
  CHECK(find_geometry(scene.deck, "hopper") == nullptr);
  CHECK(scene.stop != nullptr);
  CHECK(scene.options.duration > 0.2);

  // Same seed, same scene; another seed, other orientations.
  const calib::RigScene again = rig->build(deck, spec, 3);
  CHECK(again.deck == scene.deck);
  const calib::RigScene other = rig->build(deck, spec, 4);
  CHECK(!(other.deck.particles == scene.deck.particles));
  // Beads of one fixed size draw nothing from their orientation: the seed stirs them instead,
  // with a start velocity of up to 1 % of sqrt(g r) per axis, so every seed makes another pile.
  REQUIRE(other.deck.particles.size() == ps.size());
  double fastest = 0.0;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    CHECK(other.deck.particles[i].position == ps[i].position);
    for (int a = 0; a < 3; ++a) fastest = std::max(fastest, std::abs(other.deck.particles[i].velocity[a]));
  }
  CHECK(fastest > 0.0);
  CHECK(fastest <= 0.01 * std::sqrt(9.81 * 0.004));
}

TEST_CASE("repose rig: a fill too large for the cone gets a hopper lifted with the funnel",
          "[rigs][repose]") {
  calib::TestSpec spec = quick_spec();
  spec.setup["mass"] = 0.1;  // 373 beads
  const calib::RigScene scene = calib::find_rig("repose")->build(bead_deck(), spec, 1);
  const io::Geometry* hopper = find_geometry(scene.deck, "hopper");
  const io::Geometry* funnel = find_geometry(scene.deck, "funnel");
  REQUIRE(hopper != nullptr);
  CHECK(hopper->kind == io::Geometry::Kind::cylinder);
  CHECK(hopper->radius == Approx(0.04));
  CHECK(hopper->base[2] == Approx(0.06));  // on the cone's top: spout 10 mm + cone 50 mm
  CHECK(hopper->height == scene.context.at("hopper_height"));
  CHECK(hopper->kinematics == funnel->kinematics);
  double top = 0.0;
  for (const auto& p : scene.deck.particles) {
    top = std::max(top, p.position[2] + 0.004 * p.scale);
    if (p.position[2] > 0.06 + 0.004) CHECK(std::hypot(p.position[0], p.position[1]) + 0.004 < 0.04);
  }
  CHECK(top > 0.06);
  CHECK(top < 0.06 + hopper->height);
}

TEST_CASE("repose rig: a blend is placed by mass fractions", "[rigs][repose]") {
  const io::Deck deck = bead_deck();
  calib::TestSpec spec = quick_spec();
  spec.particle.clear();
  spec.blend = {{"Bead", 0.6}, {"SmallBead", 0.4}};
  spec.setup["mass"] = 0.05;
  const calib::RigScene scene = calib::find_rig("repose")->build(deck, spec, 1);
  double big = 0.0, small = 0.0;
  for (const auto& p : scene.deck.particles)
    (p.type == "Bead" ? big : small) += bead_mass(p.type == "Bead" ? 0.004 : 0.003, p.scale);
  CHECK(big + small >= 0.05);
  // Each component within one piece of its share of what was placed.
  CHECK(std::abs(big - 0.6 * (big + small)) < bead_mass(0.004, 1.0));
  CHECK(std::abs(small - 0.4 * (big + small)) < bead_mass(0.004, 1.0));
  CHECK(scene.context.at("mass:Bead") == Approx(big).epsilon(1e-9));

  spec.particle = "Bead";  // both a particle and a blend
  CHECK_THROWS_AS(calib::find_rig("repose")->build(deck, spec, 1), std::invalid_argument);
  spec.particle.clear();
  spec.blend.clear();
  CHECK_THROWS_AS(calib::find_rig("repose")->build(deck, spec, 1), std::invalid_argument);
}

TEST_CASE("repose rig: without a steel material the funnel takes another equipment material",
          "[rigs][repose]") {
  io::Deck deck = bead_deck();
  for (auto& m : deck.materials)
    if (m.name == "Steel") m.name = "Alu";
  for (auto& in : deck.interactions) {
    if (in.a == "Steel") in.a = "Alu";
    if (in.b == "Steel") in.b = "Alu";
  }
  const calib::RigScene scene = calib::find_rig("repose")->build(deck, quick_spec(), 1);
  CHECK(find_geometry(scene.deck, "funnel")->material == "Alu");
}

TEST_CASE("repose rig: a quick pile forms, is measured, and repeats bit for bit", "[rigs][repose]") {
  const io::Deck deck = bead_deck();
  const calib::TestSpec spec = flowing_spec();
  calib::TestOptions options;
  options.seed = 5;
  options.jobs = 1;
  const calib::Measurement m = calib::run_virtual_test(deck, spec, options);
  REQUIRE(m.repeats.size() == 1);
  INFO(m.repeats[0].failure);
  REQUIRE(m.repeats_ok == 1);
  const auto& r = m.repeats[0].result;
  CHECK(m.quantity == "angle of repose");
  CHECK(m.display_unit == "deg");
  CHECK(m.display_value() > 10.0);
  CHECK(m.display_value() < 60.0);
  CHECK(r.extras.at("left_angle") > 10.0 * kPi / 180);
  CHECK(r.extras.at("right_angle") > 10.0 * kPi / 180);
  CHECK(r.extras.at("left_angle") < 60.0 * kPi / 180);
  CHECK(r.extras.at("right_angle") < 60.0 * kPi / 180);
  CHECK(r.value == Approx(0.5 * (r.extras.at("left_angle") + r.extras.at("right_angle"))));
  CHECK(r.extras.at("carried_pieces") == 0.0);  // the whole fill left the funnel: a pile of the fill
  // The profile has both flanks and reaches the pile's height.
  const auto& pr = r.series.at("profile_r");
  const auto& ph = r.series.at("profile_h");
  REQUIRE(pr.size() == ph.size());
  REQUIRE(pr.size() > 10);
  CHECK(pr.front() < 0.0);
  CHECK(pr.back() > 0.0);
  CHECK(*std::max_element(ph.begin(), ph.end()) == Approx(r.extras.at("height")));
  CHECK(r.extras.at("height") > 0.008);  // more than one bead layer
  // Every view's profile (view_count 16 by default): the first is profile_r/h, the others _2 .. _16.
  for (int view = 2; view <= 16; ++view) {
    const auto& hv = r.series.at("profile_h_" + std::to_string(view));
    CHECK(hv.size() == r.series.at("profile_r_" + std::to_string(view)).size());
    CHECK(*std::max_element(hv.begin(), hv.end()) <= r.extras.at("height") + 0.008);
  }
  CHECK(r.series.count("profile_h_17") == 0);
  // The funnel was lifted and cleared the pile before the run stopped.
  CHECK(r.extras.at("settled_time") > 0.2);
  CHECK(m.repeats[0].simulated_time < m.spec.setup.at("settle_time") + 10.0);

  const calib::Measurement again = calib::run_virtual_test(deck, spec, options);
  REQUIRE(again.repeats_ok == 1);
  CHECK(again.repeats[0].result.value == r.value);
  CHECK(again.repeats[0].result.series.at("profile_h") == ph);
  CHECK(again.repeats[0].steps == m.repeats[0].steps);
}

TEST_CASE("repose rig: pieces that cling to the funnel ride with it and the run stops at rest",
          "[rigs][repose]") {
  // Beads stuck to the steel funnel by JKR (pull-off 1.5 pi w R = 0.019 N, 7 times a bead's weight)
  // rise with it and never reach the plate. The run stops once the rest of the pile is at rest,
  // not at the duration cap (which waits 2 s more after the outlet clears the fill's top).
  io::Deck deck = bead_deck();
  io::Model jkr{"jkr", "", {}, {}, {}};
  jkr.pairs.push_back(io::ModelPair{"Bulk", "Steel", {{"surface_energy", 1.0}}, {}});
  deck.physics.particle_geometry.models.push_back(jkr);
  const calib::TestSpec spec = flowing_spec();  // the 50 mm outlet: no arch, only the clinging beads stay
  const PileRun run = run_pile(deck, spec);
  const calib::Measurement& m = run.m;
  REQUIRE(m.repeats_ok == 1);
  const auto& r = m.repeats[0].result;
  CHECK(r.extras.at("carried_pieces") > 0.0);
  CHECK(r.extras.at("carried_pieces") < 0.5 * run.pieces);  // more would be a plug (a failure)
  CHECK(m.repeats[0].simulated_time < run.cap - 1.0);
  // The pieces left on the plate make a pile that is measured as any other.
  CHECK(r.extras.at("height") > 0.004);
  CHECK(m.display_value() > 5.0);
  CHECK(m.display_value() < 60.0);
}

TEST_CASE("repose rig: a plug above a pile that never rests ends 1 s after it cleared the pile, a failure",
          "[rigs][repose]") {
  // Through the 30 mm outlet 61 of the 75 beads arch and rise with the funnel (quick_spec). With no
  // rolling friction on the plate the beads that reached it roll on and the pile is never at rest,
  // as under a plug that drips: without the plug rule the run waits for the duration cap.
  io::Deck deck = bead_deck();
  for (auto& in : deck.interactions)
    if ((in.a == "PMMA") != (in.b == "PMMA")) in.rolling_friction = 0.0;
  const calib::TestSpec spec = quick_spec();
  const PileRun run = run_pile(deck, spec);
  const calib::Measurement& m = run.m;
  REQUIRE(m.repeats.size() == 1);
  const auto& rep = m.repeats[0];
  INFO(rep.failure << " at t = " << rep.simulated_time << " s, cap " << run.cap << " s");
  // More than half the fill in the funnel: the 14 beads on the plate are not the fill's pile.
  CHECK(!rep.ok);
  CHECK_THAT(rep.failure, Catch::Contains("a plug: 61 of the 75 pieces stay in the funnel"));
  // The run ends 1 s after the arch cleared the beads at rest (1.72 s), well before the cap
  // (3.33 s), which it reaches without the rule.
  CHECK(rep.simulated_time < run.cap - 1.0);
}

TEST_CASE("repose rig: a fill that sticks in the funnel as a plug is a failure that says so", "[rigs][repose]") {
  // 5 J/m2 between the beads and with the funnel: the whole fill rises with the funnel. The lift
  // is at constant speed, so at rest in the funnel the plug stays there; the run stops soon after
  // the lift starts (0.2 s) instead of at the cap, and the repeat fails naming the plug.
  io::Deck deck = bead_deck();
  io::Model jkr{"jkr", "", {}, {}, {}};
  jkr.pairs.push_back(io::ModelPair{"Bulk", "Steel", {{"surface_energy", 5.0}}, {}});
  jkr.pairs.push_back(io::ModelPair{"Bulk", "Bulk", {{"surface_energy", 5.0}}, {}});
  deck.physics.particle_geometry.models.push_back(jkr);
  deck.physics.particle_particle.models.push_back(jkr);
  calib::TestOptions options;
  options.seed = 5;
  options.jobs = 1;
  const calib::Measurement m = calib::run_virtual_test(deck, quick_spec(), options);
  REQUIRE(m.repeats.size() == 1);
  CHECK(m.repeats_ok == 0);
  CHECK_THAT(m.repeats[0].failure, Catch::Contains("stick in the funnel"));
  CHECK(m.repeats[0].simulated_time < 0.2 + 0.5);
}
