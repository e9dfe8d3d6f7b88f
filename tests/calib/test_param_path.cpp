// Parameters by path: get/set on a deck built in code, errors that list what exists.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "demcal/calib/param_path.hpp"

using namespace demcal;

static io::Deck small_deck() {
  io::Deck d;
  d.name = "t";
  io::Material chicken{"Chicken", io::MaterialType::bulk, 0.45, 1.19e6, 1085};
  io::Material peanut{"Peanut", io::MaterialType::bulk, 0.362, 13.37e6, 748};
  io::Material pmma{"PMMA", io::MaterialType::equipment, 0.35, 1.1e9, 1190};
  d.materials = {chicken, peanut, pmma};
  d.interactions = {{"Chicken", "Chicken", 0.24, 0.758, 0.196},
                    {"Chicken", "Peanut", 0.27, 0.667, 0.247},
                    {"Peanut", "Peanut", 0.345, 0.673, 0.146},
                    {"Chicken", "PMMA", 0.417, 0.308, 0.042},
                    {"Peanut", "PMMA", 0.252, 0.448, 0.224}};
  io::Model hm{"hertz-mindlin"};
  io::Model jkr{"jkr"};
  jkr.pairs.push_back({"Chicken", "Chicken", {{"surface_energy", 0.88}}});
  io::Model rf{"rolling-friction", "type-c"};
  d.physics.particle_particle.models = {hm, jkr, rf};
  d.physics.particle_geometry.models = {hm, rf};
  io::ParticleType t;
  t.name = "Peanut";
  t.material = "Peanut";
  t.spheres = {{{0, 0, 0}, 0.003, 0.003}};
  d.particle_types = {t};
  return d;
}

TEST_CASE("parameter paths read and write every kind of field", "[params]") {
  auto d = small_deck();
  CHECK(calib::get_parameter(d, "interaction:PMMA:Chicken:static_friction") == 0.308);
  calib::set_parameter(d, "interaction:Chicken:PMMA:static_friction", 0.35);
  CHECK(d.interaction("Chicken", "PMMA")->static_friction == 0.35);

  CHECK(calib::get_parameter(d, "interaction:Peanut:Peanut:restitution") == 0.345);
  CHECK(calib::get_parameter(d, "material:Chicken:shear_modulus") == 1.19e6);
  // Young's modulus is derived: setting it changes G, keeping nu.
  calib::set_parameter(d, "material:Chicken:youngs_modulus", 3.45e6);
  CHECK(d.material("Chicken")->shear_modulus == Approx(3.45e6 / 2.9).epsilon(1e-12));

  CHECK(calib::get_parameter(d, "jkr:Chicken:Chicken:surface_energy") == 0.88);
  // No row yet: reads as zero, and setting adds the row.
  CHECK(calib::get_parameter(d, "jkr:Chicken:Peanut:surface_energy") == 0.0);
  calib::set_parameter(d, "jkr:Peanut:Chicken:surface_energy", 0.653);
  REQUIRE(d.physics.particle_particle.find("jkr")->pair("Chicken", "Peanut"));
  CHECK(calib::get_parameter(d, "jkr:Chicken:Peanut:surface_energy") == 0.653);

  CHECK(calib::get_parameter(d, "physics:particle-particle:rolling-friction:damping") == 0.3);
  calib::set_parameter(d, "physics:particle-particle:rolling-friction:damping", 0.5);
  CHECK(calib::get_parameter(d, "physics:particle-particle:rolling-friction:damping") == 0.5);

  calib::set_parameter(d, "particle-type:Peanut:size_std", 0.14);
  CHECK(d.particle_type("Peanut")->size.std == 0.14);
  calib::set_parameter(d, "simulation:time_step", 2e-5);
  CHECK_FALSE(d.simulation.time_step.is_fraction_of_rayleigh);
  CHECK(calib::get_parameter(d, "simulation:time_step") == 2e-5);
}

TEST_CASE("values with units on the command line", "[params]") {
  auto d = small_deck();
  calib::apply_assignment(d, "material:Chicken:shear_modulus=1.5 MPa");
  CHECK(d.material("Chicken")->shear_modulus == Approx(1.5e6));
  calib::apply_assignment(d, "jkr:Chicken:Chicken:surface_energy=500 mJ/m2");
  CHECK(calib::get_parameter(d, "jkr:Chicken:Chicken:surface_energy") == Approx(0.5));
  CHECK_THROWS_WITH(calib::apply_assignment(d, "material:Chicken:shear_modulus=3 mm"),
                    Catch::Contains("mm") && Catch::Contains("pressure"));
  CHECK_THROWS_AS(calib::apply_assignment(d, "interaction:Chicken:PMMA:static_friction"), calib::ParameterPathError);
}

TEST_CASE("unknown paths list what exists", "[params]") {
  auto d = small_deck();
  try {
    calib::get_parameter(d, "interaction:Chicken:Scallion:static_friction");
    FAIL("expected an error");
  } catch (const calib::ParameterPathError& e) {
    const std::string m = e.what();
    CHECK(m.find("Scallion") != std::string::npos);
    CHECK(m.find("interaction:Chicken:PMMA:static_friction") != std::string::npos);
    CHECK(m.find("jkr:Chicken:Peanut:surface_energy") != std::string::npos);
  }
  CHECK_THROWS_AS(calib::get_parameter(d, "interaction:Chicken:PMMA:stiffness"), calib::ParameterPathError);
  CHECK_THROWS_AS(calib::get_parameter(d, "jkr:Chicken:PMMA:surface_energy"), calib::ParameterPathError);  // no jkr in p-g
  CHECK_THROWS_AS(calib::get_parameter(d, "nonsense"), calib::ParameterPathError);
  CHECK_THROWS_AS(calib::get_parameter(d, "material::density"), calib::ParameterPathError);
}

TEST_CASE("out-of-range values are refused with the range", "[params]") {
  auto d = small_deck();
  CHECK_THROWS_WITH(calib::set_parameter(d, "interaction:Chicken:PMMA:restitution", 1.5), Catch::Contains("<= 1"));
  CHECK_THROWS(calib::set_parameter(d, "interaction:Chicken:PMMA:restitution", 0.0));
  CHECK_THROWS(calib::set_parameter(d, "interaction:Chicken:PMMA:static_friction", -0.1));
  CHECK_THROWS(calib::set_parameter(d, "material:Chicken:poisson", 0.5));
  CHECK_THROWS(calib::set_parameter(d, "jkr:Chicken:Chicken:surface_energy", std::nan("")));
  CHECK(d.interaction("Chicken", "PMMA")->restitution == 0.417);
}

TEST_CASE("list_parameters covers pairs that exist and pairs that could", "[params]") {
  const auto d = small_deck();
  const auto all = calib::list_parameters(d);
  auto has = [&](const std::string& p) { return std::find(all.begin(), all.end(), p) != all.end(); };
  CHECK(has("interaction:Chicken:PMMA:rolling_friction"));
  CHECK(has("jkr:Chicken:Peanut:surface_energy"));
  CHECK_FALSE(has("jkr:Chicken:PMMA:surface_energy"));
  CHECK_FALSE(has("jkr:PMMA:PMMA:surface_energy"));
  // Every listed path reads without error.
  for (const auto& p : all) CHECK_NOTHROW(calib::get_parameter(d, p));
}
