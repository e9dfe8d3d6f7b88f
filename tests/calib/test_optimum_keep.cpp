// Which confirmed optimum an optimize stage keeps. The readings are the whole Kung Pao run's five
// candidates (10 mixture piles each, deg): 30.15 +- 2.13, 29.72 +- 1.70, 27.93 +- 2.14,
// 28.15 +- 1.18, 30.58 +- 1.57 (standard errors) against the lab's 29.96. Every one of them agrees
// with the lab within its 95 % half-width, so the closest reading says nothing the others do not.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "demcal/calib/campaign.hpp"

using namespace demcal;
using calib::OptimumKeep;

namespace {

calib::DesignRun confirmed(double mean, double std_error, int repeats = 10) {
  calib::DesignRun r;
  r.ok = repeats > 0;
  r.simulated.value = repeats > 0 ? mean : NAN;
  r.simulated.std_error = std_error;
  r.simulated.std_dev = std_error * std::sqrt(static_cast<double>(repeats));
  r.simulated.repeats_ok = repeats;
  return r;
}

constexpr double kLab = 29.96;

}  // namespace

TEST_CASE("optimize keep: the surface's best candidate that agrees with the lab, not the closest reading",
          "[campaign][design]") {
  // The run's candidates in the surface's order: the first is also the closest; both rules keep it.
  const std::vector<calib::DesignRun> run = {confirmed(30.15, 2.13), confirmed(29.72, 1.70), confirmed(27.93, 2.14),
                                             confirmed(28.15, 1.18), confirmed(30.58, 1.57)};
  CHECK(calib::choose_optimum_candidate(run, kLab, OptimumKeep::consistent) == 0u);
  CHECK(calib::choose_optimum_candidate(run, kLab, OptimumKeep::closest) == 0u);

  // The same readings in another rank: the surface's best now reads 28.15, 1.81 deg low, inside
  // its 95 % half-width of 2.32 deg. The closest rule would keep 30.15 (0.19 off) on noise.
  const std::vector<calib::DesignRun> reranked = {run[3], run[0], run[1]};
  CHECK(calib::choose_optimum_candidate(reranked, kLab, OptimumKeep::consistent) == 0u);
  CHECK(calib::choose_optimum_candidate(reranked, kLab, OptimumKeep::closest) == 1u);

  // A best-ranked candidate whose reading is 4.96 deg off against a half-width of 0.98 is
  // rejected: the next one that agrees is kept.
  const std::vector<calib::DesignRun> rejected = {confirmed(25.0, 0.5), run[2], run[0]};
  CHECK(calib::choose_optimum_candidate(rejected, kLab, OptimumKeep::consistent) == 1u);

  // None agrees (each half-width about 0.4 deg, each miss 1.5 deg or more): the closest.
  const std::vector<calib::DesignRun> none = {confirmed(27.0, 0.2), confirmed(31.46, 0.2), confirmed(33.0, 0.2)};
  CHECK(calib::choose_optimum_candidate(none, kLab, OptimumKeep::consistent) == 1u);
  CHECK(calib::choose_optimum_candidate(none, kLab, OptimumKeep::closest) == 1u);

  // One repeat has no spread to agree by (half-width 0): it is judged as the closest.
  const std::vector<calib::DesignRun> single = {confirmed(29.0, 0, 1), confirmed(29.9, 0, 1)};
  CHECK(calib::choose_optimum_candidate(single, kLab, OptimumKeep::consistent) == 1u);

  // A candidate whose every repeat failed is passed over; when all failed, nothing is kept.
  const std::vector<calib::DesignRun> failed = {confirmed(0, 0, 0), run[1]};
  CHECK(calib::choose_optimum_candidate(failed, kLab, OptimumKeep::consistent) == 1u);
  CHECK(calib::choose_optimum_candidate(failed, kLab, OptimumKeep::closest) == 1u);
  CHECK_FALSE(calib::choose_optimum_candidate({confirmed(0, 0, 0)}, kLab, OptimumKeep::consistent));
  CHECK_FALSE(calib::choose_optimum_candidate({}, kLab, OptimumKeep::closest));
}

TEST_CASE("campaign file: keep belongs to optimize stages", "[campaign][design]") {
  const auto read = [](const std::string& keep) {
    return calib::read_campaign_string(R"(<campaign format="demcal-campaign" version="1" name="c">
  <deck href="deck.xml"/>
  <lab href="lab.xml"/>
  <stage name="bbd" method="box-behnken">
    <factor path="interaction:Chicken:PMMA:restitution" low="0.2" high="0.8"/>
    <factor path="interaction:Peanut:PMMA:restitution" low="0.2" high="0.6"/>
    <factor path="interaction:Scallion:PMMA:restitution" low="0.2" high="0.6"/>
    <measurement kind="drop" particle="Chicken" surface="PMMA"/>
  </stage>
  <stage name="best" method="optimize" surface="bbd")" + keep + R"(/>
</campaign>
)",
                                       "camp.xml");
  };
  const auto by_default = read("");
  REQUIRE(by_default.campaign);
  CHECK(by_default.campaign->stages.at(1).keep == OptimumKeep::consistent);
  const auto closest = read(R"( keep="closest")");
  REQUIRE(closest.campaign);
  CHECK(closest.campaign->stages.at(1).keep == OptimumKeep::closest);
  const auto wrong = read(R"( keep="nearest")");
  CHECK_FALSE(wrong.campaign);
  CHECK_THAT(wrong.diagnostics.format(), Catch::Contains("keep"));
}
