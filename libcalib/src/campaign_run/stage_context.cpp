// The stage context's helpers (stage_context.hpp).
#include "stage_context.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include <fmt/format.h>

#include "demcal/calib/param_path.hpp"

namespace demcal::calib::campaign_run {

io::Deck StageContext::stage_deck(const CampaignStage& s) const {
  io::Deck d = deck;
  for (const ParameterSetting& p : s.settings) set_parameter(d, p.path, p.value.value);
  return d;
}

TestOptions StageContext::options(const CampaignStage& s) const {
  TestOptions o = test;
  o.repeats = s.repeats;
  o.seed = s.seed;
  o.engine = s.engine;  // every method runs its tests through here: one place for the engine
  o.mpi_ranks = s.mpi_ranks;
  return o;
}

const io::LabMeasurement& StageContext::lab_of(const MeasurementRef& ref) const {
  const io::LabMeasurement* m = find_lab_measurement(lab, ref);
  if (!m) throw std::runtime_error(fmt::format("{}: no single lab measurement matches {}", campaign.file, ref.text()));
  return *m;
}

const StageOutcome* StageContext::outcome(const std::string& name) const {
  for (const StageOutcome& o : done)
    if (o.stage && o.stage->name == name) return &o;
  return nullptr;
}

double relative_error(const Measurement& m, const io::LabMeasurement& lab) {
  if (m.repeats_ok == 0) return std::numeric_limits<double>::infinity();
  return std::abs(m.value - lab.value) / std::abs(lab.value);
}

double display(const Measurement& m, double si) { return si / io::display_factor(m.display_unit, m.dimension); }

void set_result(StageContext& c, StageOutcome& out, const std::string& path, double value) {
  if (!out.before.count(path)) out.before[path] = get_parameter(c.deck, path);
  set_parameter(c.deck, path, value);  // throws naming the valid range when the value is outside it
  out.set[path] = value;
}

}  // namespace demcal::calib::campaign_run
