// A CampaignResult's rows point into its lab data and its outcomes into its campaign: the result
// owns both, and a copy points into its own, so a result outlives the LabData it was run with.
#include <catch2/catch.hpp>

#include <memory>
#include <optional>
#include <string>

#include "campaign_test_support.hpp"
#include "demcal/calib/campaign.hpp"

using namespace demcal;

TEST_CASE("campaign result: a copy outlives the lab data and the result it came from", "[campaign]") {
  const std::string text = R"(<campaign format="demcal-campaign" version="1" name="copy">
  <deck href="deck.xml"/>
  <lab href="lab.xml"/>
  <defaults repeats="2" seed="1"/>
  <stage name="check" method="validate" tolerance="5 %">
    <measurement kind="drop" particle="Ball" surface="Plate"/>
  </stage>
</campaign>
)";
  // e = 0.5 from 0.3 m: the lab's 75 mm (campaign_ball_deck), in a LabData that is gone below.
  auto lab = std::make_unique<io::LabData>(test::ball_drop_lab(0.075));
  auto original = std::make_unique<calib::CampaignResult>(
      test::run_campaign_text(text, test::campaign_ball_deck(), *lab, "result-copy"));
  REQUIRE(original->stages.size() == 1);
  REQUIRE(original->stages[0].comparisons.size() == 1);
  // The rows point into the result's own lab data, not the caller's.
  CHECK(original->stages[0].comparisons[0].lab == &original->lab.measurements.at(0));
  CHECK(original->stages[0].stage == &original->campaign.stages.at(0));
  const std::string text_before = original->text(), json_before = original->json();
  const std::string html_before = calib::campaign_report_html(*original);

  // Assignment over a result of its own (another lab, its rows in that lab), and construction.
  const io::LabData other_lab = test::ball_drop_lab(0.05);
  std::optional<calib::CampaignResult> copy(test::run_campaign_text(text, test::campaign_ball_deck(), other_lab, "result-copy"));
  REQUIRE(copy->stages.at(0).comparisons.at(0).lab->value == Approx(0.05));
  *copy = *original;
  const calib::CampaignResult constructed(*original);
  lab.reset();
  original.reset();
  for (const calib::CampaignResult* r : {static_cast<const calib::CampaignResult*>(&*copy), &constructed}) {
    const calib::StageOutcome& o = r->stages.at(0);
    CHECK(o.stage == &r->campaign.stages.at(0));
    CHECK(o.comparisons.at(0).lab == &r->lab.measurements.at(0));
    CHECK(o.comparisons.at(0).lab->value == Approx(0.075));
    CHECK(r->text() == text_before);
    CHECK(r->json() == json_before);
    CHECK(calib::campaign_report_html(*r) == html_before);
  }
  // A move keeps the storage the pointers point into.
  const calib::CampaignResult moved(std::move(*copy));
  CHECK(moved.stages.at(0).stage == &moved.campaign.stages.at(0));
  CHECK(moved.stages.at(0).comparisons.at(0).lab == &moved.lab.measurements.at(0));
  CHECK(moved.json() == json_before);
}
