// `demcal simulate` and `demcal bench` as a user runs them: a spec-written deck in, particles.csv
// out, and the analytic result recovered from the CSV alone.
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "run_command.hpp"

using demcal::test::run_demcal;
namespace fs = std::filesystem;

namespace {

const std::string samples = std::string(DEMCAL_SOURCE_DIR) + "/samples/verification/";

struct Row {
  double t;
  long id;
  std::string type;
  double v[13];  // x y z qw qx qy qz vx vy vz wx wy wz
};

/// Parse particles.csv (after its header line) with nothing but the standard library.
std::vector<Row> parse_rows(const std::string& csv) {
  std::vector<Row> rows;
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::stringstream ls(line);
    for (std::string cell; std::getline(ls, cell, ',');) f.push_back(cell);
    REQUIRE(f.size() == 16);
    Row r;
    r.t = std::stod(f[0]);
    r.id = std::stol(f[1]);
    r.type = f[2];
    for (int k = 0; k < 13; ++k) r.v[k] = std::stod(f[3 + k]);
    rows.push_back(r);
  }
  return rows;
}

}  // namespace

TEST_CASE("demcal simulate: the drop deck's free fall and rebound, read back from particles.csv",
          "[cli][simulate]") {
  const auto dir = demcal::test::fresh_temp_dir("simulate");
  const auto r = run_demcal("simulate \"" + samples + "drop.xml\" -o \"" + dir + "\"");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  for (const char* s : {"Steps", "Simulated time", "Wall time", "Contacts per second", "Largest overlap"})
    CHECK(r.out.find(s) != std::string::npos);
  CHECK(fs::exists(dir + "/simulation.pvd"));
  CHECK(fs::exists(dir + "/vtk/spheres_000000.vtp"));
  CHECK(fs::exists(dir + "/vtk/geometry_000000.vtp"));
  CHECK_FALSE(fs::exists(dir + "/particles.csv.partial"));

  const std::string csv = demcal::test::slurp(dir + "/particles.csv");
  CHECK(csv.substr(0, csv.find('\n')) == "t,id,type,x,y,z,qw,qx,qy,qz,vx,vy,vz,wx,wy,wz");
  const auto rows = parse_rows(csv);
  REQUIRE(rows.size() == 301);  // t = 0, 1 ms, ..., 300 ms
  CHECK(rows.front().t == 0.0);
  CHECK(rows.back().t == Approx(0.3).epsilon(1e-12));

  // The deck: R = 5 mm, z0 = 0.1 m, v0 = (0.1, 0, 0.5) m/s, g = 9.81, e = 0.5.
  const double R = 0.005, z0 = 0.1, vz0 = 0.5, vx0 = 0.1, g = 9.81, e = 0.5;
  // Free flight until the surface touches the floor: z0 + vz0 t - g t^2/2 = R.
  const double t_hit = (vz0 + std::sqrt(vz0 * vz0 + 2 * g * (z0 - R))) / g;
  const double v_hit = std::sqrt(vz0 * vz0 + 2 * g * (z0 - R));
  int before = 0, after = 0;
  for (const Row& row : rows) {
    CHECK(row.id == 0);
    CHECK(row.type == "ball");
    const double t = row.t, z = row.v[2], vz = row.v[9];
    if (t < t_hit - 1e-3) {
      // Velocity Verlet integrates the constant gravity exactly: the parabola to 1e-6 relative.
      const double z_exact = z0 + vz0 * t - 0.5 * g * t * t;
      CHECK(std::abs(z - z_exact) <= 1e-6 * z_exact);
      CHECK(std::abs(row.v[0] - vx0 * t) <= 1e-6 * std::max(vx0 * t, 1e-9));
      ++before;
    } else if (t > t_hit + 2e-3) {
      // Free flight after the bounce (the contact lasts ~0.25 ms): the normal speed with which it
      // left the floor (at z = R) follows from energy, v_out^2 = vz^2 + 2 g (z - R).
      const double v_out = std::sqrt(vz * vz + 2 * g * (z - R));
      CHECK(std::abs(v_out / v_hit - e) <= 0.015 * e);
      ++after;
    }
  }
  CHECK(before > 150);
  CHECK(after > 50);
  fs::remove_all(dir);
}

TEST_CASE("demcal simulate: --duration and --save-interval take units", "[cli][simulate]") {
  const auto dir = demcal::test::fresh_temp_dir("simulate-units");
  const auto r = run_demcal("simulate \"" + samples + "drop.xml\" -o \"" + dir +
                            "\" --duration \"20 ms\" --save-interval \"5 ms\" --threads 2");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const auto rows = parse_rows(demcal::test::slurp(dir + "/particles.csv"));
  REQUIRE(rows.size() == 5);  // 0, 5, 10, 15, 20 ms
  CHECK(rows.back().t == Approx(0.02).epsilon(1e-12));
  CHECK(r.err.find("warning") == std::string::npos);
  // An interval below the deck's 2 us step saves every step, and says so (with how many states:
  // 500 steps in 1 ms, and the start).
  const auto every = run_demcal("simulate \"" + samples + "drop.xml\" -o \"" + dir +
                                "/every\" --duration \"1 ms\" --save-interval \"1e-9 s\"");
  REQUIRE(every.exit_code == 0);
  CHECK(every.err.find("demcal: warning: save interval 1e-09 s is shorter than the time step 2e-06 s: a state is "
                       "saved at every step (about 501 states)") != std::string::npos);
  fs::remove_all(dir);
}

TEST_CASE("demcal simulate: bad input exits 2", "[cli][simulate]") {
  const auto dir = demcal::test::fresh_temp_dir("simulate-bad");
  CHECK(run_demcal("simulate \"" + samples + "no-such-deck.xml\" -o \"" + dir + "\"").exit_code == 2);
  const auto r = run_demcal("simulate \"" + samples + "drop.xml\" -o \"" + dir + "\" --duration \"5 kg\"");
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("--duration") != std::string::npos);
  CHECK(run_demcal("simulate \"" + samples + "drop.xml\"").exit_code == 2);  // no -o
  fs::remove_all(dir);
}

TEST_CASE("demcal simulate: an unstable deck exits 3 naming the body", "[cli][simulate]") {
  const auto dir = demcal::test::fresh_temp_dir("simulate-unstable");
  const auto r = run_demcal("simulate \"" + samples + "unstable.xml\" -o \"" + dir + "\"");
  CHECK(r.exit_code == 3);
  CHECK(r.err.find("body 0 (ball)") != std::string::npos);
  CHECK(r.err.find("time step") != std::string::npos);
  // What was saved before the failure is complete; nothing half-written is left.
  CHECK_FALSE(fs::exists(dir + "/particles.csv.partial"));
  const std::string csv = demcal::test::slurp(dir + "/particles.csv");
  CHECK(csv.rfind("t,id,type,x,y,z,qw,qx,qy,qz,vx,vy,vz,wx,wy,wz\n", 0) == 0);
  fs::remove_all(dir);
}

TEST_CASE("demcal bench: a small run prints its speed figures", "[cli][bench]") {
  const auto r = run_demcal("bench --spheres 200 --steps 50");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  for (const char* s : {"200 spheres", "Sphere-steps/s", "Contacts/s", "Wall time"})
    CHECK(r.out.find(s) != std::string::npos);
  CHECK(run_demcal("bench --spheres 0").exit_code == 2);
}
