// `demcal test` as a user runs it: the Kung Pao deck, text and JSON from the same numbers, set-up
// values with units, --set, repeats, VTK output and the errors a user can make.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "run_command.hpp"

using demcal::test::run_demcal;
namespace fs = std::filesystem;

namespace {
const std::string deck = "--deck " + std::string(DEMCAL_SOURCE_DIR) + "/samples/kung-pao/deck.xml";
}

TEST_CASE("demcal test --help lists every rig's set-up values", "[cli][test]") {
  const auto r = run_demcal("test --help");
  REQUIRE(r.exit_code == 0);
  CHECK(r.out.find("drop_height = 300 mm (length)") != std::string::npos);
  CHECK(r.out.find("drop (rebound height in mm)") != std::string::npos);
}

TEST_CASE("demcal test drop: text and JSON agree, set-up values take units", "[cli][test]") {
  const std::string spec = "test drop " + deck + " --particle Peanut --surface PMMA --repeats 3 --seed 4 --jobs 1";
  const auto text = run_demcal(spec + " --setup drop_height=200mm");
  REQUIRE(text.exit_code == 0);
  CHECK(text.out.rfind("rebound height ", 0) == 0);
  CHECK(text.out.find("(3 repeats)") != std::string::npos);
  const auto js = run_demcal(spec + " --setup drop_height=20cm --json");
  REQUIRE(js.exit_code == 0);
  const auto j = nlohmann::json::parse(js.out);
  // The text names the spread and the standard error (SD / sqrt 3) the JSON gives.
  CHECK(text.out.find(fmt::format(", SD {:.2g}, standard error {:.2g} (3 repeats)", j["std_dev"].get<double>(),
                                  j["std_error"].get<double>())) != std::string::npos);
  CHECK(j["std_error"].get<double>() == Approx(j["std_dev"].get<double>() / std::sqrt(3.0)));
  CHECK(j["kind"] == "drop");
  CHECK(j["unit"] == "mm");
  CHECK(j["spec"]["setup"]["drop_height"].get<double>() == Approx(0.2));
  REQUIRE(j["repeats"].size() == 3);
  CHECK(j["repeats"][0]["seed"] == 4);
  CHECK(j["value"].get<double>() == Approx(1000 * j["value_si"].get<double>()));
  const double e = j["extras"]["restitution"].get<double>();
  CHECK(e > 0);
  CHECK(e < 0.3);  // input 0.252 for peanut on PMMA; spin only takes energy away (5 % slack above)
  // The same seeds and set-up (200 mm = 20 cm) give the same mean, printed to 4 digits.
  char mean[32];
  std::snprintf(mean, sizeof mean, "%.4g mm", j["value"].get<double>());
  CHECK(text.out.find(mean) != std::string::npos);
}

TEST_CASE("demcal test drop --set changes the deck before the test", "[cli][test]") {
  const std::string spec = "test drop " + deck + " --particle Peanut --surface PMMA --json --seed 2";
  const auto base = run_demcal(spec);
  const auto bouncy = run_demcal(spec + " --set interaction:Peanut:PMMA:restitution=0.8");
  REQUIRE(base.exit_code == 0);
  REQUIRE(bouncy.exit_code == 0);
  const double h0 = nlohmann::json::parse(base.out)["value_si"].get<double>();
  const double h1 = nlohmann::json::parse(bouncy.out)["value_si"].get<double>();
  CHECK(h1 > 2 * h0);  // same seed, same landing; e 0.252 -> 0.8
}

TEST_CASE("demcal test drop --vtk writes ParaView files per repeat", "[cli][test]") {
  const std::string dir = demcal::test::fresh_temp_dir("cli-test-vtk");
  const auto r = run_demcal("test drop " + deck + " --particle Chicken --surface PMMA --repeats 2 --vtk " + dir);
  REQUIRE(r.exit_code == 0);
  CHECK(fs::exists(fs::path(dir) / "repeat_0" / "simulation.pvd"));
  CHECK(fs::exists(fs::path(dir) / "repeat_1" / "particles.csv"));
}

TEST_CASE("demcal test: user errors exit 2 with a message", "[cli][test]") {
  const std::string base = "test drop " + deck + " --surface PMMA";
  auto r = run_demcal(base + " --particle Chicken --setup ramp_angle=30deg");
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("drop_height") != std::string::npos);
  r = run_demcal(base + " --particle Chicken --setup drop_height=3kg");
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("length") != std::string::npos);
  r = run_demcal(base + " --particle Tofu");
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("Tofu") != std::string::npos);
  r = run_demcal(base);
  CHECK(r.exit_code == 2);
  r = run_demcal("test bounce " + deck + " --particle Chicken --surface PMMA");
  CHECK(r.exit_code == 2);
}


TEST_CASE("demcal test: a set-up value without its unit, or given twice, or a funnel off the repose test, is refused",
          "[cli][test]") {
  const std::string drop = "test drop --deck \"" + std::string(DEMCAL_SOURCE_DIR) +
                           "/samples/kung-pao/deck.xml\" --particle Peanut --surface PMMA";
  // 300 would be 300 m: the drop would be a fall of 77 m/s, reported as an unstable simulation.
  const auto bare = run_demcal(drop + " --setup drop_height=300");
  CHECK(bare.exit_code == 2);
  CHECK(bare.err == "demcal: --setup drop_height=300: a number without its unit (it would be SI: 300 m), expected e.g. "
                    "'drop_height=300 mm' (a length)\n");
  const auto twice = run_demcal(drop + " --setup drop_height=100mm --setup drop_height=300mm");
  CHECK(twice.exit_code == 2);
  CHECK(twice.err == "demcal: --setup drop_height: given twice, expected each set-up value once\n");
  // A funnel belongs to the repose test: elsewhere it would be ignored, and so would a typo in it.
  const auto funnel = run_demcal(drop + " --funnel Wood");
  CHECK(funnel.exit_code == 2);
  CHECK(funnel.err == "demcal: --funnel Wood: the drop test has no funnel (repose tests only)\n");
  // An unsigned seed: CLI11 alone would read -1 as 2^64 - 1.
  const auto seed = run_demcal(drop + " --seed -1");
  CHECK(seed.exit_code == 2);
  CHECK(seed.err.find("--seed: expected a whole number >= 0, got -1") == 0);
  // A time is what a bare number says (seconds), and 0 is 0 in any unit.
  CHECK(run_demcal("test sliding --deck \"" + std::string(DEMCAL_SOURCE_DIR) +
                   "/samples/kung-pao/deck.xml\" --particle Chicken --surface PMMA --setup settle_time=0.1 "
                   "--setup start_angle=0")
            .exit_code == 0);
}
