// The compromise of several tests of one parameter (compromise.hpp): against the closed form of
// two straight lines, at an end of the range, its refusals; and as a campaign stage, on two balls
// whose rebounds e^2 H the lab gives inconsistent restitutions for.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "campaign_test_support.hpp"
#include "demcal/calib/compromise.hpp"

using namespace demcal;

namespace {

/// A response-curve sweep of `path` over 0 .. 0.1: readings a + b x in mm (display units) with
/// alternating noise of `noise` mm, so that the line has a covariance; the lab value in m.
calib::SweepResult line_sweep(double a, double b, double noise, double target_m,
                              const std::string& path = "interaction:A:B:rolling_friction") {
  calib::SweepResult s;
  s.parameter = path;
  s.quantity = "rolling distance";
  s.measurement_unit = "mm";
  s.measurement_dimension = io::Dimension::length;
  s.direction = calib::SweepOptions::Direction::measurement_of_parameter;
  s.spec.kind = "rolling";
  std::vector<double> x, y;
  for (int i = 0; i <= 10; ++i) {
    calib::SweepPoint p;
    p.parameter = 0.01 * i;
    p.fitted = true;
    const double mm = a + b * p.parameter + (i % 2 ? noise : -noise);
    p.measurement.value = mm * 1e-3;
    s.points.push_back(p);
    x.push_back(p.parameter);
    y.push_back(mm);
  }
  s.fit = calib::fit_curve(x, y, calib::CurveModel::linear);
  s.target_si = target_m;
  return s;
}

}  // namespace

TEST_CASE("a compromise of two straight lines is their tolerance-weighted least squares", "[compromise]") {
  // Roll: 108 - 172 x mm against 94 mm, tolerance 4.7 mm; a second line rising 357 mm per unit
  // from 261.5 mm against 280 mm, tolerance 10 mm (a pile's 26.15 + 35.7 x deg against 28.0 deg,
  // tolerance 1 deg, scaled to a length).
  const std::vector<calib::SweepResult> sweeps = {line_sweep(108.0, -172.0, 0.8, 0.094),
                                                  line_sweep(261.5, 357.0, 5.0, 0.280)};
  const std::vector<double> tol = {4.7e-3, 10e-3};
  const calib::Compromise c = calib::compromise(sweeps, tol);
  INFO(c.message);
  REQUIRE(c.ok);
  // Closed form on the fitted lines (SI): x = sum w b (t - a) / sum w b^2, w = 1 / tol^2.
  double num = 0, den = 0;
  std::vector<double> av, bv;
  for (std::size_t i = 0; i < 2; ++i) {
    const double a = sweeps[i].fit.parameters[0] * 1e-3, b = sweeps[i].fit.parameters[1] * 1e-3;
    const double w = 1 / (tol[i] * tol[i]);
    num += w * b * (*sweeps[i].target_si - a);
    den += w * b * b;
    av.push_back(a), bv.push_back(b);
  }
  const double x = num / den;
  CHECK(x > 0.04);
  CHECK(x < 0.09);  // between the two lines' own readings (0.081 and 0.052), inside the range
  CHECK(c.estimate_si == Approx(x).epsilon(1e-7));  // golden section: sqrt(machine epsilon)
  CHECK_FALSE(c.at_range_end);
  REQUIRE(c.terms.size() == 2);
  double cost = 0, variance = 0;
  for (std::size_t i = 0; i < 2; ++i) {
    const double reading = av[i] + bv[i] * x;
    CHECK(c.terms[i].reading_si == Approx(reading).epsilon(1e-7));
    CHECK(c.terms[i].misses == Approx((reading - *sweeps[i].target_si) / tol[i]).epsilon(1e-6));
    cost += std::pow(c.terms[i].misses, 2);
    // The reading's standard error from the line's covariance (display units, mm).
    const Eigen::MatrixXd C = 1e-6 * sweeps[i].fit.covariance;  // SI
    const double se = std::sqrt(C(0, 0) + 2 * x * C(0, 1) + x * x * C(1, 1));
    CHECK(c.terms[i].reading_std_error_si == Approx(se).epsilon(1e-7));
    // The estimate's: the closed form x = N / D differentiated in each line's a and b,
    // dx/da = -w b / D, dx/db = w (t - a - 2 b x) / D, through the line's covariance.
    const double w = 1 / (tol[i] * tol[i]);
    const double da = -w * bv[i] / den, db = w * (*sweeps[i].target_si - av[i] - 2 * bv[i] * x) / den;
    variance += da * da * C(0, 0) + 2 * da * db * C(0, 1) + db * db * C(1, 1);
  }
  // The lines run opposite ways, so at the minimum both tests miss on the same side (the roll
  // long, the pile steep), each by as much as its slope in tolerances allows:
  // sum_i (b_i / tol_i) misses_i = 0.
  CHECK(c.terms[0].misses * c.terms[1].misses > 0);
  CHECK(bv[0] / tol[0] * c.terms[0].misses + bv[1] / tol[1] * c.terms[1].misses == Approx(0).margin(1e-5));
  CHECK(c.cost == Approx(cost).epsilon(1e-7));
  CHECK(c.estimate_std_error_si == Approx(std::sqrt(variance)).epsilon(1e-4));
  // The plot draws each test's miss curve and its means, the +-1 band and the value kept.
  const calib::Plot p = calib::compromise_plot(sweeps, c);
  CHECK(p.series.size() == 4);
  CHECK(p.reference_lines.size() == 3);
  CHECK(p.reference_lines.back().value == Approx(x));
}

TEST_CASE("a compromise whose minimum lies past the swept range takes the range's end", "[compromise]") {
  // Both lines ask for more than 0.1: 100 - 100 x reaches 80 mm at 0.2, 50 - 50 x reaches 42 at 0.16.
  const std::vector<calib::SweepResult> sweeps = {line_sweep(100, -100, 0, 0.080), line_sweep(50, -50, 0, 0.042)};
  const calib::Compromise c = calib::compromise(sweeps, {1e-3, 1e-3});
  REQUIRE(c.ok);
  CHECK(c.estimate_si == 0.1);
  CHECK(c.at_range_end);
  CHECK(std::isnan(c.estimate_std_error_si));  // the minimum's condition does not hold at an end
  CHECK_THAT(c.message, Catch::Contains("at an end of the swept range"));
}

TEST_CASE("a compromise searches only where every sweep was fitted, and its plot draws that range",
          "[compromise]") {
  // The same two lines, the second fitted only up to 0.07 (its last three points not fitted):
  // the minimum, past 0.1, is taken at 0.07, the end of the common range.
  calib::SweepResult shorter = line_sweep(50, -50, 0, 0.042);
  for (std::size_t i = 8; i < shorter.points.size(); ++i) shorter.points[i].fitted = false;
  const std::vector<calib::SweepResult> sweeps = {line_sweep(100, -100, 0, 0.080), shorter};
  const calib::Compromise c = calib::compromise(sweeps, {1e-3, 1e-3});
  REQUIRE(c.ok);
  CHECK(c.range_lo_si == 0.0);
  CHECK(c.range_hi_si == Approx(0.07));
  CHECK(c.estimate_si == Approx(0.07));
  CHECK(c.at_range_end);
  const calib::Plot p = calib::compromise_plot(sweeps, c);
  REQUIRE(p.series.size() == 4);
  CHECK(p.series[0].x.front() == 0.0);
  CHECK(p.series[0].x.back() == Approx(0.07));
  CHECK(p.series[3].x.size() == 8);  // the second test's fitted means only
  // Each test's curve and its means share a colour, one colour per test.
  CHECK(p.series[0].color == p.series[1].color);
  CHECK(p.series[2].color == p.series[3].color);
  CHECK(p.series[0].color != p.series[2].color);
}

TEST_CASE("a compromise refuses what it cannot weigh, saying why", "[compromise]") {
  const calib::SweepResult roll = line_sweep(108, -172, 0.8, 0.094);
  CHECK_THAT(calib::compromise({roll}, {1e-3}).message, Catch::Contains("two or more sweeps"));
  CHECK_THAT(calib::compromise({roll, roll}, {1e-3}).message, Catch::Contains("each with a tolerance"));
  CHECK_THAT(calib::compromise({roll, roll}, {1e-3, 0.0}).message, Catch::Contains("expected a finite value > 0"));
  calib::SweepResult other = line_sweep(10, 1, 0, 0.01, "interaction:A:A:rolling_friction");
  CHECK_THAT(calib::compromise({roll, other}, {1e-3, 1e-3}).message, Catch::Contains("different parameters"));
  calib::SweepResult no_lab = roll;
  no_lab.target_si.reset();
  CHECK_THAT(calib::compromise({roll, no_lab}, {1e-3, 1e-3}).message, Catch::Contains("no lab value"));
  calib::SweepResult paper = roll;
  paper.direction = calib::SweepOptions::Direction::parameter_of_measurement;
  CHECK_THAT(calib::compromise({roll, paper}, {1e-3, 1e-3}).message, Catch::Contains("response curves"));
  for (const auto& c : {calib::compromise({roll, paper}, {1e-3, 1e-3}), calib::compromise({roll}, {1e-3})}) {
    CHECK_FALSE(c.ok);
    CHECK(std::isnan(c.range_lo_si));  // no range was searched
    CHECK(std::isnan(c.range_hi_si));
  }
}

TEST_CASE("campaign: a compromise stage weighs two balls' rebounds, each in its tolerance", "[campaign][compromise]") {
  // Two balls of one material drop from 0.3 m: each rebounds e^2 H. The lab says 75 mm (e 0.5)
  // for one and 108 mm (e 0.6) for the other, each with a tolerance of 5 %: one restitution
  // cannot give both. The compromise puts the common rebound at the weighted mean
  // y = (75 / 3.75^2 + 108 / 5.4^2) / (1 / 3.75^2 + 1 / 5.4^2) = 85.74 mm, e = sqrt(y / H).
  io::Deck deck = test::campaign_ball_deck();
  deck.particle_types.push_back(test::sphere_type("Ball2", "Body", 4e-3));
  io::LabData lab = test::ball_drop_lab(0.075);
  io::LabMeasurement second = lab.measurements.front();
  second.particle = "Ball2";
  second.value = 0.108;
  lab.measurements.push_back(second);
  const std::string text = R"(<campaign format="demcal-campaign" version="1" name="two balls">
  <deck href="deck.xml"/>
  <lab href="lab.xml"/>
  <defaults repeats="1" seed="1"/>
  <stage name="e" method="compromise" tolerance="5 %">
    <parameter path="interaction:Body:Plate:restitution" values="0.3:0.8:0.1"/>
    <measurement kind="drop" particle="Ball" surface="Plate"/>
    <measurement kind="drop" particle="Ball2" surface="Plate" repeats="2"/>
    <fit model="quadratic"/>
  </stage>
</campaign>
)";
  const calib::CampaignResult r = test::run_campaign_text(text, deck, lab, "compromise");
  REQUIRE(r.stages.size() == 1);
  const calib::StageOutcome& s = r.stages[0];
  INFO(s.message);
  REQUIRE(s.ok);
  REQUIRE(s.sweeps.size() == 2);
  CHECK(s.sweeps[0].points[0].measurement.repeats.size() == 1);
  CHECK(s.sweeps[1].points[0].measurement.repeats.size() == 2);  // the measurement's own repeats
  CHECK(s.simulations == 6 + 12);
  const double w1 = 1 / (3.75 * 3.75), w2 = 1 / (5.4 * 5.4);
  const double y = (75 * w1 + 108 * w2) / (w1 + w2);
  REQUIRE(s.compromise);
  CHECK(s.compromise->estimate_si == Approx(std::sqrt(y / 300)).epsilon(2e-3));
  CHECK(s.compromise->terms[0].misses == Approx((y - 75) / 3.75).epsilon(0.02));
  CHECK(s.compromise->terms[1].misses == Approx((y - 108) / 5.4).epsilon(0.02));
  CHECK(r.final_deck.interactions[0].restitution == s.compromise->estimate_si);
  // Alone, each ball reads its own restitution, and the message says what each would.
  REQUIRE(s.sweeps[0].estimate_si);
  REQUIRE(s.sweeps[1].estimate_si);
  CHECK(*s.sweeps[0].estimate_si == Approx(0.5).epsilon(5e-3));
  CHECK(*s.sweeps[1].estimate_si == Approx(0.6).epsilon(5e-3));
  CHECK_THAT(s.message, Catch::Contains("alone it reads"));
  // results.json keeps the value and each test's miss.
  const auto j = nlohmann::json::parse(r.json());
  const auto& c = j["stages"][0]["compromise"];
  CHECK(c["estimate_si"].get<double>() == s.compromise->estimate_si);
  CHECK(c["terms"].size() == 2);
  CHECK(c["range_si"][0].get<double>() == s.compromise->range_lo_si);
  CHECK(c["range_si"][1].get<double>() == s.compromise->range_hi_si);
  CHECK(s.compromise->range_lo_si < s.compromise->estimate_si);
  CHECK(s.compromise->estimate_si < s.compromise->range_hi_si);
  CHECK(c["terms"][1]["misses_in_tolerances"].get<double>() < -1.0);  // (85.7 - 108) / 5.4: -4.1 tolerances
  // The report: both tests' sweeps, the table of misses (the 108 mm ball's row outside) and the plot.
  const std::string html = calib::campaign_report_html(r);
  CHECK_THAT(html, Catch::Contains("Test 1: drop Ball on Plate"));
  CHECK_THAT(html, Catch::Contains("Test 2: drop Ball2 on Plate"));
  CHECK_THAT(html, Catch::Contains("The value kept"));
  CHECK_THAT(html, Catch::Contains("-4.12"));
  CHECK_THAT(html, Catch::Contains("Compromise on interaction:Body:Plate:restitution"));
}
