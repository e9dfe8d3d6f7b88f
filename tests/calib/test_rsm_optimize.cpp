// Desirability functions in closed form and optima of known quadratic surfaces recovered.
#include <catch2/catch.hpp>

#include <cmath>

#include <nlohmann/json.hpp>

#include "demcal/calib/surface_optimize.hpp"

using namespace demcal::calib;

namespace {

const std::vector<Factor> kFactors = {{"P", 10.0, 30.0, "kPa"}, {"Q", 0.0, 1.0, ""}};

/// An exact quadratic fit of f(z) in coded units over a face-centred CCD with 3 centre points.
RsmFit exact_fit(const std::function<double(double, double)>& f, const std::string& name) {
  DesignOptions o;
  o.kind = DesignKind::central_composite;
  o.alpha_kind = DesignOptions::Alpha::face_centred;
  o.centre_points = 3;
  const Design d = make_design(kFactors, o);
  Eigen::VectorXd y(d.runs());
  for (int i = 0; i < d.runs(); ++i) y[i] = f(d.coded(i, 0), d.coded(i, 1));
  // A whisper of noise on the centre points so the residual is not exactly zero.
  y[d.runs() - 1] += 1e-9;
  return fit_rsm(kFactors, d.actual, y, {}, name);
}

}  // namespace

TEST_CASE("Derringer-Suich desirabilities in closed form", "[rsm][optimize]") {
  ResponseGoal g;
  g.lower = 2, g.upper = 6;
  g.goal = ResponseGoal::Goal::minimize;
  CHECK(desirability(g, 1) == 1.0);
  CHECK(desirability(g, 5) == Approx(0.25));
  CHECK(desirability(g, 7) == 0.0);
  g.weight_upper = 2;
  CHECK(desirability(g, 4) == Approx(0.25));
  g.goal = ResponseGoal::Goal::maximize;
  CHECK(desirability(g, 5) == Approx(0.75));
  CHECK(desirability(g, 6.5) == 1.0);
  g.goal = ResponseGoal::Goal::target;
  g.target = 3;
  g.weight_lower = 0.5;
  CHECK(desirability(g, 2.25) == Approx(std::sqrt(0.25)));
  CHECK(desirability(g, 4.5) == Approx(std::pow(1.5 / 3, 2)));
  CHECK(desirability(g, 3) == 1.0);
  CHECK(desirability(g, 1.9) == 0.0);
  g.goal = ResponseGoal::Goal::in_range;
  CHECK(desirability(g, 5.9) == 1.0);
  CHECK(desirability(g, 6.1) == 0.0);
  CHECK(SurfaceOptimizeOptions{}.IsValid(nullptr));
}

TEST_CASE("maximising a known quadratic recovers its peak in coded and actual units", "[rsm][optimize]") {
  const RsmFit fit = exact_fit([](double a, double b) { return 5 - std::pow(a - 0.3, 2) - 2 * std::pow(b + 0.4, 2); },
                               "yield");
  ResponseGoal g;
  g.model = fit;
  g.goal = ResponseGoal::Goal::maximize;
  g.lower = 0;
  g.upper = 6;  // unreachable, so D < 1 everywhere and the peak is the unique optimum
  const SurfaceOptimum best = optimize_surface({g});
  REQUIRE(!best.solutions.empty());
  const auto& s = best.solutions.front();
  CHECK(s.coded[0] == Approx(0.3).margin(1e-4));
  CHECK(s.coded[1] == Approx(-0.4).margin(1e-4));
  CHECK(s.actual[0] == Approx(23.0).margin(2e-3));  // 20 + 0.3 * 10 kPa
  CHECK(s.actual[1] == Approx(0.3).margin(1e-4));   // 0.5 - 0.4 * 0.5
  CHECK(s.responses[0] == Approx(5.0).epsilon(1e-7));
  CHECK(s.desirability == Approx(5.0 / 6).epsilon(1e-6));
  // A peak outside the box: the optimum sits on the boundary.
  const RsmFit edge = exact_fit([](double a, double b) { return -std::pow(a - 2, 2) - std::pow(b, 2); }, "edge");
  g.model = edge;
  g.lower = -10, g.upper = 0;
  const auto e = optimize_surface({g}).solutions.front();
  CHECK(e.coded[0] == Approx(1.0).margin(1e-9));
  CHECK(e.coded[1] == Approx(0.0).margin(1e-4));
}

TEST_CASE("two responses: a target and a minimum meet at the one point that satisfies both", "[rsm][optimize]") {
  // y1 = a + b aimed at 0.5, y2 = (a - b)^2 minimised down to 0: both are met only at a = b = 0.25.
  ResponseGoal t, m;
  t.model = exact_fit([](double a, double b) { return a + b; }, "sum");
  t.goal = ResponseGoal::Goal::target;
  t.target = 0.5;
  m.model = exact_fit([](double a, double b) { return (a - b) * (a - b); }, "gap");
  m.goal = ResponseGoal::Goal::minimize;
  m.lower = 0;
  SurfaceOptimizeOptions o;
  o.solutions = 3;
  const SurfaceOptimum best = optimize_surface({t, m}, o);
  const auto& s = best.solutions.front();
  CHECK(s.coded[0] == Approx(0.25).margin(2e-3));
  CHECK(s.coded[1] == Approx(0.25).margin(2e-3));
  CHECK(s.desirability > 0.995);
  CHECK(best.responses == std::vector<std::string>{"sum", "gap"});
  // Ranked, and distinct by at least min_distance.
  for (std::size_t i = 1; i < best.solutions.size(); ++i) {
    CHECK(best.solutions[i].desirability <= best.solutions[i - 1].desirability + 1e-9);
    for (std::size_t j = 0; j < i; ++j) CHECK((best.solutions[i].coded - best.solutions[j].coded).norm() >= o.min_distance);
  }
  const auto j = nlohmann::json::parse(best.json());
  CHECK(j["solutions"][0]["actual"].size() == 2);
  CHECK(best.text().find("Desirability") != std::string::npos);
}

TEST_CASE("a plateau of full desirability yields several distinct ranked solutions", "[rsm][optimize]") {
  // |error| small on a whole valley (a - b = 0): every start lands somewhere on it.
  ResponseGoal g;
  g.model = exact_fit([](double a, double b) { return 0.01 + (a - b) * (a - b); }, "error");
  g.goal = ResponseGoal::Goal::minimize;
  g.lower = 0.02;
  g.upper = 1.0;
  SurfaceOptimizeOptions o;
  o.solutions = 5;
  o.min_distance = 0.2;
  const SurfaceOptimum best = optimize_surface({g}, o);
  REQUIRE(best.solutions.size() == 5);
  for (std::size_t i = 0; i < best.solutions.size(); ++i) {
    CHECK(best.solutions[i].desirability == Approx(1.0));
    // Ties broken by the smaller predicted error.
    if (i) CHECK(best.solutions[i].responses[0] >= best.solutions[i - 1].responses[0] - 1e-12);
    for (std::size_t j = 0; j < i; ++j) CHECK((best.solutions[i].coded - best.solutions[j].coded).norm() >= 0.2);
  }
  ResponseGoal bad = g;
  bad.goal = ResponseGoal::Goal::target;
  bad.target = 5;
  CHECK_THROWS_AS(optimize_surface({bad}), DesignError);
  CHECK_THROWS_AS(optimize_surface({}), DesignError);
}
