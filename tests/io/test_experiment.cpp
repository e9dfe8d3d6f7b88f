// The experiment reader (io/experiment.hpp): one good file of each kind read into SI values, and
// one broken file per class of error, each message naming the file, the line and what was expected.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <string>

#include "demcal/io/atomic_file.hpp"
#include "demcal/io/experiment.hpp"

using namespace demcal;

namespace {

const std::filesystem::path kDir = std::filesystem::path(DEMCAL_TEST_DATA_DIR) / "experiments";
constexpr double kDeg = std::numbers::pi / 180.0;

io::Experiment good(const std::string& name) { return io::read_experiment(kDir / "good" / name); }

/// The errors of a broken file (it must not read).
io::Diagnostics errors_of(const std::string& name) {
  try {
    io::read_experiment(kDir / "broken" / name);
  } catch (const io::ExperimentError& e) {
    io::Diagnostics d;
    for (const auto& x : e.diagnostics.items)
      if (x.severity == io::Severity::error) d.items.push_back(x);
    return d;
  }
  FAIL("broken/" << name << " was read without error");
  return {};
}

/// The one error whose file ends with `file`; checks it names line, item and expectation.
io::Diagnostic only_error(const io::Diagnostics& d, const std::string& file) {
  INFO(d.format());
  REQUIRE(d.error_count() == 1);
  const io::Diagnostic& e = d.items.front();
  CHECK(std::filesystem::path(e.file).filename() == file);
  CHECK_FALSE(e.expected.empty());
  return e;
}

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

}  // namespace

TEST_CASE("a drop experiment reads into SI with its deck", "[experiment]") {
  const io::Experiment e = good("drop.xml");
  CHECK(e.kind == "drop");
  CHECK(e.particle == "Pea");
  CHECK(e.surface == "PMMA");
  CHECK(e.deck.particle_type("Cracker") != nullptr);
  CHECK(e.deck_file.filename() == "deck.xml");
  CHECK(e.setup.at("drop_height") == Approx(0.05).epsilon(1e-15));
  CHECK(e.time_column == "t");
  REQUIRE(e.rows() == 40);
  const io::RecordingColumn* t = e.column("t");
  const io::RecordingColumn* z = e.column("z");
  REQUIRE(t);
  REQUIRE(z);
  CHECK(z->unit == "mm");
  CHECK(z->dimension == io::Dimension::length);
  CHECK(t->values[39] == Approx(0.078).epsilon(1e-12));
  // z = 54 mm - g t^2 / 2, written in mm with 4 decimals: m in SI, to the rounding of the file.
  for (std::size_t k = 0; k < e.rows(); ++k)
    CHECK(std::abs(z->values[k] - (0.054 - 0.5 * 9.81 * t->values[k] * t->values[k])) < 0.6e-7);
  CHECK_FALSE(e.noise.relative);
  CHECK(e.noise.value == Approx(2e-4).epsilon(1e-15));
  CHECK(e.noise.text == "0.2 mm");
  CHECK(e.column("x") == nullptr);
}

TEST_CASE("a drop-series reads quoted headers, heights in any length unit and a relative noise", "[experiment]") {
  const io::Experiment e = good("drop-series.xml");
  CHECK(e.time_column.empty());
  CHECK(e.setup.empty());
  REQUIRE(e.rows() == 5);  // the comment line is skipped
  CHECK(e.column("drop_height")->values[1] == Approx(0.1).epsilon(1e-15));    // 10 cm
  CHECK(e.column("rebound_height")->values[1] == Approx(0.0365).epsilon(1e-15));  // 36.5 mm
  CHECK(e.column("drop_height")->values[2] == e.column("drop_height")->values[1]);  // repeats kept
  CHECK(e.noise.relative);
  CHECK(e.noise.value == Approx(0.02).epsilon(1e-15));
}

TEST_CASE("a sliding recording with CRLF lines, ms and a missing frame", "[experiment]") {
  const io::Experiment e = good("sliding.xml");
  CHECK(e.setup.at("start_angle") == Approx(20 * kDeg).epsilon(1e-15));
  CHECK(e.setup.at("tilt_rate") == Approx(10 * kDeg).epsilon(1e-15));
  REQUIRE(e.rows() == 19);
  const auto& t = e.column("t")->values;
  CHECK(t[6] == Approx(0.024).epsilon(1e-15));
  CHECK(t[7] == Approx(0.032).epsilon(1e-15));  // the frame at 28 ms is missing: a gap, not an error
  CHECK(e.column("s")->values[18] == Approx(0.5 * 1.2 * 0.076 * 0.076).epsilon(1e-5));
}

TEST_CASE("a rolling recording with a named time column and an extra column", "[experiment]") {
  const io::Experiment e = good("rolling.xml");
  CHECK(e.time_column == "time");
  REQUIRE(e.columns.size() == 3);
  CHECK(e.columns[0].name == "time");
  CHECK(e.columns[1].name == "s");
  CHECK(e.columns[2].name == "x");  // file order
  CHECK(e.column("x")->dimension == io::Dimension::length);
  CHECK(e.column("x")->values[0] == Approx(-0.08).epsilon(1e-15));
  CHECK(e.setup.at("release_distance") == Approx(0.08).epsilon(1e-15));
}

TEST_CASE("a repose profile of a blend", "[experiment]") {
  const io::Experiment e = good("repose.xml");
  CHECK(e.particle.empty());
  CHECK(e.blend == "Pea:0.7,Cracker:0.3");
  REQUIRE(e.blend_components.size() == 2);
  CHECK(e.blend_components[1].type == "Cracker");
  CHECK(e.blend_components[1].fraction == Approx(0.3).epsilon(1e-15));
  CHECK(e.setup.at("mass") == Approx(0.2).epsilon(1e-15));
  CHECK(e.setup.count("blend") == 0);  // text, not a number
  CHECK(e.rows() == 21);
  CHECK(e.column("r")->values.front() == Approx(-0.05).epsilon(1e-15));
  // The funnel the lab used (demcal's extension of the spec: the repose rig's own set-up names).
  CHECK(e.setup.at("funnel_outlet_diameter") == Approx(0.03).epsilon(1e-15));
  CHECK(e.setup.at("settle_time") == Approx(0.4).epsilon(1e-15));
}

TEST_CASE("broken: a funnel of negative size", "[experiment]") {
  const auto e = only_error(errors_of("bad_funnel.xml"), "bad_funnel.xml");
  CHECK(e.line == 5);
  CHECK(e.element == "setup");
  CHECK(e.attribute == "funnel_outlet_diameter");
  CHECK(e.expected == "a value > 0");
}

TEST_CASE("kinds and time series", "[experiment]") {
  CHECK(io::experiment_kinds() ==
        std::vector<std::string>{"drop", "drop-series", "sliding", "rolling", "repose"});
  CHECK(io::is_time_series_kind("drop"));
  CHECK(io::is_time_series_kind("sliding"));
  CHECK_FALSE(io::is_time_series_kind("drop-series"));
  CHECK_FALSE(io::is_time_series_kind("repose"));
  CHECK_FALSE(io::is_time_series_kind("bounce"));
}

TEST_CASE("broken: a missing recording names the path tried", "[experiment]") {
  const auto e = only_error(errors_of("missing_recording.xml"), "missing_recording.xml");
  CHECK(e.line == 7);
  CHECK(e.element == "recording");
  CHECK(e.attribute == "file");
  CHECK(contains(e.found, "tried "));
  CHECK(contains(e.found, (kDir / "broken" / "no_such_recording.csv").lexically_normal().string()));
  CHECK(contains(e.expected, "existing CSV"));
}

TEST_CASE("broken: a length column in deg names both dimensions", "[experiment]") {
  const auto e = only_error(errors_of("wrong_unit_dimension.xml"), "wrong_unit_dimension.csv");
  CHECK(e.line == 1);
  CHECK(e.element == "header");
  CHECK(e.attribute == "z");
  CHECK(contains(e.found, "'deg' is an angle"));
  CHECK(contains(e.expected, "a length (m, cm, mm, um"));
  CHECK(contains(e.expected, "for the drop column 'z'"));
  CHECK(contains(e.format(), "wrong_unit_dimension.csv:1: header@z: found"));
}

TEST_CASE("broken: an unknown particle type lists the deck's", "[experiment]") {
  const auto e = only_error(errors_of("unknown_particle.xml"), "unknown_particle.xml");
  CHECK(e.line == 4);
  CHECK(e.element == "test");
  CHECK(e.attribute == "particle");
  CHECK(e.found == "'Peanut'");
  CHECK(contains(e.expected, "a particle type of the deck deck.xml (Pea, Cracker)"));
}

TEST_CASE("broken: an unknown surface lists the deck's materials", "[experiment]") {
  const auto e = only_error(errors_of("unknown_surface.xml"), "unknown_surface.xml");
  CHECK(e.line == 4);
  CHECK(e.attribute == "surface");
  CHECK(contains(e.expected, "(Pea, Cracker, PMMA)"));
}

TEST_CASE("broken: too few frames", "[experiment]") {
  const auto e = only_error(errors_of("too_few_frames.xml"), "too_few_frames.csv");
  CHECK(e.line == 1);
  CHECK(e.found == "5 frames");
  CHECK(contains(e.expected, "at least 10 frames"));
}

TEST_CASE("broken: time going back names the row", "[experiment]") {
  const auto e = only_error(errors_of("non_monotonic_time.xml"), "non_monotonic_time.csv");
  CHECK(e.line == 15);
  CHECK(e.element == "row");
  CHECK(e.attribute == "t");
  CHECK(e.found == "0.024 s");
  CHECK(contains(e.expected, "after the previous row's 0.026 s (line 14)"));
}

TEST_CASE("broken: an unknown kind lists the kinds", "[experiment]") {
  const auto e = only_error(errors_of("unknown_kind.xml"), "unknown_kind.xml");
  CHECK(e.line == 4);
  CHECK(e.attribute == "kind");
  CHECK(e.found == "'bounce'");
  CHECK(e.expected == "one of drop, drop-series, sliding, rolling, repose");
}

TEST_CASE("broken: a missing column names the kind's columns", "[experiment]") {
  const auto e = only_error(errors_of("missing_column.xml"), "missing_column.csv");
  CHECK(e.line == 1);
  CHECK(e.element == "header");
  CHECK(e.attribute == "z");
  CHECK(e.found == "no column 'z'");
  CHECK(contains(e.expected, "drop recording: t [time], z [length], x [length] (optional)"));
}

TEST_CASE("broken: a noise of the wrong dimension", "[experiment]") {
  const auto e = only_error(errors_of("bad_noise.xml"), "bad_noise.xml");
  CHECK(e.line == 8);
  CHECK(e.element == "noise");
  CHECK(e.attribute == "position");
  CHECK(e.found == "'0.2 kg'");
  CHECK(contains(e.expected, "a length (m, cm, mm, um"));
  CHECK(contains(e.expected, "or a percentage"));
}

TEST_CASE("broken: a set-up name the kind does not have", "[experiment]") {
  const auto e = only_error(errors_of("bad_setup_name.xml"), "bad_setup_name.xml");
  CHECK(e.line == 5);
  CHECK(e.element == "setup");
  CHECK(e.attribute == "drop_hieght");
  CHECK(e.expected == "one of drop_height");
}

TEST_CASE("broken: a value that is not a finite number names row and column", "[experiment]") {
  const auto e = only_error(errors_of("non_finite_value.xml"), "non_finite_value.csv");
  CHECK(e.line == 10);
  CHECK(e.element == "row");
  CHECK(e.attribute == "z");
  CHECK(e.found == "'nan'");
  CHECK(e.expected == "a finite number in mm");
}

TEST_CASE("broken: a missing deck names the path tried", "[experiment]") {
  const auto e = only_error(errors_of("missing_deck.xml"), "missing_deck.xml");
  CHECK(e.line == 3);
  CHECK(e.element == "deck");
  CHECK(contains(e.found, (kDir / "broken" / "no_such_deck.xml").lexically_normal().string()));
}

TEST_CASE("broken: a drop-series of two trials", "[experiment]") {
  const auto e = only_error(errors_of("too_few_trials.xml"), "too_few_trials.csv");
  CHECK(e.found == "2 trials");
  CHECK(contains(e.expected, "at least 3 rows"));
}

TEST_CASE("broken: blend fractions that do not sum to 1", "[experiment]") {
  const auto e = only_error(errors_of("bad_blend.xml"), "bad_blend.xml");
  CHECK(e.line == 5);
  CHECK(e.attribute == "blend");
  CHECK(e.found == "mass fractions summing to 0.9");
}

TEST_CASE("broken: a recording with a header and no data", "[experiment]") {
  const auto e = only_error(errors_of("no_rows.xml"), "no_rows.csv");
  CHECK(e.line == 1);
  CHECK(e.found == "a header without data rows");
  CHECK(contains(e.expected, "one row of values"));
}

TEST_CASE("a missing experiment file", "[experiment]") {
  // A missing experiment file is one error naming it.
  try {
    io::read_experiment(kDir / "broken" / "no_such_experiment.xml");
    FAIL("read a missing file");
  } catch (const io::ExperimentError& e) {
    REQUIRE(e.diagnostics.error_count() == 1);
    CHECK(contains(e.diagnostics.items[0].found, "no_such_experiment.xml"));
  }
  // An ExperimentError is an InputError (the demcal command's exit code 2).
  CHECK_THROWS_AS(io::read_experiment(kDir / "broken" / "unknown_kind.xml"), io::InputError);
}

TEST_CASE("every error of a file is reported at once", "[experiment]") {
  // An unknown particle type, a misspelt set-up name and a noise of the wrong dimension.
  const io::Diagnostics d = errors_of("several_errors.xml");
  INFO(d.format());
  REQUIRE(d.error_count() == 3);
  CHECK(d.items[0].attribute == "drop_hieght");
  CHECK(d.items[1].attribute == "particle");
  CHECK(d.items[2].element == "noise");
}

TEST_CASE("the diagnosis samples read, with the series the generator wrote", "[experiment]") {
  // samples/diagnosis (tools/recording_generator): every case reads against the sample deck.
  const std::filesystem::path dir = std::filesystem::path(DEMCAL_SOURCE_DIR) / "samples" / "diagnosis";
  int cases = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    const auto file = entry.path() / "experiment.xml";
    if (!std::filesystem::exists(file)) continue;
    INFO(file.string());
    const io::Experiment e = io::read_experiment(file);
    ++cases;
    CHECK(e.warnings.items.empty());
    if (e.kind == "drop-series") {
      CHECK(e.rows() >= io::kMinDropSeriesRows);
      CHECK(e.rows() <= 12);  // the diagnosis simulates each trial at every evaluation
      continue;
    }
    if (e.kind == "repose") {
      // A side profile every 1 mm across the pile and the plate beside it, a few points lost, and
      // the funnel the lab used.
      const auto& r = e.column("r")->values;
      CHECK(e.rows() >= 90);
      CHECK(r.front() < -0.04);
      CHECK(r.back() > 0.04);
      CHECK(std::is_sorted(r.begin(), r.end()));
      CHECK(e.setup.at("funnel_outlet_diameter") == Approx(0.025));
      CHECK(e.setup.at("mass") == Approx(0.008));
      continue;
    }
    REQUIRE(io::is_time_series_kind(e.kind));
    const auto& t = e.column("t")->values;
    CHECK(t.front() == 0.0);
    CHECK(e.rows() >= 100);
    // Frames at a camera rate: every interval a multiple of the smallest (a dropped frame doubles one).
    double dt = INFINITY;
    for (std::size_t i = 1; i < t.size(); ++i) dt = std::min(dt, t[i] - t[i - 1]);
    for (std::size_t i = 1; i < t.size(); ++i) {
      const double k = (t[i] - t[i - 1]) / dt;
      CHECK(std::abs(k - std::round(k)) < 1e-6);
    }
  }
  CHECK(cases >= 8);
}

TEST_CASE("the example of docs/experiment-format.md is the air-drag sample, and reads", "[experiment]") {
  const auto text = [](const std::filesystem::path& p) { return io::read_file(p.string()); };
  const std::filesystem::path src(DEMCAL_SOURCE_DIR);
  const std::string doc = text(src / "docs" / "experiment-format.md");
  const auto begin = doc.find("```xml\n");
  REQUIRE(begin != std::string::npos);
  const auto end = doc.find("```", begin + 7);
  const std::string example = doc.substr(begin + 7, end - begin - 7);
  // The sample without its "made by" comment line.
  const std::filesystem::path file = src / "samples" / "diagnosis" / "air-drag" / "experiment.xml";
  std::string sample = text(file);
  const auto c0 = sample.find("<!--"), c1 = sample.find("-->\n");
  REQUIRE(c0 != std::string::npos);
  REQUIRE(c1 != std::string::npos);
  sample.erase(c0, c1 + 4 - c0);
  CHECK(example == sample);
  const io::Experiment e = io::read_experiment(file);
  CHECK(e.kind == "drop");
  CHECK(e.particle == "Puff");
  CHECK(e.setup.at("drop_height") == Approx(0.5));
  CHECK(e.noise.value == Approx(2e-4));
}
