// `demcal calibrate` as a user runs it: a campaign of every method on cheap tests of the Kung Pao
// sample, its outputs, and resume after a kill giving the results of an uninterrupted run.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include "run_command.hpp"

using demcal::test::run_demcal;
using demcal::test::slurp;
namespace fs = std::filesystem;

namespace {

const std::string kCampaign = std::string(DEMCAL_TEST_DATA_DIR) + "/campaign-run/drop-campaign.xml";

/// results.json without what legitimately differs between two runs of the same campaign: wall
/// times, the runs into the folder (a resumed campaign has more), how many simulations came from
/// the store, and what the simulations cost (a repeat run again after a kill takes its own time).
nlohmann::json stable(nlohmann::json j) {
  if (j.is_object()) {
    nlohmann::json out = nlohmann::json::object();
    for (auto& [k, v] : j.items())
      if (k != "wall_time" && k != "wall_time_all_runs" && k != "runs" && k != "reused" && k != "simulation_seconds")
        out[k] = stable(v);
    return out;
  }
  if (j.is_array()) {
    nlohmann::json out = nlohmann::json::array();
    for (auto& v : j) out.push_back(stable(v));
    return out;
  }
  return j;
}

nlohmann::json results(const std::string& dir) { return stable(nlohmann::json::parse(slurp(dir + "/results.json"))); }

const std::string kSample = std::string(DEMCAL_SOURCE_DIR) + "/samples/kung-pao/";

/// Writes a campaign named `name` on the Kung Pao sample's deck and lab to `path`: `body` is all
/// that follows <lab> (defaults, presets, stages). Returns `path`.
std::string sample_campaign(const std::string& path, const std::string& name, const std::string& body) {
  std::ofstream(path) << R"(<campaign format="demcal-campaign" version="1" name=")" << name << R"(">
  <deck href=")" << kSample << R"(deck.xml"/>
  <lab href=")" << kSample << R"(lab.xml"/>
)" << body << "</campaign>\n";
  return path;
}

}  // namespace

TEST_CASE("demcal calibrate: every method on one campaign, outputs a reviewer can read", "[cli][calibrate]") {
  const std::string dir = demcal::test::fresh_temp_dir("calibrate") + "/out";
  const auto r = run_demcal("calibrate " + kCampaign + " -o " + dir + " --jobs 2");
  INFO(r.out << r.err);
  REQUIRE(r.exit_code == 0);
  for (const char* f : {"calibrated-deck.xml", "results.json", "report.html", "plots/sf.svg", "plots/e-solve.svg"})
    CHECK(fs::exists(dir + "/" + f));
  const auto j = nlohmann::json::parse(slurp(dir + "/results.json"));
  REQUIRE(j["stages"].size() == 6);
  for (const auto& s : j["stages"]) CHECK(s["ok"] == true);
  // Static friction from the sliding sweep: a flat-lying dice slides near tan(18.6 deg) = 0.3365.
  const double mu = j["changes"]["interaction:Chicken:PMMA:static_friction"]["calibrated_si"].get<double>();
  CHECK(mu == Approx(std::tan(18.6 * M_PI / 180)).margin(0.02));
  // The Box-Behnken design: 12 edge runs and 3 centre runs whose seeds differ, so pure error exists.
  const auto& bbd = j["stages"][3];
  REQUIRE(bbd["runs"].size() == 15);
  CHECK(bbd["surface"]["anova"]["pure_error"]["df"] == 2);
  // The calibrated deck holds exactly the values results.json reports.
  // (Both write the shortest decimal that reads back the same double, so the texts agree.)
  CHECK(run_demcal("check " + dir + "/calibrated-deck.xml").exit_code == 0);
  const std::string xml = slurp(dir + "/calibrated-deck.xml");
  CHECK(xml.find("static_friction=\"" + nlohmann::json(mu).dump() + "\"") != std::string::npos);
  // Validation: every row within the campaign's 10 %.
  for (const auto& row : j["stages"][5]["comparisons"]) CHECK(row["within_tolerance"] == true);
  const std::string html = slurp(dir + "/report.html");
  CHECK(html.find("<html") != std::string::npos);
  CHECK(html.find("<svg") != std::string::npos);
  CHECK(r.out.find("validation (lab, simulated +- standard error, relative error):") != std::string::npos);
  // The log says what each stage found as it ends: the sweep's line and the parameter it set.
  CHECK(r.err.find("stage 1/6 sf: ok, ") != std::string::npos);
  CHECK(r.err.find("  interaction:Chicken:PMMA:static_friction 0.308 -> ") != std::string::npos);
  CHECK(r.err.find("stage 6/6 check: ok, ") != std::string::npos);
  CHECK(j["stages"][0]["reused"] == 0);
  // What the simulations cost: the stages' sum, and on 2 jobs at most twice the run's wall time.
  double stage_seconds = 0;
  for (const auto& s : j["stages"]) stage_seconds += s["simulation_seconds"].get<double>();
  CHECK(j["simulation_seconds"].get<double>() == Approx(stage_seconds).epsilon(1e-12));
  CHECK(j["simulation_seconds"].get<double>() > 0);
  CHECK(j["simulation_seconds"].get<double>() <= 2.0 * j["wall_time"].get<double>());
  CHECK(html.find("simulation time") != std::string::npos);
  CHECK(html.find("standard error") != std::string::npos);  // next to every simulated mean

  SECTION("a second run into the same folder needs --resume, and then simulates nothing") {
    const auto again = run_demcal("calibrate " + kCampaign + " -o " + dir);
    CHECK(again.exit_code == 2);
    CHECK(again.err.find("--resume") != std::string::npos);
    const auto resumed = run_demcal("calibrate " + kCampaign + " -o " + dir + " --resume --json");
    REQUIRE(resumed.exit_code == 0);
    const auto rj = nlohmann::json::parse(resumed.out);
    CHECK(rj["reused"] == rj["simulations"]);
    for (const auto& s : rj["stages"]) CHECK(s["reused"] == s["simulations"]);
    CHECK(results(dir) == stable(j));
    // Nothing ran, yet the cost is the first run's to the last bit: each stored repeat keeps its time.
    CHECK(rj["simulation_seconds"] == j["simulation_seconds"]);
    REQUIRE(rj["stages"].size() == j["stages"].size());
    for (std::size_t i = 0; i < j["stages"].size(); ++i)
      CHECK(rj["stages"][i]["simulation_seconds"] == j["stages"][i]["simulation_seconds"]);
    CHECK(rj["wall_time"].get<double>() < j["wall_time"].get<double>());
  }
}

TEST_CASE("demcal calibrate: a run that could not write its report is not finished", "[cli][calibrate][resume]") {
  // A folder in the report's place: every stage runs, results.json is written, the report is not.
  // The ledger must not say "finished" then (the kill of the test below, in that moment, is rare).
  const std::string dir = demcal::test::fresh_temp_dir("unfinished") + "/out";
  fs::create_directories(dir + "/report.html");
  const auto r = run_demcal("calibrate " + kCampaign + " -o " + dir);
  CHECK(r.exit_code == 1);
  CHECK(r.err.find("report.html") != std::string::npos);
  CHECK(fs::exists(dir + "/results.json"));
  const auto runs = nlohmann::json::parse(slurp(dir + "/runs.json"))["runs"];
  REQUIRE(runs.size() == 1);
  CHECK(runs[0]["finished"] == false);
  // With the folder gone, the resume writes the report from the store and finishes.
  fs::remove(dir + "/report.html");
  const auto resumed = run_demcal("calibrate " + kCampaign + " -o " + dir + " --resume");
  REQUIRE(resumed.exit_code == 0);
  CHECK(fs::is_regular_file(dir + "/report.html"));
  const auto after = nlohmann::json::parse(slurp(dir + "/runs.json"))["runs"];
  REQUIRE(after.size() == 2);
  CHECK(after[0]["finished"] == false);
  CHECK(after[1]["finished"] == true);
}

TEST_CASE("demcal calibrate: killed at any moment, --resume finishes with the same results", "[cli][calibrate][resume]") {
  const std::string base = demcal::test::fresh_temp_dir("resume");
  const std::string whole = base + "/whole", killed = base + "/killed";
  REQUIRE(run_demcal("calibrate " + kCampaign + " -o " + whole + " --jobs 1").exit_code == 0);
  const auto reference = results(whole);
  // Kill -9 part way (no chance to clean up), at two different moments, then resume.
  for (const char* when : {"0.7", "2.0"}) {
    fs::remove_all(killed);
    const std::string cmd = std::string("timeout -s KILL ") + when + " \"" + DEMCAL_BINARY + "\" calibrate " + kCampaign +
                            " -o " + killed + " --jobs 2 >/dev/null 2>&1";
    const int status = std::system(cmd.c_str());
    INFO("killed after " << when << " s, status " << status);
    // What the killed run left: its ledger, and its results as they were when it was stopped.
    const bool ledger_finished =
        fs::exists(killed + "/runs.json") && nlohmann::json::parse(slurp(killed + "/runs.json"))["runs"].back()["finished"];
    const auto left = fs::exists(killed + "/results.json") ? results(killed) : nlohmann::json();
    const auto resumed = run_demcal("calibrate " + kCampaign + " -o " + killed + " --resume --jobs 2");
    REQUIRE(resumed.exit_code == 0);
    CHECK(results(killed) == reference);
    // The runs into the folder: the killed one (unless it was killed before its first stage began,
    // when runs.json is first written), not finished, then the resumed one.
    const auto runs = nlohmann::json::parse(slurp(killed + "/results.json"))["runs"];
    REQUIRE((runs.size() == 1 || runs.size() == 2));
    CHECK(runs.back()["finished"] == true);
    if (status == 0) CHECK(runs.size() == 2);  // it ended before the kill: two finished runs
    if (status == 0 && runs.size() == 2) CHECK(runs[0]["finished"] == true);
    // A run the kill stopped is not finished, unless the kill came after its last write (a loaded
    // machine stretches the moment between that write and the process's exit): then everything
    // it had to write was already on disk.
    if (runs.size() == 2) CHECK(runs[0]["finished"] == ledger_finished);
    if (ledger_finished) {
      CHECK(left == reference);
      CHECK(fs::exists(killed + "/report.html"));
    }
  }
  // A store that lost entries (every other file deleted) is completed the same way.
  int k = 0;
  for (const auto& e : fs::directory_iterator(killed + "/simulations"))
    if (k++ % 2 == 0) fs::remove(e.path());
  REQUIRE(run_demcal("calibrate " + kCampaign + " -o " + killed + " --resume").exit_code == 0);
  CHECK(results(killed) == reference);
}

TEST_CASE("demcal calibrate: a bad campaign is exit code 2 with file and line", "[cli][calibrate]") {
  const std::string dir = demcal::test::fresh_temp_dir("badcampaign");
  const auto missing = run_demcal("calibrate " + dir + "/none.xml -o " + dir + "/out");
  CHECK(missing.exit_code == 2);
  const auto broken = run_demcal("calibrate " + std::string(DEMCAL_TEST_DATA_DIR) +
                                 "/campaigns/broken/" + fs::directory_iterator(std::string(DEMCAL_TEST_DATA_DIR) + "/campaigns/broken")->path().filename().string() +
                                 " -o " + dir + "/out");
  CHECK(broken.exit_code == 2);
  CHECK(broken.err.find(".xml:") != std::string::npos);
  CHECK(!fs::exists(dir + "/out/results.json"));
}

TEST_CASE("demcal calibrate: a folder another run is writing into is refused, naming its pid", "[cli][calibrate]") {
  const std::string dir = demcal::test::fresh_temp_dir("locked") + "/out";
  fs::create_directories(dir);
  // Hold the folder's lock as a running campaign would (the documented file, flock(2)).
  const int fd = open((dir + "/.demcal.lock").c_str(), O_RDWR | O_CREAT, 0644);
  REQUIRE(fd >= 0);
  REQUIRE(flock(fd, LOCK_EX | LOCK_NB) == 0);
  const std::string pid = "pid " + std::to_string(getpid()) + "\n";
  REQUIRE(write(fd, pid.data(), pid.size()) == static_cast<ssize_t>(pid.size()));
  const auto refused = run_demcal("calibrate " + kCampaign + " -o " + dir + " --resume");
  CHECK(refused.exit_code == 2);
  CHECK(refused.err.find("in use by another demcal calibrate (pid " + std::to_string(getpid()) + ")") !=
        std::string::npos);
  CHECK(!fs::exists(dir + "/simulations"));
  CHECK(!fs::exists(dir + "/results.json"));
  // Released (as when the first run ends, or is killed), the same command runs.
  close(fd);
  CHECK(run_demcal("calibrate " + kCampaign + " -o " + dir + " --resume").exit_code == 0);
  CHECK(fs::exists(dir + "/results.json"));
}

TEST_CASE("demcal calibrate: a failed stage a later stage supersedes does not fail the run", "[cli][calibrate]") {
  // The peanut's restitution on PMMA swept over 0.05 .. 0.15 only: the lab's rebound needs about
  // 0.4, farther than the line may be read past its data, so the sweep has no estimate and fails.
  const std::string dir = demcal::test::fresh_temp_dir("superseded");
  auto campaign = [&](const std::string& name, bool with_solve, bool chicken_too = false) {
    return sample_campaign(dir + "/" + name + ".xml", name, std::string(R"(  <defaults repeats="2" seed="1"/>
  <stage name="e-first" method="sweep">
    <parameter path="interaction:Peanut:PMMA:restitution" values="0.05:0.15:0.05"/>
    <measurement kind="drop" particle="Peanut" surface="PMMA"/>
    <fit model="linear" x="parameter"/>
  </stage>
)") + (with_solve ? R"(  <stage name="e-second" method="solve" tolerance="2 %" max-evaluations="10">
    <parameter path="interaction:Peanut:PMMA:restitution" min="0.2" max="0.8"/>
    <measurement kind="drop" particle="Peanut" surface="PMMA"/>
  </stage>
)" : "") + (chicken_too ? R"(  <stage name="e-chicken" method="sweep">
    <parameter path="interaction:Chicken:PMMA:restitution" values="0.05:0.15:0.05"/>
    <measurement kind="drop" particle="Chicken" surface="PMMA"/>
    <fit model="linear" x="parameter"/>
  </stage>
)" : ""));
  };
  const auto alone = run_demcal("calibrate " + campaign("alone", false) + " -o " + dir + "/alone --no-report");
  INFO(alone.out << alone.err);
  CHECK(alone.exit_code == 1);
  CHECK(alone.err.find("1 stage(s) failed (see the summary") != std::string::npos);
  const auto solved = run_demcal("calibrate " + campaign("solved", true) + " -o " + dir + "/solved --no-report");
  INFO(solved.out << solved.err);
  CHECK(solved.exit_code == 0);
  CHECK(solved.out.find("1 failed (1 of them superseded") != std::string::npos);
  CHECK(solved.out.find("superseded: e-second calibrated what it would have, from the same test") !=
        std::string::npos);
  const auto j = nlohmann::json::parse(slurp(dir + "/solved/results.json"));
  CHECK(j["superseded_stages"] == 1);
  CHECK(j["stages"][0]["superseded_by"] == "e-second");
  CHECK(j["stages"][1]["ok"] == true);
  // The chicken's sweep fails the same way, with nothing after it: the run fails for it alone.
  const auto mixed = run_demcal("calibrate " + campaign("mixed", true, true) + " -o " + dir + "/mixed --no-report");
  INFO(mixed.out << mixed.err);
  CHECK(mixed.exit_code == 1);
  CHECK(mixed.err.find("1 stage(s) failed, and 1 more that later stages superseded") != std::string::npos);
}

TEST_CASE("demcal calibrate --deck: the same stages on another deck, such as a calibrated one", "[cli][calibrate]") {
  // A campaign whose preset runs only its validation, as the Kung Pao sample's `validations` does:
  // with --deck it re-runs the lab test on that deck and calibrates nothing.
  const std::string dir = demcal::test::fresh_temp_dir("deck-option");
  const std::string campaign = sample_campaign(dir + "/campaign.xml", "deck option", R"(  <defaults repeats="3" seed="1"/>
  <preset name="check" stages="check"/>
  <stage name="e" method="solve" tolerance="2 %" max-evaluations="10">
    <parameter path="interaction:Peanut:PMMA:restitution" min="0.2" max="0.8"/>
    <measurement kind="drop" particle="Peanut" surface="PMMA"/>
  </stage>
  <stage name="check" method="validate" tolerance="5 %">
    <measurement kind="drop" particle="Peanut" surface="PMMA"/>
  </stage>
)");
  // The other deck: the sample with the peanut's restitution on PMMA at 0.6 instead of 0.252.
  std::string xml = slurp(kSample + "deck.xml");
  const std::string row = R"(<interaction a="Peanut"   b="PMMA" restitution="0.252")";
  const auto at = xml.find(row);
  REQUIRE(at != std::string::npos);
  xml.replace(at, row.size(), R"(<interaction a="Peanut"   b="PMMA" restitution="0.6")");
  const std::string other = dir + "/lively-peanut.xml";
  std::ofstream(other) << xml;

  const auto own = run_demcal("calibrate " + campaign + " --preset check -o " + dir + "/own --no-report");
  INFO(own.out << own.err);
  REQUIRE(own.exit_code == 0);
  const auto lively = run_demcal("calibrate " + campaign + " --preset check --deck " + other + " -o " + dir +
                               "/lively --no-report");
  INFO(lively.out << lively.err);
  REQUIRE(lively.exit_code == 0);
  const auto j_own = nlohmann::json::parse(slurp(dir + "/own/results.json"));
  const auto j_lively = nlohmann::json::parse(slurp(dir + "/lively/results.json"));
  CHECK(j_own["deck"].get<std::string>().find("samples/kung-pao/deck.xml") != std::string::npos);
  CHECK(j_lively["deck"] == other);
  CHECK(lively.out.find("on the deck " + other) != std::string::npos);
  // Only the validation ran: the calibrated deck is the deck given.
  REQUIRE(j_lively["stages"].size() == 1);
  CHECK(slurp(dir + "/lively/calibrated-deck.xml").find("restitution=\"0.6\"") != std::string::npos);
  // The rebound is the deck's: a peanut dropped from 300 mm on PMMA bounces 5.6 +- 2.2 mm at
  // 0.252 and 57 +- 14 mm at 0.6 (3 drops each, `demcal test drop`).
  const auto& row_own = j_own["stages"][0]["comparisons"][0];
  const auto& row_lively = j_lively["stages"][0]["comparisons"][0];
  CHECK(row_lively["simulated_si"].get<double>() > 4 * row_own["simulated_si"].get<double>());
  CHECK(row_lively["simulated_si"].get<double>() == Approx(0.057).margin(0.015));

  // A deck that does not exist: exit 2 naming it, and nothing written, not even the folder.
  const auto missing = run_demcal("calibrate " + campaign + " --deck " + dir + "/none.xml -o " + dir + "/none");
  CHECK(missing.exit_code == 2);
  CHECK(missing.err.find(dir + "/none.xml") != std::string::npos);
  CHECK(!fs::exists(dir + "/none"));
}

TEST_CASE("demcal calibrate --reuse: a check of a run's deck takes what the run simulated from its store",
          "[cli][calibrate]") {
  const std::string dir = demcal::test::fresh_temp_dir("reuse-option");
  const std::string campaign = sample_campaign(dir + "/campaign.xml", "reuse option", R"(  <defaults repeats="4" seed="1"/>
  <preset name="check" stages="check"/>
  <stage name="check" method="validate" tolerance="5 %">
    <measurement kind="drop" particle="Peanut" surface="PMMA"/>
    <measurement kind="drop" particle="Chicken" surface="PMMA"/>
  </stage>
)");
  const auto run = run_demcal("calibrate " + campaign + " -o " + dir + "/run --no-report");
  INFO(run.out << run.err);
  REQUIRE(run.exit_code == 0);
  // The check on the run's calibrated deck, reusing the run's store: nothing simulated again, the
  // same readings to the last digit, and the entries copied, so the check resumes on its own.
  const std::string check = "calibrate " + campaign + " --preset check --deck " + dir + "/run/calibrated-deck.xml";
  const auto reused = run_demcal(check + " -o " + dir + "/check --no-report --reuse " + dir + "/run");
  INFO(reused.out << reused.err);
  REQUIRE(reused.exit_code == 0);
  const auto j_run = nlohmann::json::parse(slurp(dir + "/run/results.json"));
  const auto j_check = nlohmann::json::parse(slurp(dir + "/check/results.json"));
  CHECK(j_check["simulations"] == 8);
  CHECK(j_check["reused"] == 8);
  for (int k = 0; k < 2; ++k)
    CHECK(j_check["stages"][0]["comparisons"][k]["simulated_si"].get<double>() ==
          j_run["stages"][0]["comparisons"][k]["simulated_si"].get<double>());
  std::size_t copied = 0;
  for (const auto& e : fs::directory_iterator(dir + "/check/simulations")) copied += e.path().extension() == ".json";
  CHECK(copied == 8);
  CHECK(j_check["uncopied"] == 0);
  // An entry that cannot be copied (a folder where it goes) is still reused, and the check says so.
  fs::create_directories(dir + "/blocked/simulations/" + fs::directory_iterator(dir + "/run/simulations")->path().filename().string());
  const auto blocked = run_demcal(check + " -o " + dir + "/blocked --no-report --resume --reuse " + dir + "/run");
  INFO(blocked.out << blocked.err);
  REQUIRE(blocked.exit_code == 0);
  const auto j_blocked = nlohmann::json::parse(slurp(dir + "/blocked/results.json"));
  CHECK(j_blocked["reused"] == 8);
  CHECK(j_blocked["uncopied"] == 1);
  CHECK((blocked.out + blocked.err).find("1 simulation found in a --reuse folder could not be copied") != std::string::npos);
  fs::remove_all(dir + "/run/simulations");
  const auto alone = run_demcal(check + " -o " + dir + "/check --no-report --resume --json");
  REQUIRE(alone.exit_code == 0);
  CHECK(nlohmann::json::parse(alone.out)["reused"] == 8);

  // A folder that holds no run: exit 2 naming it, and nothing written.
  const auto none = run_demcal(check + " -o " + dir + "/other --reuse " + dir + "/run");
  CHECK(none.exit_code == 2);
  CHECK(none.err.find(dir + "/run: no simulations/ folder") != std::string::npos);
  CHECK(!fs::exists(dir + "/other"));
}

TEST_CASE("demcal calibrate --liggghts: an executable the shell cannot run, or a folder, is exit code 2", "[cli][calibrate]") {
  // Nothing runs on LIGGGHTS here: a script whose #! interpreter is missing, and a folder.
  const std::string dir = demcal::test::fresh_temp_dir("liggghts-not-runnable");
  const std::string campaign = sample_campaign(dir + "/campaign.xml", "on liggghts", R"(  <defaults repeats="2" seed="1"/>
  <stage name="e" method="sweep" engine="liggghts">
    <parameter path="interaction:Peanut:PMMA:restitution" values="0.2:0.4:0.1"/>
    <measurement kind="drop" particle="Peanut" surface="PMMA"/>
    <fit model="linear" x="parameter"/>
  </stage>
)");
  const std::string bad = dir + "/badlmp";
  std::ofstream(bad) << "#!/nonexistent/interp\n";
  fs::permissions(bad, fs::perms::owner_all, fs::perm_options::add);
  const auto r = run_demcal("calibrate " + campaign + " -o " + dir + "/out --liggghts " + bad);
  INFO(r.out << r.err);
  CHECK(r.exit_code == 2);
  // Said once, naming the executable: not as six failed simulations of a stage.
  const std::string said = "the LIGGGHTS executable " + bad + " could not be run (exit code 127";
  const auto at = r.err.find(said);
  CHECK(at != std::string::npos);
  CHECK(r.err.find(said, at + 1) == std::string::npos);
  CHECK(r.err.find("stage 'e' runs on LIGGGHTS") != std::string::npos);
  CHECK(r.err.find("simulations failed") == std::string::npos);
  CHECK(fs::is_empty(dir + "/out/simulations"));  // nothing kept for --resume to replay
  CHECK(!fs::exists(dir + "/out/results.json"));

  const auto folder = run_demcal("calibrate " + campaign + " -o " + dir + "/out2 --liggghts " + dir);
  INFO(folder.out << folder.err);
  CHECK(folder.exit_code == 2);
  CHECK(folder.err.find(dir + " is a folder, not an executable") != std::string::npos);
  CHECK(!fs::exists(dir + "/out2"));
}

TEST_CASE("demcal calibrate -o: a folder that cannot be made is exit code 2 naming it, nothing written", "[cli][calibrate]") {
  const std::string dir = demcal::test::fresh_temp_dir("bad-output");
  const std::string file = dir + "/afile";
  std::ofstream(file) << "not a folder\n";
  for (const std::string& out : {file, file + "/sub", std::string("/proc/demcal-no-such-folder")}) {
    const auto r = run_demcal("calibrate " + kCampaign + " -o " + out);
    INFO(out << ": " << r.out << r.err);
    CHECK(r.exit_code == 2);
    CHECK(r.err.find("demcal: " + out + ": cannot create the output folder: ") != std::string::npos);
    CHECK(r.out.empty());
  }
  const auto r = run_demcal("calibrate " + kCampaign + " -o " + file + "/sub");
  CHECK(r.err.find(file + " is a file, not a folder") != std::string::npos);  // what is in the way
  CHECK(slurp(file) == "not a folder\n");
  CHECK(!fs::exists("/proc/demcal-no-such-folder"));
}

TEST_CASE("demcal calibrate --resume into another campaign's folder is exit code 2, its results untouched",
          "[cli][calibrate]") {
  const std::string dir = demcal::test::fresh_temp_dir("other-campaign");
  auto campaign = [&](const std::string& name) {
    return sample_campaign(dir + "/" + name + ".xml", name, R"(  <defaults repeats="1" seed="1"/>
  <stage name="check" method="validate" tolerance="50 %">
    <measurement kind="drop" particle="Peanut" surface="PMMA"/>
  </stage>
)");
  };
  const std::string a = campaign("camp-a"), b = campaign("camp-b");
  REQUIRE(run_demcal("calibrate " + a + " -o " + dir + "/out").exit_code == 0);
  const std::string results = slurp(dir + "/out/results.json"), report = slurp(dir + "/out/report.html");
  const auto r = run_demcal("calibrate " + b + " -o " + dir + "/out --resume");
  INFO(r.out << r.err);
  CHECK(r.exit_code == 2);
  CHECK(r.err.find(dir + "/out holds a run of campaign 'camp-a' (file " + a + ")") != std::string::npos);
  CHECK(slurp(dir + "/out/results.json") == results);
  CHECK(slurp(dir + "/out/report.html") == report);
  CHECK(run_demcal("calibrate " + a + " -o " + dir + "/out --resume").exit_code == 0);  // its own campaign resumes
}
