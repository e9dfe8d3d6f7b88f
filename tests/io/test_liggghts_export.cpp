// The LIGGGHTS writer: the script's content against the deck (atom types, E from G, per-pair
// matrices in type order, the contact chain and its warnings, templates, walls, run segments), and
// the JKR -> SJKR conversion against an independent minimisation of the SJKR force curve.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <regex>
#include <sstream>

#include "deck_builders.hpp"
#include "demcal/io/liggghts_export.hpp"

namespace {

using namespace demcal;

io::Deck two_material_deck() {
  io::Deck d;
  d.name = "export test";
  d.materials = {test::material("Food", io::MaterialType::bulk, 0.45, 1.19e6, 1085),
                 test::material("PMMA", io::MaterialType::equipment, 0.35, 1.1e9, 1190)};
  d.interactions = {test::interaction("Food", "Food", 0.24, 0.758, 0.196),
                    test::interaction("Food", "PMMA", 0.417, 0.308, 0.042),
                    test::interaction("PMMA", "PMMA", 0.6, 0.8, 0.01)};
  test::use_hertz_mindlin_standard_rolling(d);
  io::ParticleType ball;
  ball.name = "Ball";
  ball.material = "Food";
  ball.spheres = {test::sphere({0, 0, 0}, 0.005)};
  d.particle_types.push_back(ball);
  io::ExplicitParticle p;
  p.type = "Ball";
  p.position = {0, 0, 0.1};
  p.velocity = {0.5, 0, 0};
  d.particles.push_back(p);
  io::Geometry board;
  board.name = "board";
  board.material = "PMMA";
  d.geometries.push_back(board);
  d.simulation.time_step = {false, 1e-5};
  d.simulation.duration = 0.5;
  d.simulation.save_interval = 0.01;
  return d;
}

/// The line of `script` that starts with `prefix` ("" when none).
std::string line_with(const std::string& script, const std::string& prefix) {
  std::istringstream in(script);
  std::string l;
  while (std::getline(in, l))
    if (l.rfind(prefix, 0) == 0) return l;
  return "";
}

std::vector<double> numbers_after(const std::string& line, const std::string& key) {
  std::istringstream in(line.substr(line.find(key) + key.size()));
  std::vector<double> v;
  double x;
  while (in >> x) v.push_back(x);
  return v;
}

}  // namespace

TEST_CASE("LIGGGHTS export: types in deck order, E = 2 (1 + nu) G, pair matrices", "[io][liggghts]") {
  const io::LiggghtsExport ex = io::export_liggghts(two_material_deck());
  REQUIRE(ex.atom_types == std::vector<std::string>{"Food", "PMMA"});
  const std::string& s = ex.files.at(ex.main_file);
  const auto e = numbers_after(line_with(s, "fix m_E "), "peratomtype");
  REQUIRE(e.size() == 2);
  CHECK(e[0] == Approx(2 * 1.45 * 1.19e6).epsilon(1e-15));  // 3.451 MPa, the paper's 3.45
  CHECK(e[1] == Approx(2 * 1.35 * 1.1e9).epsilon(1e-15));
  CHECK(numbers_after(line_with(s, "fix m_nu "), "peratomtype") == std::vector<double>{0.45, 0.35});
  // peratomtypepair N, then row-major: (1,1) (1,2) (2,1) (2,2).
  CHECK(numbers_after(line_with(s, "fix m_coefficientRestitution "), "peratomtypepair") ==
        std::vector<double>{2, 0.24, 0.417, 0.417, 0.6});
  CHECK(numbers_after(line_with(s, "fix m_coefficientFriction "), "peratomtypepair") ==
        std::vector<double>{2, 0.758, 0.308, 0.308, 0.8});
  CHECK(numbers_after(line_with(s, "fix m_coefficientRollingFriction "), "peratomtypepair") ==
        std::vector<double>{2, 0.196, 0.042, 0.042, 0.01});
  // 3.45 MPa is below LIGGGHTS' 5 MPa and 2.97 GPa above its 1 GPa: both switches.
  CHECK(line_with(s, "soft_particles yes").size() > 0);
  CHECK(line_with(s, "hard_particles yes").size() > 0);
  CHECK(line_with(s, "pair_style gran") == "pair_style gran model hertz tangential history rolling_friction cdt torsionTorque on");
  // The level board is an exact primitive wall of type 2 (PMMA) at z = 0.
  CHECK(line_with(s, "fix wall1 ") ==
        "fix wall1 all wall/gran model hertz tangential history rolling_friction cdt primitive type 2 zplane 0 "
        "torsionTorque on");
  // Standard rolling friction has no twin: a warning, also a comment in the script.
  REQUIRE(ex.warnings.size() == 2);  // one per chain
  CHECK(ex.warnings[0].find("no LIGGGHTS twin") != std::string::npos);
  CHECK(s.find("# WARNING: particle-particle: EDEM standard rolling friction") != std::string::npos);
  // The explicit sphere: created exactly, mass kept by the density, velocity set.
  CHECK(line_with(s, "create_atoms 1 single") == "create_atoms 1 single 0 0 0.10000000000000001 units box");
  const std::string set = line_with(s, "set atom 1 ");
  CHECK(set.find("diameter 0.01 density ") != std::string::npos);
  CHECK(set.find(" vx 0.5 vy 0 vz 0 omegax 0 omegay 0 omegaz 0") != std::string::npos);
  CHECK(numbers_after(set, "density ").front() == Approx(1085).epsilon(1e-14));
  CHECK(ex.time_step == 1e-5);
  CHECK(ex.steps == 50000);
  CHECK(ex.dump_every == 1000);
  CHECK(line_with(s, "run ") == "run 50000  # t = 0 .. 0.5 s");
  REQUIRE(ex.explicit_atoms.size() == 1);
  CHECK(ex.explicit_atoms[0][0] == 0);
  CHECK(ex.body_dump.empty());
}

TEST_CASE("LIGGGHTS export: JKR becomes SJKR with EDEM's pull-off force", "[io][liggghts]") {
  io::Deck d = two_material_deck();
  io::Model jkr;
  jkr.name = "jkr";
  io::ModelPair row;
  row.a = row.b = "Food";
  row.values["surface_energy"] = 0.88;
  jkr.pairs.push_back(row);
  d.physics.particle_particle.models.insert(d.physics.particle_particle.models.begin() + 1, jkr);
  const io::LiggghtsExport ex = io::export_liggghts(d);
  const std::string& s = ex.files.at(ex.main_file);
  CHECK(line_with(s, "pair_style gran") ==
        "pair_style gran model hertz tangential history cohesion sjkr rolling_friction cdt torsionTorque on");
  // Walls have no JKR in this deck: no cohesion there.
  CHECK(line_with(s, "fix wall1 ").find("sjkr") == std::string::npos);
  const auto k = numbers_after(line_with(s, "fix m_cohesionEnergyDensity "), "peratomtypepair");
  REQUIRE(k.size() == 5);
  CHECK(k[2] == 0.0);
  CHECK(k[3] == 0.0);
  // Independent check: minimise F(d) = 4/3 E* sqrt(R*) d^1.5 - k 2 pi R* d on a fine grid; its
  // tensile extreme must equal 3/2 pi gamma R* (EDEM's pull-off), R* = 2.5 mm for two 5 mm spheres.
  const double nu = 0.45, E = 2 * 1.45 * 1.19e6;
  const double e_star = 1.0 / (2 * (1 - nu * nu) / E), r_star = 0.0025, gamma = 0.88;
  double f_min = 0.0;
  for (int i = 1; i <= 200000; ++i) {
    const double delta = 1e-9 * i;  // up to 0.2 mm
    f_min = std::min(f_min, 4.0 / 3.0 * e_star * std::sqrt(r_star) * std::pow(delta, 1.5) -
                                k[1] * 2 * std::numbers::pi * r_star * delta);
  }
  CHECK(-f_min == Approx(1.5 * std::numbers::pi * gamma * r_star).epsilon(1e-4));
  CHECK(io::sjkr_pull_off(k[1], e_star, r_star) == Approx(1.5 * std::numbers::pi * gamma * r_star).epsilon(1e-12));
  CHECK(ex.warnings.size() == 3);
}

TEST_CASE("LIGGGHTS export: multi-sphere template, tilted moving plane as an STL mesh", "[io][liggghts]") {
  io::Deck d = two_material_deck();
  io::ParticleType pair;
  pair.name = "Pair";
  pair.material = "Food";
  pair.spheres = {test::sphere({-0.003, 0, 0}, 0.004), test::sphere({0.003, 0, 0}, 0.004)};
  d.particle_types.push_back(pair);
  io::ExplicitParticle p;
  p.type = "Pair";
  p.position = {0.02, 0, 0.05};
  d.particles.push_back(p);
  io::Geometry ramp;
  ramp.name = "ramp";
  ramp.material = "PMMA";
  ramp.normal = {std::sin(0.3), 0, std::cos(0.3)};
  io::Kinematic k;
  k.kind = io::Kinematic::Kind::rotation;
  k.axis = {0, -1, 0};
  k.angular_velocity = 0.1;
  k.start = 0.2;
  ramp.kinematics.push_back(k);
  d.geometries.push_back(ramp);
  const io::LiggghtsExport ex = io::export_liggghts(d);
  const std::string& s = ex.files.at(ex.main_file);
  const std::string t = line_with(s, "fix pt2 all particletemplate/multisphere");
  REQUIRE(!t.empty());
  CHECK(t.find("nspheres 2") != std::string::npos);
  CHECK(t.find("spheres -0.0030000000000000001 0 0 0.0040000000000000001 0.0030000000000000001 0 0 0.0040000000000000001") !=
        std::string::npos);
  CHECK(line_with(s, "fix ms all multisphere").size() > 0);
  REQUIRE(ex.explicit_bodies.size() == 1);
  CHECK(ex.explicit_bodies[0][0] == 1);  // demcal id 1: the second explicit particle
  CHECK(ex.files.count("geometry_2.stl") == 1);
  CHECK(line_with(s, "fix geom2 all mesh/surface file geometry_2.stl type 2").size() > 0);
  // The rotation starts at 0.2 s: two run segments, the move/mesh fix defined between them.
  CHECK(line_with(s, "run 20000") == "run 20000  # t = 0 .. 0.20000000000000001 s");
  CHECK(line_with(s, "run 30000") == "run 30000  # t = 0.20000000000000001 .. 0.5 s");
  const std::string mv = line_with(s, "fix mv2_1 all move/mesh mesh geom2 rotate origin 0 0 0 axis 0 -1 0 period ");
  REQUIRE(!mv.empty());
  CHECK(std::stod(mv.substr(mv.find("period ") + 7)) == Approx(2 * std::numbers::pi / 0.1));
  CHECK(s.find("run 20000") < s.find("fix mv2_1"));
  CHECK(s.find("fix mv2_1") < s.find("run 30000"));
}

TEST_CASE("LIGGGHTS export: a scene without the first material still starts its types at 1", "[io][liggghts]") {
  // LIGGGHTS refuses to run ("Atom types must start from 1") unless something in use has type 1:
  // a PMMA-only scene of a deck whose first material is Food gets an unused type-1 distribution.
  io::Deck d = two_material_deck();
  const std::string with_food = io::export_liggghts(d).files.at("main.in");
  CHECK(with_food.find("pt_type1") == std::string::npos);  // the Food ball is type 1
  d.materials.push_back(test::material("Pea", io::MaterialType::bulk, 0.3, 1e7, 1000));
  d.interactions.push_back(test::interaction("Pea", "Pea", 0.5, 0.5, 0.1));
  d.interactions.push_back(test::interaction("Pea", "PMMA", 0.5, 0.5, 0.1));
  d.interactions.push_back(test::interaction("Pea", "Food", 0.5, 0.5, 0.1));
  io::ParticleType pea;
  pea.name = "PeaBall";
  pea.material = "Pea";
  pea.spheres = {test::sphere({0, 0, 0}, 0.004)};
  d.particle_types.push_back(pea);
  d.particles[0].type = "PeaBall";
  const io::LiggghtsExport ex = io::export_liggghts(d);
  const std::string& s = ex.files.at(ex.main_file);
  CHECK(line_with(s, "create_atoms 3 single").size() > 0);
  const std::string t = line_with(s, "fix pt_type1 all particletemplate/sphere");
  REQUIRE(!t.empty());
  CHECK(t.find(" atom_type 1 ") != std::string::npos);
  CHECK(line_with(s, "fix pd_type1 all particledistribution/discrete/numberbased").find(" 1 pt_type1 1.0") !=
        std::string::npos);
  CHECK(s.find("insert/pack") == std::string::npos);  // nothing inserts from it
}
