// Reading, writing and validating decks: values from the sample decks, exact round trips, the
// deterministic writer, warnings-only foreign decks, validate_deck on decks built in code.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <numbers>
#include <random>

#include "demcal/io/atomic_file.hpp"
#include "demcal/io/deck_xml.hpp"
#include "demcal/io/model_catalog.hpp"

using namespace demcal::io;
namespace fs = std::filesystem;

namespace {

std::string deck_path(const std::string& name) { return std::string(DEMCAL_TEST_DATA_DIR) + "/decks/" + name; }

Deck read_good(const std::string& name) {
  const DeckReadResult r = read_deck(deck_path(name));
  INFO(r.diagnostics.format());
  REQUIRE(r.deck.has_value());
  return *r.deck;
}

/// A fresh empty folder under the system temp dir, removed at scope end.
struct TempDir {
  fs::path path;
  TempDir() {
    std::random_device rd;
    path = fs::temp_directory_path() / ("demcal-deck-test-" + std::to_string(rd()));
    fs::create_directories(path);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
};

/// A deck with every feature the writer knows, built in code with values that have no short
/// decimal form (so exactness of the round trip is really tested).
Deck everything_deck() {
  Deck d;
  d.name = "built <in> \"code\" & co";
  d.materials.push_back({"Grain", MaterialType::bulk, 0.3, 1.0 / 3.0 * 1e7, 2650.0 + 1.0 / 7.0, 7.1e-19, {}});
  d.materials.push_back({"Wall", MaterialType::equipment, 0.29, 8.1e10, 7800.0, 0.0, {}});
  d.interactions.push_back({"Grain", "Grain", 0.1 * 3, 0.6, 0.01 + 0.02, {}});
  d.interactions.push_back({"Wall", "Grain", 1.0, 0.0, 0.0, {}});
  Model hm{"hertz-mindlin", "", {}, {}, {}};
  Model jkr{"jkr", "", {}, {{"Grain", "Grain", {{"surface_energy", 0.88}}, {}}}, {}};
  Model rf{"rolling-friction", "type-c", {{"damping", 2.0 / 3.0}}, {}, {}};
  d.physics.particle_particle.models = {hm, jkr, rf};
  Model rf2{"rolling-friction", "", {}, {}, {}};  // type left to the catalogue default
  Model jkr2{"jkr", "", {}, {{"Grain", "Wall", {{"surface_energy", 0.0}}, {}}}, {}};
  d.physics.particle_geometry.models = {hm, jkr2, rf2};

  ParticleType a;
  a.name = "Cluster";
  a.material = "Grain";
  a.spheres = {{{-1e-3 / 3, 0, 0}, 1e-3, 1e-3}, {{1e-3 / 3, 0, 0}, 1e-3, 1.1e-3}};
  MassProperties mp;
  mp.mass = 1e-5 / 3;
  mp.volume = 4e-9 / 3;
  mp.centre_of_mass = {0, 1e-7, 0};
  mp.principal_inertia = {1e-12, 2e-12, 2.5e-12};
  mp.principal_axes = {std::sqrt(0.5), 0, 0, std::sqrt(0.5)};
  a.mass_properties = mp;
  a.size.kind = SizeDistributionKind::table;
  a.size.scaling = SizeScaling::volume;
  a.size.basis = SizeBasis::mass;
  a.size.table = {{0.9, 0.1 + 0.2}, {1.0, 0.4}, {1.1, 1.0 - 0.3 - 0.4}};
  d.particle_types.push_back(a);
  ParticleType b;
  b.name = "Ball";
  b.material = "Grain";
  b.spheres = {{{0, 0, 0}, 2e-3, 2e-3}};
  b.size = {SizeDistributionKind::normal, 1.0, 0.1, 0.8, 1.2, SizeScaling::radius, SizeBasis::number, {}};
  d.particle_types.push_back(b);
  ParticleType c;
  c.name = "Pebble";
  c.material = "Grain";
  c.spheres = {{{0, 0, 0}, 1e-3, 1e-3}};
  c.size.kind = SizeDistributionKind::lognormal;
  c.size.std = 0.2;
  d.particle_types.push_back(c);

  Geometry plane;
  plane.name = "floor";
  plane.material = "Wall";
  plane.kind = Geometry::Kind::plane;
  plane.normal = {0, std::sqrt(0.5), std::sqrt(0.5)};
  Kinematic rot;
  rot.kind = Kinematic::Kind::rotation;
  rot.axis_point = {0.1, 0, 0};
  rot.axis = {0, 1, 0};
  rot.angular_velocity = std::numbers::pi / 30;
  rot.start = 0.5;
  rot.end = 2.0;
  plane.kinematics.push_back(rot);
  d.geometries.push_back(plane);
  Geometry box;
  box.name = "board";
  box.material = "Wall";
  box.kind = Geometry::Kind::box;
  box.min = {-0.1, -0.1, -0.01};
  box.max = {0.1, 0.1, 0};
  Kinematic tr;
  tr.velocity = {0, 0, 0.02};
  tr.start = 1;
  box.kinematics.push_back(tr);
  d.geometries.push_back(box);
  Geometry cyl;
  cyl.name = "tube";
  cyl.material = "Wall";
  cyl.kind = Geometry::Kind::cylinder;
  cyl.axis = {0, 0, 1};
  cyl.radius = 0.025;
  cyl.height = 0.1;
  d.geometries.push_back(cyl);

  ExplicitParticle p;
  p.type = "Ball";
  p.position = {0, 0, 0.3};
  p.orientation = {0.5, 0.5, 0.5, 0.5};
  p.velocity = {0.1, 0, -1};
  p.angular_velocity = {0, 0, std::numbers::pi};
  p.scale = 1.05;
  d.particles.push_back(p);
  Factory f;
  f.type = "Cluster";
  f.count = 123;
  f.seed = 99;
  f.velocity = {0, 0, -0.5};
  f.region.kind = Region::Kind::cylinder;
  f.region.base = {0, 0, 0.1};
  f.region.radius = 0.05;
  f.region.height = 0.1;
  d.factories.push_back(f);
  Factory g;
  g.type = "Pebble";
  g.mass = 0.25;
  g.region.kind = Region::Kind::box;
  g.region.min = {-0.03, -0.03, 0.02};
  g.region.max = {0.03, 0.03, 0.12};
  d.factories.push_back(g);

  d.simulation.gravity = {0, 0, -9.80665};
  d.simulation.time_step = {false, 1.0 / 3.0 * 1e-5};
  d.simulation.duration = 2.5;
  d.simulation.save_interval = 1e-3;
  return d;
}

}  // namespace

TEST_CASE("the kung pao deck reads with its values in SI", "[deck]") {
  const DeckReadResult r = read_deck(deck_path("kung_pao.xml"));
  INFO(r.diagnostics.format());
  REQUIRE(r.deck);
  CHECK(r.diagnostics.items.empty());
  const Deck& d = *r.deck;
  CHECK(d.name == "kung pao chicken");
  REQUIRE(d.materials.size() == 4);
  CHECK(d.material("Chicken")->shear_modulus == 1.19e6);
  CHECK(d.material("Chicken")->poisson == 0.45);
  CHECK(d.material("Peanut")->density == 1120.0);
  CHECK(d.material("PMMA")->type == MaterialType::equipment);
  // Steel gives E = 210 GPa: G = E / (2 (1 + nu)).
  CHECK(d.material("Steel")->shear_modulus == 210e9 / 2.6);
  CHECK(d.material("Steel")->youngs_modulus() == Approx(210e9).epsilon(1e-15));
  CHECK(d.interactions.size() == 7);
  CHECK(d.interaction("PMMA", "Chicken")->restitution == 0.41);
  CHECK(d.interaction("Chicken", "PMMA")->rolling_friction == 0.042);
  CHECK(d.interaction("Chicken", "Peanut")->rolling_friction == 0.0);  // default
  const Model* jkr = d.physics.particle_particle.find("jkr");
  REQUIRE(jkr);
  CHECK(jkr->pair("Peanut", "Chicken")->values.at("surface_energy") == 0.35);
  CHECK(model_type(*d.physics.particle_geometry.find("rolling-friction")) == "standard");
  const ParticleType* pe = d.particle_type("Peanut");
  REQUIRE(pe);
  REQUIRE(pe->spheres.size() == 2);
  CHECK(pe->spheres[0].position == Vec3{0, 0, -0.002});
  CHECK(pe->spheres[0].contact_radius == 0.0035);  // defaults to the radius
  CHECK(pe->spheres[1].contact_radius == 0.0036);
  REQUIRE(pe->mass_properties);
  CHECK(pe->mass_properties->mass == 0.00044);
  CHECK(pe->mass_properties->principal_inertia == Vec3{1.1e-8, 1.1e-8, 0.8e-8});
  const SizeDistribution& s = d.particle_type("Cube")->size;
  CHECK(s.kind == SizeDistributionKind::normal);
  CHECK(s.smallest_scale() == 0.8);  // the cap wins over mean - 3 std = 0.7
  CHECK(s.largest_scale() == 1.2);
  REQUIRE(d.geometries.size() == 3);
  CHECK(d.geometries[2].kinematics.at(0).velocity == Vec3{0, 0, 0.02});
  CHECK(d.geometries[2].kinematics.at(0).end == 6.0);
  CHECK(d.particles.at(0).position == Vec3{0, 0, 0.3});
  CHECK(d.factories.at(0).mass == 0.25);
  CHECK_FALSE(d.factories.at(0).count);
  CHECK(d.simulation.time_step.is_fraction_of_rayleigh);
  CHECK(d.simulation.time_step.value == 0.2);
  CHECK(d.simulation.save_interval == 1e-3);
}

TEST_CASE("every feature: units, normalisation, defaults", "[deck]") {
  const Deck d = read_good("every_feature.xml");
  CHECK(d.name == "every feature & unit");
  CHECK(d.material("Grain")->work_function == Approx(4.5 * 1.602176634e-19).epsilon(1e-15));
  CHECK(d.material("Grain")->density == 1500.0);
  const Model* rf = d.physics.particle_particle.find("rolling-friction");
  CHECK(model_param(*rf, "damping") == 0.25);
  const ParticleType& ball = *d.particle_type("Ball");
  CHECK(ball.mass_properties->centre_of_mass == Vec3{0, 0, 1e-6});
  CHECK(ball.mass_properties->principal_axes == Quat{0, 0, 0, 1});  // "0 0 0 2" normalised
  REQUIRE(ball.size.table.size() == 3);
  CHECK(ball.size.table[1].fraction == 0.5);
  // Ball scales by volume: the table's 0.9 and 1.1 are volume factors, the scale their cube root.
  CHECK(ball.size.smallest_scale() == std::cbrt(0.9));
  CHECK(ball.size.largest_scale() == std::cbrt(1.1));
  CHECK(d.particle_type("Rod")->size.smallest_scale() == 0.9);
  CHECK(d.particle_type("Dot")->size.largest_scale() == 1.25);
  CHECK(d.particle_type("Dot")->spheres[0].radius == 5e-4);
  const Geometry& floor = d.geometries[0];
  CHECK(floor.normal == Vec3{0, 0, 1});
  CHECK(floor.kinematics[0].axis == Vec3{0, 1, 0});
  CHECK(floor.kinematics[0].angular_velocity == Approx(std::numbers::pi).epsilon(1e-15));  // 30 rpm
  CHECK(floor.kinematics[0].start == 0.5);
  CHECK(d.geometries[1].kinematics.size() == 2);
  CHECK(std::isinf(d.geometries[1].kinematics[0].end));
  const Vec3 axis = d.geometries[2].axis;
  CHECK(axis[0] == Approx(std::sqrt(0.5)).epsilon(1e-15));
  CHECK(axis[0] == axis[1]);
  CHECK(d.particles[0].orientation == Quat{1, 0, 0, 0});
  CHECK(d.particles[0].velocity == Vec3{0, 0, -1.5});
  CHECK(d.particles[1].scale == 1.0);
  CHECK(d.factories[0].count == 1000);
  CHECK(d.factories[0].seed == 42);
  CHECK(d.factories[0].region.kind == Region::Kind::cylinder);
  CHECK(d.factories[1].count == 7);  // spelled "number"
  CHECK(d.factories[1].seed == 0);
  CHECK_FALSE(d.simulation.time_step.is_fraction_of_rayleigh);
  CHECK(d.simulation.time_step.value == 2e-5);
  CHECK(d.simulation.duration == 2.5);
}

TEST_CASE("size distribution bounds: 3-sigma rules checked against sampling", "[deck]") {
  SizeDistribution n{SizeDistributionKind::normal, 1.0, 0.05, 0.0, INFINITY, SizeScaling::radius, SizeBasis::number, {}};
  CHECK(n.smallest_scale() == Approx(0.85).epsilon(1e-15));
  CHECK(n.largest_scale() == Approx(1.15).epsilon(1e-15));
  // Lognormal with mean 1 and std 0.2 of the factor itself: sampled with the stated (mu, sigma),
  // the samples must have that mean and std, and about Phi(-3) = 0.135 % must fall below the
  // smallest scale (and as many above the largest).
  SizeDistribution l = n;
  l.kind = SizeDistributionKind::lognormal;
  l.std = 0.2;
  const double sigma = std::sqrt(std::log(1.04));
  std::lognormal_distribution<double> dist(-0.5 * sigma * sigma, sigma);
  std::mt19937_64 rng(3);
  const int N = 400000;
  double sum = 0, sum2 = 0;
  int below = 0, above = 0;
  for (int i = 0; i < N; ++i) {
    const double x = dist(rng);
    sum += x;
    sum2 += x * x;
    below += x < l.smallest_scale();
    above += x > l.largest_scale();
  }
  const double mean = sum / N, sd = std::sqrt(sum2 / N - mean * mean);
  CHECK(mean == Approx(1.0).epsilon(2e-3));
  CHECK(sd == Approx(0.2).epsilon(1e-2));
  CHECK(below / double(N) == Approx(0.00135).epsilon(0.15));
  CHECK(above / double(N) == Approx(0.00135).epsilon(0.15));
  l.max = 1.3;
  CHECK(l.largest_scale() == 1.3);
}

TEST_CASE("read, write, read gives an equal deck, and writing is deterministic", "[deck][roundtrip]") {
  for (const char* name : {"kung_pao.xml", "every_feature.xml", "foreign_tool.xml"}) {
    INFO(name);
    const Deck d = read_good(name);
    const std::string once = write_deck_string(d);
    const DeckReadResult back = read_deck_string(once, "rewritten.xml", deck_path(""));
    INFO(back.diagnostics.format() << once);
    REQUIRE(back.deck);
    CHECK(back.diagnostics.items.empty());  // what we write has nothing unknown in it
    CHECK(*back.deck == d);
    CHECK(write_deck_string(*back.deck) == once);
    CHECK(write_deck_string(d) == once);
  }
}

TEST_CASE("a deck built in code with every feature round-trips exactly", "[deck][roundtrip]") {
  const Deck d = everything_deck();
  const Diagnostics v = validate_deck(d);
  INFO(v.format());
  CHECK(v.items.empty());
  const std::string text = write_deck_string(d);
  const DeckReadResult r = read_deck_string(text, "code.xml");
  INFO(r.diagnostics.format() << text);
  REQUIRE(r.deck);
  CHECK(r.diagnostics.items.empty());
  CHECK(*r.deck == d);
  CHECK(r.deck->materials[0].shear_modulus == 1.0 / 3.0 * 1e7);  // bit-exact, not approximately
  CHECK(r.deck->particle_types[0].size.table[2].fraction == 1.0 - 0.3 - 0.4);
  CHECK(write_deck_string(*r.deck) == text);
  // The canonical text: header, 2-space indent, SI units spelled out, defaults left out.
  CHECK(text.rfind("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<deck format=\"demcal-deck\" version=\"1\" "
                   "name=\"built &lt;in&gt; &quot;code&quot; &amp; co\">\n  <materials>\n    <material name=\"Grain\"", 0) == 0);
  CHECK(text.find("shear_modulus=\"3333333.333333333 Pa\"") != std::string::npos);
  CHECK(text.find("time_step=\"3.3333333333333333e-06 s\"") != std::string::npos);
  CHECK(text.find("<size-distribution type=\"normal\" std=\"0.1\" min=\"0.8\" max=\"1.2\"/>") != std::string::npos);
  CHECK(text.find("contact_radius=\"0.0011 m\"") != std::string::npos);
  CHECK(text.find("contact_radius=\"0.001 m\"") == std::string::npos);
  CHECK(text.find("<translation velocity=\"0 0 0.02 m/s\" start=\"1 s\"/>") != std::string::npos);
}

TEST_CASE("a deck from another tool loads with a warning per unknown element or attribute", "[deck]") {
  const DeckReadResult r = read_deck(deck_path("foreign_tool.xml"));
  INFO(r.diagnostics.format());
  REQUIRE(r.deck);
  CHECK(r.diagnostics.error_count() == 0);
  CHECK(r.diagnostics.warning_count() == 11);
  CHECK(r.diagnostics.items[0].format() ==
        "warning: " + deck_path("foreign_tool.xml") +
            ":4: deck@generator: found an unknown attribute (ignored), expected one of: format, version, name");
  CHECK(r.deck->materials.size() == 2);
  CHECK(r.deck->simulation.time_step.value == 1e-6);
}

TEST_CASE("a bare number far from any material's value is read as SI and warned about with its likely unit",
          "[deck]") {
  const std::string kungpao = read_file(deck_path("kung_pao.xml"));
  const auto with = [&](const std::string& from, const std::string& to) {
    std::string t = kungpao;
    REQUIRE(t.find(from) != std::string::npos);
    t.replace(t.find(from), from.size(), to);
    return read_deck_string(t, "bare.xml", deck_path(""));
  };
  // "1.19" meant as MPa is 1.19 Pa: still read (a bare number is SI), but said.
  const DeckReadResult g = with("shear_modulus=\"1.19 MPa\"", "shear_modulus=\"1.19\"");
  INFO(g.diagnostics.format());
  REQUIRE(g.deck);
  CHECK(g.deck->materials.at(0).shear_modulus == 1.19);
  REQUIRE(g.diagnostics.warning_count() == 1);
  CHECK_THAT(g.diagnostics.items[0].format(),
             Catch::Matches("warning: bare\\.xml:[0-9]+: material@shear_modulus: found '1\\.19' \\(a number without a "
                            "unit is SI: 1\\.19 Pa\\), expected a pressure with its unit, e\\.g\\. '1\\.19 MPa' "
                            "\\(check the value\\)"));
  // A density in g/cm3 written bare: 1.085 kg/m3.
  const DeckReadResult rho = with("density=\"1085 kg/m3\"", "density=\"1.085\"");
  REQUIRE(rho.diagnostics.warning_count() == 1);
  CHECK(rho.diagnostics.items[0].attribute == "density");
  // A bare number in the plausible range, or a unit however small the value: no warning.
  CHECK(with("density=\"1085 kg/m3\"", "density=\"1085\"").diagnostics.warning_count() == 0);
  CHECK(with("shear_modulus=\"1.19 MPa\"", "shear_modulus=\"1.19 Pa\"").diagnostics.warning_count() == 0);
}

TEST_CASE("validate_deck checks decks built or changed in code", "[deck][validate]") {
  Deck d = everything_deck();
  d.interactions.pop_back();  // Wall-Grain: a particle on the floor now has no coefficients
  d.physics.particle_particle.models.push_back({"capillary-bridge", "", {}, {}, {}});
  d.physics.particle_geometry.models[2].type = "type-d";
  d.physics.particle_geometry.models[1].pairs[0].values["surface_energy"] = -1;
  d.particle_types.push_back(d.particle_types[0]);
  const Diagnostics v = validate_deck(d, "changed.xml");
  INFO(v.format());
  CHECK(v.error_count() == 5);
  CHECK(v.format().find("changed.xml: particle-type@name: found a second particle type named 'Cluster'") != std::string::npos);
  CHECK(v.format().find("model@name: found unknown physics model 'capillary-bridge'") != std::string::npos);
  CHECK(v.format().find("model@type: found 'type-d' for model 'rolling-friction', expected one of standard | rvd | type-c") != std::string::npos);
  CHECK(v.format().find("pair@surface_energy: found -1 J/m2, expected a value >= 0 J/m2") != std::string::npos);
  CHECK(v.format().find("interactions: found no <interaction> for 'Grain' and 'Wall'") != std::string::npos);
}

TEST_CASE("the model catalogue: defaults, types and lookups", "[deck][catalog]") {
  // The base models first; the diagnosis' laws follow (squeeze-film, air-drag, ...).
  CHECK(known_model_names().rfind("hertz-mindlin, jkr, rolling-friction, ", 0) == 0);
  CHECK(known_model_names().find("squeeze-film") != std::string::npos);
  CHECK(known_model_names().find("air-drag") != std::string::npos);
  Model rf{"rolling-friction", "type-c", {}, {}, {}};
  CHECK(model_param(rf, "damping") == 0.3);
  rf.params["damping"] = 0.5;
  CHECK(model_param(rf, "damping") == 0.5);
  CHECK_THROWS_AS(model_param(rf, "stiffness"), std::out_of_range);
  CHECK(model_type(Model{"rolling-friction", "", {}, {}, {}}) == "standard");
  CHECK(model_type(Model{"hertz-mindlin", "", {}, {}, {}}).empty());
  REQUIRE(find_model_spec("jkr"));
  CHECK(find_model_spec("jkr")->pair_params.at(0).dimension == Dimension::surface_energy);
  CHECK_FALSE(find_model_spec("JKR"));
  // A parameter meant for another type is kept but warned about.
  const std::string text = write_deck_string(everything_deck());
  std::string changed = text;
  const std::string from = "<model name=\"rolling-friction\" type=\"type-c\" damping";
  changed.replace(changed.find(from), from.size(), "<model name=\"rolling-friction\" type=\"rvd\" damping");
  const DeckReadResult r = read_deck_string(changed, "rvd.xml");
  REQUIRE(r.deck);
  REQUIRE(r.diagnostics.warning_count() == 1);
  CHECK(r.diagnostics.items[0].attribute == "damping");
}

TEST_CASE("write_deck writes atomically and refuses to overwrite its own source", "[deck][write]") {
  TempDir tmp;
  const std::string first = (tmp.path / "deck.xml").string();
  write_deck(everything_deck(), first);
  Deck d = read_deck_or_throw(first);
  CHECK(d == everything_deck());
  CHECK(d.origin.file == first);
  CHECK_THROWS_AS(write_deck(d, first), std::runtime_error);
  d.name = "changed";
  write_deck(d, first, /*overwrite_input=*/true);
  CHECK(read_deck_or_throw(first).name == "changed");
  int files = 0;
  for (const auto& e : fs::directory_iterator(tmp.path)) files += e.is_regular_file();
  CHECK(files == 1);  // no temporary left behind
  CHECK_THROWS_AS(write_file_atomic((tmp.path / "no-such-dir" / "x").string(), "x"), std::runtime_error);
  CHECK(read_file(first) == write_deck_string(d, {tmp.path.string()}));
}

TEST_CASE("mesh paths are rewritten relative to the output folder", "[deck][write]") {
  Deck d = everything_deck();
  d.origin.directory = "/data/project/decks";
  Geometry m;
  m.name = "funnel";
  m.material = "Wall";
  m.kind = Geometry::Kind::mesh;
  m.file = "meshes/funnel.stl";
  m.unit = "mm";
  d.geometries.push_back(m);
  CHECK(write_deck_string(d).find("file=\"meshes/funnel.stl\" unit=\"mm\"") != std::string::npos);
  CHECK(write_deck_string(d, {"/data/project/out"}).find("file=\"../decks/meshes/funnel.stl\"") != std::string::npos);
  CHECK(write_deck_string(d, {"/data/project/decks"}).find("file=\"meshes/funnel.stl\"") != std::string::npos);
  d.geometries.back().file = "/abs/funnel.stl";
  CHECK(write_deck_string(d, {"/data"}).find("file=\"../abs/funnel.stl\"") != std::string::npos);
}

TEST_CASE("reading files: missing file, read_deck_or_throw", "[deck]") {
  const DeckReadResult r = read_deck(deck_path("no-such-deck.xml"));
  CHECK_FALSE(r.deck);
  REQUIRE(r.diagnostics.error_count() == 1);
  CHECK(r.diagnostics.items[0].file == deck_path("no-such-deck.xml"));
  try {
    read_deck_or_throw(deck_path("broken/multiple_errors.xml"));
    FAIL("expected InputError");
  } catch (const InputError& e) {
    CHECK(e.diagnostics.error_count() == 4);
    CHECK(std::string(e.what()).find("multiple_errors.xml:5: material@poisson") != std::string::npos);
  }
}

TEST_CASE("diagnostics format as file:line: element@attribute: found X, expected Y", "[diagnostics]") {
  Diagnostics d;
  d.error("a.xml", 12, "sphere", "radius", "'-1 mm'", "a value > 0");
  d.warning("a.xml", 3, "foo", "", "", "nothing here");
  d.error("a.xml", 0, "deck", "", "an empty file", "a deck");
  CHECK(d.items[0].format() == "a.xml:12: sphere@radius: found '-1 mm', expected a value > 0");
  CHECK(d.items[1].format() == "warning: a.xml:3: foo: found nothing, expected nothing here");
  CHECK(d.items[2].format() == "a.xml: deck: found an empty file, expected a deck");
  CHECK(d.error_count() == 2);
  CHECK(d.warning_count() == 1);
  CHECK(d.has_errors());
  Diagnostics e;
  e.append(d);
  CHECK(e.format() == d.items[0].format() + "\n" + d.items[1].format() + "\n" + d.items[2].format() + "\n");
}

TEST_CASE("mesh geometries load their STL relative to the deck, in the deck's unit", "[deck][mesh]") {
  const std::string path = deck_path("mesh/mesh_deck.xml");
  const DeckReadResult r = read_deck(path);
  INFO(r.diagnostics.format());
  REQUIRE(r.deck);
  const Geometry& g = r.deck->geometries.at(1);
  CHECK(g.kind == Geometry::Kind::mesh);
  CHECK(g.file == "tetra.stl");
  CHECK(g.unit == "mm");
  CHECK(g.mesh.vertices.size() == 4);  // welded: 12 corners, 4 distinct points
  CHECK(g.mesh.triangles.size() == 4);
  double extent = 0;
  for (const auto& v : g.mesh.vertices) extent = std::max({extent, v[0], v[1], v[2]});
  CHECK(extent == Approx(0.01).epsilon(1e-12));  // 10 mm

  // Written to another folder, the mesh path is rewritten so that the new deck finds the STL.
  TempDir tmp;
  const std::string out = (tmp.path / "copy.xml").string();
  write_deck(*r.deck, out);
  const std::string text = read_file(out);
  const std::string rel = fs::path(deck_path("mesh/tetra.stl")).lexically_normal().lexically_relative(tmp.path).string();
  CHECK(text.find("file=\"" + rel + "\" unit=\"mm\"") != std::string::npos);
  const DeckReadResult back = read_deck(out);
  INFO(back.diagnostics.format());
  REQUIRE(back.deck);
  CHECK(back.deck->geometries.at(1).mesh == g.mesh);
  Deck same_file = *back.deck;
  same_file.geometries.at(1).file = g.file;
  CHECK(same_file == *r.deck);
  // Round trip in the deck's own folder: identical, file name included.
  const DeckReadResult again = read_deck_string(write_deck_string(*r.deck), "again.xml", deck_path("mesh"));
  REQUIRE(again.deck);
  CHECK(*again.deck == *r.deck);
}

TEST_CASE("fixed particles: fixed and follow round-trip, written only when set, validated",
          "[deck][roundtrip][fixed]") {
  Deck d = everything_deck();
  ExplicitParticle still = d.particles[0];
  still.position = {0, 0, 0.01};
  still.fixed = true;  // fixed in place
  ExplicitParticle rider = still;
  rider.position = {0.01, 0, 0.01};
  rider.follow = "board";  // fixed and moving with the box "board"
  d.particles.push_back(still);
  d.particles.push_back(rider);
  CHECK(validate_deck(d).items.empty());
  const std::string text = write_deck_string(d);
  // The first particle (not fixed) carries neither attribute; the others carry what they set.
  const std::size_t first = text.find("<particle type=");
  const std::size_t first_end = text.find("/>", first);
  CHECK(text.substr(first, first_end - first).find("fixed") == std::string::npos);
  CHECK(text.find("fixed=\"true\"/>") != std::string::npos);
  CHECK(text.find("fixed=\"true\" follow=\"board\"/>") != std::string::npos);
  const DeckReadResult r = read_deck_string(text, "fixed.xml");
  INFO(r.diagnostics.format() << text);
  REQUIRE(r.deck);
  CHECK(r.diagnostics.items.empty());
  CHECK(*r.deck == d);
  CHECK(r.deck->particles[1].fixed);
  CHECK(r.deck->particles[2].follow == "board");
  CHECK(!r.deck->particles[0].fixed);

  // follow needs fixed, and must name a geometry; fixed takes only true or false.
  Deck bad = d;
  bad.particles[2].fixed = false;
  bad.particles[1].follow = "no-such-geometry";
  const Diagnostics v = validate_deck(bad, "bad.xml");
  INFO(v.format());
  CHECK(v.error_count() == 2);
  CHECK(v.format().find("particle@follow: found follow='board' on a particle that is not fixed") !=
        std::string::npos);
  CHECK(v.format().find("particle@follow: found undefined geometry 'no-such-geometry', expected one of "
                        "the geometries: floor, board, tube") != std::string::npos);
  std::string yes = text;
  yes.replace(yes.find("fixed=\"true\""), 12, "fixed=\"yes\"");
  const DeckReadResult y = read_deck_string(yes, "yes.xml");
  CHECK(y.diagnostics.error_count() == 1);
  CHECK(y.diagnostics.format().find("particle@fixed: found 'yes', expected one of true | false") !=
        std::string::npos);
}

TEST_CASE("a turning gravity round-trips, is written only when set, and needs all four values",
          "[deck][roundtrip][gravity]") {
  Deck d = everything_deck();
  CHECK(write_deck_string(d).find("gravity_turn") == std::string::npos);
  d.simulation.gravity_turn = {{0, 1, 0}, 5 * std::numbers::pi / 180, 0.3, 17.3};
  const std::string text = write_deck_string(d);
  CHECK(text.find("gravity_turn_rate=\"0.08726646259971647 rad/s\"") != std::string::npos);  // 5 deg/s
  const DeckReadResult r = read_deck_string(text, "turn.xml");
  INFO(r.diagnostics.format() << text);
  REQUIRE(r.deck);
  CHECK(r.diagnostics.items.empty());
  CHECK(*r.deck == d);

  // All four or none: a turn without its end would silently be a constant gravity.
  std::string no_end = text;
  const std::size_t at = no_end.find(" gravity_turn_end=");
  no_end.erase(at, no_end.find('"', no_end.find('"', at) + 1) + 1 - at);
  const DeckReadResult e = read_deck_string(no_end, "noend.xml");
  CHECK_FALSE(e.deck);
  CHECK(e.diagnostics.format().find("simulation@gravity_turn_end") != std::string::npos);
  std::string backwards = text;
  backwards.replace(backwards.find("gravity_turn_end=\"") + 18, 6, "0.1 s");
  const DeckReadResult b = read_deck_string(backwards, "backwards.xml");
  INFO(b.diagnostics.format());
  CHECK_FALSE(b.deck);
  CHECK(b.diagnostics.format().find("expected a time after gravity_turn_start (0.3 s)") != std::string::npos);
}
