// The virtual-test framework: blends, set-up values, options, printing, spec errors, and the job
// pool (order, failures, progress).
#include <catch2/catch.hpp>

#include <atomic>
#include <cmath>
#include <stdexcept>
#include <thread>

#include <nlohmann/json.hpp>

#include "demcal/calib/jobs.hpp"
#include "demcal/calib/virtual_test.hpp"
#include "refsolver/engine_decks.hpp"

using namespace demcal;

TEST_CASE("parse_blend", "[virtual_test]") {
  const auto b = calib::parse_blend("Chicken:0.6, Peanut : 0.3,Scallion:0.1");
  REQUIRE(b.size() == 3);
  CHECK(b[0] == calib::BlendComponent{"Chicken", 0.6});
  CHECK(b[1] == calib::BlendComponent{"Peanut", 0.3});
  CHECK(b[2].mass_fraction == 0.1);
  CHECK(calib::parse_blend("A:0.5,B:0.498").size() == 2);  // within 0.5 %
  CHECK_THROWS_WITH(calib::parse_blend("A:0.5,B:0.4"), Catch::Contains("sum to 0.9"));
  CHECK_THROWS_AS(calib::parse_blend("A0.5,B:0.5"), std::invalid_argument);
  CHECK_THROWS_AS(calib::parse_blend("A:x,B:1"), std::invalid_argument);
  CHECK_THROWS_AS(calib::parse_blend("A:0.5,A:0.5"), std::invalid_argument);
  CHECK_THROWS_AS(calib::parse_blend(":1"), std::invalid_argument);
  CHECK_THROWS_AS(calib::parse_blend(""), std::invalid_argument);
  CHECK_THROWS_AS(calib::parse_blend("A:1.5,B:-0.5"), std::invalid_argument);
}

TEST_CASE("rig table and set-up values", "[virtual_test]") {
  const calib::Rig* drop = calib::find_rig("drop");
  REQUIRE(drop);
  CHECK(calib::find_rig("bounce") == nullptr);
  calib::TestSpec spec;
  spec.kind = "drop";
  CHECK(calib::setup_value(*drop, spec, "drop_height") == 0.3);
  spec.setup["drop_height"] = 0.25;
  CHECK(calib::setup_value(*drop, spec, "drop_height") == 0.25);
  CHECK_THROWS_WITH(calib::setup_value(*drop, spec, "ramp_angle"), Catch::Contains("drop_height"));
  // Every rig documents its set-up values with SI defaults.
  for (const calib::Rig& r : calib::rigs()) {
    CHECK(!r.doc.empty());
    for (const auto& p : r.setup) CHECK(std::isfinite(p.default_value));
  }
}

TEST_CASE("TestOptions::IsValid", "[virtual_test]") {
  calib::TestOptions o;
  std::string e;
  CHECK(o.IsValid(&e));
  o.repeats = 0;
  CHECK_FALSE(o.IsValid(&e));
  CHECK(e.find("repeats") != std::string::npos);
  o.repeats = 2;
  o.jobs = -1;
  CHECK_FALSE(o.IsValid(nullptr));
}

TEST_CASE("Measurement prints the same numbers as text and JSON", "[virtual_test]") {
  calib::Measurement m;
  m.kind = "sliding";
  m.quantity = "sliding angle";
  m.dimension = io::Dimension::angle;
  m.display_unit = "deg";
  m.value = 18.4 * M_PI / 180;
  m.std_dev = 0.6 * M_PI / 180;
  m.std_error = m.std_dev / std::sqrt(10.0);  // 0.19 deg
  m.repeats_ok = 10;
  m.repeats_failed = 1;
  m.extras["threshold"] = 0.001;
  calib::RepeatResult bad;
  bad.seed = 7;
  bad.failure = "no sliding before the end";
  m.repeats = {bad};
  CHECK(m.display_value() == Approx(18.4));
  const std::string t = m.text();
  CHECK(t.rfind("sliding angle 18.4 deg, SD 0.6, standard error 0.19 (10 repeats, 1 failed)", 0) == 0);
  CHECK(t.find("seed 7 failed: no sliding") != std::string::npos);
  const auto j = nlohmann::json::parse(m.json());
  CHECK(j["value"].get<double>() == Approx(18.4));
  CHECK(j["unit"] == "deg");
  CHECK(j["value_si"].get<double>() == Approx(m.value));
  CHECK(j["repeats_failed"] == 1);
  CHECK(j["repeats"][0]["failure"] == "no sliding before the end");
  CHECK(j["repeats"][0]["value_si"].is_null());  // NaN: the failed repeat has no value
}

TEST_CASE("run_virtual_test rejects a bad spec before running", "[virtual_test]") {
  io::Deck d = test::engine_deck();
  test::add_sphere_type(d, "Ball", 0.005);
  calib::TestSpec spec{"drop", "Ball", {}, "Steel", {}, ""};
  spec.kind = "bounce";
  CHECK_THROWS_WITH(calib::run_virtual_test(d, spec), Catch::Contains("drop"));
  spec.kind = "drop";
  spec.particle = "Pea";
  CHECK_THROWS_AS(calib::run_virtual_test(d, spec), std::invalid_argument);
  spec.particle = "Ball";
  spec.surface = "Wood";
  CHECK_THROWS_AS(calib::run_virtual_test(d, spec), std::invalid_argument);
  spec.surface = "Steel";
  spec.setup["ramp_angle"] = 1.0;
  CHECK_THROWS_WITH(calib::run_virtual_test(d, spec), Catch::Contains("no set-up value 'ramp_angle'"));
  spec.setup = {{"drop_height", -1.0}};
  CHECK_THROWS_AS(calib::run_virtual_test(d, spec), std::invalid_argument);
  calib::TestOptions o;
  o.repeats = 0;
  spec.setup.clear();
  CHECK_THROWS_AS(calib::run_virtual_test(d, spec, o), std::invalid_argument);
}

TEST_CASE("job pool: index order, failures per job, progress", "[jobs]") {
  for (int threads : {1, 2, 3, 0}) {
    std::vector<int> out(17, -1);
    std::vector<calib::JobProgress> seen;
    const auto st = calib::run_jobs(
        17, threads,
        [&](int i) {
          if (i % 5 == 3) throw std::runtime_error("job " + std::to_string(i) + " broke");
          std::this_thread::sleep_for(std::chrono::milliseconds(i % 3));
          out[i] = i * i;
        },
        [&](const calib::JobProgress& p) { seen.push_back(p); });
    REQUIRE(st.size() == 17);
    int failed = 0;
    for (int i = 0; i < 17; ++i) {
      if (i % 5 == 3) {
        CHECK_FALSE(st[i].ok);
        CHECK(st[i].failure == "job " + std::to_string(i) + " broke");
        ++failed;
      } else {
        CHECK(st[i].ok);
        CHECK(out[i] == i * i);
      }
    }
    REQUIRE(seen.size() == 18);  // once before, once per job
    CHECK(seen.front().done == 0);
    for (std::size_t k = 1; k < seen.size(); ++k) {
      CHECK(seen[k].done == static_cast<int>(k));
      CHECK(seen[k].elapsed >= seen[k - 1].elapsed);
    }
    CHECK(seen.back().failed == failed);
    CHECK(seen.back().total == 17);
    CHECK(seen.back().estimated_remaining == 0);
  }
  CHECK(calib::run_jobs(0, 2, [](int) {}).empty());
  CHECK(calib::resolve_threads(0, 3) >= 1);
  CHECK(calib::resolve_threads(8, 3) == 3);
  CHECK(calib::resolve_threads(2, 10) == 2);
}

TEST_CASE("job pool runs jobs concurrently when asked", "[jobs]") {
  std::atomic<int> running{0}, peak{0};
  calib::run_jobs(4, 2, [&](int) {
    const int now = ++running;
    int p = peak.load();
    while (now > p && !peak.compare_exchange_weak(p, now)) {}
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    --running;
  });
  CHECK(peak.load() == 2);
}
