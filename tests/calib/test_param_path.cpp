// Parameters by path: get/set on a deck built in code, errors that list what exists.
#include <catch2/catch.hpp>

#include "deck_builders.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>

#include <fmt/format.h>

#include "demcal/calib/param_path.hpp"

using namespace demcal;

static io::Deck small_deck() {
  io::Deck d;
  d.name = "t";
  d.materials = {test::material("Chicken", io::MaterialType::bulk, 0.45, 1.19e6, 1085),
                 test::material("Peanut", io::MaterialType::bulk, 0.362, 13.37e6, 748),
                 test::material("PMMA", io::MaterialType::equipment, 0.35, 1.1e9, 1190)};
  d.interactions = {test::interaction("Chicken", "Chicken", 0.24, 0.758, 0.196),
                    test::interaction("Chicken", "Peanut", 0.27, 0.667, 0.247),
                    test::interaction("Peanut", "Peanut", 0.345, 0.673, 0.146),
                    test::interaction("Chicken", "PMMA", 0.417, 0.308, 0.042),
                    test::interaction("Peanut", "PMMA", 0.252, 0.448, 0.224)};
  io::Model hm;
  hm.name = "hertz-mindlin";
  io::Model jkr;
  jkr.name = "jkr";
  io::ModelPair cc;
  cc.a = cc.b = "Chicken";
  cc.values = {{"surface_energy", 0.88}};
  jkr.pairs.push_back(cc);
  io::Model rf;
  rf.name = "rolling-friction";
  rf.type = "type-c";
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
    INFO(m);
    CHECK(m.find("Scallion") != std::string::npos);
    // The five nearest of the deck's paths, nearest first, not all of them.
    const auto n = calib::list_parameters(d).size();
    CHECK(m.find(fmt::format("the nearest of this deck's {} parameters (every one: demcal check DECK --parameters):", n)) !=
          std::string::npos);
    CHECK(m.find(":\n  interaction:Chicken:Chicken:static_friction\n  interaction:Chicken:Peanut:static_friction\n") !=
          std::string::npos);
    CHECK(m.find("interaction:Chicken:PMMA:static_friction") != std::string::npos);
    CHECK(std::count(m.begin(), m.end(), '\n') == 5);
    CHECK(m.find("jkr:Chicken:Peanut:surface_energy") == std::string::npos);
  }
  // Letters are compared without case: a Pmma typo finds PMMA's first.
  try {
    calib::get_parameter(d, "interaction:Chicken:Pmma:restitution");
    FAIL("expected an error");
  } catch (const calib::ParameterPathError& e) {
    CHECK(std::string(e.what()).find(":\n  interaction:Chicken:PMMA:restitution\n") != std::string::npos);
  }
  CHECK_THROWS_AS(calib::get_parameter(d, "interaction:Chicken:PMMA:stiffness"), calib::ParameterPathError);
  // No jkr in p-g: it reads as the base (0), and setting it would add jkr there (below).
  CHECK(calib::get_parameter(d, "jkr:Chicken:PMMA:surface_energy") == 0.0);
  // The base models are not added by path: their presence alone would change the physics.
  CHECK_THROWS_AS(calib::get_parameter(d, "physics:particle-geometry:hertz-mindlin:x"), calib::ParameterPathError);
  d.physics.particle_geometry.models.resize(1);  // hertz-mindlin only
  CHECK_THROWS_WITH(calib::get_parameter(d, "physics:particle-geometry:rolling-friction:damping"),
                    Catch::Contains("the particle-geometry chain has no model 'rolling-friction'"));
  CHECK_THROWS_WITH(calib::get_parameter(d, "physics:wall:air-drag:viscosity"),
                    Catch::Contains("particle-particle, particle-geometry or body-forces"));
  // A model in the wrong kind of chain is not addable either.
  CHECK_THROWS_AS(calib::get_parameter(d, "physics:body-forces:squeeze-film:min_gap"), calib::ParameterPathError);
  CHECK_THROWS_AS(calib::get_parameter(d, "physics:particle-particle:air-drag:viscosity"), calib::ParameterPathError);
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
  CHECK(has("jkr:Chicken:PMMA:surface_energy"));  // p-g has no jkr, but a path can add it
  CHECK_FALSE(has("jkr:PMMA:PMMA:surface_energy"));
  // The diagnosis' models, absent from the deck, with their paths.
  CHECK(has("squeeze-film:Chicken:Peanut:viscosity"));
  CHECK(has("squeeze-film:Chicken:PMMA:film_thickness"));
  CHECK(has("physics:particle-geometry:squeeze-film:min_gap"));
  CHECK(has("physics:body-forces:air-drag:fluid_density"));
  CHECK(has("physics:body-forces:air-drag:viscosity"));
  CHECK(has("physics:body-forces:air-drag:drag_scale"));
  CHECK_FALSE(has("physics:particle-particle:air-drag:fluid_density"));
  CHECK_FALSE(has("physics:body-forces:squeeze-film:min_gap"));
  // A model present in the chain is listed once (not again as addable).
  CHECK(std::count(all.begin(), all.end(), "physics:particle-geometry:rolling-friction:damping") == 1);
  CHECK(std::count(all.begin(), all.end(), "jkr:Chicken:Chicken:surface_energy") == 1);
  // Every listed path reads without error.
  for (const auto& p : all) CHECK_NOTHROW(calib::get_parameter(d, p));
}

TEST_CASE("paths switch the diagnosis' effects on: absent models are added by the value set", "[params]") {
  auto d = small_deck();
  // squeeze-film is absent: it reads as the base (no film; default thickness).
  CHECK(calib::get_parameter(d, "squeeze-film:Chicken:Chicken:viscosity") == 0.0);
  CHECK(calib::get_parameter(d, "squeeze-film:Chicken:Chicken:film_thickness") == 2e-4);
  CHECK(calib::get_parameter(d, "physics:particle-particle:squeeze-film:min_gap") == 1e-6);
  CHECK(calib::parameter_dimension(d, "squeeze-film:Chicken:Chicken:viscosity") == io::Dimension::viscosity);
  CHECK_FALSE(d.physics.particle_particle.find("squeeze-film"));  // reading adds nothing

  calib::set_parameter_text(d, "squeeze-film:Chicken:Chicken:viscosity", "50 mPa s");
  const io::Model* film = d.physics.particle_particle.find("squeeze-film");
  REQUIRE(film);
  CHECK(d.physics.particle_particle.models.back().name == "squeeze-film");  // appended
  REQUIRE(film->pair("Chicken", "Chicken"));
  // The optional thickness is left out of the new row: the model-wide / default value applies.
  CHECK(film->pair("Chicken", "Chicken")->values == std::map<std::string, double>{{"viscosity", 0.05}});
  CHECK(calib::get_parameter(d, "squeeze-film:Chicken:Chicken:viscosity") == 0.05);
  calib::set_parameter(d, "physics:particle-particle:squeeze-film:film_thickness", 3e-4);
  CHECK(calib::get_parameter(d, "squeeze-film:Chicken:Chicken:film_thickness") == 3e-4);
  calib::set_parameter(d, "squeeze-film:Chicken:Chicken:film_thickness", 1e-4);
  CHECK(calib::get_parameter(d, "squeeze-film:Chicken:Chicken:film_thickness") == 1e-4);
  CHECK(calib::get_parameter(d, "squeeze-film:Chicken:Peanut:film_thickness") == 3e-4);
  CHECK(d.physics.particle_particle.models.size() == 4);  // added once
  // Against the board: the particle-geometry chain.
  calib::set_parameter(d, "squeeze-film:PMMA:Peanut:viscosity", 0.2);
  REQUIRE(d.physics.particle_geometry.find("squeeze-film"));
  CHECK(d.physics.particle_geometry.find("squeeze-film")->pair("Peanut", "PMMA")->values.at("viscosity") == 0.2);
  CHECK_THROWS_WITH(calib::set_parameter(d, "squeeze-film:Chicken:Chicken:viscosity", -1.0), Catch::Contains(">= 0"));

  // jkr in the p-g chain, by path (the diagnosis' adhesion against the board).
  calib::set_parameter(d, "jkr:Chicken:PMMA:surface_energy", 0.1);
  REQUIRE(d.physics.particle_geometry.find("jkr"));
  CHECK(calib::get_parameter(d, "jkr:PMMA:Chicken:surface_energy") == 0.1);

  // air-drag in the new body-forces chain.
  CHECK(calib::get_parameter(d, "physics:body-forces:air-drag:fluid_density") == 0.0);
  CHECK(calib::get_parameter(d, "physics:body-forces:air-drag:viscosity") == 1.81e-5);
  CHECK(d.physics.body_forces.models.empty());
  calib::apply_assignment(d, "physics:body-forces:air-drag:fluid_density=1.2 kg/m3");
  REQUIRE(d.physics.body_forces.models.size() == 1);
  CHECK(d.physics.body_forces.models[0].name == "air-drag");
  CHECK(d.physics.body_forces.models[0].params == std::map<std::string, double>{{"fluid_density", 1.2}});
  calib::apply_assignment(d, "physics:body-forces:air-drag:viscosity=0.0181 mPa s");
  CHECK(calib::get_parameter(d, "physics:body-forces:air-drag:viscosity") == Approx(1.81e-5).epsilon(1e-15));
  calib::set_parameter(d, "physics:body-forces:air-drag:drag_scale", 1.5);
  CHECK(d.physics.body_forces.models.size() == 1);
  CHECK_THROWS(calib::set_parameter(d, "physics:body-forces:air-drag:buoyancy", 2.0));  // range [0, 1]
  // Every listed path of the changed deck still reads.
  for (const auto& p : calib::list_parameters(d)) CHECK_NOTHROW(calib::get_parameter(d, p));
}

TEST_CASE("a value a parameter can never take is known without a deck", "[params]") {
  CHECK(calib::parameter_value_problem("interaction:Chicken:PMMA:restitution", 0.5) == std::nullopt);
  CHECK(calib::parameter_value_problem("interaction:Chicken:PMMA:restitution", 1.07) ==
        "interaction:Chicken:PMMA:restitution = 1.07: expected a finite value > 0 and <= 1");
  CHECK(calib::parameter_value_problem("interaction:A:B:static_friction", -0.1).has_value());
  CHECK(calib::parameter_value_problem("material:Chicken:poisson", 0.5).has_value());  // below 0.5
  CHECK(calib::parameter_value_problem("jkr:Chicken:Peanut:surface_energy", -1.0).has_value());
  // Not a path, or no such field: nothing to say (a design's factor may be any name).
  CHECK(calib::parameter_value_problem("X1", -5.0) == std::nullopt);
  CHECK(calib::parameter_value_problem("interaction:A:B:stiffness", -5.0) == std::nullopt);
}
