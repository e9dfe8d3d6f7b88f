// Curve fitting: exact recovery per family, the paper's own equations, input checks, reports.
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <cmath>

#include "demcal/calib/fit.hpp"
#include "test_fit_support.hpp"

using namespace demcal::calib;
using demcal::test::Gaussian;
using demcal::test::linspace;

namespace {

struct Case {
  CurveModel model;
  std::vector<double> truth;
  double lo, hi;
};

const std::vector<Case>& cases() {
  static const std::vector<Case> c = {
      {CurveModel::linear, {1.5, -0.7}, 0, 10},
      {CurveModel::quadratic, {-0.023, 0.013, 1e-4}, 20, 60},           // scallion on PMMA, mu(theta)
      {CurveModel::cubic, {1.0, -2.0, 0.5, 0.1}, -3, 3},
      {CurveModel::exponential, {-0.03457, 0.3738, 0.98832}, 40, 200},  // chicken rolling, mu_r(L)
      {CurveModel::power, {2.0, 0.6}, 1, 20},
      {CurveModel::logistic, {3.0, 1.2, 5.0, 0.5}, 0, 10},
  };
  return c;
}

/// The model's value with the true parameters, computed independently of the library.
double truth_value(CurveModel m, const std::vector<double>& p, double x) {
  switch (m) {
    case CurveModel::linear: return p[0] + p[1] * x;
    case CurveModel::quadratic: return p[0] + p[1] * x + p[2] * x * x;
    case CurveModel::cubic: return p[0] + p[1] * x + p[2] * x * x + p[3] * x * x * x;
    case CurveModel::exponential: return p[0] + p[1] * std::pow(p[2], x);
    case CurveModel::power: return p[0] * std::pow(x, p[1]);
    case CurveModel::logistic: return p[3] + p[0] / (1 + std::exp(-p[1] * (x - p[2])));
  }
  return NAN;
}

}  // namespace

TEST_CASE("default FitOptions are valid; bad fields are named", "[fit]") {
  std::string err;
  CHECK(FitOptions{}.IsValid(&err));
  FitOptions o;
  o.confidence = 1.0;
  CHECK_FALSE(o.IsValid(&err));
  CHECK(err.find("confidence") != std::string::npos);
  o = {};
  o.max_iterations = 0;
  CHECK_FALSE(o.IsValid(&err));
  o = {};
  o.loss_scale = 0.1;  // a scale without a loss is a mistake
  CHECK_FALSE(o.IsValid(&err));
  o.loss = FitOptions::Loss::huber;
  CHECK(o.IsValid(&err));
  o.candidates = {CurveModel::linear, CurveModel::linear};
  CHECK_FALSE(o.IsValid(&err));
  CHECK_THROWS_AS(fit_curve({1, 2, 3, 4}, {1, 2, 3, 4}, CurveModel::linear, o), FitError);
}

TEST_CASE("model names round-trip and aliases parse", "[fit]") {
  for (CurveModel m : all_curve_models()) CHECK(curve_model_from_string(to_string(m)) == m);
  CHECK(curve_model_from_string("poly2") == CurveModel::quadratic);
  CHECK(curve_model_from_string("Exp") == CurveModel::exponential);
  CHECK(curve_model_from_string("sigmoid") == CurveModel::logistic);
  CHECK_FALSE(curve_model_from_string("spline"));
  CHECK(parameter_count(CurveModel::logistic) == 4);
  CHECK(parameter_names(CurveModel::exponential) == std::vector<std::string>{"a", "b", "c"});
}

TEST_CASE("a default FitResult says it was not computed", "[fit]") {
  FitResult r;
  CHECK_FALSE(r.converged);
  CHECK(r.message == "fit_curve was not called");
  CHECK(std::isnan(r.r_squared));
  CHECK_THROWS_AS(r.evaluate(1.0), FitError);
  CHECK_THROWS_AS(invert_curve(r, 1.0), FitError);
}

TEST_CASE("noise-free data of every family are recovered to 1e-8", "[fit]") {
  for (const auto& c : cases()) {
    const auto x = linspace(c.lo, c.hi, 15);
    std::vector<double> y;
    for (double v : x) y.push_back(truth_value(c.model, c.truth, v));
    const FitResult f = fit_curve(x, y, c.model);
    INFO(to_string(c.model) << ": " << f.message);
    REQUIRE(f.parameters.size() == static_cast<int>(c.truth.size()));
    CHECK(f.converged);
    for (std::size_t k = 0; k < c.truth.size(); ++k)
      CHECK(f.parameters[k] == Approx(c.truth[k]).epsilon(1e-8));
    CHECK(f.r_squared == Approx(1.0).epsilon(1e-12));
    // evaluate and derivative agree with the independent formula and a central difference.
    const double xm = 0.37 * c.lo + 0.63 * c.hi, h = 1e-5 * (c.hi - c.lo);
    CHECK(f.evaluate(xm) == Approx(truth_value(c.model, c.truth, xm)).epsilon(1e-9));
    const double fd = (truth_value(c.model, c.truth, xm + h) - truth_value(c.model, c.truth, xm - h)) / (2 * h);
    CHECK(f.derivative(xm) == Approx(fd).epsilon(1e-6));
  }
}

TEST_CASE("the paper's sweeps reproduce its calibrated values", "[fit]") {
  Gaussian noise(20250701);
  SECTION("scallion on PMMA: mu = -0.023 + 0.013 theta + 1e-4 theta^2 gives 0.789 at 46.1 deg") {
    // Sweep mu = 0.1 .. 0.9, 10 repeats each; the simulated angle scatters by 0.3 deg.
    std::vector<double> theta, mu;
    for (int k = 1; k <= 9; ++k) {
      const double m = 0.1 * k;
      const double t = (-0.013 + std::sqrt(0.013 * 0.013 + 4e-4 * (m + 0.023))) / 2e-4;
      for (int r = 0; r < 10; ++r) {
        theta.push_back(t + 0.3 * noise());
        mu.push_back(m);
      }
    }
    const FitResult f = fit_curve(theta, mu, CurveModel::quadratic);
    REQUIRE(f.converged);
    const Prediction p = predict(f, 46.1);
    CHECK(p.value == Approx(0.789).margin(0.002));
    CHECK(p.std_error > 0);
    CHECK(p.std_error < 0.005);
    CHECK(p.inside_data_range);
  }
  SECTION("chicken rolling on PMMA: mu_r = -0.03457 + 0.3738 * 0.98832^L gives 0.042 at 135.3 mm") {
    std::vector<double> L, mur;
    for (int k = 0; k < 9; ++k) {
      const double m = 0.02 + 0.03 * k;
      const double l = std::log((m + 0.03457) / 0.3738) / std::log(0.98832);
      for (int r = 0; r < 10; ++r) {
        L.push_back(l + 1.0 * noise());
        mur.push_back(m);
      }
    }
    const FitResult f = fit_curve(L, mur, CurveModel::exponential);
    INFO(f.text());
    REQUIRE(f.converged);
    CHECK(predict(f, 135.3).value == Approx(0.042).margin(0.001));
    CHECK(f.parameters[2] == Approx(0.98832).margin(0.001));
  }
  SECTION("peanut-peanut restitution: e = -0.0785 + 0.0183 h - 1.7472e-4 h^2 gives 0.345 at 34.8 mm") {
    std::vector<double> h, e;
    for (int k = 0; k < 8; ++k) {
      const double ek = 0.10 + 0.04 * k;
      const double hk = (0.0183 - std::sqrt(0.0183 * 0.0183 - 4 * 1.7472e-4 * (ek + 0.0785))) / (2 * 1.7472e-4);
      for (int r = 0; r < 10; ++r) {
        h.push_back(hk + 0.2 * noise());
        e.push_back(ek);
      }
    }
    const FitResult f = fit_curve(h, e, CurveModel::quadratic);
    REQUIRE(f.converged);
    CHECK(predict(f, 34.8).value == Approx(0.345).margin(0.002));
  }
}

TEST_CASE("fits refuse data they cannot fit, with the reason", "[fit]") {
  auto message = [](auto&& fn) {
    try {
      fn();
    } catch (const FitError& e) {
      return std::string(e.what());
    }
    return std::string("no exception");
  };
  CHECK(message([] { fit_curve({1, 2, 3}, {1, 4, 9}, CurveModel::quadratic); }).find("at least 4 points") !=
        std::string::npos);
  CHECK(message([] { fit_curve({1, 2, 3}, {1, 2}, CurveModel::linear); }).find("x has 3 values") != std::string::npos);
  CHECK(message([] { fit_curve({0, 1, 2, 3}, {0, 1, 2, 3}, CurveModel::power); }).find("x > 0") != std::string::npos);
  CHECK(message([] { fit_curve({1, 1, 1, 1}, {1, 2, 3, 4}, CurveModel::linear); }).find("same") != std::string::npos);
  CHECK(message([] { fit_curve({1, 1, 2, 2, 2}, {1, 2, 3, 4, 5}, CurveModel::quadratic); }).find("distinct") !=
        std::string::npos);
  CHECK(message([] { fit_curve({1, 2, NAN, 4}, {1, 2, 3, 4}, CurveModel::linear); }).find("not finite") !=
        std::string::npos);
}

TEST_CASE("statistics match closed forms for a straight line", "[fit]") {
  // Ordinary least squares by hand: b = Sxy/Sxx, se(b) = s / sqrt(Sxx), se(a) = s sqrt(1/n + xbar^2/Sxx).
  const std::vector<double> x = {0, 1, 2, 3, 4, 5, 6, 7};
  const std::vector<double> y = {0.9, 3.2, 4.8, 7.1, 9.2, 10.8, 13.1, 15.2};
  const int n = 8;
  double xb = 0, yb = 0;
  for (int i = 0; i < n; ++i) xb += x[i] / n, yb += y[i] / n;
  double sxx = 0, sxy = 0, syy = 0;
  for (int i = 0; i < n; ++i) sxx += (x[i] - xb) * (x[i] - xb), sxy += (x[i] - xb) * (y[i] - yb), syy += (y[i] - yb) * (y[i] - yb);
  const double b = sxy / sxx, a = yb - b * xb;
  double rss = 0;
  for (int i = 0; i < n; ++i) rss += std::pow(y[i] - a - b * x[i], 2);
  const double s = std::sqrt(rss / (n - 2));
  const FitResult f = fit_curve(x, y, CurveModel::linear);
  CHECK(f.parameters[0] == Approx(a).epsilon(1e-12));
  CHECK(f.parameters[1] == Approx(b).epsilon(1e-12));
  CHECK(f.std_errors[1] == Approx(s / std::sqrt(sxx)).epsilon(1e-9));
  CHECK(f.std_errors[0] == Approx(s * std::sqrt(1.0 / n + xb * xb / sxx)).epsilon(1e-9));
  CHECK(f.covariance(0, 1) == Approx(-xb * s * s / sxx).epsilon(1e-9));
  CHECK(f.r_squared == Approx(1 - rss / syy).epsilon(1e-12));
  CHECK(f.adjusted_r_squared == Approx(1 - (rss / (n - 2)) / (syy / (n - 1))).epsilon(1e-12));
  CHECK(f.rmse == Approx(std::sqrt(rss / n)).epsilon(1e-12));
  const int k = 3;
  CHECK(f.aicc == Approx(n * std::log(rss / n) + 2 * k + 2.0 * k * (k + 1) / (n - k - 1)).epsilon(1e-12));
  CHECK(f.bic == Approx(n * std::log(rss / n) + k * std::log(n)).epsilon(1e-12));
  // t(0.975, 6 dof) = 2.446912
  CHECK(f.confidence_intervals[1].second - f.parameters[1] == Approx(2.446912 * f.std_errors[1]).epsilon(1e-6));
  const Prediction p = predict(f, 10.0);
  CHECK(p.std_error == Approx(s * std::sqrt(1.0 / n + (10 - xb) * (10 - xb) / sxx)).epsilon(1e-9));
  CHECK(p.prediction_std == Approx(std::hypot(p.std_error, s)).epsilon(1e-12));
  CHECK_FALSE(p.inside_data_range);
}

TEST_CASE("equation, text and json carry the fit", "[fit]") {
  const auto x = linspace(20, 60, 12);
  std::vector<double> y;
  for (double v : x) y.push_back(-0.023 + 0.013 * v + 1e-4 * v * v);
  const FitResult f = fit_curve(x, y, CurveModel::quadratic);
  CHECK(f.equation() == "y = -0.023 + 0.013 x + 0.0001 x^2");
  CHECK(f.equation("theta", "mu") == "mu = -0.023 + 0.013 theta + 0.0001 theta^2");
  const std::string t = f.text();
  for (const char* s : {"quadratic", "std error", "95% confidence interval", "R^2", "AICc", "converged"})
    CHECK(t.find(s) != std::string::npos);
  const auto j = nlohmann::json::parse(f.json());
  CHECK(j["model"] == "quadratic");
  REQUIRE(j["parameters"].size() == 3);
  CHECK(j["parameters"][1]["value"].get<double>() == Approx(0.013).epsilon(1e-9));
  CHECK(j["covariance"].size() == 3);
  CHECK(j["n"] == 12);

  std::vector<double> ye;
  for (double v : x) ye.push_back(-0.03457 + 0.3738 * std::pow(0.98832, v));
  CHECK(fit_curve(x, ye, CurveModel::exponential).equation("L", "mu_r") == "mu_r = -0.03457 + 0.3738 * 0.98832^L");
}
