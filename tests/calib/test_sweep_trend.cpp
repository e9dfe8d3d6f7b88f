// A known trend (SweepOptions::trend): the isotonic regression against an exhaustive search, and a
// sweep whose fitted line runs against the trend read from the monotone regression instead.
#include <catch2/catch.hpp>

#include <cmath>
#include <map>
#include <random>

#include "demcal/calib/fit.hpp"
#include "demcal/calib/param_path.hpp"
#include "demcal/calib/repeat_cache.hpp"
#include "demcal/calib/sweep.hpp"
#include "refsolver/engine_decks.hpp"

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

/// A store that answers every repeat from a table (key -> value): the sweep simulates nothing.
class Scripted : public calib::RepeatCache {
 public:
  std::map<std::string, double> values;
  std::optional<calib::RepeatResult> find(const std::string& key) override {
    const auto it = values.find(key);
    if (it == values.end()) return std::nullopt;
    ++hits_;
    calib::RepeatResult r;
    r.ok = true;
    r.result.value = it->second;
    return r;
  }
  void store(const std::string&, const calib::RepeatResult&) override {}
};

const char* kRestitution = "interaction:Bulk:Steel:restitution";

io::Deck ball_deck() {
  io::Deck d = test::engine_deck(1e7, 0.3, 1000.0, 0.5, 0.5);
  test::add_sphere_type(d, "Ball", 0.005);
  return d;
}

calib::TestSpec drop_spec() {
  calib::TestSpec s;
  s.kind = "drop";
  s.particle = "Ball";
  s.surface = "Steel";
  s.setup["drop_height"] = 0.1;
  return s;
}

/// A sweep of restitution 0.1 .. 0.7 whose rebounds come from `means` (mm, one per value): three
/// repeats per value at the mean -1, 0 and +1 mm (a standard deviation of 1 mm).
calib::SweepResult scripted_sweep(const std::vector<double>& means, calib::SweepOptions::Trend trend) {
  calib::SweepOptions o;
  o.parameter = kRestitution;
  o.values = calib::parse_value_range("0.1:0.7:0.1", io::Dimension::fraction);
  o.model = calib::CurveModel::linear;
  o.direction = calib::SweepOptions::Direction::measurement_of_parameter;
  o.trend = trend;
  o.target = 35.89e-3;
  o.test.repeats = 3;
  o.test.jobs = 1;
  auto store = std::make_shared<Scripted>();
  for (std::size_t i = 0; i < o.values.size(); ++i) {
    io::Deck at = ball_deck();
    calib::set_parameter(at, kRestitution, o.values[i]);
    for (unsigned long seed = 1; seed <= 3; ++seed)
      store->values[calib::repeat_key(at, drop_spec(), seed)] = (means.at(i) + double(seed) - 2.0) * 1e-3;
  }
  o.test.cache = store;
  calib::SweepResult r = calib::run_sweep(ball_deck(), drop_spec(), o);
  REQUIRE(store->hits() == 21);  // nothing simulated
  return r;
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

TEST_CASE("sweep: a fitted line against the known trend is read from the monotone regression", "[sweep]") {
  // The Kung Pao scallion pile's means over surface energy 0 .. 1.2 J/m2 (session 7, 3 piles per
  // value, lab 35.89 deg): the least-squares line falls, though a pile cannot flatten as cohesion
  // grows. Pooled: 35.8 at the first value, 38.75 at every other (232.5 / 6).
  const std::vector<double> scallion{35.8, 40.0, 41.0, 36.0, 41.6, 40.5, 33.4};
  const calib::SweepResult r = scripted_sweep(scallion, calib::SweepOptions::Trend::rising);
  REQUIRE(r.fit.parameters[1] < 0);  // the line falls
  REQUIRE(r.monotone.size() == 7);
  CHECK(r.monotone[0].second == Approx(35.8));
  for (std::size_t i = 1; i < 7; ++i) CHECK(r.monotone[i].second == Approx(38.75));
  REQUIRE(r.estimate_si);
  const double t = (35.89 - 35.8) / (38.75 - 35.8);
  CHECK(*r.estimate_si == Approx(0.1 + 0.1 * t).epsilon(1e-9));
  // Pooled repeat variance 1 mm2; the segment's ends are means of 3 and of 18 repeats.
  const double se = std::sqrt(std::pow(1 - t, 2) / 3 + t * t / 18) / ((38.75 - 35.8) / 0.1);
  CHECK(r.estimate_std_error_si == Approx(se).epsilon(1e-9));
  CHECK(r.estimate_message.find("the fitted linear falls") == 0);
  CHECK(r.response(0.15) == Approx((35.8 + 38.75) / 2));  // straight between the values
  CHECK(r.response(0.45) == Approx(38.75));
  CHECK(r.json().find("\"monotone\"") != std::string::npos);

  // Without the trend, the falling line is inverted where it reaches the lab value, far from it.
  const calib::SweepResult plain = scripted_sweep(scallion, calib::SweepOptions::Trend::none);
  CHECK(plain.monotone.empty());
  if (plain.estimate_si) CHECK(std::abs(*plain.estimate_si - *r.estimate_si) > 0.3);

  // A line that runs the trend's way is read as without a trend.
  const std::vector<double> rising{34.0, 35.0, 35.5, 37.0, 37.2, 38.9, 40.0};
  const calib::SweepResult with = scripted_sweep(rising, calib::SweepOptions::Trend::rising);
  const calib::SweepResult without = scripted_sweep(rising, calib::SweepOptions::Trend::none);
  CHECK(with.monotone.empty());
  REQUIRE(with.estimate_si);
  CHECK(*with.estimate_si == *without.estimate_si);
}

TEST_CASE("sweep: a trend needs the response curve", "[sweep]") {
  calib::SweepOptions o;
  o.parameter = kRestitution;
  o.values = {0.2, 0.4};
  o.trend = calib::SweepOptions::Trend::rising;
  std::string why;
  CHECK_FALSE(o.IsValid(&why));
  CHECK(why == "a trend needs the response curve (measurement as a function of the parameter)");
  o.direction = calib::SweepOptions::Direction::measurement_of_parameter;
  CHECK(o.IsValid(&why));
}
