// What a campaign shows while it runs: each stage's outcome as it ends (CampaignOptions::
// stage_finished, StageOutcome::summary) and the report and plots of the stages finished so far.
#include <catch2/catch.hpp>

#include <filesystem>
#include <string>
#include <vector>

#include <unistd.h>

#include "campaign_test_support.hpp"
#include "demcal/calib/campaign.hpp"
#include "demcal/io/atomic_file.hpp"

using namespace demcal;
namespace fs = std::filesystem;

namespace {

const char* const kCampaign = R"(<campaign format="demcal-campaign" version="1" name="progress">
  <deck href="deck.xml"/>
  <lab href="lab.xml"/>
  <defaults repeats="1" seed="1"/>
  <stage name="e" method="sweep">
    <parameter path="interaction:Body:Plate:restitution" values="0.3:0.8:0.1"/>
    <measurement kind="drop" particle="Ball" surface="Plate"/>
    <fit model="quadratic" x="parameter"/>
  </stage>
  <stage name="check" method="validate" tolerance="5 %">
    <measurement kind="drop" particle="Ball" surface="Plate"/>
  </stage>
</campaign>
)";

struct Seen {
  std::string summary;
  bool report = false;        // report.html existed when the stage had ended
  std::string report_text;
  bool plot = false;          // plots/e.svg existed
};

std::vector<Seen> run(double report_interval, const fs::path& dir) {
  const auto read = calib::read_campaign_string(kCampaign, "camp.xml");
  INFO(read.diagnostics.format());
  REQUIRE(read.campaign);
  fs::remove_all(dir);
  calib::CampaignOptions o;
  o.output_dir = dir.string();
  o.jobs = 1;
  o.report_interval = report_interval;
  std::vector<Seen> seen;
  o.stage_finished = [&](const calib::StageOutcome& s, int stage, int stages) {
    CHECK(stage == static_cast<int>(seen.size()));
    CHECK(stages == 2);
    Seen x;
    x.summary = s.summary();
    x.report = fs::exists(dir / "report.html");
    if (x.report) x.report_text = io::read_file((dir / "report.html").string());
    x.plot = fs::exists(dir / "plots" / "e.svg");
    seen.push_back(x);
  };
  // The lab's rebound e^2 H for e = 0.5: 75 mm.
  calib::run_campaign(*read.campaign, test::campaign_ball_deck(), test::ball_drop_lab(0.075), o);
  return seen;
}

}  // namespace

TEST_CASE("campaign: each stage's outcome as it ends, the report of the stages so far", "[campaign][progress]") {
  const fs::path dir = fs::temp_directory_path() / ("demcal-progress-" + std::to_string(::getpid()));

  SECTION("report_interval 0: the report and plots follow every stage") {
    const auto seen = run(0.0, dir);
    REQUIRE(seen.size() == 2);
    // The sweep's line: its estimate, its simulations (6 values x 1 repeat, none from the store),
    // then the parameter it set, from the deck's 0.5.
    CHECK(seen[0].summary.rfind("e: ok, interaction:Body:Plate:restitution = 0.5", 0) == 0);
    CHECK(seen[0].summary.find("(6 simulations, 0 from the store, ") != std::string::npos);
    CHECK(seen[0].summary.find("\n  interaction:Body:Plate:restitution 0.5 -> 0.5") != std::string::npos);
    CHECK(seen[0].plot);
    REQUIRE(seen[0].report);
    CHECK(seen[0].report_text.find("1 of 2 finished when this report was written") != std::string::npos);
    CHECK(seen[0].report_text.find("Comparison and parameters so far") != std::string::npos);
    CHECK(seen[0].report_text.find("Final comparison") == std::string::npos);
    // The validation runs seed 1 at the found e, which the sweep did not: 1 simulation.
    CHECK(seen[1].summary.rfind("check: ok, 1 of 1 within tolerance", 0) == 0);
    // After the last stage the final report is written (after the callback): it says so.
    const std::string final_report = io::read_file((dir / "report.html").string());
    CHECK(final_report.find("Final comparison and calibrated parameters") != std::string::npos);
    CHECK(final_report.find("so far") == std::string::npos);
  }
  SECTION("the default 60 s: a quick stage leaves the report to the end; the plots follow each stage") {
    const auto seen = run(60.0, dir);
    REQUIRE(seen.size() == 2);
    CHECK_FALSE(seen[0].report);
    CHECK(seen[0].plot);
    CHECK(fs::exists(dir / "report.html"));
  }
  fs::remove_all(dir);
}

TEST_CASE("campaign: failed repeats that differ only in their numbers are one reason", "[campaign][progress]") {
  calib::StageOutcome o;
  o.add_failure("repose: a plug: 49 of the 75 pieces stay in the funnel (at t = 3.81 s)\n");
  o.add_failure("unstable: a sphere moved 2.5 mm in one step");
  // Alone, a reason keeps its own numbers.
  REQUIRE(o.failure_reasons.size() == 2);
  CHECK(o.failure_reasons[0].first == "repose: a plug: 49 of the 75 pieces stay in the funnel (at t = 3.81 s)");
  o.add_failure("repose: a plug: 43 of the 78 pieces stay in the funnel (at t = 4.19 s)");
  o.add_failure("repose: a plug: 47 of the 78 pieces stay in the funnel (at t = 12 s)");
  o.add_failure("unstable: a sphere moved 2.5 mm in one step");
  o.add_failure("repose: no pile formed");
  CHECK(o.failed_simulations == 6);
  REQUIRE(o.failure_reasons.size() == 3);
  CHECK(o.failure_reasons[0] == std::pair<std::string, int>{"repose: a plug: N of the N pieces stay in the funnel (at t = N s)", 3});
  CHECK(o.failure_reasons[1] == std::pair<std::string, int>{"unstable: a sphere moved 2.5 mm in one step", 2});
  CHECK(o.failure_reasons[2] == std::pair<std::string, int>{"repose: no pile formed", 1});
  CHECK(o.failures_text(2) == "repose: a plug: N of the N pieces stay in the funnel (at t = N s) (x3); "
                              "unstable: a sphere moved 2.5 mm in one step (x2); 1 more (results.json)");
}
