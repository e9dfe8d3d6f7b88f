// isotonic_regression (the monotone fit behind SweepOptions::trend) against an exhaustive search.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "demcal/calib/fit.hpp"

namespace {

using namespace demcal;

/// The weighted least-squares non-decreasing fit by exhaustive search: every split of the sequence
/// into runs of consecutive values, each run at its weighted mean, keeping the best split whose
/// run means do not decrease (the optimum is always of that form).
std::vector<double> isotonic_by_search(const std::vector<double>& y, const std::vector<double>& w) {
  const std::size_t n = y.size();
  double best = INFINITY;
  std::vector<double> best_fit;
  for (unsigned cuts = 0; cuts < (1u << (n - 1)); ++cuts) {
    std::vector<double> fit(n);
    double previous = -INFINITY, sse = 0;
    bool ordered = true;
    for (std::size_t start = 0; start < n && ordered;) {
      std::size_t end = start + 1;
      while (end < n && !(cuts & (1u << (end - 1)))) ++end;
      double sw = 0, swy = 0;
      for (std::size_t i = start; i < end; ++i) sw += w[i], swy += w[i] * y[i];
      const double mean = swy / sw;
      ordered = mean >= previous;
      for (std::size_t i = start; i < end; ++i) fit[i] = mean, sse += w[i] * std::pow(y[i] - mean, 2);
      previous = mean;
      start = end;
    }
    if (ordered && sse < best) best = sse, best_fit = fit;
  }
  return best_fit;
}

}  // namespace

TEST_CASE("isotonic regression: the best monotone fit, as an exhaustive search finds it", "[fit]") {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> value(-1, 1), weight(0.5, 3);
  for (int trial = 0; trial < 200; ++trial) {
    const std::size_t n = 2 + trial % 7;
    std::vector<double> y(n), w(n);
    for (std::size_t i = 0; i < n; ++i) y[i] = value(rng) + 0.1 * i, w[i] = weight(rng);
    const std::vector<double> rising = calib::isotonic_regression(y, w, true);
    const std::vector<double> expected = isotonic_by_search(y, w);
    for (std::size_t i = 0; i < n; ++i) REQUIRE(rising[i] == Approx(expected[i]).margin(1e-12));
    // Falling: the rising fit of the negated values, negated.
    std::vector<double> negated(n);
    for (std::size_t i = 0; i < n; ++i) negated[i] = -y[i];
    const std::vector<double> falling = calib::isotonic_regression(y, w, false);
    const std::vector<double> expected_falling = isotonic_by_search(negated, w);
    for (std::size_t i = 0; i < n; ++i) REQUIRE(falling[i] == Approx(-expected_falling[i]).margin(1e-12));
  }
  CHECK_THROWS_AS(calib::isotonic_regression({1, 2}, {1}, true), calib::FitError);
  CHECK_THROWS_AS(calib::isotonic_regression({1, 2}, {1, 0}, true), calib::FitError);
}
