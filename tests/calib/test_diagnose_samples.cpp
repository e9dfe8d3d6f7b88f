// The diagnosis on every sample experiment (samples/diagnosis/, made by tools/recording_generator
// with other functional forms of the physics): a case named after an effect (a pile's: "pile-"
// and the effect) must be diagnosed with that effect, its RMS falling at least threefold or to the
// noise (1.5 sigma; a pile's noise includes one pile's scatter about the simulated mean), with the
// held-out check improving too; a "-null" case must be "consistent". The written deck must run.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "demcal/calib/diagnose.hpp"
#include "demcal/calib/virtual_test.hpp"
#include "demcal/io/experiment.hpp"

using namespace demcal;

namespace {

std::vector<std::filesystem::path> sample_experiments() {
  std::vector<std::filesystem::path> out;
  const std::filesystem::path root = std::filesystem::path(DEMCAL_SOURCE_DIR) / "samples" / "diagnosis";
  for (const auto& e : std::filesystem::directory_iterator(root))
    if (e.is_directory() && std::filesystem::exists(e.path() / "experiment.xml")) out.push_back(e.path() / "experiment.xml");
  std::sort(out.begin(), out.end());  // a fixed order
  return out;
}

}  // namespace

TEST_CASE("diagnosis of the samples: every hidden effect named, every null consistent", "[diagnose][samples]") {
  const auto files = sample_experiments();
  REQUIRE(files.size() >= 8);
  int nulls = 0;
  for (const auto& file : files) {
    const std::string name = file.parent_path().filename().string();
    const bool null_case = name.size() > 5 && name.ends_with("-null");
    INFO("sample " << name);
    const io::Experiment ex = io::read_experiment(file);
    calib::DiagnoseOptions o;
    o.jobs = 2;
    const calib::Diagnosis d = calib::diagnose(ex, o);
    INFO(d.text());
    if (null_case) {
      ++nulls;
      CHECK(d.verdict == "consistent");
      CHECK(d.effect == "none");
      continue;
    }
    CHECK(d.verdict == "missing-physics");
    CHECK(d.effect == (name.starts_with("pile-") ? name.substr(5) : name));
    const double noise = std::hypot(d.noise, std::sqrt(1.0 + 1.0 / o.pile_repeats) * d.pile_scatter);
    CHECK((d.rms_extended <= d.rms_base / 3.0 || d.rms_extended <= 1.5 * noise));
    CHECK(d.aic_extended < d.aic_base);
    if (d.held_out.done) CHECK(d.held_out.rms_extended < d.held_out.rms_base);
    // The deck with the effect runs in the virtual test of the same kind.
    calib::TestSpec spec;
    spec.kind = ex.kind == "drop-series" ? "drop" : ex.kind;
    spec.particle = ex.particle;
    spec.surface = ex.surface;
    if (ex.kind == "repose") {
      spec.setup = ex.setup;  // the recorded funnel and mass
      // As the diagnosis ran it: the sauced lentils leave the 25 mm outlet as a plug, most of it
      // riding up in the funnel, which by default would be a failed repeat.
      spec.setup["plug_fraction"] = 1.0;
    }
    calib::TestOptions to;
    to.repeats = 1;
    const calib::Measurement m = calib::run_virtual_test(d.deck, spec, to);
    CHECK(m.repeats_failed == 0);
    CHECK(m.repeats_ok == 1);
  }
  CHECK(nulls >= 2);
}
