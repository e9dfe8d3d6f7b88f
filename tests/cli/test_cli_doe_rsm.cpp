// `demcal doe` and `demcal rsm` as a user runs them: a design out, results in, ANOVA and optimum out.
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "run_command.hpp"

using demcal::test::run_demcal;

namespace {

const char* kPaperFactors = "--factor X1=0.4:0.8:J/m2 --factor X2=0.9:1.5:J/m2 --factor X3=0.6:1.4:J/m2";

/// The comma-separated cells of one CSV line.
std::vector<std::string> cells_of(const std::string& line) {
  std::stringstream cells(line);
  std::vector<std::string> c;
  for (std::string s; std::getline(cells, s, ',');) c.push_back(s);
  return c;
}

/// The design file with a response column appended: y = f(coded X1, X2, X3) from the data rows.
std::string add_response(const std::string& csv_path, const std::string& out_path) {
  std::ifstream in(csv_path);
  std::ofstream out(out_path);
  std::string line;
  bool header = true;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') {
      out << line << "\n";
      continue;
    }
    if (header) {
      out << line << ",error\n";
      header = false;
      continue;
    }
    const std::vector<std::string> c = cells_of(line);
    const double a = std::stod(c[3]), b = std::stod(c[4]), d = std::stod(c[5]);
    // A bowl with its minimum at coded (0.25, -0.2, 0.1), no noise.
    const double y = 0.02 + 0.05 * std::pow(a - 0.25, 2) + 0.03 * std::pow(b + 0.2, 2) + 0.04 * std::pow(d - 0.1, 2) +
                     0.01 * a * b;
    out << line << "," << y << "\n";
  }
  return out_path;
}

}  // namespace

TEST_CASE("demcal doe box-behnken writes the coded and actual run table", "[cli][doe]") {
  const auto dir = demcal::test::fresh_temp_dir("doe");
  const auto csv = dir + "/bbd.csv";
  const auto r = run_demcal(std::string("doe box-behnken ") + kPaperFactors + " --center 5 -o \"" + csv + "\"");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  CHECK(r.out.find("17 runs written") != std::string::npos);
  const auto text = demcal::test::slurp(csv);
  CHECK(text.find("run,std_order,type,X1 coded,X2 coded,X3 coded,X1 [J/m2],X2 [J/m2],X3 [J/m2]") != std::string::npos);
  CHECK(text.find(",edge,1,1,0,0.8,1.5,1\n") != std::string::npos);
  CHECK(text.find(",centre,0,0,0,0.6,1.2,1\n") != std::string::npos);
  int rows = 0;
  for (const char c : text) rows += c == '\n';
  CHECK(rows == 4 + 1 + 17);  // description, 3 factor ranges, header, runs
  // JSON, and the other designs.
  auto j = run_demcal(std::string("doe ccd ") + kPaperFactors + " --json");
  REQUIRE(j.exit_code == 0);
  const auto d = nlohmann::json::parse(j.out);
  CHECK(d["runs"].size() == 8 + 6 + 6);
  CHECK(d["alpha"].get<double>() == Approx(std::pow(8.0, 0.25)));
  j = run_demcal("doe plackett-burman --factor A=0:1 --factor B=0:1 --factor C=0:1 --factor D=0:1 --factor E=0:1 "
                 "--factor F=0:1 --factor G=0:1 --factor H=0:1 --json");
  REQUIRE(j.exit_code == 0);
  CHECK(nlohmann::json::parse(j.out)["runs"].size() == 12);
  j = run_demcal("doe factorial --factor A=0:1 --factor B=0:1 --factor C=0:1 --factor D=0:1 --fraction 1 --json");
  REQUIRE(j.exit_code == 0);
  CHECK(nlohmann::json::parse(j.out)["runs"].size() == 8);
  j = run_demcal("doe lhs --factor A=0:1 --factor B=5:6 --runs 7 --seed 3");
  REQUIRE(j.exit_code == 0);
  CHECK(j.out.find("maximin latin hypercube") != std::string::npos);
}

TEST_CASE("demcal doe rejects bad factors and designs with exit 2", "[cli][doe]") {
  auto r = run_demcal("doe box-behnken --factor X1=0.8:0.4 --factor X2=0:1 --factor X3=0:1");
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("low must be below high") != std::string::npos);
  r = run_demcal("doe box-behnken --factor X1=0:1 --factor X2=0:1");
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("3 to 7 factors") != std::string::npos);
  r = run_demcal("doe taguchi --factor X1=0:1");
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("taguchi") != std::string::npos);
  r = run_demcal("doe ccd --factor X1=a:1 --factor X2=0:1");
  CHECK(r.exit_code == 2);
  // A parameter path as a factor: a rotatable design's axial points would set a restitution below 0.
  r = run_demcal("doe ccd --factor interaction:Chicken:PMMA:restitution=0.1:0.9 --factor "
                 "interaction:Chicken:PMMA:static_friction=0.2:0.5");
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("--factor interaction:Chicken:PMMA:restitution=0.1:0.9: the design's runs reach -0.06569, a value "
                   "the parameter cannot take") != std::string::npos);
  CHECK(r.err.find("use --alpha face or --inscribed") != std::string::npos);
  CHECK(run_demcal("doe ccd --alpha face --factor interaction:Chicken:PMMA:restitution=0.1:0.9 --factor "
                   "interaction:Chicken:PMMA:static_friction=0.2:0.5")
            .exit_code == 0);
  // A centre count that is a typo is refused, not run for minutes.
  r = run_demcal("doe box-behnken --factor A=0:1 --factor B=0:1 --factor C=0:1 --center 100000000");
  CHECK(r.exit_code == 2);
  CHECK(r.err == "demcal: centre points 100000000: expected 0 to 100000 (or -1 for the design's default)\n");
}

TEST_CASE("demcal rsm refuses a response that is a factor or that never varies", "[cli][rsm]") {
  const std::string table7 = "\"" + std::string(DEMCAL_SOURCE_DIR) + "/samples/kung-pao/table7-box-behnken.csv\"";
  auto r = run_demcal("rsm " + table7 + " --factors X1,X2,X3 --response X1");
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("the response column 'X1' is also a factor") != std::string::npos);
  const std::string dir = demcal::test::fresh_temp_dir("rsm-constant");
  const std::string constant = dir + "/constant.csv";
  std::ofstream(constant) << "run,X1,X2,X3,error\n1,1,1,0,0.05\n2,0,0,0,0.05\n3,-1,-1,0,0.05\n4,1,-1,0,0.05\n"
                             "5,-1,1,0,0.05\n6,0,1,1,0.05\n7,0,-1,-1,0.05\n";
  r = run_demcal("rsm \"" + constant + "\" --factors X1,X2,X3 --response error --order 1");
  CHECK(r.exit_code == 2);
  CHECK(r.err == "demcal: the response 'error' is the same (0.05) in every run: nothing to fit\n");
  std::filesystem::remove_all(dir);
}

TEST_CASE("demcal rsm prints the ANOVA and equations and finds the surface's minimum", "[cli][rsm]") {
  const auto dir = demcal::test::fresh_temp_dir("rsm");
  const auto csv = dir + "/bbd.csv";
  REQUIRE(run_demcal(std::string("doe box-behnken ") + kPaperFactors + " -o \"" + csv + "\"").exit_code == 0);
  const auto data = add_response(csv, dir + "/results.csv");
  auto r = run_demcal("rsm \"" + data + "\" --factor X1 --factor X2 --factor X3 --response error");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  for (const char* s : {"ANOVA", "Model", "X1*X2", "X3^2", "Residual", "Lack of Fit", "Pure Error", "Cor Total",
                        "Predicted R^2", "Adeq Precision", "Equation in coded factors", "Equation in actual factors"})
    CHECK(r.out.find(s) != std::string::npos);
  r = run_demcal("rsm \"" + data + "\" --factor X1 --factor X2 --factor X3 --response error --minimize --json");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j["r_squared"].get<double>() > 0.999999);
  CHECK(j["terms"].size() == 10);
  const auto& best = j["optimization"]["solutions"][0];
  // D = 1 wherever the prediction is at or below the smallest observed error (the centre run's
  // 0.024725), so the default ranks settings on that plateau.
  CHECK(best["desirability"].get<double>() == Approx(1.0));
  CHECK(best["responses"][0].get<double>() <= 0.024725 + 1e-9);
  CHECK(j["optimization"]["solutions"].size() == 5);
  // With the lower limit at 0 no setting is fully desirable and the optimum is the bowl's bottom:
  // grad = 0 gives b = -0.0145 / 0.059, a = 0.25 - 0.1 b, c = 0.1 (coded).
  r = run_demcal("rsm \"" + data + "\" --factor X1 --factor X2 --factor X3 --response error --minimize --lower 0 --json");
  REQUIRE(r.exit_code == 0);
  const auto low = nlohmann::json::parse(r.out)["optimization"]["solutions"][0]["coded"];
  CHECK(low[0].get<double>() == Approx(0.25 + 0.1 * 0.0145 / 0.059).margin(1e-3));
  CHECK(low[1].get<double>() == Approx(-0.0145 / 0.059).margin(1e-3));
  CHECK(low[2].get<double>() == Approx(0.1).margin(1e-3));
  // First order with elimination, and a bad column.
  r = run_demcal("rsm \"" + data + "\" --factor X1 --factor X2 --factor X3 --response error --order 1 --eliminate 0.1");
  CHECK(r.exit_code == 0);
  r = run_demcal("rsm \"" + data + "\" --factor X1 --factor X9 --response error");
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("X9") != std::string::npos);
  r = run_demcal("rsm \"" + data + "\" --factor X1 --factor X2 --factor X3 --response error --order 5");
  CHECK(r.exit_code == 2);
}

TEST_CASE("demcal rsm on the seed paper's Table 7 reproduces its Table 8", "[cli][rsm]") {
  // Table 8 was computed from unrounded errors; Table 7 prints them to 0.01 %: F within 2 %.
  const auto r = demcal::test::run_demcal("rsm " + std::string(DEMCAL_SOURCE_DIR) +
                                          "/samples/kung-pao/table7-box-behnken.csv --factor X1 X2 X3 --response error --json");
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j["r_squared"].get<double>() == Approx(0.992).margin(0.0005));
  CHECK(j["anova"]["model"]["f"].get<double>() == Approx(96.31).epsilon(0.02));
  const std::map<std::string, double> table8 = {{"X1", 298.62},   {"X2", 0.3082},  {"X3", 182.56},
                                                {"X1*X2", 17.56}, {"X1*X3", 27.46}, {"X2*X3", 26.94},
                                                {"X1^2", 157.13}, {"X2^2", 114.93}, {"X3^2", 14.64}};
  REQUIRE(j["anova"]["terms"].size() == 9);
  for (const auto& t : j["anova"]["terms"]) {
    INFO(t["source"]);
    CHECK(t["f"].get<double>() == Approx(table8.at(t["source"].get<std::string>())).epsilon(0.02));
  }
  CHECK(j["anova"]["lack_of_fit"]["p"].get<double>() == Approx(0.9836).margin(0.002));
}

TEST_CASE("demcal rsm --factors A,B,C --coded-levels: a table printed in coded levels, its equation in actual units",
          "[cli][rsm]") {
  const std::string table7 = std::string(DEMCAL_SOURCE_DIR) + "/samples/kung-pao/table7-box-behnken.csv";
  const std::string levels = " --coded-levels X1=0.4:0.8,X2=0.9:1.5,X3=0.6:1.4";
  auto r = run_demcal("rsm \"" + table7 + "\" --factors X1,X2,X3" + levels + " --response error --json");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const auto coded_levels = nlohmann::json::parse(r.out);
  // The same runs written in actual units by hand (Table 6's levels), fitted with their ranges.
  const auto dir = demcal::test::fresh_temp_dir("rsm-coded");
  const std::string actual = dir + "/table7-actual.csv";
  {
    std::ifstream in(table7);
    std::ofstream out(actual);
    const double mid[] = {0.6, 1.2, 1.0}, half[] = {0.2, 0.3, 0.4};
    bool header = true;
    for (std::string line; std::getline(in, line);) {
      if (line.empty() || line[0] == '#' || header) {
        out << line << "\n";
        header = header && (line.empty() || line[0] == '#');
        continue;
      }
      const std::vector<std::string> c = cells_of(line);
      REQUIRE(c.size() == 5);
      out << c[0];
      for (int k = 0; k < 3; ++k) out << "," << mid[k] + std::stod(c[k + 1]) * half[k];
      out << "," << c[4] << "\n";
    }
  }
  r = run_demcal("rsm \"" + actual + "\" --factor X1=0.4:0.8 X2=0.9:1.5 X3=0.6:1.4 --response error --json");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const auto by_hand = nlohmann::json::parse(r.out);
  REQUIRE(coded_levels["actual_terms"].size() == 10);
  REQUIRE(by_hand["actual_terms"].size() == 10);
  for (std::size_t t = 0; t < 10; ++t) {
    INFO(by_hand["actual_terms"][t]["term"]);
    CHECK(coded_levels["actual_terms"][t]["coefficient"].get<double>() ==
          Approx(by_hand["actual_terms"][t]["coefficient"].get<double>()).epsilon(1e-9));
  }
  // Not the coded equation: expanding b1 c1 + b11 c1^2 + b12 c1 c2 + b13 c1 c3 with c = (x - mid) / half
  // gives X1's actual coefficient b1/h1 - 2 b11 m1/h1^2 - b12 m2/(h1 h2) - b13 m3/(h1 h3); the F
  // values stay the coded table's (Table 8's X1: 298.62).
  const auto& b = coded_levels["terms"];  // Intercept, X1, X2, X3, X1*X2, X1*X3, X2*X3, X1^2, X2^2, X3^2
  REQUIRE(b[4]["term"] == "X1*X2");
  REQUIRE(b[7]["term"] == "X1^2");
  const double x1 = b[1]["coefficient"].get<double>() / 0.2 - 2 * b[7]["coefficient"].get<double>() * 0.6 / 0.04 -
                    b[4]["coefficient"].get<double>() * 1.2 / 0.06 - b[5]["coefficient"].get<double>() * 1.0 / 0.08;
  CHECK(coded_levels["actual_terms"][1]["coefficient"].get<double>() == Approx(x1).epsilon(1e-9));
  CHECK(x1 == Approx(-1.3166).margin(1e-4));
  CHECK(coded_levels["anova"]["terms"][0]["f"].get<double>() == Approx(298.62).epsilon(0.02));
  CHECK(coded_levels["factors"][2]["high"].get<double>() == 1.4);

  // A column that is not coded, and a level for a column that is not a factor: exit 2, named.
  r = run_demcal("rsm \"" + table7 + "\" --factors run,X2 --coded-levels run=0:1 --response error");
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("table7-box-behnken.csv:8: column run holds 2") != std::string::npos);
  r = run_demcal("rsm \"" + table7 + "\" --factors X1,X2 --coded-levels X3=0:1 --response error");
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("X3 is not one of the factors") != std::string::npos);
  r = run_demcal("rsm \"" + table7 + "\" --response error");
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("--factors") != std::string::npos);
  // A level given twice, a range given twice, the two spellings of the list mixed: exit 2, named.
  r = run_demcal("rsm \"" + table7 + "\" --factors X1,X2,X3 --coded-levels X1=0.4:0.8,X1=0.4:0.8 --response error");
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("X1 is given twice") != std::string::npos);
  r = run_demcal("rsm \"" + table7 + "\" --factors X1=0:2,X2,X3 --coded-levels X1=0.4:0.8 --response error");
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("a range already") != std::string::npos);
  r = run_demcal("rsm \"" + table7 + "\" --factor X1 --factors X2,X3 --response error");
  CHECK(r.exit_code == 2);
  // The line of a bad row counts what the reader skips: a blank line and an indented comment.
  const std::string odd = dir + "/odd.csv";
  std::ofstream(odd) << "# runs\nA,B,y\n\n  # an indented note\n-1,0,1\n1,0,2\n0,3,3\n0,-1,4\n";
  r = run_demcal("rsm \"" + odd + "\" --factors A,B --coded-levels B=0:1 --response y --order 1");
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("odd.csv:7: column B holds 3") != std::string::npos);
}
