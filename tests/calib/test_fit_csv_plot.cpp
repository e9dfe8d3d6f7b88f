// The fitting step's input and output helpers: the CSV column reader and the SVG plot module.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>

#include "demcal/calib/fit.hpp"
#include "demcal/calib/svg_plot.hpp"
#include "demcal/io/atomic_file.hpp"
#include "demcal/io/diagnostics.hpp"

using namespace demcal::calib;

TEST_CASE("CSV columns are found by name, name with unit, or number", "[fit][csv]") {
  const std::string text =
      "# sweep of static friction, scallion on PMMA\n"
      "mu, theta [deg], \"note, free\"\n"
      "0.1, 12.5, first\n"
      "\n"
      "0.2, 19.0, \"second, with comma\"\n"
      "0.3,25.1,x\n";
  for (const auto& [xc, yc] : {std::pair{"theta", "mu"}, {"theta [deg]", "mu"}, {"2", "1"}}) {
    const XYData d = read_xy_csv_string(text, xc, yc, "sweep.csv");
    REQUIRE(d.x.size() == 3);
    CHECK(d.x == std::vector<double>{12.5, 19.0, 25.1});
    CHECK(d.y == std::vector<double>{0.1, 0.2, 0.3});
    CHECK(d.x_name == "theta");
    CHECK(d.x_unit == "deg");
    CHECK(d.y_unit.empty());
    CHECK(d.lines == std::vector<int>{3, 5, 6});
  }
  // Semicolons (a European spreadsheet) and tabs.
  CHECK(read_xy_csv_string("a;b\n1;2\n3;4\n", "a", "b", "s.csv").y == std::vector<double>{2, 4});
  CHECK(read_xy_csv_string("a\tb\n1\t2\n", "a", "b", "t.csv").x == std::vector<double>{1});
}

TEST_CASE("CSV errors name the file, line and column and are all reported", "[fit][csv]") {
  const std::string text = "L [mm],mu_r\n120,0.05\nabc,0.04\n100\n90,1e999\n";
  try {
    read_xy_csv_string(text, "L", "mu_r", "roll.csv");
    FAIL("expected io::InputError");
  } catch (const demcal::io::InputError& e) {
    const auto& items = e.diagnostics.items;
    REQUIRE(items.size() == 3);
    CHECK(items[0].line == 3);
    CHECK(items[0].attribute == "L");
    CHECK(items[0].format().find("roll.csv:3") != std::string::npos);
    CHECK(items[0].format().find("\"abc\"") != std::string::npos);
    CHECK(items[1].line == 4);  // a short row
    CHECK(items[2].line == 5);  // out of range is not a number we can use
  }
  CHECK_THROWS_AS(read_xy_csv_string("a,b\n1,2\n", "a", "c", "f.csv"), demcal::io::InputError);
  CHECK_THROWS_AS(read_xy_csv_string("# only a comment\n", "a", "b", "f.csv"), demcal::io::InputError);
  CHECK_THROWS_AS(read_xy_csv_string("a,b\n", "a", "b", "f.csv"), demcal::io::InputError);
  CHECK_THROWS_AS(read_xy_csv("/nonexistent/dir/x.csv", "a", "b"), demcal::io::InputError);
}

TEST_CASE("CSV from a spreadsheet: a byte-order mark is skipped, decimal commas are refused, not read shifted",
          "[fit][csv]") {
  // Excel's "CSV UTF-8" starts with a byte-order mark: the first column keeps its name.
  const XYData bom = read_xy_csv_string("\xEF\xBB\xBFmu,theta [deg]\n0.2,12.1\n0.3,16.5\n", "mu", "theta", "bom.csv");
  CHECK(bom.x == std::vector<double>{0.2, 0.3});
  // Every message reading `text` gives (none when it reads).
  const auto messages = [](const std::string& text, const std::string& x, const std::string& y, const std::string& file) {
    std::vector<std::string> out;
    try {
      read_xy_csv_string(text, x, y, file);
    } catch (const demcal::io::InputError& e) {
      for (const auto& d : e.diagnostics.items) out.push_back(d.format());
    }
    return out;
  };
  // A decimal comma in a comma-separated file splits a cell in two: the row has more cells than
  // the header, and reading it would take 0 for 0,0090 and shift every later column.
  CHECK(messages("run,X1,error\n1,1,0.0335\n2,0,0,0090\n", "X1", "error", "design.csv") ==
        std::vector<std::string>{"design.csv:3: row: found 4 cells, expected 3 cells, as the header on line 1 has (a "
                                 "decimal comma? write 0.5, or separate the cells with ';')"});
  // Separated by ';' with decimal commas: each cell says what was meant.
  CHECK(messages("mu;theta\n0,2;12,1\n", "mu", "theta", "eu.csv") ==
        std::vector<std::string>{"eu.csv:2: row@mu: found \"0,2\", expected a number with a decimal point (0.2)",
                                 "eu.csv:2: row@theta: found \"12,1\", expected a number with a decimal point (12.1)"});
}

TEST_CASE("nice ticks cover the range with 1-2-2.5-5 steps", "[fit][plot]") {
  for (auto [lo, hi] : {std::pair{0.0, 1.0}, {12.3, 47.9}, {-0.034, 0.41}, {0.98, 0.99}, {-5e5, 3e6}, {3.0, 3.0}}) {
    const auto t = nice_ticks(lo, hi);
    REQUIRE(t.size() >= 3);
    CHECK(t.size() <= 12);
    CHECK(t.front() <= lo);
    CHECK(t.back() >= hi);
    const double step = t[1] - t[0];
    const double mant = step / std::pow(10.0, std::floor(std::log10(step) + 1e-12));
    CHECK((std::abs(mant - 1) < 1e-9 || std::abs(mant - 2) < 1e-9 || std::abs(mant - 2.5) < 1e-9 ||
           std::abs(mant - 5) < 1e-9));
    for (std::size_t i = 1; i < t.size(); ++i) CHECK(t[i] - t[i - 1] == Approx(step).epsilon(1e-9));
  }
  CHECK(nice_ticks(0, 10, 5) == std::vector<double>{0, 2, 4, 6, 8, 10});
}

TEST_CASE("an SVG plot has its series, ticks, labels and legend, and is written atomically", "[fit][plot]") {
  Plot plot;
  plot.title = "Scallion on PMMA <test> & more";
  plot.x_label = "theta [deg]";
  plot.y_label = "mu";
  plot.add_scatter("sweep", {10, 20, 30}, {0.1, 0.3, 0.5});
  plot.add_line("fit", {10, 20, NAN, 30}, {0.1, 0.3, NAN, 0.5});
  plot.add_vertical_line(25, "lab");
  const std::string svg = plot.svg();
  CHECK(svg.rfind("<?xml", 0) == 0);
  CHECK(svg.find("</svg>") != std::string::npos);
  CHECK(svg.find("&lt;test&gt; &amp; more") != std::string::npos);
  const std::regex circle("<circle ");
  CHECK(std::distance(std::sregex_iterator(svg.begin(), svg.end(), circle), std::sregex_iterator()) == 3 + 1);  // + legend
  CHECK(svg.find(">theta [deg]<") != std::string::npos);
  CHECK(svg.find(">0.3<") != std::string::npos);  // a y tick label (step 0.1)
  CHECK(svg.find(">sweep<") != std::string::npos);
  CHECK(svg.find(">lab<") != std::string::npos);
  // The NaN splits the line into two sub-paths.
  const auto path = svg.substr(svg.find("<path d=\""), 200);
  CHECK(std::count(path.begin(), path.end(), 'M') == 2);
  const auto dir = std::filesystem::temp_directory_path() / "demcal_svg_plot_test";
  std::filesystem::create_directories(dir);
  const std::string file = (dir / "p.svg").string();
  plot.write(file);
  CHECK(demcal::io::read_file(file) == svg);
  plot.series[0].y.pop_back();
  CHECK_THROWS_AS(plot.svg(), std::invalid_argument);
}
