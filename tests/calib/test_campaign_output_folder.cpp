// The output folder of a campaign run: a folder holding another campaign's run is refused before
// anything in it changes, while the same campaign on another deck or preset resumes there; a
// resumed run clears the temporary files an interrupted run's store writes left, and only those;
// runs.json keeps every run's wall time.
#include <catch2/catch.hpp>

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "campaign_test_support.hpp"
#include "demcal/calib/campaign.hpp"
#include "demcal/io/atomic_file.hpp"

namespace {

using namespace demcal;
namespace fs = std::filesystem;

/// A 3-point restitution sweep of the Ball's drop (one repeat: milliseconds), in a campaign named
/// `name` read from `file`, with a preset "first" of its first stage.
calib::CampaignFile drop_campaign(const std::string& name, const std::string& file) {
  const std::string stage = R"(
    <parameter path="interaction:Body:Plate:restitution" values="0.4:0.6:0.1"/>
    <measurement kind="drop" particle="Ball" surface="Plate"/>
    <fit model="linear"/>
  </stage>)";
  const std::string text = R"(<campaign format="demcal-campaign" version="1" name=")" + name + R"(">
  <deck href="deck.xml"/>
  <lab href="lab.xml"/>
  <defaults repeats="1" seed="1"/>
  <preset name="first" stages="e"/>
  <stage name="e" method="sweep">)" + stage + R"(
  <stage name="e-again" method="sweep">)" + stage + "\n</campaign>\n";
  const auto r = calib::read_campaign_string(text, file);
  INFO(r.diagnostics.format());
  REQUIRE(r.campaign);
  return *r.campaign;
}

/// A fresh folder path (not created) under the temporary folder, removed when the test ends.
struct Scratch {
  fs::path dir;
  explicit Scratch(const std::string& name)
      : dir(fs::temp_directory_path() / ("demcal-output-folder-" + std::to_string(::getpid()) + "-" + name)) {
    fs::remove_all(dir);
  }
  ~Scratch() {
    std::error_code ec;
    fs::remove_all(dir, ec);
  }
};

calib::CampaignOptions options_in(const fs::path& dir, bool resume = false) {
  calib::CampaignOptions o;
  o.output_dir = dir.string();
  o.jobs = 1;
  o.resume = resume;
  return o;
}

std::string text_of(const fs::path& p) { return io::read_file(p.string()); }

}  // namespace

TEST_CASE("campaign: a folder holding another campaign's run is refused, the same campaign resumes there",
          "[campaign][output]") {
  const io::Deck deck = test::campaign_ball_deck();
  const io::LabData lab = test::ball_drop_lab(0.075);
  const Scratch tmp("other");
  const calib::CampaignFile a = drop_campaign("camp A", "a.xml"), b = drop_campaign("camp B", "b.xml");
  REQUIRE(calib::run_campaign(a, deck, lab, options_in(tmp.dir)).failed_stages == 0);
  const std::string results = text_of(tmp.dir / "results.json"), deck_xml = text_of(tmp.dir / "calibrated-deck.xml"),
                    report = text_of(tmp.dir / "report.html");

  // Resumed into, or started afresh in (where the earlier run's simulations would say --resume).
  for (const bool resume : {true, false}) {
    INFO("resume " << resume);
    try {
      calib::run_campaign(b, deck, lab, options_in(tmp.dir, resume));
      FAIL("campaign B ran into campaign A's folder");
    } catch (const std::invalid_argument& e) {
      const std::string what = e.what();
      INFO(what);
      CHECK(what.find(tmp.dir.string() + " holds a run of campaign 'camp A' (file a.xml), not of 'camp B' (b.xml)") == 0);
      CHECK(what.find("choose another folder") != std::string::npos);
    }
    CHECK(text_of(tmp.dir / "results.json") == results);
    CHECK(text_of(tmp.dir / "calibrated-deck.xml") == deck_xml);
    CHECK(text_of(tmp.dir / "report.html") == report);
  }

  // The same campaign: a preset of it, and another deck (the store keys hash the deck: its runs
  // simulate afresh beside the first deck's).
  calib::CampaignOptions part = options_in(tmp.dir, true);
  part.preset = "first";
  const calib::CampaignResult p = calib::run_campaign(a, deck, lab, part);
  CHECK(p.stages.size() == 1);
  CHECK(p.reused == 3);
  io::Deck other = deck;
  REQUIRE(other.interactions[1].a == "Body");
  REQUIRE(other.interactions[1].b == "Body");
  other.interactions[1].restitution = 0.45;  // a pair the drop never meets: same numbers, new keys
  const calib::CampaignResult o = calib::run_campaign(a, other, lab, options_in(tmp.dir, true));
  CHECK(o.failed_stages == 0);
  CHECK(o.stages.size() == 2);
  CHECK(o.reused == 3);  // the second stage's repeats are the first's
}

TEST_CASE("campaign: a resumed run removes the store's temporary files of interrupted writes, only those",
          "[campaign][output]") {
  const io::Deck deck = test::campaign_ball_deck();
  const io::LabData lab = test::ball_drop_lab(0.075);
  const Scratch tmp("stale");
  const calib::CampaignFile a = drop_campaign("camp A", "a.xml");
  calib::CampaignOptions first = options_in(tmp.dir);
  first.preset = "first";
  REQUIRE(calib::run_campaign(a, deck, lab, first).failed_stages == 0);
  // What Ctrl-C in io::write_file_atomic leaves (mkstemp's suffix), and look-alikes to keep.
  const fs::path store = tmp.dir / "simulations";
  const std::string stale = ".0123456789abcdef.json.tmp-Ab3xYz";
  const std::vector<fs::path> kept = {
      store / ".0123456789abcdef.json.tmp-Ab3xY",    // five characters: not mkstemp's
      store / ".0123456789ABCDEF.json.tmp-Ab3xYz",   // not a key: keys are lower-case
      store / ".results.json.tmp-Ab3xYz",            // not an entry's
      store / "notes.txt",
      store / "sub" / stale,                          // not in the store folder itself
      tmp.dir / stale,                                // the output folder is not the store
  };
  fs::create_directories(store / "sub");
  for (const fs::path& p : kept) std::ofstream(p) << "x";
  std::ofstream(store / stale) << "{\"seed\":";  // half an entry
  const std::size_t entries = std::distance(fs::directory_iterator(store), fs::directory_iterator());

  // While another run holds the folder, nothing is touched.
  {
    const int fd = open((tmp.dir / ".demcal.lock").c_str(), O_RDWR | O_CREAT, 0644);
    REQUIRE(fd >= 0);
    REQUIRE(flock(fd, LOCK_EX | LOCK_NB) == 0);
    CHECK_THROWS_AS(calib::run_campaign(a, deck, lab, options_in(tmp.dir, true)), std::invalid_argument);
    close(fd);
    CHECK(fs::exists(store / stale));
  }
  const calib::CampaignResult r = calib::run_campaign(a, deck, lab, options_in(tmp.dir, true));
  CHECK(r.reused == 6);  // the first stage's 3, twice: the stale file was no entry
  CHECK_FALSE(fs::exists(store / stale));
  for (const fs::path& p : kept) {
    INFO(p);
    CHECK(fs::exists(p));
  }
  CHECK(std::distance(fs::directory_iterator(store), fs::directory_iterator()) ==
        static_cast<std::ptrdiff_t>(entries) - 1);
}

TEST_CASE("campaign: a file where the run keeps its simulations or plots is bad input, nothing run",
          "[campaign][output]") {
  const io::Deck deck = test::campaign_ball_deck();
  const io::LabData lab = test::ball_drop_lab(0.075);
  const calib::CampaignFile a = drop_campaign("camp A", "a.xml");
  for (const std::string sub : {"simulations", "plots"}) {
    INFO(sub);
    const Scratch tmp("file-" + sub);
    fs::create_directories(tmp.dir);
    std::ofstream(tmp.dir / sub) << "not a folder";
    try {
      calib::run_campaign(a, deck, lab, options_in(tmp.dir, true));
      FAIL("the run went on with a file as its " << sub << " folder");
    } catch (const std::invalid_argument& e) {  // bad input (exit 2), not an internal failure
      const std::string what = e.what();
      INFO(what);
      CHECK(what.find((tmp.dir / sub).string() + " is a file, not a folder") == 0);
    }
    CHECK(text_of(tmp.dir / sub) == "not a folder");
    CHECK_FALSE(fs::exists(tmp.dir / "results.json"));
  }
}

TEST_CASE("campaign: runs.json counts every run into the folder, so a campaign run in parts says what the whole took",
          "[campaign][output]") {
  const io::Deck deck = test::campaign_ball_deck();
  const io::LabData lab = test::ball_drop_lab(0.075);
  const Scratch tmp("ledger");
  const calib::CampaignFile a = drop_campaign("camp A", "a.xml");
  const calib::CampaignResult first = calib::run_campaign(a, deck, lab, options_in(tmp.dir));
  REQUIRE(first.runs.size() == 1);
  CHECK(first.runs[0].finished);
  CHECK(first.runs[0].jobs == 1);
  CHECK(first.runs[0].wall_time == first.wall_time);  // the same figure, to the digit
  CHECK(first.runs[0].started.size() == 20);  // 2026-12-25T02:00:00Z
  CHECK(first.runs[0].started.back() == 'Z');

  // A killed part: its ledger entry as the last rewrite left it (not finished, 1 h).
  nlohmann::json ledger = nlohmann::json::parse(text_of(tmp.dir / "runs.json"));
  REQUIRE(ledger["runs"].size() == 1);
  ledger["runs"].push_back({{"started", "2026-12-24T20:00:00Z"}, {"wall_time", 3600.0}, {"jobs", 2},
                            {"preset", "first"}, {"finished", false}});
  io::write_file_atomic((tmp.dir / "runs.json").string(), ledger.dump());
  const calib::CampaignResult resumed = calib::run_campaign(a, deck, lab, options_in(tmp.dir, true));
  REQUIRE(resumed.runs.size() == 3);
  CHECK(resumed.runs[0].wall_time == first.wall_time);
  CHECK(resumed.runs[1].wall_time == 3600.0);
  CHECK_FALSE(resumed.runs[1].finished);
  CHECK(resumed.runs[1].preset == "first");
  CHECK(resumed.runs[2].finished);
  CHECK(resumed.wall_time_all_runs() == Approx(first.wall_time + 3600.0 + resumed.wall_time));
  const nlohmann::json results = nlohmann::json::parse(text_of(tmp.dir / "results.json"));
  CHECK(results["runs"].size() == 3);
  CHECK(results["wall_time_all_runs"].get<double>() == Approx(resumed.wall_time_all_runs()));
  CHECK(nlohmann::json::parse(text_of(tmp.dir / "runs.json"))["runs"].size() == 3);
  CHECK(resumed.text().find("over the folder's 3 runs") != std::string::npos);

  // While a stage runs, the file is rewritten from a thread of its own (one simulation may take
  // an hour): a progress report that waits 1 s finds this run's time there.
  const Scratch fresh("ledger-heartbeat");
  calib::CampaignOptions slow = options_in(fresh.dir);
  slow.runs_interval = 0.05;
  double seen = -1.0;
  bool seen_finished = true;
  slow.progress = [&](const calib::CampaignProgress&) {
    if (seen >= 0) return;  // the first report, before the first simulation
    std::this_thread::sleep_for(std::chrono::seconds(1));
    const auto j = nlohmann::json::parse(text_of(fresh.dir / "runs.json"));
    seen = j["runs"].back()["wall_time"].get<double>();
    seen_finished = j["runs"].back()["finished"].get<bool>();
  };
  const calib::CampaignResult watched = calib::run_campaign(a, deck, lab, slow);
  CHECK(seen >= 0.5);  // rewritten every 0.05 s while the report waited 1 s (slack for a loaded machine)
  CHECK_FALSE(seen_finished);
  REQUIRE(watched.runs.size() == 1);
  CHECK(watched.runs[0].wall_time >= 1.0);
  CHECK(watched.runs[0].finished);
  CHECK(watched.runs_error.empty());

  // A ledger of another campaign, or no ledger at all, counts nothing earlier.
  ledger["campaign"] = "camp B";
  io::write_file_atomic((tmp.dir / "runs.json").string(), ledger.dump());
  CHECK(calib::run_campaign(a, deck, lab, options_in(tmp.dir, true)).runs.size() == 1);
  io::write_file_atomic((tmp.dir / "runs.json").string(), "not json");
  CHECK(calib::run_campaign(a, deck, lab, options_in(tmp.dir, true)).runs.size() == 1);
}
