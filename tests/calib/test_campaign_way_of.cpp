// A solve stage with way-of solves on the measurement an earlier pick-closer kept, whichever of
// its two that was on this deck (the sample's board second passes: a cross pair's static friction
// solved again in the way its first pass kept). The pick-closer's plots have names no other
// stage's plot can have.
#include <catch2/catch.hpp>

#include <unistd.h>

#include <filesystem>
#include <string>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "campaign_test_support.hpp"
#include "demcal/calib/campaign.hpp"
#include "demcal/calib/svg_plot.hpp"
#include "demcal/io/atomic_file.hpp"

using namespace demcal;

namespace {

const char* const kStages = R"(
  <stage name="pick" method="pick-closer" rule="closed-form">
    <parameter path="interaction:Body:Plate:restitution" values="0.3:0.9:0.2"/>
    <measurement kind="drop" particle="Ball2" surface="Plate"/>
    <measurement kind="drop" particle="Ball" surface="Plate"/>
    <fit model="linear" x="parameter"/>
  </stage>
  <stage name="pick-2" method="solve" way-of="pick" tolerance="0.5 %">
    <parameter path="interaction:Body:Plate:restitution" min="0.3" max="0.9"/>
  </stage>
)";
const char* const kValidation = R"(
  <stage name="check" method="validate" tolerance="5 %">
    <measurement kind="drop" particle="Ball2" surface="Plate"/>
    <measurement kind="drop" particle="Ball" surface="Plate"/>
  </stage>
)";

std::string campaign_text(const std::string& stages) {
  return R"(<campaign format="demcal-campaign" version="1" name="way of">
  <deck href="deck.xml"/>
  <lab href="lab.xml"/>
  <defaults repeats="1" seed="1"/>)" +
         stages + "</campaign>\n";
}

/// The ball deck with a second ball, Ball2 (radius 4 mm), of the same Body.
io::Deck two_ball_deck() {
  io::Deck deck = test::campaign_ball_deck();
  deck.particle_types.push_back(test::sphere_type("Ball2", "Body", 4e-3));
  return deck;
}

/// Drops from 0.3 m on the Plate: the Ball rebounds 75 mm (e = 0.5), Ball2 `ball2_rebound` m.
io::LabData two_ball_lab(double ball2_rebound) {
  io::LabData lab = test::ball_drop_lab(0.075);
  io::LabMeasurement ball2 = lab.measurements.at(0);
  ball2.particle = "Ball2";
  ball2.value = ball2_rebound;
  lab.measurements.push_back(ball2);
  return lab;
}

}  // namespace

TEST_CASE("campaign: a solve with way-of takes the pick-closer's two measurements", "[campaign][way-of]") {
  const auto r = calib::read_campaign_string(campaign_text(kStages), "w.xml");
  INFO(r.diagnostics.format());
  REQUIRE(r.campaign);
  CHECK(r.diagnostics.items.empty());
  const calib::CampaignStage& s = r.campaign->stages.at(1);
  CHECK(s.way_of == "pick");
  REQUIRE(s.measurements.size() == 2);
  CHECK(s.measurements[0].text() == "drop Ball2 on Plate");
  CHECK(s.measurements[1].text() == "drop Ball on Plate");

  // Its own measurement besides way-of is a contradiction, said on the stage's line.
  const std::string both = R"(
  <stage name="pick" method="pick-closer">
    <parameter path="interaction:Body:Plate:restitution" values="0.3:0.9:0.2"/>
    <measurement kind="drop" particle="Ball2" surface="Plate"/>
    <measurement kind="drop" particle="Ball" surface="Plate"/>
    <fit model="linear" x="parameter"/>
  </stage>
  <stage name="pick-2" method="solve" way-of="pick">
    <parameter path="interaction:Body:Plate:restitution" min="0.3" max="0.9"/>
    <measurement kind="drop" particle="Ball" surface="Plate"/>
  </stage>
)";
  const auto bad = calib::read_campaign_string(campaign_text(both), "w.xml");
  CHECK_FALSE(bad.campaign);
  REQUIRE(bad.diagnostics.error_count() == 1);
  CHECK(bad.diagnostics.items.back().format() ==
        "w.xml:11: stage@way-of: found a solve stage with way-of and its own <measurement>, expected no "
        "<measurement>: the solve measures the way 'pick' kept");
}

TEST_CASE("campaign: a preset cannot keep a way-of solve without its pick-closer", "[campaign][way-of]") {
  const auto r = calib::read_campaign_string(
      campaign_text("\n  <preset name=\"p\" stages=\"pick-2\"/>" + std::string(kStages)), "w.xml");
  CHECK_FALSE(r.campaign);
  CHECK_THAT(r.diagnostics.format(),
             Catch::Contains("w.xml:5: preset@stages: found 'pick-2' without 'pick', expected every stage that "
                             "'pick-2' builds on (add 'pick')"));
}

TEST_CASE("campaign: a solve with way-of solves on the way the pick-closer kept", "[campaign][way-of]") {
  // Two balls dropped from 0.3 m rebound e^2 H. The lab's Ball rebounds 75 mm (e = 0.5); its Ball2
  // 400 mm, more than any restitution gives (the line reads e = 1.35: no estimate). So the pick
  // keeps its second measurement, the Ball, and the solve must solve on that one: e = 0.5. Solved
  // on the first (Ball2) it would find no bracket in [0.3, 0.9].
  const io::Deck deck = two_ball_deck();
  const io::LabData lab = two_ball_lab(0.4);

  const calib::CampaignResult r = test::run_campaign_text(campaign_text(std::string(kStages) + kValidation), deck, lab, "way-of");
  REQUIRE(r.stages.size() == 3);
  const auto& pick = r.stages[0];
  INFO(pick.message);
  REQUIRE(pick.chosen);
  CHECK(*pick.chosen == 1);
  const auto& solve = r.stages[1];
  INFO(solve.message);
  REQUIRE(solve.ok);
  CHECK_THAT(solve.message, Catch::Contains("(on drop Ball on Plate, the way 'pick' kept)"));
  REQUIRE(solve.solve);
  CHECK(solve.solve->target == 0.075);
  // 0.5 % of 75 mm in the rebound is 0.25 % in e (h ~ e^2).
  CHECK(solve.solve->estimate == Approx(0.5).epsilon(0.003));
  CHECK(r.final_deck.interactions[0].restitution == Approx(0.5).epsilon(0.003));

  // The validation says which row is the way the pick did not keep, and counts its fail apart.
  const auto& v = r.stages[2];
  INFO(v.message);
  REQUIRE(v.comparisons.size() == 2);
  const calib::ComparisonRow& other = v.comparisons[0];
  CHECK(other.ref.text() == "drop Ball2 on Plate");
  CHECK(other.way_not_kept_by == "pick");
  CHECK(other.way_kept == "drop Ball on Plate");
  CHECK(other.verdict == calib::ComparisonRow::Verdict::fail);
  CHECK(other.verdict_text() == "FAIL; the way not kept (pick kept drop Ball on Plate)");
  const calib::ComparisonRow& kept = v.comparisons[1];
  CHECK(kept.way_not_kept_by.empty());
  CHECK(kept.verdict_text() == "pass");
  CHECK(v.message ==
        "1 of 2 within tolerance (1 of the fails in a way a pick-closer did not keep: one coefficient serves both "
        "ways); largest relative error 81.2 %");
}

TEST_CASE("campaign: a failed validation row names the stage that set its parameter from another test",
          "[campaign][way-of]") {
  // Body:Plate's restitution is set from Ball2's drop (lab 48 mm from 0.3 m: e = 0.4); the Ball's
  // drop on the same pair (lab 75 mm: e = 0.5) then rebounds 48 mm, 36 % short. The row says that
  // another test chose its restitution; the Ball2 row, whose own test set it, says nothing more.
  const io::Deck deck = two_ball_deck();
  const io::LabData lab = two_ball_lab(0.048);
  const std::string stages = R"(
  <stage name="e-ball2" method="solve" tolerance="0.5 %">
    <parameter path="interaction:Plate:Body:restitution" min="0.3" max="0.9"/>
    <measurement kind="drop" particle="Ball2" surface="Plate"/>
  </stage>)" + std::string(kValidation) + R"(
  <stage name="loose" method="validate" tolerance="50 %">
    <measurement kind="drop" particle="Ball" surface="Plate"/>
  </stage>
  <stage name="own-set" method="validate" tolerance="5 %">
    <set path="interaction:Body:Plate:restitution" value="0.45"/>
    <measurement kind="drop" particle="Ball" surface="Plate"/>
  </stage>)";
  const calib::CampaignResult r = test::run_campaign_text(campaign_text(stages), deck, lab, "set-by");
  REQUIRE(r.stages.size() == 4);
  INFO(r.stages[0].message);
  REQUIRE(r.stages[0].ok);
  const auto& v = r.stages[1];
  REQUIRE(v.comparisons.size() == 2);
  const calib::ComparisonRow& own = v.comparisons[0];
  CHECK(own.verdict == calib::ComparisonRow::Verdict::pass);
  CHECK(own.set_by.empty());
  const calib::ComparisonRow& other = v.comparisons[1];
  CHECK(other.ref.text() == "drop Ball on Plate");
  CHECK(other.verdict == calib::ComparisonRow::Verdict::fail);
  CHECK(other.set_by == "e-ball2");
  CHECK_FALSE(other.at_bound);  // 0.4 is inside restitution's range
  CHECK(other.verdict_text() ==
        "FAIL; interaction:Plate:Body:restitution was set by e-ball2 from drop Ball2 on Plate");
  CHECK(other.set_path == "interaction:Plate:Body:restitution");
  // results.json carries it on the row.
  const nlohmann::json j = nlohmann::json::parse(r.json());
  const auto& row = j["stages"][1]["comparisons"][1];
  CHECK(row["set_by"]["stage"] == "e-ball2");
  CHECK(row["set_by"]["measurement"] == "drop Ball2 on Plate");
  CHECK_FALSE(j["stages"][1]["comparisons"][0].contains("set_by"));
  // Only a fail is explained: within a loose tolerance the same row says nothing more.
  REQUIRE(r.stages[2].comparisons.size() == 1);
  CHECK(r.stages[2].comparisons[0].verdict == calib::ComparisonRow::Verdict::pass);
  CHECK(r.stages[2].comparisons[0].set_by.empty());
  // A validation that <set>s the parameter itself (e 0.45: 61 mm against 75) ran on its own value.
  REQUIRE(r.stages[3].comparisons.size() == 1);
  CHECK(r.stages[3].comparisons[0].verdict == calib::ComparisonRow::Verdict::fail);
  CHECK(r.stages[3].comparisons[0].set_by.empty());
  CHECK(r.stages[3].comparisons[0].verdict_text() == "FAIL");
}

TEST_CASE("campaign: a pick-closer's plots are STAGE+K.svg, which no other stage's plot can be", "[campaign][output]") {
  // Stage names are letters, digits, '-', '_' and '.': a stage named pick-1 has the plot
  // pick-1.svg, which was the pick-closer's first alternative's too.
  std::string stages = kStages;
  const std::string solve_name = "name=\"pick-2\"";
  stages.replace(stages.find(solve_name), solve_name.size(), "name=\"pick-1\"");
  stages = "\n  <preset name=\"pick-only\" stages=\"pick\"/>" + stages;
  const auto read = calib::read_campaign_string(campaign_text(stages), "w.xml");
  INFO(read.diagnostics.format());
  REQUIRE(read.campaign);
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("demcal-plot-names-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  // Plots an earlier run of another version of the campaign left: of a stage it no longer has, a
  // third alternative of the pick-closer, and pick-1's as a pick-closer. Each would pass for this
  // run's; a file that is no plot stays, and so does an SVG demcal did not write (a user's).
  const std::filesystem::path plots = dir / "plots";
  std::filesystem::create_directories(plots);
  calib::Plot old;
  old.add_line("old", {0, 1}, {0, 1});
  REQUIRE(calib::is_demcal_plot(old.svg()));
  for (const char* name : {"gone.svg", "pick+3.svg", "pick-1+1.svg"}) old.write((plots / name).string());
  // And one as Plot::svg() wrote it before the marker (the first run of this version resumes such folders).
  std::string legacy = old.svg();
  legacy.erase(legacy.find(calib::kPlotMarker), std::string(calib::kPlotMarker).size() + 1);
  REQUIRE(legacy.find("demcal") == std::string::npos);
  REQUIRE(calib::is_demcal_plot(legacy));
  io::write_file_atomic((plots / "gone+1.svg").string(), legacy);
  io::write_file_atomic((plots / "notes.txt").string(), "old");
  const std::string mine = "<?xml version=\"1.0\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\"/>\n";
  REQUIRE_FALSE(calib::is_demcal_plot(mine));
  for (const char* name : {"gone+2.svg", "pick.svg"}) io::write_file_atomic((plots / name).string(), mine);
  calib::CampaignOptions o;
  o.output_dir = dir.string();
  o.jobs = 1;
  const calib::CampaignResult r = calib::run_campaign(*read.campaign, two_ball_deck(), two_ball_lab(0.048), o);
  INFO(r.text());
  REQUIRE(r.stages.size() == 2);
  const auto svgs = [&] {
    std::size_t files = 0;
    for (const auto& e : std::filesystem::directory_iterator(plots)) files += e.path().extension() == ".svg";
    return files;
  };
  CHECK(svgs() == 5);  // nothing overwritten, nothing left of the earlier run's plots
  CHECK(std::filesystem::exists(plots / "notes.txt"));
  CHECK(io::read_file((plots / "gone+2.svg").string()) == mine);  // a user's SVG, left alone
  CHECK(io::read_file((plots / "pick.svg").string()) == mine);
  CHECK(std::filesystem::exists(plots / "pick+1.svg"));
  CHECK(std::filesystem::exists(plots / "pick+2.svg"));
  REQUIRE(std::filesystem::exists(plots / "pick-1.svg"));
  // Each the plot of its own stage, as written: a sweep of each pick-closer alternative, the solve.
  CHECK(io::read_file((plots / "pick+1.svg").string()) == r.stages[0].sweeps.at(0).plot().svg());
  CHECK(io::read_file((plots / "pick+2.svg").string()) == r.stages[0].sweeps.at(1).plot().svg());
  CHECK(io::read_file((plots / "pick-1.svg").string()) == r.stages[1].solve->plot().svg());
  // The report embeds every plot itself: it names no file of plots/.
  const std::string report = io::read_file((dir / "report.html").string());
  CHECK(report.find("pick+1.svg") == std::string::npos);
  CHECK(report.find("<svg") != std::string::npos);
  // A preset's run into the same folder leaves the plots of the stages it does not run.
  o.resume = true;
  o.preset = "pick-only";
  const calib::CampaignResult again = calib::run_campaign(*read.campaign, two_ball_deck(), two_ball_lab(0.048), o);
  CHECK(again.stages.size() == 1);
  CHECK(svgs() == 5);
  CHECK(io::read_file((plots / "pick-1.svg").string()) == r.stages[1].solve->plot().svg());
  std::filesystem::remove_all(dir);
}

TEST_CASE("campaign: a compromise that weighs both ways after a pick-closer leaves no way not kept",
          "[campaign][way-of][compromise]") {
  // The pick keeps one ball's restitution; a validation then marks the other ball's row as the
  // way not kept. A compromise of both drops after it keeps both ways (each as near as one
  // coefficient lets it): the same validation after it marks neither row.
  const io::Deck deck = two_ball_deck();
  const io::LabData lab = two_ball_lab(0.0847);  // e = 0.531 against the Ball's 0.5
  // A stage `method` of `path` on both drops, then a validation `check` of both.
  const auto both_drops = [](const std::string& name, const std::string& method, const std::string& path,
                             const std::string& fit, const std::string& check) {
    return fmt::format(R"(
  <stage name="{}" method="{}" {}>
    <parameter path="{}" values="0.3:0.9:0.2"/>
    <measurement kind="drop" particle="Ball2" surface="Plate"/>
    <measurement kind="drop" particle="Ball" surface="Plate"/>
    <fit model="{}" x="parameter"/>
  </stage>
  <stage name="{}" method="validate" tolerance="5 %">
    <measurement kind="drop" particle="Ball2" surface="Plate"/>
    <measurement kind="drop" particle="Ball" surface="Plate"/>
  </stage>)",
                       name, method, method == "compromise" ? "tolerance=\"5 %\"" : "rule=\"closed-form\"", path,
                       fit, check);
  };
  const std::string stages = both_drops("pick", "pick-closer", "interaction:Body:Plate:restitution", "quadratic", "check") +
                             both_drops("unrelated", "compromise", "interaction:Body:Body:restitution", "linear", "check-1b") +
                             both_drops("both", "compromise", "interaction:Body:Plate:restitution", "quadratic", "check-2");
  const calib::CampaignResult r = test::run_campaign_text(campaign_text(stages), deck, lab, "compromise-ways");
  REQUIRE(r.stages.size() == 6);
  REQUIRE(r.stages[0].chosen);
  REQUIRE(r.stages[4].ok);
  const auto& before = r.stages[1].comparisons;
  const auto& after = r.stages[5].comparisons;
  // A compromise of another parameter (the balls' own pair, which a drop on the plate does not
  // feel) weighed the same two tests: the pick's restitution still serves one way only.
  const std::size_t kept = static_cast<std::size_t>(*r.stages[0].chosen);
  REQUIRE(r.stages[3].comparisons.size() == 2);
  CHECK(r.stages[3].comparisons[1 - kept].way_not_kept_by == "pick");
  REQUIRE(before.size() == 2);
  REQUIRE(after.size() == 2);
  const std::size_t not_kept = *r.stages[0].chosen == 0 ? 1 : 0;
  CHECK(before[not_kept].way_not_kept_by == "pick");
  CHECK(before[1 - not_kept].way_not_kept_by.empty());
  CHECK(after[0].way_not_kept_by.empty());
  CHECK(after[1].way_not_kept_by.empty());
  // The value kept lies between the two balls' own restitutions.
  const double e = r.stages[4].compromise->estimate_si;
  CHECK(e > 0.5);
  CHECK(e < 0.531);
}
