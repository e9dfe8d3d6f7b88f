// mark_superseded (stage_context.hpp): a failed stage is superseded when later stages calibrated
// every parameter it would have from the test it used (a first-pass sweep whose line read a
// negative rolling friction, solved by the second pass on the same roll). Then the calibrated
// deck holds a value for each of them that matches that test, and the failure is a step of the
// procedure, not a gap in its result.
#include <algorithm>
#include <string>
#include <tuple>
#include <vector>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "demcal/calib/param_path.hpp"
#include "stage_context.hpp"

namespace demcal::calib::campaign_run {

namespace {

/// The parameters a stage calibrates: a sweep's, solve's or pick-closer's parameter, a design's
/// factors, an optimize stage's surface's factors.
std::vector<std::string> calibrated_paths(const CampaignFile& campaign, const CampaignStage& s) {
  std::vector<std::string> paths;
  if (s.parameter) paths.push_back(s.parameter->path);
  const CampaignStage* design = s.method == StageMethod::optimize ? campaign.stage(s.surface_stage) : &s;
  if (design)
    for (const StageFactor& f : design->factors) paths.push_back(f.path);
  return paths;
}

/// The tests a stage calibrates from: its measurements; a way-of solve's are its pick-closer's,
/// an optimize stage's its surface's.
std::vector<MeasurementRef> calibrating_tests(const CampaignFile& campaign, const CampaignStage& s) {
  const CampaignStage* from = &s;
  if (!s.way_of.empty()) from = campaign.stage(s.way_of);
  if (s.method == StageMethod::optimize) from = campaign.stage(s.surface_stage);
  return from ? from->measurements : std::vector<MeasurementRef>{};
}

bool same_test(const MeasurementRef& a, const MeasurementRef& b) {
  return std::tie(a.kind, a.particle, a.blend, a.surface, a.funnel) ==
         std::tie(b.kind, b.particle, b.blend, b.surface, b.funnel);
}

/// A path written either way round (a pair's order is free) as one key.
std::string path_key(const std::string& text) {
  try {
    ParameterPath p = parse_parameter_path(text);
    if (p.b < p.a) std::swap(p.a, p.b);
    return fmt::format("{}|{}|{}|{}|{}|{}", static_cast<int>(p.kind), p.a, p.b, p.model, p.chain, p.field);
  } catch (const ParameterPathError&) {
    return text;
  }
}

bool sets(const StageOutcome& o, const std::string& key) {
  return std::any_of(o.set.begin(), o.set.end(), [&](const auto& kv) { return path_key(kv.first) == key; });
}

}  // namespace

void mark_superseded(CampaignResult& result) {
  result.superseded_stages = 0;
  const CampaignFile& campaign = result.campaign;
  for (std::size_t i = 0; i < result.stages.size(); ++i) {
    StageOutcome& failed = result.stages[i];
    failed.superseded_by.clear();
    // A stage whose every repeat failed (an engine that crashes, a rig that cannot run) is a
    // problem a later stage's value does not answer: it is never superseded.
    if (failed.ok || failed.simulations <= failed.failed_simulations) continue;
    const std::vector<std::string> paths = calibrated_paths(campaign, *failed.stage);
    const std::vector<MeasurementRef> tests = calibrating_tests(campaign, *failed.stage);
    auto shares_test = [&](const StageOutcome& o) {
      for (const MeasurementRef& t : calibrating_tests(campaign, *o.stage))
        if (std::any_of(tests.begin(), tests.end(), [&](const MeasurementRef& u) { return same_test(t, u); }))
          return true;
      return false;
    };
    std::vector<std::string> by;
    bool all = !paths.empty();
    for (const std::string& path : paths) {
      const std::string key = path_key(path);
      const auto later = std::find_if(result.stages.begin() + static_cast<std::ptrdiff_t>(i) + 1, result.stages.end(),
                                      [&](const StageOutcome& o) { return o.ok && sets(o, key) && shares_test(o); });
      if (later == result.stages.end()) {
        all = false;
        break;
      }
      if (std::find(by.begin(), by.end(), later->stage->name) == by.end()) by.push_back(later->stage->name);
    }
    if (!all) continue;
    failed.superseded_by = fmt::format("{}", fmt::join(by, ", "));
    ++result.superseded_stages;
  }
}

}  // namespace demcal::calib::campaign_run
