// The engine end to end: Hertz rest overlap, no self-contacts, factories, time-step choice,
// instability, sampling and stop condition, output files.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>

#include "demcal/io/atomic_file.hpp"
#include "demcal/refsolver/output.hpp"
#include "demcal/refsolver/solver.hpp"
#include "demcal/refsolver/time_step.hpp"
#include "refsolver/engine_decks.hpp"

using namespace demcal;
using namespace demcal::refsolver;

TEST_CASE("default options are valid and bad ones are named", "[engine]") {
  std::string err;
  CHECK(Options{}.IsValid(&err));
  Options o;
  o.threads = 0;
  CHECK_FALSE(o.IsValid(&err));
  CHECK(err.find("threads") != std::string::npos);
  o = Options{};
  o.skin = -1;
  CHECK_FALSE(o.IsValid(&err));
  CHECK(err.find("skin") != std::string::npos);
  o = Options{};
  o.time_step = std::nan("");
  CHECK_FALSE(o.IsValid(nullptr));
  Summary s;
  CHECK(s.termination == Termination::not_run);
}

TEST_CASE("a sphere dropped on a plane rests at the Hertz static overlap", "[engine]") {
  const double R = 0.005, G = 1e7, nu = 0.3, rho = 1000, g = 9.81;
  io::Deck d = test::engine_deck(G, nu, rho, 0.5, 0.5, -g);
  test::add_sphere_type(d, "Ball", R);
  test::add_plane(d, "floor", {0, 0, 0}, {0, 0, 1});
  test::add_particle(d, "Ball", {0, 0, R + 0.001});
  d.simulation.duration = 0.5;
  const RunResult r = run(d);
  REQUIRE(r.summary.termination == Termination::completed);
  const double m = 4.0 / 3.0 * std::numbers::pi * R * R * R * rho;
  const double E_star = effective_modulus(d.materials[0], d.materials[1]);
  // m g = 4/3 E* sqrt(R) d^1.5
  const double d_hertz = std::pow(3.0 * m * g / (4.0 * E_star * std::sqrt(R)), 2.0 / 3.0);
  const auto& last = r.trajectory.frames.back();
  const double overlap = R - last.bodies[0].position[2];
  INFO("overlap " << overlap << " m, Hertz " << d_hertz << " m");
  CHECK(overlap == Approx(d_hertz).epsilon(0.01));
  CHECK(std::abs(last.bodies[0].velocity[2]) < 1e-6);
  CHECK(r.summary.max_overlap_fraction > overlap / R);  // the impact went deeper than rest
  CHECK(r.summary.contacts_processed > 0);
}

TEST_CASE("spheres of one body never interact; spheres of two bodies do", "[engine]") {
  io::Deck d = test::engine_deck(1e7, 0.3, 1000, 0.5, 0.5, 0.0);
  io::ParticleType t;
  t.name = "Dumbbell";
  t.material = "Bulk";
  t.spheres = {io::Sphere{{-0.001, 0, 0}, 0.002, 0.002}, io::Sphere{{0.001, 0, 0}, 0.002, 0.002}};
  d.particle_types.push_back(t);
  test::add_particle(d, "Dumbbell", {0, 0, 0});
  test::add_particle(d, "Dumbbell", {0.0, 0.02, 0});  // far apart
  {
    System s(d);
    for (int n = 0; n < 200; ++n) s.step();
    CHECK(s.contact_count() == 0);
    CHECK(s.velocity(0).norm() == 0.0);
    CHECK(s.angular_velocity(0).norm() == 0.0);
  }
  d.particles[1].position = {0.0, 0.0039, 0};  // now the two bodies overlap by 0.1 mm
  System s(d);
  CHECK(s.contact_count() == 2);  // the two facing sphere pairs (the diagonals are 4.4 mm apart)
  s.step();
  CHECK(s.velocity(1).y() > 0.0);  // pushed apart
  CHECK(s.velocity(0).y() == Approx(-s.velocity(1).y()));  // equal masses, momentum conserved
}

TEST_CASE("factories place particles without overlap, by count and by mass", "[engine]") {
  io::Deck d = test::engine_deck();
  const double r = 0.001;
  test::add_sphere_type(d, "Ball", r);
  test::add_particle(d, "Ball", {0.005, 0.005, 0.005});
  test::add_box_factory(d, "Ball", 300, {0, 0, 0}, {0.02, 0.02, 0.02}, 7);
  io::Factory by_mass = d.factories[0];
  by_mass.count.reset();
  const double m1 = 4.0 / 3.0 * std::numbers::pi * r * r * r * 1000;
  by_mass.mass = 100.5 * m1;
  by_mass.region.min = {0, 0, 0.03};
  by_mass.region.max = {0.02, 0.02, 0.05};
  d.factories.push_back(by_mass);
  System s(d);
  const State& st = s.state();
  REQUIRE(s.body_count() == 1 + 300 + 101);  // mass reached: 101 particles of 100.5 m1
  CHECK(s.position(0).x() == 0.005);         // explicit particles first, id 0
  for (std::size_t i = 0; i < s.body_count(); ++i) {
    CHECK(s.id(i) == static_cast<long>(i));
    CHECK(std::abs(s.orientation(i).norm() - 1.0) < 1e-12);
    for (std::size_t j = i + 1; j < s.body_count(); ++j)
      REQUIRE((st.bodies.position[i] - st.bodies.position[j]).norm() >= 2 * r);
  }
  for (std::size_t i = 1; i <= 300; ++i)
    for (int a = 0; a < 3; ++a) {
      CHECK(st.bodies.position[i][a] >= r);
      CHECK(st.bodies.position[i][a] <= 0.02 - r);
    }
  for (std::size_t i = 301; i < s.body_count(); ++i) CHECK(st.bodies.position[i].z() >= 0.03 + r);
  CHECK(s.summary().warnings.empty());

  // Orientations are uniform: the mean of the rotated x axis is near zero.
  Vec3 mean = Vec3::Zero();
  for (std::size_t i = 1; i <= 300; ++i) mean += s.orientation(i) * Vec3::UnitX();
  CHECK(mean.norm() / 300 < 0.15);  // 3 sigma of a uniform mean is 3 / sqrt(3 * 300) = 0.1

  // A region smaller than one particle is an error; an overfull one fills and warns.
  io::Deck tiny = test::engine_deck();
  test::add_sphere_type(tiny, "Ball", r);
  test::add_box_factory(tiny, "Ball", 5, {0, 0, 0}, {0.001, 0.01, 0.01});
  CHECK_THROWS_AS(System(tiny), BuildError);
  tiny.factories[0].region.max = {0.008, 0.008, 0.008};
  tiny.factories[0].count = 1000;
  System full(tiny);
  CHECK(full.body_count() > 20);
  CHECK(full.body_count() < 1000);
  REQUIRE(full.summary().warnings.size() == 1);
  CHECK(full.summary().warnings[0].find("region full") != std::string::npos);
}

TEST_CASE("time step: fraction of the Rayleigh time at the smallest radius, or fixed",
          "[engine]") {
  io::Deck d = test::engine_deck(1e6, 0.25, 1200);
  test::add_sphere_type(d, "Big", 0.004);
  test::add_sphere_type(d, "Small", 0.0015);
  test::add_particle(d, "Big", {0, 0, 0.01});
  test::add_particle(d, "Small", {0, 0, 0.03});
  const double tr = rayleigh_time(0.0015, d.materials[0]);
  CHECK(tr == Approx(std::numbers::pi * 0.0015 * std::sqrt(1200 / 1e6) / (0.1631 * 0.25 + 0.8766)));
  {
    System s(d);
    CHECK(s.summary().rayleigh_time == Approx(tr));
    CHECK(s.time_step() == Approx(0.2 * tr));
    CHECK(s.summary().time_step_source == TimeStepSource::deck_rayleigh_fraction);
    CHECK(s.summary().warnings.empty());
    CHECK(s.summary().hertz_time > 10 * s.time_step());
  }
  d.simulation.time_step = {true, 0.5};
  {
    System s(d);
    REQUIRE(s.summary().warnings.size() >= 1);
    CHECK(s.summary().warnings[0].find("Rayleigh") != std::string::npos);
  }
  d.simulation.time_step = {false, 1e-6};
  CHECK(System(d).time_step() == 1e-6);
  Options o;
  o.time_step = 2e-6;
  System s(d, o);
  CHECK(s.time_step() == 2e-6);
  CHECK(s.summary().time_step_source == TimeStepSource::options);
}

TEST_CASE("an unstable run throws InstabilityError naming the body", "[engine]") {
  io::Deck d = test::engine_deck(1e7, 0.3, 1000, 0.5, 0.5, -9.81);
  test::add_sphere_type(d, "Ball", 0.005);
  test::add_plane(d, "floor", {0, 0, 0}, {0, 0, 1});
  test::add_particle(d, "Ball", {0, 0, 0.0051}, {0, 0, -5});
  // 360 % of T_R: in one step the sphere moves 3.1 mm into the floor, an overlap of 0.6 R.
  d.simulation.time_step = {true, 3.6};
  try {
    run(d);
    FAIL("expected an InstabilityError");
  } catch (const InstabilityError& e) {
    CHECK(e.kind == InstabilityError::Kind::overlap);
    CHECK(e.value > 0.5);
    CHECK(e.body_id == 0);
    CHECK(e.body_type == "Ball");
    CHECK(e.step >= 1);
    CHECK(std::string(e.what()).find("body 0 (Ball)") != std::string::npos);
  }
  Options o;
  o.throw_on_instability = false;
  const RunResult r = run(d, o);
  CHECK(r.summary.termination == Termination::unstable);
  CHECK(r.summary.message.find("unstable") != std::string::npos);
  CHECK(!r.summary.warnings.empty());  // the time step was flagged at build
}

TEST_CASE("run samples at the save times and stops when everything is at rest", "[engine]") {
  io::Deck d = test::engine_deck(1e7, 0.3, 1000, 0.3, 0.5, -9.81);
  test::add_sphere_type(d, "Ball", 0.005);
  test::add_plane(d, "floor", {0, 0, 0}, {0, 0, 1});
  test::add_particle(d, "Ball", {0, 0, 0.006});
  d.simulation.duration = 0.1;
  d.simulation.save_interval = 0.01;
  RunResult r = run(d);
  CHECK(r.summary.termination == Termination::completed);
  REQUIRE(r.trajectory.frames.size() == 11);
  const double dt = r.summary.time_step;
  for (std::size_t k = 0; k < 11; ++k)
    CHECK(std::abs(r.trajectory.frames[k].t - 0.01 * k) <= 0.5 * dt + 1e-15);
  CHECK(r.trajectory.type_names == std::vector<std::string>{"Ball"});
  CHECK(r.summary.steps == std::lround(0.1 / dt));

  d.simulation.duration = 2.0;
  Options o;
  o.rest_time = 0.05;
  o.rest_speed = 1e-3;
  long progress_calls = 0;
  o.progress = [&](const Progress&) { ++progress_calls; };
  r = run(d, o);
  CHECK(r.summary.termination == Termination::stop_condition);
  CHECK(r.summary.simulated_time < 0.5);
  CHECK(r.summary.simulated_time > 0.05);
  CHECK(r.trajectory.frames.back().t == Approx(r.summary.simulated_time));
  CHECK(progress_calls > 10);
  CHECK(r.summary.BriefReport().find("stop condition") != std::string::npos);
  CHECK(r.summary.FullReport().find("Rayleigh time") != std::string::npos);
}

TEST_CASE("output: particles.csv and ParaView files, after the run or streamed", "[engine]") {
  io::Deck d = test::engine_deck();
  test::add_sphere_type(d, "Ball", 0.002);
  test::add_open_box(d, 0.01);
  test::add_box_factory(d, "Ball", 20, {-0.01, -0.01, 0}, {0.01, 0.01, 0.02});
  d.simulation.duration = 0.02;
  d.simulation.save_interval = 0.005;
  const auto dir = std::filesystem::temp_directory_path() / "demcal_engine_output_test";
  std::filesystem::remove_all(dir);
  OutputObserver streamed((dir / "streamed").string());
  const RunResult r = run(d, {}, {&streamed});
  write_simulation_output(r.trajectory, d, (dir / "after").string());
  const std::string csv = io::read_file((dir / "after" / "particles.csv").string());
  CHECK(csv.rfind("t,id,type,x,y,z,qw,qx,qy,qz,vx,vy,vz,wx,wy,wz\n", 0) == 0);
  CHECK(std::count(csv.begin(), csv.end(), '\n') == 1 + 5 * 20);
  CHECK(csv == io::read_file((dir / "streamed" / "particles.csv").string()));
  for (const char* sub : {"after", "streamed"}) {
    CHECK(std::filesystem::exists(dir / sub / "simulation.pvd"));
    CHECK(std::filesystem::exists(dir / sub / "vtk" / "spheres_000004.vtp"));
    const std::string geo = io::read_file((dir / sub / "vtk" / "geometry_000000.vtp").string());
    CHECK(geo.find("NumberOfPolys=\"10\"") != std::string::npos);  // 5 planes x 2 triangles
  }
  // A row reads back as the same doubles.
  std::istringstream rows(csv);
  std::string header, row;
  std::getline(rows, header);
  std::getline(rows, row);
  CHECK(row.find(",Ball,") != std::string::npos);
  const double x = std::stod(row.substr(row.find(",Ball,") + 6));
  CHECK(x == r.trajectory.frames[0].bodies[0].position[0]);
  std::filesystem::remove_all(dir);
}

// Speed figure for the report, hidden from the default run: 4000 spheres settling in a box.
// Run with: demcal_refsolver_tests "[.bench]"
TEST_CASE("benchmark: 4000 spheres settling in a box", "[.bench]") {
  io::Deck d = test::engine_deck(1e7, 0.3, 1000, 0.4, 0.5, -9.81);
  test::add_sphere_type(d, "Ball", 0.002);
  test::add_open_box(d, 0.04);
  test::add_box_factory(d, "Ball", 4000, {-0.04, -0.04, 0}, {0.04, 0.04, 0.12}, 11);
  d.simulation.duration = 0.3;
  d.simulation.save_interval = 0.1;
  for (int threads : {1, 2}) {
    Options o;
    o.threads = threads;
    const RunResult r = run(d, o);
    WARN("threads " << threads << ": " << r.summary.FullReport());
  }
}
