// A campaign stage on LIGGGHTS (engine="liggghts"): the same restitution sweep on both engines
// agrees, its repeats are kept in the store under keys of their own (a bundled repeat never
// answers a LIGGGHTS one) and a resumed run simulates nothing and reports the same numbers; a
// missing executable refuses the campaign before anything runs; a LIGGGHTS run that fails is a
// failed repeat recorded with its reason, as a bundled failure is. The store keys of bundled
// repeats are pinned to the value they had before engines entered the key.
// Tests that run LIGGGHTS are tagged [liggghts] and pass with a warning when it is not on PATH.
#include <catch2/catch.hpp>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "campaign_test_support.hpp"
#include "deck_builders.hpp"
#include "demcal/calib/campaign.hpp"
#include "demcal/calib/liggghts_engine.hpp"
#include "liggghts_test_support.hpp"
#include "demcal/calib/repeat_cache.hpp"
#include "demcal/io/atomic_file.hpp"

namespace {

using namespace demcal;
namespace fs = std::filesystem;

using test::have_liggghts;

io::Deck ball_deck() { return test::campaign_ball_deck(); }

calib::TestSpec drop_spec() {
  calib::TestSpec spec;
  spec.kind = "drop";
  spec.particle = "Ball";
  spec.surface = "Plate";
  spec.setup["drop_height"] = 0.3;
  return spec;
}

/// The lab's rebound from 0.3 m: 75 mm, e^2 H for e = 0.5.
io::LabData drop_lab() { return test::ball_drop_lab(0.075); }

/// The same 3-point restitution sweep (1 repeat, a linear fit: the fewest points a fit takes) as
/// stage "e-bundled" and, on LIGGGHTS, as "e-liggghts".
calib::CampaignFile two_engine_campaign() {
  const std::string sweep = R"(
    <parameter path="interaction:Body:Plate:restitution" values="0.4:0.6:0.1"/>
    <measurement kind="drop" particle="Ball" surface="Plate"/>
    <fit model="linear"/>
  </stage>)";
  const std::string text = R"(<campaign format="demcal-campaign" version="1" name="two engines">
  <deck href="deck.xml"/>
  <lab href="lab.xml"/>
  <defaults repeats="1" seed="1"/>
  <preset name="bundled-only" stages="e-bundled"/>
  <stage name="e-bundled" method="sweep">)" + sweep + R"(
  <stage name="e-liggghts" method="sweep" engine="liggghts">)" + sweep + "\n</campaign>\n";
  const auto r = calib::read_campaign_string(text, "camp.xml");
  INFO(r.diagnostics.format());
  REQUIRE(r.campaign);
  const io::Diagnostics v = calib::validate_campaign(*r.campaign, ball_deck(), drop_lab());
  INFO(v.format());
  REQUIRE_FALSE(v.has_errors());
  return *r.campaign;
}

/// A fresh, empty folder path under the system's temporary folder (not created), and NAME-bin
/// beside it; both removed when the test ends, passed or not.
struct Scratch {
  fs::path dir, bin;
  explicit Scratch(const std::string& name)
      : dir(fs::temp_directory_path() / ("demcal-campaign-liggghts-" + std::to_string(::getpid()) + "-" + name)),
        bin(dir.string() + "-bin") {
    fs::remove_all(dir);
    fs::remove_all(bin);
  }
  ~Scratch() {
    std::error_code ec;
    fs::remove_all(dir, ec);
    fs::remove_all(bin, ec);
  }
};

calib::CampaignOptions options_in(const fs::path& dir) {
  calib::CampaignOptions o;
  o.output_dir = dir.string();
  o.jobs = 2;
  return o;
}

nlohmann::json results_of(const fs::path& dir) { return nlohmann::json::parse(io::read_file((dir / "results.json").string())); }

/// `j` without its wall times and store counts (the only numbers a resumed run may change).
nlohmann::json without_wall_times(nlohmann::json j) {
  if (j.is_object()) {
    j.erase("wall_time");
    j.erase("reused");  // a resumed stage finds its simulations in the store
    for (auto& [k, v] : j.items()) v = without_wall_times(v);
  } else if (j.is_array()) {
    for (auto& v : j) v = without_wall_times(v);
  }
  return j;
}

std::size_t entries(const fs::path& dir) {
  std::size_t n = 0;
  for (const auto& e : fs::directory_iterator(dir)) n += e.path().extension() == ".json";
  return n;
}

/// An executable shell script that stands in for LIGGGHTS.
std::string fake_liggghts(const fs::path& dir, const std::string& body) {
  fs::create_directories(dir);
  const fs::path p = dir / "fake-liggghts";
  std::ofstream(p) << "#!/bin/sh\n" << body << "\n";
  fs::permissions(p, fs::perms::owner_all, fs::perm_options::add);
  return p.string();
}

/// What the two-engine campaign run with `o` throws, an E: its what(), or "" (a failed check) when
/// it ran or threw something else.
template <class E = std::invalid_argument>
std::string refusal(const calib::CampaignOptions& o) {
  try {
    calib::run_campaign(two_engine_campaign(), ball_deck(), drop_lab(), o);
  } catch (const E& e) {
    return e.what();
  }
  FAIL_CHECK("the campaign ran, refused by nothing");
  return "";
}

/// Options for a run into tmp.dir on a stand-in for LIGGGHTS (in tmp.bin) that runs `body`.
calib::CampaignOptions options_with_fake(const Scratch& tmp, const std::string& body) {
  calib::CampaignOptions o = options_in(tmp.dir);
  o.liggghts_command = fake_liggghts(tmp.bin, body);
  return o;
}

}  // namespace

TEST_CASE("repeat keys: a bundled key is as before engines entered it; other engines and ranks differ", "[campaign][cache]") {
  const io::Deck d = ball_deck();
  const calib::TestSpec s = drop_spec();
  // Computed with the key function as it was before the engine was part of it: a finished
  // bundled campaign must still resume. A change of the deck's XML or of the key text changes
  // this value: then bump the key version on purpose, or keep the text.
  CHECK(calib::repeat_key(d, s, 1) == "887d2a4f9ddf1dd1");
  CHECK(calib::repeat_key(d, s, 1, "bundled", 1) == "887d2a4f9ddf1dd1");
  CHECK(calib::repeat_key(d, s, 1, "bundled", 4) == "887d2a4f9ddf1dd1");  // ranks mean nothing there
  const std::string l1 = calib::repeat_key(d, s, 1, "liggghts", 1);
  const std::string l2 = calib::repeat_key(d, s, 1, "liggghts", 2);
  CHECK(l1.size() == 16);  // a file name like every key
  CHECK(l1.find_first_not_of("0123456789abcdef") == std::string::npos);
  CHECK(l1 != "887d2a4f9ddf1dd1");
  CHECK(l2 != l1);
  CHECK(calib::repeat_key(d, s, 2, "liggghts", 1) != l1);
  CHECK(calib::repeat_key(d, s, 1, "liggghts", 1) == l1);
}

TEST_CASE("campaign: a stage on LIGGGHTS agrees with the bundled stage and resumes from its store", "[campaign][liggghts]") {
  if (!have_liggghts()) return;
  const calib::CampaignFile campaign = two_engine_campaign();
  const Scratch tmp("agree");
  const fs::path& dir = tmp.dir;
  const calib::CampaignResult r = calib::run_campaign(campaign, ball_deck(), drop_lab(), options_in(dir));
  INFO(r.text());
  REQUIRE(r.stages.size() == 2);
  REQUIRE(r.stages[0].ok);
  REQUIRE(r.stages[1].ok);
  // Same scenes, same seeds: had the LIGGGHTS repeats the bundled keys, stage 2 would be answered
  // by stage 1's store entries.
  CHECK(r.simulations == 6);
  CHECK(r.reused == 0);
  CHECK(entries(dir / "simulations") == 6);
  CHECK(r.stages[1].failed_simulations == 0);
  CHECK(r.liggghts_executable == calib::find_liggghts());

  // Per point the rebounds agree to 0.1 % (as the single drop of test_liggghts_engine.cpp;
  // measured here: 47.689 / 47.692, 74.659 / 74.655, 107.657 / 107.657 mm, LIGGGHTS / bundled), and
  // the restitution read off the fits at 75 mm to 0.1 % (measured: 0.494454 / 0.494456). The estimate is the least-squares line e = a + b h through the three points, read at
  // 75 mm (computed here from the points), 1.1 % under the closed form sqrt(h / H) = 0.5: a line
  // through a concave curve lies under it in the middle.
  const auto& b = r.stages[0].sweeps.at(0);
  const auto& l = r.stages[1].sweeps.at(0);
  REQUIRE(b.points.size() == 3);
  REQUIRE(l.points.size() == 3);
  for (std::size_t i = 0; i < 3; ++i) {
    INFO("e = " << b.points[i].parameter);
    CHECK(l.points[i].parameter == b.points[i].parameter);
    CHECK(l.points[i].measurement.value == Approx(b.points[i].measurement.value).epsilon(0.001));
  }
  REQUIRE(b.estimate_si);
  REQUIRE(l.estimate_si);
  CHECK(*l.estimate_si == Approx(*b.estimate_si).epsilon(0.001));
  for (const calib::SweepResult* sw : {&b, &l}) {
    double hm = 0, em = 0, shh = 0, she = 0;
    for (const auto& p : sw->points) hm += p.measurement.value / 3, em += p.parameter / 3;
    for (const auto& p : sw->points) {
      shh += (p.measurement.value - hm) * (p.measurement.value - hm);
      she += (p.measurement.value - hm) * (p.parameter - em);
    }
    CHECK(*sw->estimate_si == Approx(em + she / shh * (0.075 - hm)).epsilon(1e-9));
    CHECK(*sw->estimate_si == Approx(0.5).epsilon(0.02));
  }

  // results.json and the report say which engine each stage used.
  const nlohmann::json j = results_of(dir);
  CHECK(j.at("liggghts") == r.liggghts_executable);
  CHECK(j.at("stages")[0].at("engine") == "bundled");
  CHECK_FALSE(j.at("stages")[0].contains("mpi_ranks"));
  CHECK(j.at("stages")[1].at("engine") == "liggghts");
  CHECK(j.at("stages")[1].at("mpi_ranks") == 1);
  CHECK(j.at("stages")[1].at("failed_simulations") == 0);
  const std::string report = io::read_file((dir / "report.html").string());
  CHECK(report.find("<dt>engine</dt><dd>bundled</dd>") != std::string::npos);
  CHECK(report.find("<dt>engine</dt><dd>LIGGGHTS</dd>") != std::string::npos);
  CHECK(r.text().find("[LIGGGHTS] ") != std::string::npos);

  // Resumed: every repeat of both engines from the store, the same numbers to the last bit.
  calib::CampaignOptions again = options_in(dir);
  again.resume = true;
  const calib::CampaignResult r2 = calib::run_campaign(campaign, ball_deck(), drop_lab(), again);
  CHECK(r2.simulations == 6);
  CHECK(r2.reused == 6);
  CHECK(entries(dir / "simulations") == 6);
  CHECK(without_wall_times(results_of(dir).at("stages")) == without_wall_times(j.at("stages")));
}

TEST_CASE("campaign: a missing LIGGGHTS refuses the campaign before anything runs", "[campaign]") {
  // No LIGGGHTS is needed: the executable is looked up, never run.
  const calib::CampaignFile campaign = two_engine_campaign();
  const Scratch tmp("missing");
  const fs::path& dir = tmp.dir;
  calib::CampaignOptions o = options_in(dir);
  o.liggghts_command = (dir / "no-such-liggghts").string();
  {
    const std::string what = refusal(o);
    INFO(what);
    CHECK(what.find("camp.xml:") == 0);                          // the campaign file and the stage's line
    CHECK(what.find("stage 'e-liggghts' runs on LIGGGHTS") != std::string::npos);
    CHECK(what.find("no-such-liggghts is missing") != std::string::npos);
    CHECK(what.find("apt-get install liggghts") != std::string::npos);  // the package to install
  }
  CHECK_FALSE(fs::exists(dir));  // nothing written: not even the store

  // A preset that leaves the LIGGGHTS stage out runs without it (3 bundled drops, milliseconds).
  o.preset = "bundled-only";
  const calib::CampaignResult r = calib::run_campaign(campaign, ball_deck(), drop_lab(), o);
  CHECK(r.stages.size() == 1);
  CHECK(r.stages[0].ok);
  CHECK(r.liggghts_executable.empty());
  CHECK_FALSE(results_of(dir).contains("liggghts"));
}

TEST_CASE("campaign: a LIGGGHTS run that fails is a recorded failure, kept and resumed like a bundled one", "[campaign]") {
  // A stand-in for LIGGGHTS, so this runs anywhere: it exits 3 with an error line, or exits 0
  // without writing a dump.
  const calib::CampaignFile campaign = two_engine_campaign();
  const Scratch tmp("fails");
  const fs::path& dir = tmp.dir;
  const calib::CampaignOptions o = options_with_fake(tmp, "echo 'ERROR: Lost atoms: original 1 current 0'; exit 3");
  const calib::CampaignResult r = calib::run_campaign(campaign, ball_deck(), drop_lab(), o);
  INFO(r.text());
  REQUIRE(r.stages.size() == 2);
  CHECK(r.stages[0].ok);  // the bundled stage is not affected
  const calib::StageOutcome& s = r.stages[1];
  CHECK_FALSE(s.ok);
  CHECK(r.failed_stages == 1);
  CHECK(s.simulations == 3);
  CHECK(s.failed_simulations == 3);
  REQUIRE(s.failure_reasons.size() == 1);  // one reason, three repeats
  CHECK(s.failure_reasons[0].second == 3);
  const std::string reason = s.failure_reasons[0].first;
  CHECK(reason.find("LIGGGHTS failed (exit code 3)") == 0);
  CHECK(reason.find("ERROR: Lost atoms: original 1 current 0") != std::string::npos);
  // The bundled stage's estimate stays in the deck; the failed stage set nothing.
  CHECK(s.set.empty());
  CHECK(r.final_deck.interactions[0].restitution == *r.stages[0].sweeps[0].estimate_si);

  const nlohmann::json j = results_of(dir);
  const auto& js = j.at("stages")[1];
  CHECK(js.at("ok") == false);
  CHECK(js.at("failed_simulations") == 3);
  CHECK(js.at("failures")[0].at("reason") == reason);
  CHECK(js.at("failures")[0].at("count") == 3);
  CHECK(js.at("sweeps")[0].at("points")[0].at("measurement").at("repeats")[0].at("failure") == reason);
  CHECK(io::read_file((dir / "report.html").string()).find("Lost atoms") != std::string::npos);
  CHECK(r.text().find("3 of 3 simulations failed: LIGGGHTS failed (exit code 3)") != std::string::npos);

  // A failure is as deterministic as a success: kept, and a resumed run does not run it again.
  calib::CampaignOptions again = o;
  again.resume = true;
  const calib::CampaignResult r2 = calib::run_campaign(campaign, ball_deck(), drop_lab(), again);
  CHECK(r2.reused == 6);
  CHECK(r2.stages[1].failure_reasons == s.failure_reasons);

  // A run that ends without a dump fails on the dump, with that reason.
  const Scratch tmp2("no-dump");
  const calib::CampaignOptions o2 = options_with_fake(tmp2, "exit 0");
  const calib::CampaignResult r3 = calib::run_campaign(campaign, ball_deck(), drop_lab(), o2);
  INFO(r3.text());
  REQUIRE(r3.stages.size() == 2);
  CHECK_FALSE(r3.stages[1].ok);
  CHECK(r3.stages[1].failed_simulations == 3);
  // The reason names the file, not the run's temporary folder: one reason for the three repeats.
  REQUIRE(r3.stages[1].failure_reasons.size() == 1);
  CHECK(r3.stages[1].failure_reasons[0].first.find("particles.dump is missing") != std::string::npos);
  CHECK(r3.stages[1].failure_reasons[0].first.find("demcal-liggghts-") == std::string::npos);
  CHECK(r3.stages[1].failure_reasons[0].second == 3);
}

TEST_CASE("campaign: a LIGGGHTS run ended by a signal is not kept, and resume runs it again", "[campaign]") {
  // The out-of-memory killer or a kill says nothing about the scene: the repeat fails now (the
  // stage records why) but is not stored, so a resumed run simulates it again.
  const calib::CampaignFile campaign = two_engine_campaign();
  const Scratch tmp("signal");
  const calib::CampaignOptions o = options_with_fake(tmp, "kill -KILL $$");
  const calib::CampaignResult r = calib::run_campaign(campaign, ball_deck(), drop_lab(), o);
  INFO(r.text());
  REQUIRE(r.stages.size() == 2);
  CHECK(r.stages[0].ok);
  CHECK_FALSE(r.stages[1].ok);
  REQUIRE(r.stages[1].failure_reasons.size() == 1);
  CHECK(r.stages[1].failure_reasons[0].first == "LIGGGHTS was ended by signal 9 (Killed)");
  CHECK(entries(tmp.dir / "simulations") == 3);  // only the bundled stage's repeats are kept

  calib::CampaignOptions again = o;
  again.resume = true;
  const calib::CampaignResult r2 = calib::run_campaign(campaign, ball_deck(), drop_lab(), again);
  CHECK(r2.reused == 3);                          // the bundled stage's
  CHECK(r2.stages[1].simulations == 3);           // the signalled ones, run again
  CHECK(r2.stages[1].failed_simulations == 3);
}

TEST_CASE("campaign: a LIGGGHTS the shell cannot run stops the campaign, keeps nothing, and resume runs it", "[campaign]") {
  // A script whose #! interpreter does not exist: the shell says "not found" (exit code 127) for
  // every run. That is the installation's fault, not the scene's: not N failed repeats, not kept.
  const calib::CampaignFile campaign = two_engine_campaign();
  const Scratch tmp("not-runnable");
  fs::create_directories(tmp.bin);
  const fs::path bad = tmp.bin / "badlmp";
  std::ofstream(bad) << "#!/nonexistent/interp\n";
  fs::permissions(bad, fs::perms::owner_all, fs::perm_options::add);
  calib::CampaignOptions o = options_in(tmp.dir);
  o.liggghts_command = bad.string();
  {
    const std::string what = refusal<calib::LiggghtsNotRunnable>(o);  // an std::invalid_argument: exit code 2
    INFO(what);
    CHECK(what.find("camp.xml:") == 0);
    CHECK(what.find("stage 'e-liggghts' runs on LIGGGHTS") != std::string::npos);
    CHECK(what.find("the LIGGGHTS executable " + bad.string() + " could not be run (exit code 127") != std::string::npos);
    CHECK(what.find("--resume") != std::string::npos);
    CHECK(what.find('\n') == std::string::npos);
  }
  // The bundled stage before it finished and is on disk; of the LIGGGHTS stage nothing is.
  CHECK(results_of(tmp.dir).at("stages").size() == 1);
  CHECK(entries(tmp.dir / "simulations") == 3);

  // Resumed with a LIGGGHTS that runs (here one that reports an error of its own): the bundled
  // repeats from the store, the LIGGGHTS ones run now, none replayed from the failed start.
  calib::CampaignOptions again = o;
  again.resume = true;
  again.liggghts_command = fake_liggghts(tmp.bin, "echo 'ERROR: Lost atoms: original 1 current 0'; exit 3");
  const calib::CampaignResult r = calib::run_campaign(campaign, ball_deck(), drop_lab(), again);
  INFO(r.text());
  CHECK(r.reused == 3);
  REQUIRE(r.stages.size() == 2);
  REQUIRE(r.stages[1].failure_reasons.size() == 1);
  CHECK(r.stages[1].failure_reasons[0].first.find("LIGGGHTS failed (exit code 3)") == 0);
  CHECK(entries(tmp.dir / "simulations") == 6);

  // A folder passes the test for an executable (a folder's x bit lets one enter it): refused
  // before anything runs or is written.
  const Scratch tmp2("folder");
  fs::create_directories(tmp2.bin);
  calib::CampaignOptions o2 = options_in(tmp2.dir);
  o2.liggghts_command = tmp2.bin.string();
  {
    const std::string what = refusal(o2);
    INFO(what);
    CHECK(what.find("stage 'e-liggghts' runs on LIGGGHTS") != std::string::npos);
    CHECK(what.find(tmp2.bin.string() + " is a folder, not an executable") != std::string::npos);
  }
  CHECK_FALSE(fs::exists(tmp2.dir));
}

TEST_CASE("campaign: a LIGGGHTS failure's reason is one line, kept and printed without a line break", "[campaign]") {
  // No ERROR line: the reason is the run's last lines, joined; blank lines and the final newline
  // would otherwise split the stage's summary line and stay in every stored repeat.
  const calib::CampaignFile campaign = two_engine_campaign();
  const Scratch tmp("reason-line");
  const calib::CampaignOptions o = options_with_fake(tmp, "echo 'first line'; echo; echo 'last line  '; exit 3");
  const calib::CampaignResult r = calib::run_campaign(campaign, ball_deck(), drop_lab(), o);
  REQUIRE(r.stages.size() == 2);
  const std::string expected = "LIGGGHTS failed (exit code 3): first line | last line";
  REQUIRE(r.stages[1].failure_reasons.size() == 1);
  CHECK(r.stages[1].failure_reasons[0].first == expected);
  const nlohmann::json j = results_of(tmp.dir);
  const auto& repeat = j.at("stages")[1].at("sweeps")[0].at("points")[0].at("measurement").at("repeats")[0];
  CHECK(repeat.at("failure") == expected);  // as kept in results.json and in the store
  for (const auto& e : fs::directory_iterator(tmp.dir / "simulations")) {
    const auto entry = nlohmann::json::parse(io::read_file(e.path().string()));
    if (!entry.at("ok").get<bool>()) CHECK(entry.at("failure") == expected);
  }
  const std::string summary = r.stages[1].summary();
  CHECK(summary.find("3 of 3 simulations failed: " + expected + " (x3)\n") != std::string::npos);
}

TEST_CASE("find_liggghts: a relative path comes back absolute (runs start in their own folder)", "[campaign]") {
  // A run does `cd TMP && EXE ...`: a relative EXE would not be found there, and its exit 127
  // would read as "cannot be run".
  const fs::path dir = fs::temp_directory_path() / ("demcal-find-liggghts-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path exe = dir / "lmp";
  std::ofstream(exe) << "#!/bin/sh\nexit 0\n";
  fs::permissions(exe, fs::perms::owner_all);
  const fs::path relative = fs::relative(exe);
  REQUIRE(relative.is_relative());
  REQUIRE(relative.string().find('/') != std::string::npos);
  const std::string found = calib::find_liggghts(relative.string());
  CHECK(fs::path(found).is_absolute());
  CHECK(fs::equivalent(found, exe));
  fs::remove_all(dir);
}
