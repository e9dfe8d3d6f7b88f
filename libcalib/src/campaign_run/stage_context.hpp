// What every stage of a running campaign sees: the campaign, the lab data, the working deck, the
// test options (store, jobs, progress) and the outcomes of the stages before it. Internal to
// run_campaign; each method is one function in its own file.
#pragma once

#include <string>
#include <vector>

#include "demcal/calib/campaign.hpp"

namespace demcal::calib::campaign_run {

struct StageContext {
  const CampaignFile& campaign;
  const io::LabData& lab;
  io::Deck& deck;                         ///< the working deck: what earlier stages found
  TestOptions test;                       ///< jobs, progress, store; repeats and seed per stage
  const std::vector<StageOutcome>& done;  ///< earlier stages, in order

  /// The working deck with this stage's <set> values (for its runs only).
  io::Deck stage_deck(const CampaignStage& s) const;
  /// Options with the stage's repeats, seed, engine and MPI ranks (the LIGGGHTS executable is the
  /// campaign's, in `test`).
  TestOptions options(const CampaignStage& s) const;
  /// The lab measurement a reference selects (the campaign was validated: exactly one).
  const io::LabMeasurement& lab_of(const MeasurementRef& ref) const;
  /// The earlier outcome of stage `name`, or nullptr.
  const StageOutcome* outcome(const std::string& name) const;
};

/// |simulated - lab| / |lab| of a measurement (infinity when no repeat succeeded).
double relative_error(const Measurement& m, const io::LabMeasurement& lab);
/// The value in the test's display unit (deg, mm).
double display(const Measurement& m, double si);

/// Whether the parameter refuses values just past `end` on the side of `beyond`: then `end` is
/// its own bound (a surface energy of 0, a restitution of 1), not merely a sweep's last value.
bool is_bound(const io::Deck& deck, const std::string& path, double end, double beyond);

/// Set `path` to `value` in the working deck and record before/after in the outcome.
void set_result(StageContext& c, StageOutcome& out, const std::string& path, double value);

void run_sweep_stage(StageContext& c, StageOutcome& out);        // sweep
void run_solve_stage(StageContext& c, StageOutcome& out);        // solve
void run_pick_closer_stage(StageContext& c, StageOutcome& out);  // pick-closer
void run_compromise_stage(StageContext& c, StageOutcome& out);   // compromise
void run_ascent_stage(StageContext& c, StageOutcome& out);       // steepest-ascent
void run_design_stage(StageContext& c, StageOutcome& out);       // box-behnken, ccd
void run_optimize_stage(StageContext& c, StageOutcome& out);     // optimize
void run_validate_stage(StageContext& c, StageOutcome& out);     // validate

/// Marks each failed stage that later stages superseded (StageOutcome::superseded_by) and counts
/// them (CampaignResult::superseded_stages), over the stages run so far.
void mark_superseded(CampaignResult& result);

}  // namespace demcal::calib::campaign_run
