// demcal diagnose through the user's door: bad experiment files exit 2 with the file named and no
// output written; a good one writes diagnosis.json (the spec's keys), report.html and a deck that
// reads back.
#include <catch2/catch.hpp>

#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "cli/run_command.hpp"

using demcal::test::fresh_temp_dir;
using demcal::test::run_demcal;
using demcal::test::slurp;

namespace {
const std::string kData = DEMCAL_TEST_DATA_DIR;
}

TEST_CASE("demcal diagnose: bad experiment files exit 2, name the file and write nothing", "[cli][diagnose]") {
  struct Case {
    const char* file;
    const char* says;
  };
  const Case cases[] = {
      {"missing_recording.xml", "recording"},  {"wrong_unit_dimension.xml", "expected"},
      {"unknown_particle.xml", "particle"},    {"too_few_frames.xml", "frames"},
      {"non_monotonic_time.xml", "row"},       {"unknown_kind.xml", "kind"},
  };
  for (const auto& c : cases) {
    const std::string path = kData + "/experiments/broken/" + c.file;
    INFO(path);
    const std::string out = fresh_temp_dir("diag-bad") + "/out";
    const auto r = run_demcal("diagnose '" + path + "' -o '" + out + "'");
    CHECK(r.exit_code == 2);
    // The experiment or its recording (same stem) is named with the line.
    CHECK(r.err.find(std::filesystem::path(c.file).stem().string()) != std::string::npos);
    CHECK(r.err.find(c.says) != std::string::npos);
    CHECK_FALSE(std::filesystem::exists(out));
  }
}

TEST_CASE("demcal diagnose: a free-fall recording is consistent, the outputs are complete", "[cli][diagnose]") {
  const std::string out = fresh_temp_dir("diag-good") + "/out";
  const auto r = run_demcal("diagnose '" + kData + "/experiments/good/drop.xml' -o '" + out + "' --json -q");
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.out);
  for (const char* key : {"verdict", "effect", "located", "candidates", "rms_base", "rms_extended", "noise",
                          "parameters", "aic_base", "aic_extended", "deck"})
    CHECK(j.contains(key));
  CHECK(j["verdict"] == "consistent");
  CHECK(j["effect"] == "none");
  CHECK(j["noise"].get<double>() == Approx(0.2));
  CHECK(nlohmann::json::parse(slurp(out + "/diagnosis.json")) == j);
  const std::string html = slurp(out + "/report.html");
  CHECK(html.find("<svg") != std::string::npos);
  CHECK(html.find("consistent") != std::string::npos);
  // The written deck is a deck demcal reads, tests and simulates.
  const std::string deck = j["deck"].get<std::string>();
  CHECK(run_demcal("check '" + deck + "'").exit_code == 0);
  CHECK(run_demcal("test drop --deck '" + deck + "' --particle Pea --surface PMMA --repeats 1").exit_code == 0);
  CHECK(run_demcal("simulate '" + deck + "' -o '" + out + "/sim'").exit_code == 0);
}

TEST_CASE("demcal diagnose: a hidden air drag is named and its deck carries the drag", "[cli][diagnose]") {
  const std::string out = fresh_temp_dir("diag-drag") + "/out";
  const auto r = run_demcal("diagnose '" + std::string(DEMCAL_SOURCE_DIR) +
                            "/samples/diagnosis/air-drag/experiment.xml' -o '" + out + "' --json -q --jobs 2");
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j["verdict"] == "missing-physics");
  CHECK(j["effect"] == "air-drag");
  CHECK(j["rms_extended"].get<double>() < j["rms_base"].get<double>() / 3.0);
  CHECK(j["candidates"][0]["effect"] == "air-drag");
  CHECK_FALSE(j["located"].empty());
  // Real air: the fitted density within 20 % of 1.204 kg/m3 (the generator's Cd is another
  // correlation, so not exactly).
  double rho = 0;
  for (const auto& p : j["parameters"]["extended"])
    if (p["name"] == "physics:body-forces:air-drag:fluid_density") rho = p["value"].get<double>();
  CHECK(rho == Approx(1.204).epsilon(0.2));
  const std::string deck = slurp(j["deck"].get<std::string>());
  CHECK(deck.find("air-drag") != std::string::npos);
  CHECK(run_demcal("test drop --deck '" + j["deck"].get<std::string>() +
                   "' --particle Puff --surface PMMA --repeats 1").exit_code == 0);
}

TEST_CASE("demcal diagnose: a null recording whose noise is understated twofold stays consistent", "[cli][diagnose]") {
  // The drop-null sample with its 0.2 mm tracking noise declared as 0.1 mm: the base residual is
  // twice the stated noise but white, so no window is located and no effect may be named.
  const std::string dir = fresh_temp_dir("diag-noise");
  const std::string src = std::string(DEMCAL_SOURCE_DIR) + "/samples/diagnosis/";
  std::filesystem::copy_file(src + "deck.xml", dir + "/deck.xml");
  std::filesystem::create_directory(dir + "/case");
  std::filesystem::copy_file(src + "drop-null/recording.csv", dir + "/case/recording.csv");
  std::string xml = slurp(src + "drop-null/experiment.xml");
  const auto at = xml.find("position=\"0.2 mm\"");
  REQUIRE(at != std::string::npos);
  xml.replace(at, std::string("position=\"0.2 mm\"").size(), "position=\"0.1 mm\"");
  {
    std::FILE* f = std::fopen((dir + "/case/experiment.xml").c_str(), "w");
    REQUIRE(f);
    std::fputs(xml.c_str(), f);
    std::fclose(f);
  }
  const auto r = run_demcal("diagnose '" + dir + "/case/experiment.xml' -o '" + dir + "/out' --json -q");
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j["verdict"] == "consistent");
  CHECK(j["effect"] == "none");
  CHECK(j["rms_base"].get<double>() > 1.5 * j["noise"].get<double>());  // the noise really is understated
  CHECK(j["located"].empty());
}

TEST_CASE("demcal diagnose: --effect takes one name, checked before any simulation", "[cli][diagnose]") {
  const std::string experiment = "\"" + std::string(DEMCAL_SOURCE_DIR) + "/samples/diagnosis/air-drag/experiment.xml\"";
  const std::string dir = fresh_temp_dir("diagnose-effect");
  // A misspelt effect is refused at once, naming the catalogue (no base fit is run first).
  const auto typo = run_demcal("diagnose --effect air-dragg " + experiment + " -o \"" + dir + "/out\"");
  CHECK(typo.exit_code == 2);
  CHECK(typo.err.find("demcal: --effect 'air-dragg': expected one of air-drag, ") == 0);
  CHECK(typo.err.find("diagnose: base fit") == std::string::npos);
  CHECK_FALSE(std::filesystem::exists(dir + "/out"));
  // Written before the experiment file, --effect leaves the file to the positional argument.
  const auto before = run_demcal("diagnose --effect air-drag " + experiment + " -o \"" + dir + "/out\" --json");
  CHECK(before.exit_code == 0);
  CHECK(nlohmann::json::parse(before.out)["effect"] == "air-drag");
  std::filesystem::remove_all(dir);
}
