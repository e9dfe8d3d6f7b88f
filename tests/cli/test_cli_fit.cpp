// `demcal fit` as a user runs it: a sweep CSV in, the fit, the read-off value and a plot out.
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>

#include "run_command.hpp"

using demcal::test::run_demcal;

namespace {

/// The paper's scallion-on-PMMA sweep, noise-free: mu = -0.023 + 0.013 theta + 1e-4 theta^2.
std::string write_sweep(const std::string& dir) {
  const std::string path = dir + "/sweep.csv";
  std::ofstream f(path);
  f.precision(17);
  f << "# static friction sweep, scallion on PMMA\nmu,theta [deg],run\n";
  for (int k = 1; k <= 9; ++k) {
    const double mu = 0.1 * k;
    const double theta = (-0.013 + std::sqrt(0.013 * 0.013 + 4e-4 * (mu + 0.023))) / 2e-4;
    f << mu << "," << theta << ",run" << k << "\n";
  }
  return path;
}

}  // namespace

TEST_CASE("demcal fit reads a sweep, fits mu(theta) and evaluates it at the lab angle", "[cli][fit]") {
  const auto dir = demcal::test::fresh_temp_dir("fit");
  const auto csv = write_sweep(dir);
  const auto r = run_demcal("fit \"" + csv + "\" --x theta --y mu --model quadratic --at 46.1");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  for (const char* s : {"mu = -0.023 + 0.013 theta + 0.0001 theta^2", "std error", "R^2", "AICc", "At theta = 46.1",
                        "mu = 0.78882", "theta [deg]"})
    CHECK(r.out.find(s) != std::string::npos);
}

TEST_CASE("demcal fit --json --target inverts and carries the numbers", "[cli][fit]") {
  const auto dir = demcal::test::fresh_temp_dir("fit");
  const auto csv = write_sweep(dir);
  // The other direction: theta(mu), inverted at the lab angle, model chosen automatically.
  const auto r = run_demcal("fit \"" + csv + "\" --x mu --y \"theta [deg]\" --model auto --target 46.1 --json");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j["candidates"].size() == 6);
  CHECK(j["inversion"]["x"].get<double>() == Approx(0.7888).margin(0.002));
  CHECK(j["inversion"]["inside_data_range"] == true);
  CHECK(j["y_column"]["unit"] == "deg");
  CHECK(j["r_squared"].get<double>() > 0.999);
}

TEST_CASE("demcal fit --plot writes an SVG with the data, the curve and the inverted point", "[cli][fit]") {
  const auto dir = demcal::test::fresh_temp_dir("fit");
  const auto csv = write_sweep(dir);
  const auto svg = dir + "/fit.svg";
  const auto r = run_demcal("fit \"" + csv + "\" --x theta --y mu --model quadratic --target 0.5 --plot \"" + svg + "\"");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  CHECK(r.out.find("Inverted at mu = 0.5") != std::string::npos);
  const auto text = demcal::test::slurp(svg);
  CHECK(text.find("<svg") != std::string::npos);
  CHECK(text.find("theta [deg]") != std::string::npos);
  CHECK(text.find("inverted theta") != std::string::npos);
  CHECK(text.find("target mu = 0.5") != std::string::npos);
}

TEST_CASE("demcal fit reports bad cells with file and line and exits 2", "[cli][fit]") {
  const auto dir = demcal::test::fresh_temp_dir("fit");
  const std::string path = dir + "/bad.csv";
  std::ofstream(path) << "L [mm],mu_r\n120,0.05\n11O,0.04\n90,0.1\n80,0.12\n";
  auto r = run_demcal("fit \"" + path + "\" --x L --y mu_r --model linear");
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("bad.csv:3") != std::string::npos);
  CHECK(r.err.find("11O") != std::string::npos);
  // Unknown column, unknown model, too few points, unreachable target: all exit 2 with a reason.
  r = run_demcal("fit \"" + path + "\" --x angle --y mu_r");
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("\"L [mm]\"") != std::string::npos);
  const auto csv = write_sweep(dir);
  r = run_demcal("fit \"" + csv + "\" --x theta --y mu --model spline");
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("spline") != std::string::npos);
  r = run_demcal("fit \"" + csv + "\" --x theta --y mu --model linear --target 99");
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("no x in") != std::string::npos);
  // The CSV's numbers have no unit, so --at and --target have none either: said, not CLI11's text.
  r = run_demcal("fit \"" + csv + "\" --x theta --y mu --model linear --target 20deg");
  CHECK(r.exit_code == 2);
  CHECK(r.err == "demcal: --target '20deg': expected a number in the unit of the CSV's y column, without a unit (the "
                 "CSV's numbers have none)\n");
  std::ofstream(dir + "/three.csv") << "x,y\n1,1\n2,4\n3,9\n";
  r = run_demcal("fit \"" + dir + "/three.csv\" --x x --y y --model quadratic");
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("at least 4 points") != std::string::npos);
}
