// `demcal sweep` and `demcal solve` on the Kung Pao sample as a user runs them: the paper's
// friction step (chicken on PMMA, lab angle 18.6 deg), JSON and plot output, and the errors.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "run_command.hpp"

using demcal::test::run_demcal;

namespace {
const std::string kDeck = "--deck " + std::string(DEMCAL_SOURCE_DIR) + "/samples/kung-pao/deck.xml";
const std::string kSliding = "sliding " + kDeck + " --particle Chicken --surface PMMA --param interaction:Chicken:PMMA:static_friction";
// A piece lying on a flat face slides at tan(theta) = mu to within its contact-point geometry:
// the estimate at 18.6 deg must be near tan(18.6 deg) = 0.3365.
const double kTan = std::tan(18.6 * M_PI / 180);
}  // namespace

TEST_CASE("demcal sweep sliding: table, fit and the friction at the lab angle", "[cli][sweep]") {
  const std::string dir = demcal::test::fresh_temp_dir("sweep");
  const auto r = run_demcal("sweep " + kSliding + " --values 0.2:0.4:0.1 --repeats 1 --fit linear --target 18.6deg --json --plot " +
                            dir + "/sweep.svg");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.out);
  REQUIRE(j["points"].size() == 3);
  CHECK(j["points"][1]["parameter"].get<double>() == Approx(0.3));
  CHECK(j["fit"]["model"] == "linear");
  const double mu = j["estimate"].get<double>();
  CHECK(mu == Approx(kTan).margin(0.02));
  CHECK(j["estimate_inside_range"] == true);
  CHECK(j["simulations"] == 3);
  CHECK(demcal::test::slurp(dir + "/sweep.svg").find("<svg") != std::string::npos);

  const auto text = run_demcal("sweep " + kSliding + " --values 0.2:0.4:0.1 --repeats 1 --fit linear --target 18.6deg");
  REQUIRE(text.exit_code == 0);
  CHECK(text.out.find("estimate interaction:Chicken:PMMA:static_friction = ") != std::string::npos);

  // The sliding angle rises with friction: with that trend given, the rising line is read as is.
  const auto rising = run_demcal("sweep " + kSliding +
                                 " --values 0.2:0.4:0.1 --repeats 1 --fit linear --target 18.6deg --direction response"
                                 " --trend rising --json");
  INFO(rising.err);
  REQUIRE(rising.exit_code == 0);
  const auto jr = nlohmann::json::parse(rising.out);
  CHECK(jr["monotone"].empty());
  CHECK(jr["estimate"].get<double>() == Approx(kTan).margin(0.02));
}

TEST_CASE("demcal solve sliding: the direct inverse agrees with the sweep", "[cli][solve]") {
  const auto r = run_demcal("solve " + kSliding + " --bounds 0.1:0.6 --target 18.6deg --tolerance 0.05deg --repeats 1 --json");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j["converged"] == true);
  CHECK(j["estimate_si"].get<double>() == Approx(kTan).margin(0.02));
  CHECK(std::abs(j["residual_si"].get<double>()) <= 0.05 * M_PI / 180);
  CHECK(j["simulations"].get<int>() <= 8);
}

TEST_CASE("demcal sweep and solve: bad input is exit code 2 with the reason", "[cli][sweep][solve]") {
  const auto bad_path = run_demcal("sweep sliding " + kDeck +
                                   " --particle Chicken --surface PMMA --param interaction:Chicken:PMMA:friction --values 0.1:0.2:0.1");
  CHECK(bad_path.exit_code == 2);
  CHECK(bad_path.err.find("static_friction") != std::string::npos);  // lists what exists
  const auto bad_values = run_demcal("sweep " + kSliding + " --values 0.1:0.5");
  CHECK(bad_values.exit_code == 2);
  CHECK(bad_values.err.find("FROM:TO:STEP") != std::string::npos);
  const auto bad_trend = run_demcal("sweep " + kSliding + " --values 0.2:0.4:0.1 --trend rising");
  CHECK(bad_trend.exit_code == 2);
  CHECK(bad_trend.err.find("--trend needs --direction response") != std::string::npos);
  const auto bad_target = run_demcal("solve " + kSliding + " --bounds 0.1:0.6 --target 18.6mm");
  CHECK(bad_target.exit_code == 2);
  CHECK(bad_target.err.find("angle") != std::string::npos);
  const auto bad_bounds = run_demcal("solve " + kSliding + " --bounds 0.6:0.1 --target 18.6deg");
  CHECK(bad_bounds.exit_code == 2);
  CHECK(bad_bounds.err.find("lower < upper") != std::string::npos);
  const auto unbracketed = run_demcal("solve " + kSliding + " --bounds 0.1:0.15 --target 18.6deg --repeats 1");
  CHECK(unbracketed.exit_code == 1);
  CHECK(unbracketed.err.find("widen the bounds") != std::string::npos);
}

TEST_CASE("demcal sweep: a target without its unit is refused; an estimate the parameter cannot take is no result",
          "[cli][sweep]") {
  const std::string drop = "sweep drop " + kDeck +
                           " --particle Peanut --surface PMMA --param interaction:Peanut:PMMA:restitution"
                           " --values 0.3:0.8:0.1 --repeats 5 --fit quadratic";
  // A bare 20 would be 20 m (SI), where the user means a 20 mm rebound.
  const auto bare = run_demcal(drop + " --target 20");
  CHECK(bare.exit_code == 2);
  CHECK(bare.err == "demcal: --target '20': a number without its unit, expected e.g. '20 mm' (the drop test measures a "
                    "length)\n");
  CHECK(bare.out.empty());
  // 20 m is far above every rebound swept: the extrapolated curve reads no restitution in (0, 1].
  const auto far = run_demcal(drop + " --target '20 m'");
  CHECK(far.exit_code == 1);
  CHECK(far.err.find("demcal: no usable estimate: the curve reads ") == 0);
  CHECK(far.err.find("a value interaction:Peanut:PMMA:restitution cannot take") != std::string::npos);
  CHECK(far.err.find("the target lies outside the swept readings") != std::string::npos);
  // Within the swept readings (about 10-100 mm) the same sweep gives its estimate (0.365), exit 0.
  const auto ok = run_demcal(drop + " --target '20 mm'");
  CHECK(ok.exit_code == 0);
}
