// The bench scene of the solver issue, exported by the LIGGGHTS writer (what `demcal bench
// --engine liggghts` runs: refsolver::bench_deck through io::export_liggghts), is the same input as
// the hand-written samples/bench/in.bench with gen_positions.py in everything that decides the
// physics: the spheres (count, radius, mass, positions bit for bit, at rest), the walls (planes
// and where they are), the contact law (pair_style and wall models, every per-pair value the
// spheres meet), time step, gravity and neighbour skin. Parsing only, no run: the box, bins,
// ghost cutoff, dumps and atom types of the walls may differ (the export gives the walls their own
// material; every matrix entry a sphere meets is checked instead).
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "demcal/io/liggghts_export.hpp"
#include "demcal/refsolver/bench.hpp"

namespace {

using namespace demcal;
using Words = std::vector<std::string>;

/// The commands of a LIGGGHTS script: comments cut, `${name}` replaced from `vars`, split into
/// words. Lines are not continued (neither script uses '&').
std::vector<Words> commands(const std::string& script, const std::map<std::string, std::string>& vars) {
  std::vector<Words> out;
  std::istringstream in(script);
  std::string line;
  while (std::getline(in, line)) {
    line = line.substr(0, line.find('#'));
    for (const auto& [name, value] : vars)
      for (std::size_t at; (at = line.find("${" + name + "}")) != std::string::npos;)
        line.replace(at, name.size() + 3, value);
    std::istringstream ws(line);
    Words w;
    for (std::string t; ws >> t;) w.push_back(t);
    if (!w.empty()) out.push_back(w);
  }
  return out;
}

/// Commands whose first word is `verb` and, when `key` is given, one of whose words is `key`.
std::vector<Words> with(const std::vector<Words>& cmds, const std::string& verb, const std::string& key = "") {
  std::vector<Words> out;
  for (const auto& c : cmds) {
    if (c[0] != verb) continue;
    bool has = key.empty();
    for (const auto& w : c) has = has || w == key;
    if (has) out.push_back(c);
  }
  return out;
}

/// The numbers after word `key` of command c.
std::vector<double> after(const Words& c, const std::string& key) {
  std::vector<double> v;
  bool on = false;
  for (const auto& w : c) {
    if (on) {
      char* end = nullptr;
      const double x = std::strtod(w.c_str(), &end);
      if (*end != '\0') break;
      v.push_back(x);
    }
    on = on || w == key;
  }
  return v;
}

/// Value of fix property/global `name` for atom types a, b (1-based) of a peratomtype or
/// peratomtypepair fix (b ignored for peratomtype).
double property(const std::vector<Words>& cmds, const std::string& name, int a, int b = 1) {
  for (const auto& c : with(cmds, "fix", name)) {
    if (c.size() < 6 || c[3] != "property/global" || c[4] != name) continue;
    if (c[5] == "peratomtype") return after(c, "peratomtype").at(static_cast<std::size_t>(a - 1));
    const std::vector<double> v = after(c, "peratomtypepair");
    const int n = static_cast<int>(v.at(0));
    return v.at(static_cast<std::size_t>(1 + (a - 1) * n + (b - 1)));
  }
  FAIL("no fix property/global " << name);
  return 0.0;
}

/// The planes of primitive walls: "xplane 0.075" etc., with the contact law: the model words before
/// `primitive` and the model keywords after the plane.
struct Walls {
  std::multiset<std::pair<std::string, double>> planes;
  std::set<std::string> models;  // the words between wall/gran and primitive
  std::set<int> types;
};
Walls walls(const std::vector<Words>& cmds) {
  Walls w;
  for (const auto& c : with(cmds, "fix", "wall/gran")) {
    std::string model;
    std::size_t k = 4;
    for (; k < c.size() && c[k] != "primitive"; ++k) model += (model.empty() ? "" : " ") + c[k];
    REQUIRE(k + 4 < c.size());
    REQUIRE(c[k + 1] == "type");
    w.types.insert(std::stoi(c[k + 2]));
    w.planes.insert({c[k + 3], std::stod(c[k + 4])});
    // Model keywords follow the plane (torsionTorque on): part of the contact law.
    for (std::size_t j = k + 5; j < c.size(); ++j) model += " " + c[j];
    w.models.insert(model);
  }
  return w;
}

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  REQUIRE(in.good());
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// Output of a shell command ("" when it cannot be started).
std::string run_capture(const std::string& cmd) {
  std::string out;
  FILE* p = ::popen(cmd.c_str(), "r");
  if (!p) return out;
  char buf[4096];
  for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, p)) > 0;) out.append(buf, n);
  if (::pclose(p) != 0) out.clear();
  return out;
}

}  // namespace

TEST_CASE("liggghts bench: the exported bench deck is samples/bench/in.bench in effect", "[liggghts][bench]") {
  // N = 1000: n = ceil(sqrt(100)) = 10 columns, L = 75 mm, 10 layers; small enough to parse in
  // well under a second, large enough for several layers and jitter draws.
  constexpr long N = 1000;
  const std::string dir = std::string(DEMCAL_SOURCE_DIR) + "/samples/bench";
  refsolver::BenchSpec spec;
  spec.spheres = N;
  const io::Deck deck = refsolver::bench_deck(spec);
  io::LiggghtsExportOptions eo;
  eo.save_interval = deck.simulation.duration;  // as cmd_bench.cpp: two frames
  const io::LiggghtsExport ex = io::export_liggghts(deck, eo);
  const auto exp = commands(ex.files.at(ex.main_file), {});

  // in.bench's own formulas for n and L, pinned here, then evaluated by the test.
  const std::string bench_text = slurp(dir + "/in.bench");
  const auto raw = commands(bench_text, {});
  REQUIRE(with(raw, "variable", "n").at(0) == Words{"variable", "n", "equal", "ceil(sqrt(${N}/10))"});
  REQUIRE(with(raw, "variable", "L").at(0) == Words{"variable", "L", "equal", "${n}*0.0075"});
  const long n = static_cast<long>(std::ceil(std::sqrt(N / 10.0)));
  const double L = n * 0.0075;
  REQUIRE(n == refsolver::bench_columns(N));
  REQUIRE(L == refsolver::bench_box_side(N));
  char lbuf[64];
  std::snprintf(lbuf, sizeof lbuf, "%.17g", L);
  const auto ben = commands(bench_text, {{"N", std::to_string(N)}, {"n", std::to_string(n)}, {"L", lbuf}});

  SECTION("contact law, time step, gravity, skin") {
    REQUIRE(with(ben, "pair_style").size() == 1);
    CHECK(with(exp, "pair_style").at(0) == with(ben, "pair_style").at(0));
    CHECK(with(exp, "pair_coeff").at(0) == with(ben, "pair_coeff").at(0));
    CHECK(after(with(exp, "timestep").at(0), "timestep") == after(with(ben, "timestep").at(0), "timestep"));
    // gravity: magnitude and direction (the ids differ).
    const Words ge = with(exp, "fix", "gravity").at(0), gb = with(ben, "fix", "gravity").at(0);
    CHECK(std::stod(ge[4]) == std::stod(gb[4]));
    CHECK(after(ge, "vector") == after(gb, "vector"));
    CHECK(after(with(exp, "neighbor").at(0), "neighbor") == after(with(ben, "neighbor").at(0), "neighbor"));
    CHECK(with(exp, "soft_particles").size() == 1);  // E = 3.45 MPa < 5 MPa, as in.bench says
    CHECK(with(ben, "soft_particles").size() == 1);
    CHECK(with(exp, "hard_particles").empty());
  }

  SECTION("every material value a sphere meets") {
    // in.bench: one atom type for spheres and walls. The export: type 1 = Sphere, 2 = Wall.
    REQUIRE(ex.atom_types == std::vector<std::string>{"Sphere", "Wall"});
    for (int t : {1, 2}) {
      // E = 2 (1 + nu) G of G = E / (2 (1 + nu)): equal to rounding.
      CHECK(property(exp, "youngsModulus", t) == Approx(property(ben, "youngsModulus", 1)).epsilon(1e-15));
      CHECK(property(exp, "poissonsRatio", t) == property(ben, "poissonsRatio", 1));
    }
    for (const char* name : {"coefficientRestitution", "coefficientFriction", "coefficientRollingFriction"})
      for (int other : {1, 2}) {
        INFO(name << " (1, " << other << ")");
        CHECK(property(exp, name, 1, other) == property(ben, name, 1, 1));
        CHECK(property(exp, name, other, 1) == property(ben, name, 1, 1));
      }
    CHECK(with(exp, "fix", "cohesionEnergyDensity").empty());
    CHECK(with(ben, "fix", "cohesionEnergyDensity").empty());
  }

  SECTION("walls: the same five planes with the same model") {
    const Walls we = walls(exp), wb = walls(ben);
    CHECK(wb.planes.size() == 5);
    CHECK(we.planes == wb.planes);  // x 0, x L, y 0, y L, z 0 (L as in.bench evaluates it)
    CHECK(we.models == wb.models);
    CHECK(we.models.size() == 1);
    // cdt with the spin about the normal opposed too, as demcal's RVD opposes the whole spin.
    CHECK(*we.models.begin() == "model hertz tangential history rolling_friction cdt torsionTorque on");
    CHECK(we.types == std::set<int>{2});  // the Wall material: its values were checked above
    CHECK(with(exp, "fix", "mesh/surface").empty());
  }

  SECTION("spheres: count, radius, density, rest, positions bit for bit") {
    const std::string gen = run_capture("python3 '" + dir + "/gen_positions.py' " + std::to_string(N));
    if (gen.empty()) {
      WARN("python3 could not run samples/bench/gen_positions.py: positions not compared");
      return;
    }
    const auto bpos = commands(gen, {});
    const auto epos = with(exp, "create_atoms");
    REQUIRE(bpos.size() == static_cast<std::size_t>(N));
    REQUIRE(epos.size() == static_cast<std::size_t>(N));
    long same = 0;
    for (std::size_t k = 0; k < bpos.size(); ++k) {
      REQUIRE(bpos[k][1] == "1");
      REQUIRE(epos[k][1] == "1");  // the Sphere type
      same += after(epos[k], "single") == after(bpos[k], "single");
    }
    CHECK(same == N);
    // Radius and density: in.bench sets them for the group, the export per atom.
    const double d_b = after(with(ben, "set", "diameter").at(0), "diameter").at(0);
    const double rho_b = after(with(ben, "set", "density").at(0), "density").at(0);
    const auto sets = with(exp, "set", "diameter");
    REQUIRE(sets.size() == static_cast<std::size_t>(N));
    long ok = 0;
    for (const auto& c : sets) {
      bool at_rest = true;
      for (const char* v : {"vx", "vy", "vz", "omegax", "omegay", "omegaz"}) at_rest = at_rest && after(c, v) == std::vector<double>{0};
      ok += after(c, "diameter").at(0) == d_b && std::abs(after(c, "density").at(0) / rho_b - 1) < 1e-14 &&
            at_rest;
    }
    CHECK(ok == N);
    CHECK(with(ben, "velocity").at(0) == Words{"velocity", "all", "set", "0", "0", "0"});
    // Both integrate every sphere (the export's group `singles` is atoms 1..N) with nve/sphere.
    CHECK(with(exp, "fix", "nve/sphere").size() == 1);
    CHECK(with(exp, "group", "singles").back() == Words{"group", "singles", "id", "<>", "1", std::to_string(N)});
    CHECK(with(exp, "fix", "insert/pack").empty());
  }

  SECTION("the same number of steps") {
    long steps_b = 0;
    for (const auto& c : with(ben, "run")) steps_b += std::stol(c[1]);
    long steps_e = 0;
    for (const auto& c : with(exp, "run")) steps_e += std::stol(c[1]);
    CHECK(steps_b == spec.steps);
    CHECK(steps_e == spec.steps);
  }
}
