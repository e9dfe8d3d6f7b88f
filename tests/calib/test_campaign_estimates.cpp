// A fit read past its data can land on a value the parameter cannot take (a restitution above 1,
// a negative friction). The campaign then records the stage as without an estimate, says why,
// leaves the deck's value, and goes on; it does not fail the stage on the deck writer's check.
// Unless the sweep (or a solve's bracket) ran the parameter's own bound: then the bound is the
// closest the model comes to the lab, and the stage takes it.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <string>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "campaign_test_support.hpp"
#include "demcal/calib/campaign.hpp"

using namespace demcal;

namespace {

calib::CampaignResult run_drop_campaign(const std::string& values, double lab_rebound) {
  const std::string text = R"(<campaign format="demcal-campaign" version="1" name="impossible">
  <deck href="deck.xml"/>
  <lab href="lab.xml"/>
  <defaults repeats="1" seed="1"/>
  <stage name="e" method="sweep">
    <parameter path="interaction:Body:Plate:restitution" values=")" + values + R"("/>
    <measurement kind="drop" particle="Ball" surface="Plate"/>
    <fit model="linear" x="parameter"/>
  </stage>
  <stage name="check" method="validate">
    <measurement kind="drop" particle="Ball" surface="Plate"/>
  </stage>
</campaign>
)";
  return test::run_campaign_text(text, test::campaign_ball_deck(), test::ball_drop_lab(lab_rebound), "estimates");
}

/// A campaign of one solve of `path` in lower .. upper on the Ball's `kind` test on `surface`,
/// then `more` stages.
std::string solve_campaign(const std::string& path, double lower, double upper, const char* kind, const char* surface,
                           int repeats, const std::string& more = "") {
  return fmt::format(R"(<campaign format="demcal-campaign" version="1" name="impossible">
  <deck href="deck.xml"/>
  <lab href="lab.xml"/>
  <defaults repeats="{}" seed="1"/>
  <stage name="e" method="solve">
    <parameter path="{}" min="{}" max="{}"/>
    <measurement kind="{}" particle="Ball" surface="{}"/>
  </stage>{}
</campaign>
)", repeats, path, lower, upper, kind, surface, more);
}

calib::CampaignResult run_drop_solve(double lower, double upper, double lab_rebound) {
  return test::run_campaign_text(solve_campaign("interaction:Body:Plate:restitution", lower, upper, "drop", "Plate", 1),
                                 test::campaign_ball_deck(), test::ball_drop_lab(lab_rebound), "estimates");
}

/// A lab with one roll of the Ball down a 30 deg ramp from 50 mm onto a board of Balls, rolling
/// `distance` m on it.
io::LabData ball_roll_lab(double distance) {
  return test::ball_lab(io::LabKind::rolling, "Body", distance,
                        {{"ramp_angle", 30.0 * std::numbers::pi / 180.0}, {"release_distance", 0.05}});
}

/// A solve of the Balls' rolling friction in 0 .. `upper` on the roll above, the Ball's scale
/// drawn from N(1, 0.1) in 0.8 .. 1.2 so that the repeats scatter.
calib::CampaignResult run_roll_solve(double upper, int repeats, double lab_distance, const std::string& more = "") {
  io::Deck d = test::campaign_ball_deck();
  d.interactions[1].rolling_friction = 0.1;  // Body:Body's start value, which a failed stage keeps
  auto& z = d.particle_types[0].size;
  z.kind = io::SizeDistributionKind::normal;
  z.mean = 1.0;
  z.std = 0.1;
  z.min = 0.8;
  z.max = 1.2;
  return test::run_campaign_text(
      solve_campaign("interaction:Body:Body:rolling_friction", 0.0, upper, "rolling", "Body", repeats, more), d,
      ball_roll_lab(lab_distance), "lower-bound");
}

}  // namespace

TEST_CASE("campaign: a fit that reads an impossible value leaves the deck and says why", "[campaign][estimate]") {
  // The Ball rebounds e^2 H from H = 0.3 m; the lab says 400 mm, more than any restitution gives.
  // The straight line through (0.3, 27), (0.6, 108), (0.9, 243) mm reaches 400 mm at e = 1.35,
  // inside the range the inversion may extrapolate to (the data's width either side) but above 1.
  const calib::CampaignResult r = run_drop_campaign("0.3:0.9:0.3", 0.4);
  REQUIRE(r.stages.size() == 2);
  const auto& e = r.stages[0];
  INFO(e.message);
  CHECK_FALSE(e.ok);
  CHECK_THAT(e.message, Catch::Contains("cannot take"));
  CHECK_THAT(e.message, Catch::Contains("interaction:Body:Plate:restitution"));
  REQUIRE(e.sweeps.size() == 1);
  REQUIRE(e.sweeps[0].estimate_si);
  CHECK(*e.sweeps[0].estimate_si > 1.0);
  // The deck keeps its 0.5, and the next stage runs on it: 75 mm against the lab's 400.
  CHECK(r.final_deck.interactions[0].restitution == 0.5);
  REQUIRE(r.stages[1].comparisons.size() == 1);
  CHECK(r.stages[1].comparisons[0].simulated.value == Approx(0.075).epsilon(0.02));
  // No later stage sets the restitution: the failure stands (demcal calibrate exits 1).
  CHECK(r.failed_stages == 1);
  CHECK(r.superseded_stages == 0);
  CHECK(e.superseded_by.empty());
}

TEST_CASE("campaign: a failed stage is superseded when a later stage calibrates its parameter from its test",
          "[campaign][estimate]") {
  // Two balls of Body dropped on the Plate from 0.3 m: the 5 mm Ball rebounds 150 mm in the lab
  // (e = 0.707), the 10 mm Big 120 mm (e = 0.632). The sweep of e over 0.3 .. 0.4 may be read
  // 0.2 .. 0.5 at most, so it has no estimate and fails. A solve on Big's drop sets the same
  // restitution from another test; a solve on the Ball's drop (the path written the other way
  // round) finds 0.707 from the sweep's own test and supersedes it. A sweep of Body:Body, which
  // a drop on the Plate does not touch, fails with nothing to supersede it.
  io::Deck deck = test::campaign_ball_deck();
  deck.particle_types.push_back(test::sphere_type("Big", "Body", 10e-3));
  io::LabData lab = test::ball_drop_lab(0.15);
  lab.measurements.push_back(lab.measurements[0]);
  lab.measurements[1].particle = "Big";
  lab.measurements[1].value = 0.12;
  auto campaign = [](bool with_own_solve) {
    return std::string(R"(<campaign format="demcal-campaign" version="1" name="superseded">
  <deck href="deck.xml"/>
  <lab href="lab.xml"/>
  <defaults repeats="1" seed="1"/>
  <stage name="e" method="sweep">
    <parameter path="interaction:Body:Plate:restitution" values="0.3:0.4:0.05"/>
    <measurement kind="drop" particle="Ball" surface="Plate"/>
    <fit model="linear" x="parameter"/>
  </stage>
  <stage name="other" method="sweep">
    <parameter path="interaction:Body:Body:restitution" values="0.3:0.9:0.3"/>
    <measurement kind="drop" particle="Ball" surface="Plate"/>
    <fit model="linear" x="parameter"/>
  </stage>
  <stage name="e-big" method="solve">
    <parameter path="interaction:Body:Plate:restitution" min="0.4" max="1.0"/>
    <measurement kind="drop" particle="Big" surface="Plate"/>
  </stage>
)") + (with_own_solve ? R"(  <stage name="e-2" method="solve">
    <parameter path="interaction:Plate:Body:restitution" min="0.4" max="1.0"/>
    <measurement kind="drop" particle="Ball" surface="Plate"/>
  </stage>
)"
                        : "") +
           "</campaign>\n";
  };
  const calib::CampaignResult r = test::run_campaign_text(campaign(true), deck, lab, "superseded");
  REQUIRE(r.stages.size() == 4);
  INFO(r.text());
  CHECK_FALSE(r.stages[0].ok);
  CHECK_THAT(r.stages[0].message, Catch::Contains("no estimate"));
  CHECK_FALSE(r.stages[1].ok);
  REQUIRE(r.stages[2].ok);
  REQUIRE(r.stages[3].ok);
  CHECK(r.final_deck.interactions[0].restitution == Approx(std::sqrt(0.5)).epsilon(0.02));
  CHECK(r.failed_stages == 2);
  CHECK(r.superseded_stages == 1);
  CHECK(r.stages[0].superseded_by == "e-2");  // not e-big: it calibrated from Big's drop
  CHECK(r.stages[1].superseded_by.empty());
  CHECK_THAT(r.text(), Catch::Contains("2 failed (1 of them superseded: later stages calibrated"));
  CHECK_THAT(r.text(), Catch::Contains("superseded: e-2 calibrated what it would have, from the same test"));
  const nlohmann::json j = nlohmann::json::parse(r.json());
  CHECK(j["superseded_stages"] == 1);
  CHECK(j["stages"][0]["superseded_by"] == "e-2");
  CHECK(j["stages"][1]["superseded_by"] == "");
  CHECK_FALSE(j["stages"][2].contains("superseded_by"));  // an ok stage has none
  const std::string html = calib::campaign_report_html(r);
  CHECK_THAT(html, Catch::Contains("4 (2 failed, 1 of them superseded by later stages)"));
  CHECK_THAT(html, Catch::Contains("Superseded: e-2 later calibrated what this stage would have"));

  // Without the Ball's own solve, the restitution Big's drop set does not supersede the sweep.
  const calib::CampaignResult without = test::run_campaign_text(campaign(false), deck, lab, "superseded");
  REQUIRE(without.stages.size() == 3);
  CHECK(without.stages[2].ok);
  CHECK(without.failed_stages == 2);
  CHECK(without.superseded_stages == 0);
  CHECK(without.stages[0].superseded_by.empty());
}

TEST_CASE("campaign: a fit that reads past a swept bound of the parameter takes the bound", "[campaign][estimate]") {
  // The same lab (400 mm), swept up to e = 1, restitution's own bound: the line through
  // (0.4, 48), (0.7, 147), (1.0, 300) mm reaches 400 mm at e = 1.24. No restitution rebounds higher
  // than 1 does, so the stage takes 1 and the validation shows what it gives: the full 300 mm.
  const calib::CampaignResult r = run_drop_campaign("0.4:1.0:0.3", 0.4);
  REQUIRE(r.stages.size() == 2);
  const auto& e = r.stages[0];
  INFO(e.message);
  CHECK(e.ok);
  CHECK_THAT(e.message, Catch::Contains("bound 1: the bound is taken"));
  REQUIRE(e.sweeps.size() == 1);
  REQUIRE(e.sweeps[0].estimate_si);
  CHECK(*e.sweeps[0].estimate_si > 1.0);
  CHECK(r.final_deck.interactions[0].restitution == 1.0);
  REQUIRE(r.stages[1].comparisons.size() == 1);
  CHECK(r.stages[1].comparisons[0].simulated.value == Approx(0.3).epsilon(0.02));
}

TEST_CASE("campaign: a curve that reaches the lab value only past a swept bound takes the bound", "[campaign][estimate]") {
  // A lab rebound of 2 m from 0.3 m: the line through the rebounds at e = 0.4 .. 1.0 reaches it
  // nowhere near the swept range, so the fit has no estimate; the curve comes closest at e = 1,
  // restitution's own bound, and rises towards it: the stage takes 1.
  const calib::CampaignResult r = run_drop_campaign("0.4:1.0:0.3", 2.0);
  REQUIRE(r.stages.size() == 2);
  const auto& e = r.stages[0];
  INFO(e.message);
  CHECK(e.ok);
  CHECK_THAT(e.message, Catch::Contains("comes closest to the lab value at the parameter's bound 1"));
  REQUIRE(e.sweeps.size() == 1);
  CHECK_FALSE(e.sweeps[0].estimate_si);
  CHECK(r.final_deck.interactions[0].restitution == 1.0);
  // Swept short of the bound (0.3 .. 0.9), the same lab leaves the deck's value.
  const calib::CampaignResult short_of = run_drop_campaign("0.3:0.9:0.3", 2.0);
  CHECK_FALSE(short_of.stages[0].ok);
  CHECK(short_of.final_deck.interactions[0].restitution == 0.5);
}

TEST_CASE("campaign: a solve whose closer bound is the parameter's own bound takes it", "[campaign][estimate]") {
  // The lab's 400 mm rebound from 0.3 m is beyond any restitution (e = 1 gives 300 mm). Solved
  // in 0.4 .. 1.0, the bounds do not bracket it, the closer one is 1 and no restitution lies past
  // it: the stage takes 1 and says so.
  const calib::CampaignResult r = run_drop_solve(0.4, 1.0, 0.4);
  REQUIRE(r.stages.size() == 1);
  INFO(r.stages[0].message);
  CHECK(r.stages[0].ok);
  CHECK_THAT(r.stages[0].message, Catch::Contains("at the parameter's own bound ("));
  CHECK_THAT(r.stages[0].message, Catch::Contains("the bound is taken"));
  CHECK(r.final_deck.interactions[0].restitution == 1.0);
  // The solve's record says the same, with no bracket and no standard error to report.
  REQUIRE(r.stages[0].solve);
  CHECK_FALSE(r.stages[0].solve->bracketed);
  CHECK(r.stages[0].solve->residual == Approx(-0.1).margin(0.006));  // e = 1 rebounds the full 300 mm
  CHECK_THAT(r.stages[0].solve->message, Catch::Contains("the bound is taken"));
  CHECK(std::isnan(r.stages[0].solve->estimate_std_error));
  // In 0.3 .. 0.9 the closer bound 0.9 is only the search's: the stage fails and the deck keeps 0.5.
  const calib::CampaignResult short_of = run_drop_solve(0.3, 0.9, 0.4);
  INFO(short_of.stages[0].message);
  CHECK_FALSE(short_of.stages[0].ok);
  CHECK_THAT(short_of.stages[0].message, Catch::Contains("do not bracket"));
  CHECK(short_of.final_deck.interactions[0].restitution == 0.5);
}

TEST_CASE("campaign: a solve whose closer bound is rolling friction's 0 takes it, unless within the noise",
          "[campaign][estimate]") {
  // Balls of drawn sizes (scale 0.8 .. 1.2) roll off a ramp onto a board of Balls; the lab says
  // 150 mm, farther than any rolling friction goes (the rest settle in the board's hollows, 5
  // repeats: 75 +- 5.5 mm at mu_r = 0). Solved in 0 .. 0.3 (43.8 +- 2.3 mm at 0.3), 0 is the
  // closer end by 31 mm, more than 2 standard errors of the difference (12 mm), and no rolling
  // friction lies below it: the stage takes 0.
  const calib::CampaignResult r = run_roll_solve(0.3, 5, 0.15, R"(
  <stage name="check" method="validate" tolerance="5 %">
    <measurement kind="rolling" particle="Ball" surface="Body"/>
  </stage>)");
  REQUIRE(r.stages.size() == 2);
  INFO(r.stages[0].message);
  REQUIRE(r.stages[0].solve);
  CHECK(r.stages[0].ok);
  CHECK_THAT(r.stages[0].message, Catch::Contains("at the parameter's own bound ("));
  CHECK(r.final_deck.interactions[1].rolling_friction == 0.0);
  REQUIRE(r.stages[0].solve->evaluations.size() == 2);
  CHECK(r.stages[0].solve->evaluations[0].measurement.value == Approx(0.075).margin(0.002));
  // Its validation misses by half and says the parameter can come no closer.
  REQUIRE(r.stages[1].comparisons.size() == 1);
  const calib::ComparisonRow& row = r.stages[1].comparisons[0];
  CHECK(row.verdict == calib::ComparisonRow::Verdict::fail);
  CHECK(row.at_bound);
  CHECK(row.set_from.empty());
  CHECK(row.verdict_text() == "FAIL; interaction:Body:Body:rolling_friction is at its bound 0, set by e");
  // In 0 .. 0.02 the ends read 75 +- 5.5 and 69 +- 5.1 mm: 0 is closer, but by less than the noise
  // (15 mm), so it is not known to be the closest: the stage fails and the deck keeps 0.1.
  const calib::CampaignResult near = run_roll_solve(0.02, 5, 0.15);
  INFO(near.stages[0].message);
  CHECK_FALSE(near.stages[0].ok);
  CHECK_THAT(near.stages[0].message, Catch::Contains("do not bracket"));
  CHECK(near.final_deck.interactions[1].rolling_friction == 0.1);
}
