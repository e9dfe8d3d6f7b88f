// A response surface fitted to runs that differ only by their scatter ranks settings on noise. The
// design stage then says its model is not significant, as Design-Expert does, and the optimum
// stage repeats it next to the candidate it kept; a surface the factors do drive says nothing.
#include <catch2/catch.hpp>

#include <string>

#include "campaign_test_support.hpp"
#include "demcal/calib/campaign.hpp"
#include "demcal/io/deck_xml.hpp"
#include "demcal/io/lab.hpp"

using namespace demcal;

namespace {

const std::string kSample = std::string(DEMCAL_SOURCE_DIR) + "/samples/kung-pao/";

/// A Box-Behnken design (5 centre points, one drop per run) of a chicken dice dropped on PMMA,
/// over three factors, then its optimum confirmed by 2 drops.
calib::CampaignResult run_design(const std::string& factors) {
  const std::string text = R"(<campaign format="demcal-campaign" version="1" name="significance">
  <deck href="deck.xml"/>
  <lab href="lab.xml"/>
  <defaults repeats="1" seed="1"/>
  <stage name="bbd" method="box-behnken" centre-points="5" model="quadratic" response="relative-error">
)" + factors + R"(    <measurement kind="drop" particle="Chicken" surface="PMMA"/>
  </stage>
  <stage name="best" method="optimize" surface="bbd" solutions="1" repeats="2"/>
</campaign>
)";
  const io::LabReadResult lab = io::read_lab(kSample + "lab.xml");
  REQUIRE(lab.lab);
  return test::run_campaign_text(text, io::read_deck_or_throw(kSample + "deck.xml"), *lab.lab, "significance");
}

}  // namespace

TEST_CASE("campaign: a surface of pure scatter is called not significant, a driven one is not",
          "[campaign][design]") {
  // First factor: none the chicken-on-PMMA drop touches, or the chicken's own restitution on PMMA.
  const bool driven = GENERATE(false, true);
  const std::string first = driven ? "interaction:Chicken:PMMA:restitution\" low=\"0.2\" high=\"0.8"
                                   : "interaction:Chicken:Chicken:restitution\" low=\"0.2\" high=\"0.6";
  const calib::CampaignResult r = run_design("    <factor path=\"" + first + R"("/>
    <factor path="interaction:Peanut:PMMA:restitution" low="0.2" high="0.6"/>
    <factor path="interaction:Scallion:PMMA:restitution" low="0.2" high="0.6"/>
)");
  REQUIRE(r.stages.size() == 2);
  const auto& bbd = r.stages[0];
  INFO(bbd.message);
  INFO(r.stages[1].message);
  REQUIRE(bbd.ok);
  REQUIRE(bbd.surface);
  if (driven) {
    // The rebound height goes as e^2: the model explains the runs, p far below 0.05.
    CHECK(bbd.surface->anova.model.p < 0.05);
    CHECK_THAT(bbd.message, !Catch::Contains("not significant"));
    CHECK_THAT(r.stages[1].message, !Catch::Contains("not significant"));
  } else {
    // The 12 edge runs share seed 1 and parameters that play no part in the drop, so they are one
    // drop 12 times; the 4 extra centre points draw seeds 2-5. All the model can fit is the centre
    // mean against the edges', which is scatter: expected F about 0.5.
    CHECK(bbd.surface->anova.model.p >= 0.05);
    CHECK_THAT(bbd.message, Catch::Contains("the model is not significant (p = "));
    CHECK_THAT(r.stages[1].message, Catch::Contains("stage 'bbd': the model is not significant"));
  }
}
