// The main door: `demcal check` and `demcal convert` on real decks, as a user runs them.
#include <catch2/catch.hpp>
#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <regex>

#include "run_command.hpp"

using demcal::test::run_demcal;
namespace fs = std::filesystem;

static const std::string kungpao = std::string(DEMCAL_SOURCE_DIR) + "/samples/kung-pao/deck.xml";

TEST_CASE("demcal --help lists every command and exit codes", "[cli]") {
  const auto r = run_demcal("--help");
  CHECK(r.exit_code == 0);
  for (const char* c : {"check", "convert"}) CHECK(r.out.find(c) != std::string::npos);
  CHECK(r.out.find("Exit codes") != std::string::npos);
  CHECK(run_demcal("check --help").out.find("--json") != std::string::npos);
}

TEST_CASE("demcal without a command or with an unknown option exits 2", "[cli]") {
  CHECK(run_demcal("").exit_code == 2);
  CHECK(run_demcal("check --no-such-option x.xml").exit_code == 2);
  CHECK(run_demcal("frobnicate").exit_code == 2);
}

TEST_CASE("demcal check summarises the Kung Pao deck", "[cli]") {
  const auto r = run_demcal("check \"" + kungpao + "\"");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  for (const char* s : {"Chicken", "Peanut", "Scallion", "PMMA", "Rayleigh", "recommended step", "sphericity",
                        "every needed interaction is defined"})
    CHECK(r.out.find(s) != std::string::npos);
}

TEST_CASE("demcal check --json parses and carries the same figures", "[cli]") {
  const auto r = run_demcal("check --json \"" + kungpao + "\"");
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.out);
  REQUIRE(j["particle_types"].size() == 3);
  CHECK(j["missing_interactions"] == 0);
  // Chicken: 1085 kg/m3, a piece of about 17 x 15 x 13 mm weighs a few grams.
  for (const auto& t : j["particle_types"]) {
    CHECK(t["mass"].get<double>() > 1e-4);
    CHECK(t["mass"].get<double>() < 1e-2);
    CHECK(t["sphericity"].get<double>() > 0.5);
    CHECK(t["sphericity"].get<double>() <= 1.0);
  }
  const double rayleigh = j["time_step"]["smallest_rayleigh_time"].get<double>();
  CHECK(j["time_step"]["recommended"].get<double>() == Approx(0.2 * rayleigh).epsilon(1e-12));
  // The smallest Rayleigh time is the minimum over materials that particles are made of.
  double smallest = 1e9;
  for (const auto& m : j["materials"])
    if (!m["rayleigh_time"].is_null()) smallest = std::min(smallest, m["rayleigh_time"].get<double>());
  CHECK(smallest == rayleigh);
}

TEST_CASE("demcal convert round-trips the Kung Pao deck", "[cli]") {
  const auto dir = demcal::test::fresh_temp_dir("convert");
  const auto once = dir + "/once.xml", twice = dir + "/twice.xml", js = dir + "/deck.json";
  REQUIRE(run_demcal("convert \"" + kungpao + "\" --to xml -o \"" + once + "\"").exit_code == 0);
  REQUIRE(run_demcal("convert \"" + once + "\" --to xml -o \"" + twice + "\"").exit_code == 0);
  CHECK(demcal::test::slurp(once) == demcal::test::slurp(twice));
  REQUIRE(run_demcal("convert \"" + kungpao + "\" --to json -o \"" + js + "\"").exit_code == 0);
  const auto j = nlohmann::json::parse(demcal::test::slurp(js));
  CHECK(j["units"] == "SI");
  CHECK(j["materials"].size() >= 4);
  // The same figures in both outputs: the check of the normalised deck equals the original's.
  const auto a = nlohmann::json::parse(run_demcal("check --json \"" + kungpao + "\"").out);
  auto b = nlohmann::json::parse(run_demcal("check --json \"" + once + "\"").out);
  b["file"] = a["file"];
  CHECK(a == b);
  fs::remove_all(dir);
}

TEST_CASE("demcal convert refuses to overwrite its input", "[cli]") {
  const auto dir = demcal::test::fresh_temp_dir("overwrite");
  const auto copy = dir + "/deck.xml";
  fs::copy_file(kungpao, copy);
  const auto before = demcal::test::slurp(copy);
  const auto r = run_demcal("convert \"" + copy + "\" --to xml -o \"" + copy + "\"");
  CHECK(r.exit_code == 2);
  CHECK(demcal::test::slurp(copy) == before);
  fs::remove_all(dir);
}

TEST_CASE("every broken deck of the corpus exits 2 with file:line messages", "[cli]") {
  const fs::path corpus = fs::path(DEMCAL_TEST_DATA_DIR) / "decks" / "broken";
  REQUIRE(fs::is_directory(corpus));
  int n = 0;
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(corpus))
    if (e.path().extension() == ".xml") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  for (const auto& f : files) {
    INFO(f.string());
    const auto r = run_demcal("check \"" + f.string() + "\"");
    CHECK(r.exit_code == 2);
    CHECK(r.out.empty());
    // file:line: element...
    const std::regex located(std::regex_replace(f.filename().string(), std::regex(R"([.])"), R"(\.)") + R"(:[0-9]+: )");
    CHECK(std::regex_search(r.err, located));
    ++n;
  }
  CHECK(n >= 15);
}

TEST_CASE("a missing deck file is a clear error, exit 2", "[cli]") {
  const auto r = run_demcal("check /nonexistent/deck.xml");
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("/nonexistent/deck.xml") != std::string::npos);
}

TEST_CASE("demcal check --parameters lists every parameter path with its value, as --set takes them", "[cli]") {
  const auto r = run_demcal("check \"" + kungpao + "\" --parameters");
  REQUIRE(r.exit_code == 0);
  CHECK(r.out.find("interaction:Chicken:PMMA:static_friction = 0.308\n") != std::string::npos);  // the paper's
  CHECK(r.out.find("jkr:Chicken:Peanut:surface_energy = 0.653\n") != std::string::npos);
  // As many lines as the deck has parameters: the count an unknown path's message gives.
  const auto lines = std::count(r.out.begin(), r.out.end(), '\n');
  const auto bad = run_demcal("test drop --deck \"" + kungpao +
                              "\" --particle Peanut --surface PMMA --set interaction:Peanut:PMMA:restitutoin=0.3");
  CHECK(bad.exit_code == 2);
  CHECK(bad.err.find(fmt::format("the nearest of this deck's {} parameters", lines)) != std::string::npos);
  CHECK(bad.err.find(":\n  interaction:Peanut:PMMA:restitution\n") != std::string::npos);
}
