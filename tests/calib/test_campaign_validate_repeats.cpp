// A validate stage with max-repeats runs an undecided row again with the repeats its spread asks
// for: a chicken dice's rebound from 300 mm scatters by about 20 mm, so 10 drops know the mean only
// to about +- 13 mm against a 2 mm tolerance, and some 500 are needed.
#include <catch2/catch.hpp>

#include <string>

#include "campaign_test_support.hpp"
#include "demcal/calib/campaign.hpp"
#include "demcal/io/deck_xml.hpp"
#include "demcal/io/lab.hpp"

using namespace demcal;
using V = calib::ComparisonRow::Verdict;

TEST_CASE("campaign: validate max-repeats extends an undecided row until it is decided, within its cap",
          "[campaign][verdict]") {
  const std::string kSample = std::string(DEMCAL_SOURCE_DIR) + "/samples/kung-pao/";
  // The restitution the first look calibrates (its 1000 drops rebound 50.47 mm; the lab 50.5).
  const std::string set = R"(<set path="interaction:Chicken:PMMA:restitution" value="0.5342"/>
    <measurement kind="drop" particle="Chicken" surface="PMMA"/>)";
  const std::string text = R"(<campaign format="demcal-campaign" version="1" name="more repeats">
  <deck href="deck.xml"/>
  <lab href="lab.xml"/>
  <defaults repeats="10" seed="1"/>
  <stage name="fixed" method="validate" tolerance="2 mm">
    )" + set + R"(
  </stage>
  <stage name="capped" method="validate" tolerance="2 mm" max-repeats="100">
    )" + set + R"(
  </stage>
  <stage name="open" method="validate" tolerance="2 mm" max-repeats="2000">
    )" + set + R"(
  </stage>
  <stage name="own" method="validate" tolerance="2 mm" max-repeats="2000">
    <set path="interaction:Chicken:PMMA:restitution" value="0.5342"/>
    <measurement kind="drop" particle="Chicken" surface="PMMA" max-repeats="100"/>
  </stage>
  <stage name="own-only" method="validate" tolerance="2 mm">
    <set path="interaction:Chicken:PMMA:restitution" value="0.5342"/>
    <measurement kind="drop" particle="Chicken" surface="PMMA" max-repeats="100"/>
  </stage>
  <stage name="own-above" method="validate" tolerance="2 mm" max-repeats="50">
    <set path="interaction:Chicken:PMMA:restitution" value="0.5342"/>
    <measurement kind="drop" particle="Chicken" surface="PMMA" max-repeats="100"/>
    <measurement kind="drop" particle="Peanut" surface="PMMA"/>
  </stage>
</campaign>
)";
  const io::LabReadResult lab = io::read_lab(kSample + "lab.xml");
  REQUIRE(lab.lab);
  const calib::CampaignResult r =
      test::run_campaign_text(text, io::read_deck_or_throw(kSample + "deck.xml"), *lab.lab, "validate-repeats");
  REQUIRE(r.stages.size() == 6);
  const calib::ComparisonRow& fixed = r.stages[0].comparisons.at(0);
  const calib::ComparisonRow& capped = r.stages[1].comparisons.at(0);
  const calib::ComparisonRow& open = r.stages[2].comparisons.at(0);
  INFO(r.text());
  // Without max-repeats: 10 drops, undecided, and the count asked for is far above 100.
  CHECK(fixed.simulated.repeats.size() == 10);
  CHECK(fixed.verdict == V::undecided);
  CHECK(fixed.uncertainty > 2e-3);
  CHECK(fixed.repeats_for_tolerance() > 100);
  CHECK(r.stages[0].simulations == 10);
  // Capped at 100: it ran the 100 and is still undecided.
  CHECK(capped.simulated.repeats.size() == 100);
  CHECK(capped.verdict == V::undecided);
  CHECK(r.stages[1].simulations == 100);
  // Open: as many as the spread asked for, then decided on a mean known to within the tolerance.
  const std::size_t n = open.simulated.repeats.size();
  CHECK(n > 100);
  CHECK(n <= 2000);
  CHECK(open.verdict != V::undecided);
  CHECK(open.uncertainty <= 2e-3);
  CHECK(open.uncertainty == Approx(1.959963984540054 * open.simulated.std_error));
  CHECK(r.stages[2].simulations == static_cast<int>(n));
  // A measurement's own cap wins over its stage's: 100 drops, as the capped stage, still undecided.
  const calib::ComparisonRow& own = r.stages[3].comparisons.at(0);
  CHECK(own.simulated.repeats.size() == 100);
  CHECK(own.verdict == V::undecided);
  CHECK(own.simulated.value == capped.simulated.value);
  // A stage without max-repeats: its measurement's own cap still extends the row.
  CHECK(r.stages[4].comparisons.at(0).simulated.repeats.size() == 100);
  // A measurement's cap above its stage's: 100 for it, the stage's 50 at most for the other row.
  CHECK(r.stages[5].comparisons.at(0).simulated.repeats.size() == 100);
  CHECK(r.stages[5].comparisons.at(1).simulated.repeats.size() <= 50);
  // Seeds 1..n: the first ten drops are the fixed stage's.
  for (std::size_t k = 0; k < 10; ++k) {
    CHECK(open.simulated.repeats[k].seed == fixed.simulated.repeats[k].seed);
    CHECK(open.simulated.repeats[k].result.value == fixed.simulated.repeats[k].result.value);
  }
}

namespace {

/// A campaign of one stage (its XML text) read, not validated against a deck: the stage starts on
/// line 4 of camp.xml.
calib::CampaignReadResult read(const std::string& stage) {
  return calib::read_campaign_string(R"(<campaign format="demcal-campaign" version="1" name="c">
  <deck href="deck.xml"/>
  <lab href="lab.xml"/>
  )" + stage + R"(
</campaign>
)",
                                     "camp.xml");
}

}  // namespace

TEST_CASE("campaign file: max-repeats belongs to validate stages and is at least repeats", "[campaign][verdict]") {
  const auto ok = read(R"(<stage name="v" method="validate" repeats="10" max-repeats="50">
    <measurement kind="drop" particle="Chicken" surface="PMMA"/></stage>)");
  REQUIRE(ok.campaign);
  CHECK(ok.campaign->stages.at(0).max_repeats == 50);
  const auto low = read(R"(<stage name="v" method="validate" repeats="10" max-repeats="5">
    <measurement kind="drop" particle="Chicken" surface="PMMA"/></stage>)");
  CHECK_FALSE(low.campaign);
  CHECK_THAT(low.diagnostics.format(), Catch::Contains("stage@max-repeats: found '5', expected at least the stage's repeats (10)"));
  const auto sweep = read(R"(<stage name="s" method="sweep" max-repeats="50">
    <parameter path="interaction:Chicken:PMMA:restitution" values="0.1:0.9:0.1"/>
    <measurement kind="drop" particle="Chicken" surface="PMMA"/></stage>)");
  CHECK_FALSE(sweep.campaign);
  CHECK_THAT(sweep.diagnostics.format(), Catch::Contains("max-repeats"));
  // On a measurement: its row's own cap, in validate stages only, at least the stage's repeats.
  const auto own = read(R"(<stage name="v" method="validate" repeats="10" max-repeats="50">
    <measurement kind="drop" particle="Chicken" surface="PMMA" max-repeats="200"/>
    <measurement kind="drop" particle="Peanut" surface="PMMA"/></stage>)");
  REQUIRE(own.campaign);
  CHECK(own.campaign->stages.at(0).measurements.at(0).max_repeats == 200);
  CHECK_FALSE(own.campaign->stages.at(0).measurements.at(1).max_repeats);
  const auto own_low = read(R"(<stage name="v" method="validate" repeats="10">
    <measurement kind="drop" particle="Chicken" surface="PMMA" max-repeats="4"/></stage>)");
  CHECK_FALSE(own_low.campaign);
  CHECK_THAT(own_low.diagnostics.format(),
             Catch::Contains("measurement@max-repeats: found '4', expected at least the stage's repeats (10)"));
  const auto own_sweep = read(R"(<stage name="s" method="sweep">
    <parameter path="interaction:Chicken:PMMA:restitution" values="0.1:0.9:0.1"/>
    <measurement kind="drop" particle="Chicken" surface="PMMA" max-repeats="50"/></stage>)");
  CHECK_FALSE(own_sweep.campaign);
  CHECK_THAT(own_sweep.diagnostics.format(), Catch::Contains("max-repeats of a measurement in validate stages only"));
}

TEST_CASE("campaign file: max-repeats where no tolerance leaves a row undecided is a warning", "[campaign][verdict]") {
  // Without any tolerance nothing is undecided: both caps are read, and said to be unused.
  const auto none = read(R"(<stage name="v" method="validate" repeats="10" max-repeats="50">
    <measurement kind="drop" particle="Chicken" surface="PMMA" max-repeats="200"/></stage>)");
  REQUIRE(none.campaign);
  CHECK(none.diagnostics.warning_count() == 2);
  CHECK_THAT(none.diagnostics.format(),
             Catch::Contains("camp.xml:5: measurement@max-repeats: found '200' on a test without a tolerance (never used)"));
  CHECK_THAT(none.diagnostics.format(),
             Catch::Contains("camp.xml:4: stage@max-repeats: found '50' where no test has a tolerance and no cap of its "
                             "own (never used)"));
  // One measurement's tolerance makes the stage's cap useful for it; the other's own cap stays unused.
  const auto one = read(R"(<stage name="v" method="validate" repeats="10" max-repeats="50">
    <measurement kind="drop" particle="Chicken" surface="PMMA" tolerance="5 %"/>
    <measurement kind="drop" particle="Peanut" surface="PMMA" max-repeats="100"/></stage>)");
  REQUIRE(one.campaign);
  CHECK(one.diagnostics.warning_count() == 1);
  CHECK_THAT(one.diagnostics.format(), Catch::Contains("camp.xml:6: measurement@max-repeats"));
  // The only row with a tolerance has its own cap: the stage's is never used; the other row's is.
  const auto own = read(R"(<stage name="v" method="validate" repeats="10" max-repeats="50">
    <measurement kind="drop" particle="Chicken" surface="PMMA" tolerance="5 %" max-repeats="100"/>
    <measurement kind="drop" particle="Peanut" surface="PMMA"/></stage>)");
  REQUIRE(own.campaign);
  CHECK(own.diagnostics.warning_count() == 1);
  CHECK_THAT(own.diagnostics.format(), Catch::Contains("camp.xml:4: stage@max-repeats"));
  // A cap below the repeats is an error, and only that: one mistake, one message.
  const auto low = read(R"(<stage name="v" method="validate" repeats="10" max-repeats="5">
    <measurement kind="drop" particle="Chicken" surface="PMMA" max-repeats="4"/></stage>)");
  CHECK_FALSE(low.campaign);
  CHECK(low.diagnostics.warning_count() == 0);
  CHECK(low.diagnostics.error_count() == 2);
  // A malformed stage tolerance has its error, not also this warning.
  const auto bad = read(R"(<stage name="v" method="validate" repeats="10" max-repeats="50" tolerance="lots">
    <measurement kind="drop" particle="Chicken" surface="PMMA"/></stage>)");
  CHECK_FALSE(bad.campaign);
  CHECK(bad.diagnostics.warning_count() == 0);
  // The stage's tolerance serves every row: no warning.
  const auto stage = read(R"(<stage name="v" method="validate" repeats="10" max-repeats="50" tolerance="5 %">
    <measurement kind="drop" particle="Chicken" surface="PMMA" max-repeats="200"/></stage>)");
  REQUIRE(stage.campaign);
  CHECK(stage.diagnostics.warning_count() == 0);
}
