// Curve fitting, statistically: interval coverage, automatic model choice, robust losses.
// Every data set comes from a fixed seed, so a failure is reproducible; the tolerances are
// binomial (400 sets: the standard deviation of a 95 % coverage estimate is 1.1 %).
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>

#include "demcal/calib/fit.hpp"
#include "test_fit_support.hpp"

using namespace demcal::calib;
using demcal::test::Gaussian;
using demcal::test::linspace;

namespace {

struct Family {
  CurveModel model;
  std::vector<double> truth;
  double lo, hi, sigma;
  int n;
};

double value(const FitResult& shape, const std::vector<double>& p, double x) {
  FitResult f = shape;
  f.parameters = Eigen::Map<const Eigen::VectorXd>(p.data(), static_cast<Eigen::Index>(p.size()));
  return f.evaluate(x);
}

}  // namespace

TEST_CASE("95 % intervals cover the true parameters in 95 % of noisy data sets", "[fit][statistics]") {
  const std::vector<Family> families = {
      {CurveModel::linear, {1.5, -0.7}, 0, 10, 0.3, 20},
      {CurveModel::quadratic, {-0.023, 0.013, 1e-4}, 20, 60, 0.01, 20},
      {CurveModel::cubic, {1.0, -2.0, 0.5, 0.1}, -3, 3, 0.2, 25},
      {CurveModel::exponential, {-0.03457, 0.3738, 0.98832}, 40, 200, 0.004, 20},
      {CurveModel::power, {2.0, 0.6}, 1, 20, 0.1, 20},
      {CurveModel::logistic, {3.0, 1.2, 5.0, 0.5}, 0, 10, 0.1, 25},
  };
  FitResult shape;
  for (const auto& fam : families) {
    shape.model = fam.model;
    const auto x = linspace(fam.lo, fam.hi, fam.n);
    const int p = static_cast<int>(fam.truth.size());
    std::vector<int> covered(p, 0);
    int converged = 0;
    const int sets = 400;
    Gaussian noise(1000 + static_cast<int>(fam.model));
    for (int s = 0; s < sets; ++s) {
      std::vector<double> y;
      for (double v : x) y.push_back(value(shape, fam.truth, v) + fam.sigma * noise());
      const FitResult f = fit_curve(x, y, fam.model);
      converged += f.converged;
      for (int k = 0; k < p; ++k)
        covered[k] += f.confidence_intervals[k].first <= fam.truth[k] && fam.truth[k] <= f.confidence_intervals[k].second;
    }
    std::string line = "coverage " + to_string(fam.model) + ":";
    for (int k = 0; k < p; ++k) line += " " + parameter_names(fam.model)[k] + " " + std::to_string(covered[k] / double(sets));
    std::printf("%s (converged %d/%d)\n", line.c_str(), converged, sets);
    INFO(line);
    CHECK(converged >= sets - 4);
    for (int k = 0; k < p; ++k) {
      CHECK(covered[k] >= 0.915 * sets);
      CHECK(covered[k] <= 0.98 * sets);
    }
  }
}

TEST_CASE("automatic choice finds the generating family", "[fit][statistics]") {
  // Nine points, like the paper's sweeps (mu = 0.1 .. 0.5 in steps of 0.05). An extra parameter
  // beats AICc's penalty by chance now and then (the cubic is the usual winner when the choice is
  // wrong), more often the more points there are: about 3 % here, 7 % at n = 15.
  const int seeds = 200;
  SECTION("a hump-shaped quadratic") {
    const auto x = linspace(0, 6, 9);
    int right = 0;
    Gaussian noise(7);
    for (int s = 0; s < seeds; ++s) {
      std::vector<double> y;
      for (double v : x) y.push_back(1 + 2 * v - 0.5 * v * v + 0.2 * noise());
      const FitResult f = fit_curve_auto(x, y);
      right += f.model == CurveModel::quadratic;
      REQUIRE(f.candidates.size() == all_curve_models().size());
    }
    std::printf("auto choice: quadratic data -> quadratic in %d/%d\n", right, seeds);
    CHECK(right > 0.9 * seeds);
  }
  SECTION("the chicken rolling-friction exponential") {
    const auto x = linspace(20, 200, 9);
    int right = 0;
    Gaussian noise(8);
    for (int s = 0; s < seeds; ++s) {
      std::vector<double> y;
      for (double v : x) y.push_back(-0.03457 + 0.3738 * std::pow(0.98832, v) + 0.003 * noise());
      right += fit_curve_auto(x, y).model == CurveModel::exponential;
    }
    std::printf("auto choice: exponential data -> exponential in %d/%d\n", right, seeds);
    CHECK(right > 0.9 * seeds);
  }
}

TEST_CASE("automatic choice reports every candidate and honours the list", "[fit]") {
  const auto x = linspace(1, 10, 6);  // 6 points: AICc needs p + 3, so cubic and logistic are skipped
  std::vector<double> y;
  for (double v : x) y.push_back(2 * std::pow(v, 0.6));
  const FitResult f = fit_curve_auto(x, y);
  CHECK(f.model == CurveModel::power);  // exact data: the two-parameter power beats its penalty
  int skipped = 0, chosen = 0;
  for (const auto& c : f.candidates) {
    skipped += !c.fitted;
    chosen += c.chosen;
  }
  CHECK(skipped == 2);
  CHECK(chosen == 1);
  FitOptions o;
  o.candidates = {CurveModel::linear, CurveModel::quadratic};
  o.criterion = FitOptions::Criterion::bic;
  const FitResult g = fit_curve_auto(x, y, o);
  CHECK(g.candidates.size() == 2);
  CHECK(g.model == CurveModel::quadratic);
  o.candidates = {CurveModel::power};
  std::vector<double> xn = {-1, 0, 1, 2, 3, 4};
  CHECK_THROWS_AS(fit_curve_auto(xn, y, o), FitError);
}

TEST_CASE("a robust loss resists a gross outlier", "[fit][statistics]") {
  const auto x = linspace(0, 19, 20);
  Gaussian noise(42);
  std::vector<double> y;
  for (double v : x) y.push_back(1.0 + 0.5 * v + 0.05 * noise());
  const FitResult clean = fit_curve(x, y, CurveModel::linear);
  y[15] += 5.0;  // a failed simulation run
  auto shift = [&](const FitResult& f) { return (f.parameters - clean.parameters).norm(); };
  const double plain = shift(fit_curve(x, y, CurveModel::linear));
  FitOptions o;
  o.loss = FitOptions::Loss::huber;
  const FitResult huber = fit_curve(x, y, CurveModel::linear, o);
  o.loss = FitOptions::Loss::cauchy;
  const FitResult cauchy = fit_curve(x, y, CurveModel::linear, o);
  INFO("plain " << plain << " huber " << shift(huber) << " cauchy " << shift(cauchy));
  CHECK(plain > 0.1);
  CHECK(shift(huber) < 0.25 * plain);
  CHECK(shift(cauchy) < 0.1 * plain);
  CHECK(huber.loss.find("huber") != std::string::npos);
  // The reported residuals are the plain ones: the outlier stands out.
  CHECK(cauchy.residuals[15] == Approx(5.0).margin(0.2));
  // Without outliers a robust fit is the least-squares fit to within the noise.
  std::vector<double> y2 = y;
  y2[15] -= 5.0;
  o.loss = FitOptions::Loss::huber;
  CHECK((fit_curve(x, y2, CurveModel::linear, o).parameters - clean.parameters).norm() < 0.02);
}
