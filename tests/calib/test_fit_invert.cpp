// Inverting fitted curves: round trips, the choice among roots, and the delta-method standard
// error against a Monte-Carlo (parametric bootstrap) of the whole fit-and-invert procedure.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>

#include "demcal/calib/fit.hpp"
#include "test_fit_support.hpp"

using namespace demcal::calib;
using demcal::test::Gaussian;
using demcal::test::linspace;

TEST_CASE("evaluate then invert returns the x for every family", "[fit][invert]") {
  struct C {
    CurveModel m;
    double lo, hi;
    std::function<double(double)> f;
  };
  const std::vector<C> cases = {
      {CurveModel::linear, 0, 10, [](double x) { return 1.5 - 0.7 * x; }},
      {CurveModel::quadratic, 20, 60, [](double x) { return -0.023 + 0.013 * x + 1e-4 * x * x; }},
      {CurveModel::cubic, 0, 3, [](double x) { return 1 + 2 * x + 0.5 * x * x + 0.1 * x * x * x; }},
      {CurveModel::exponential, 40, 200, [](double x) { return -0.03457 + 0.3738 * std::pow(0.98832, x); }},
      {CurveModel::power, 1, 20, [](double x) { return 2 * std::pow(x, 0.6); }},
      {CurveModel::logistic, 0, 10, [](double x) { return 0.5 + 3 / (1 + std::exp(-1.2 * (x - 5))); }},
  };
  Gaussian noise(3);
  for (const auto& c : cases) {
    const auto x = linspace(c.lo, c.hi, 20);
    std::vector<double> y;
    for (double v : x) y.push_back(c.f(v) * (1 + 0.002 * noise()));
    const FitResult fit = fit_curve(x, y, c.m);
    for (double u : {0.1, 0.5, 0.83}) {
      const double x0 = c.lo + u * (c.hi - c.lo);
      const Inversion inv = invert_curve(fit, fit.evaluate(x0));
      INFO(to_string(c.m) << " at " << x0 << ": " << inv.message);
      CHECK(inv.x == Approx(x0).margin(1e-9 * (c.hi - c.lo)));
      CHECK(inv.inside_data_range);
      CHECK(inv.slope == Approx(fit.derivative(x0)).epsilon(1e-9));
      CHECK(inv.std_error > 0);
      CHECK(inv.interval.first < inv.x);
      CHECK(inv.interval.second > inv.x);
    }
  }
}

TEST_CASE("inversion prefers the data range, then the root nearest the data; none is an error", "[fit][invert]") {
  // y = (x - 5)^2 on [0, 4]: y = 4 at x = 3 (inside) and x = 7 (outside).
  const auto x = linspace(0, 4, 9);
  std::vector<double> y;
  for (double v : x) y.push_back((v - 5) * (v - 5));
  const FitResult f = fit_curve(x, y, CurveModel::quadratic);
  Inversion inv = invert_curve(f, 4.0);
  CHECK(inv.x == Approx(3.0).epsilon(1e-10));
  CHECK(inv.inside_data_range);
  REQUIRE(inv.other_roots.size() == 1);
  CHECK(inv.other_roots[0] == Approx(7.0).epsilon(1e-10));
  // y = 0.25 is reached only at x = 4.5 and 5.5, both beyond the data: the nearer one, flagged.
  inv = invert_curve(f, 0.25);
  CHECK(inv.x == Approx(4.5).epsilon(1e-10));
  CHECK_FALSE(inv.inside_data_range);
  CHECK(inv.message.find("extrapolated") != std::string::npos);
  // Below the vertex there is no solution at all.
  try {
    invert_curve(f, -1.0);
    FAIL("expected FitError");
  } catch (const FitError& e) {
    CHECK(std::string(e.what()).find("covers y in") != std::string::npos);
  }
  // Two roots inside: the one next to the observation closest to the target.
  const auto xw = linspace(0, 10, 11);
  std::vector<double> yw;
  for (double v : xw) yw.push_back((v - 5) * (v - 5) + (v == 8 ? -0.5 : 0.0));
  const Inversion two = invert_curve(fit_curve(xw, yw, CurveModel::quadratic), 8.6);
  CHECK(two.x > 5);
  CHECK(two.message.find("2 roots") != std::string::npos);
}

TEST_CASE("the delta-method standard error of an inversion matches a Monte-Carlo", "[fit][invert][statistics]") {
  struct C {
    CurveModel m;
    std::vector<double> x;
    std::function<double(double)> f;
    double sigma, target;
  };
  const std::vector<C> cases = {
      // Rolling: L (mm) against mu_r, inverted at a lab distance.
      {CurveModel::exponential, linspace(0.02, 0.30, 15),
       [](double m) { return std::log((m + 0.03457) / 0.3738) / std::log(0.98832); }, 2.0, 135.3},
      // Sliding: theta (deg) against mu.
      {CurveModel::quadratic, linspace(0.1, 0.9, 12),
       [](double m) { return (-0.013 + std::sqrt(0.013 * 0.013 + 4e-4 * (m + 0.023))) / 2e-4; }, 0.4, 46.1},
      {CurveModel::logistic, linspace(0, 10, 25), [](double x) { return 0.5 + 3 / (1 + std::exp(-1.2 * (x - 5))); },
       0.08, 2.6},
  };
  Gaussian noise(99);
  for (const auto& c : cases) {
    std::vector<double> y;
    for (double v : c.x) y.push_back(c.f(v) + c.sigma * noise());
    const FitResult fit = fit_curve(c.x, y, c.m);
    const Inversion inv = invert_curve(fit, c.target);
    // Parametric bootstrap: new noise of the fit's own size around the fitted curve, refit, invert.
    const int reps = 600;
    double sum = 0, sum2 = 0;
    for (int r = 0; r < reps; ++r) {
      std::vector<double> yr;
      for (double v : c.x) yr.push_back(fit.evaluate(v) + fit.residual_std * noise());
      const double xr = invert_curve(fit_curve(c.x, yr, c.m), c.target).x;
      sum += xr;
      sum2 += xr * xr;
    }
    const double mc_std = std::sqrt((sum2 - sum * sum / reps) / (reps - 1));
    std::printf("inversion %s: delta-method std %.5g, Monte-Carlo std %.5g (ratio %.3f)\n", to_string(c.m).c_str(),
                inv.std_error, mc_std, inv.std_error / mc_std);
    CHECK(inv.std_error == Approx(mc_std).epsilon(0.15));
  }
}

TEST_CASE("the target's own uncertainty adds in quadrature through the slope", "[fit][invert]") {
  const auto x = linspace(0, 10, 12);
  Gaussian noise(5);
  std::vector<double> y;
  for (double v : x) y.push_back(2 + 0.5 * v + 0.1 * noise());
  const FitResult f = fit_curve(x, y, CurveModel::linear);
  const Inversion a = invert_curve(f, 4.0), b = invert_curve(f, 4.0, 0.3);
  CHECK(b.x == a.x);
  CHECK(b.std_error * b.std_error == Approx(a.std_error * a.std_error + std::pow(0.3 / a.slope, 2)).epsilon(1e-12));
  // A straight line: the delta method in closed form, var(x*) = (var a + 2 x* cov ab + x*^2 var b) / b^2.
  const auto& C = f.covariance;
  const double xs = a.x, bb = f.parameters[1];
  CHECK(a.std_error == Approx(std::sqrt(C(0, 0) + 2 * xs * C(0, 1) + xs * xs * C(1, 1)) / std::abs(bb)).epsilon(1e-10));
  CHECK_THROWS_AS(invert_curve(f, 4.0, -1.0), FitError);
}
