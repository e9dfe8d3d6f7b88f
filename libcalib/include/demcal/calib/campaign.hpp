// The calibration campaign: every stage of a campaign file run in order, each on the deck the
// earlier stages left, with every simulation kept on disk so that a killed run resumes.
//
//   CampaignLoadResult in = load_campaign("samples/kung-pao/campaign.xml");
//   if (!in.campaign) { std::cerr << in.diagnostics.format(); return 2; }
//   CampaignOptions o;
//   o.output_dir = "out";
//   o.preset = "quick";                       // a first look; "" = the full campaign
//   CampaignResult r = run_campaign(*in.campaign, *in.deck, *in.lab, o);
//   // out/calibrated-deck.xml, out/results.json, out/report.html, out/plots/*.svg,
//   // out/simulations/ (one file per finished simulation: the resume store)
//
// Resume: a simulation is a pure function of (deck, test, seed, engine and its MPI ranks), stored
// under a key of exactly those (repeat_cache.hpp). Running the same campaign again into the same
// folder finds every finished simulation and simulates only the rest, so a run killed at any
// moment and started again ends with the same results as an uninterrupted run. A simulation that
// fails (unstable, nothing to measure, a LIGGGHTS error) is recorded with its reason; a stage that
// cannot reach a result (no bracket, no fit) is recorded as failed, the parameters it would have
// set keep their values and the campaign goes on. A stage runs on the bundled engine or, with
// engine="liggghts", on LIGGGHTS (docs/campaign-format.md, "Engines").
#pragma once

#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "demcal/calib/campaign_file.hpp"
#include "demcal/calib/compromise.hpp"
#include "demcal/calib/doe.hpp"
#include "demcal/calib/rsm.hpp"
#include "demcal/calib/solve.hpp"
#include "demcal/calib/surface_optimize.hpp"
#include "demcal/calib/sweep.hpp"
#include "demcal/calib/virtual_test.hpp"

namespace demcal::calib {

/// Where a campaign is in its work, for a progress display.
struct CampaignProgress {
  int stage = 0;           ///< 0-based index of the running stage
  int stages = 0;          ///< number of stages
  std::string stage_name;
  JobProgress jobs;        ///< the running batch of simulations of that stage
};

struct StageOutcome;

struct CampaignOptions {
  /// Folder of the outputs (created when missing). Required.
  std::string output_dir;
  /// Preset of the campaign file to run (apply_preset), e.g. "quick"; empty = as written.
  std::string preset;
  /// Simulations at once (0 = all cores). Results do not depend on it.
  int jobs = 0;
  /// Continue a run whose folder already holds simulations. Without it, a folder with earlier
  /// simulations is refused (so that two campaigns are not mixed by mistake); with it or without,
  /// so is a folder whose results.json is of a campaign of another name.
  bool resume = false;
  /// Output folders of earlier runs whose finished simulations (FOLDER/simulations) answer too,
  /// read only, after this run's own store (DirectoryRepeatCache::add_fallback): a check of a
  /// calibrated deck (a preset of validation stages on a run's calibrated-deck.xml) simulates only
  /// what its run did not. What is found there is copied into this run's store. A folder without
  /// simulations/ is refused (std::invalid_argument) before anything is written.
  std::vector<std::string> reuse;
  /// Write report.html (self-contained) next to results.json.
  bool write_report = true;
  /// While the campaign runs, report.html (and the finished stages' plots) is rewritten as a stage
  /// ends once this many seconds have passed since the last rewrite, and at least ten times as
  /// long as that rewrite took (so a large report costs at most a tenth of the run); it is always
  /// written at the end. A run of hours can be looked at before it finishes. 0 = after every stage.
  double report_interval = 60.0;
  /// DIR/runs.json (every run into the folder with its wall time, CampaignResult::runs) is
  /// rewritten this often, s, from a thread of its own, and as each stage ends: a killed run
  /// counts its time up to at most this long before the kill.
  double runs_interval = 30.0;
  /// The LIGGGHTS executable of the stages with engine="liggghts": a path, or a name looked up on
  /// PATH ("" = "liggghts"); TestOptions::liggghts_command. Unused when no stage runs on LIGGGHTS.
  std::string liggghts_command;
  /// Reports of the running stage's simulations, for a progress display (never concurrently).
  std::function<void(const CampaignProgress&)> progress;
  /// Called as each stage ends (done or failed), with its outcome, its 0-based index and the
  /// number of stages: a log of a run of hours shows what each stage found as it is found
  /// (StageOutcome::summary()), not only at the end.
  std::function<void(const StageOutcome&, int stage, int stages)> stage_finished;
  bool IsValid(std::string* error) const;
};

/// One lab measurement against its simulation with the final deck (validate stages) or at a
/// stage's result.
struct ComparisonRow {
  std::string stage;         ///< the stage that simulated it
  MeasurementRef ref;
  /// Points into CampaignResult::lab (the result's own copy of the lab data): valid while the
  /// result it came with lives; a copied CampaignResult points its rows into its own copy.
  const io::LabMeasurement* lab = nullptr;
  Measurement simulated;
  double relative_error = 0.0;  ///< |simulated - lab| / |lab|
  std::optional<double> tolerance;  ///< SI absolute, resolved; nullopt = report only
  /// |simulated mean - lab| <= tolerance (with at least one repeat measured).
  bool within_tolerance = true;
  /// The half-width of the simulated mean's 95 % interval, 1.96 standard errors (SI; 0 with one
  /// repeat or a rig that repeats itself exactly).
  double uncertainty = 0.0;
  /// What the comparison shows, given how well the repeats pin the mean down:
  ///  - pass / fail: the mean is known to within the tolerance (uncertainty <= tolerance), and it
  ///    lies inside or outside it;
  ///  - fail also when the mean misses by more than tolerance + uncertainty (however noisy);
  ///  - undecided: the mean is known only to +- uncertainty, wider than the tolerance, and the
  ///    interval reaches the tolerance band: more repeats would decide it.
  enum class Verdict { report_only, pass, fail, undecided };
  Verdict verdict = Verdict::report_only;
  /// "pass", "fail", "undecided" or "report only" (results.json).
  const char* verdict_name() const;
  /// The verdict for a reader, in the measurement's display unit: "pass", "FAIL", "report only" or
  /// "undecided: mean known to +- 3.92 deg, tolerance 0.5 deg (about 123 repeats would know it to
  /// the tolerance)"; a row in the way a pick-closer did not keep adds "; the way not kept
  /// (STAGE kept MEASUREMENT)", and a fail whose parameter another test set adds "; PATH was set
  /// by STAGE from MEASUREMENT" (at its bound: "; PATH is at its bound 0, set by STAGE"). The
  /// report's table and the console summary both print it.
  std::string verdict_text() const;
  /// A cross pair's measurement in the way a pick-closer stage did not keep (validate): that
  /// stage's name and the measurement it kept; empty otherwise. One coefficient serves both ways,
  /// so this way's lab value need not be reproduced (the paper's Tables 2-3 show the same).
  std::string way_not_kept_by, way_kept;
  /// A failed row's pair parameter that this test reads most directly (a slide's static friction,
  /// a roll's rolling friction, a rebound's restitution), when the last stage to set it did so
  /// from another test (set_from, that measurement: the two tests ask different values of one
  /// parameter), or from this one but at the parameter's own bound (set_from empty, at_bound: the
  /// parameter cannot come closer). The path and that stage's name; empty otherwise.
  std::string set_path, set_by, set_from;
  bool at_bound = false;
  double set_value = 0.0;  ///< SI, what that stage set
  /// Undecided: the repeats that would know the mean to the tolerance, n (uncertainty /
  /// tolerance)^2 rounded up (the spread taken as measured); 0 otherwise.
  int repeats_for_tolerance() const;
};

/// The verdict of a comparison (ComparisonRow::Verdict): `miss` = |simulated mean - lab| (NaN when
/// nothing was measured: fail), `uncertainty` = the mean's 95 % half-width, all in one unit.
ComparisonRow::Verdict judge_comparison(double miss, double uncertainty, double tolerance);

/// One run of a steepest-ascent path or of a design.
struct DesignRun {
  Eigen::VectorXd actual;    ///< factor values, SI
  Measurement simulated;
  double response = 0.0;     ///< relative error, or the reading in display units (Response::value)
  bool ok = false;           ///< false when every repeat failed (left out of the surface)
};

/// Whether the lab value (SI) lies within the mean's 95 % half-width (Measurement::half_width_95;
/// one repeat agrees only when it reads the lab value exactly).
bool agrees_with_lab(const Measurement& m, double lab);

/// The candidate an optimize stage keeps (OptimumKeep): `confirmations` in the surface's rank
/// order, best first; `lab` the lab value (SI). nullopt when no confirmation measured anything.
std::optional<std::size_t> choose_optimum_candidate(const std::vector<DesignRun>& confirmations, double lab,
                                                    OptimumKeep rule);

/// The outcome of one stage. Which optional parts are set depends on the method.
struct StageOutcome {
  /// Points into CampaignResult::campaign (after the preset): valid while the result it came with
  /// lives; a copied CampaignResult points its outcomes into its own campaign.
  const CampaignStage* stage = nullptr;
  bool ok = false;
  std::string message;                     ///< what was found, or why the stage failed
  /// Parameters the stage set in the working deck: path -> SI value (before -> after in `before`).
  std::map<std::string, double> set, before;
  std::vector<SweepResult> sweeps;         ///< sweep: one; pick-closer, compromise: one per measurement
  std::optional<Compromise> compromise;    ///< compromise: the value kept and each test's miss at it
  std::optional<int> chosen;               ///< pick-closer: index of the kept alternative
  std::vector<double> closer_errors;       ///< pick-closer: the rule's relative error per alternative
  std::optional<SolveResult> solve;
  std::optional<Design> design;            ///< steepest-ascent (the path), box-behnken, ccd
  std::vector<DesignRun> runs;             ///< of `design`, in run order
  std::optional<int> best_run;             ///< steepest ascent: the step kept; optimize: the kept candidate
  std::optional<RsmFit> surface;           ///< box-behnken, ccd
  std::optional<SurfaceOptimum> optimum;   ///< optimize: the ranked candidates
  std::vector<DesignRun> confirmations;    ///< optimize: each candidate simulated
  std::vector<ComparisonRow> comparisons;  ///< validate (and the stage's own check where useful)
  int simulations = 0;                     ///< repeats simulated or found in the store
  int reused = 0;                          ///< of `simulations`, those found in the store
  /// Repeats of `simulations` that failed (unstable, nothing to measure, the engine's error), and
  /// each distinct reason with how many repeats gave it, in order of first occurrence.
  int failed_simulations = 0;
  std::vector<std::pair<std::string, int>> failure_reasons;
  double wall_time = 0.0;                  ///< s
  /// s: what the simulations this stage was the first of the run to need cost, each on one core
  /// (a LIGGGHTS repeat on N ranks counts N times its run time), summed; a repeat found in the
  /// store counts what it cost when it ran. A repeat an earlier stage of the run already used
  /// is not counted again, so the stages add up to the campaign's cost: on a run that found
  /// nothing in the store about `jobs` times its wall time, on a resumed one what the run costs
  /// uninterrupted.
  double simulation_seconds = 0.0;
  /// A failed stage whose every parameter later stages calibrated from the same test (its next
  /// pass, a solve of the same coefficient on the same roll): those stages' names, ", "-joined;
  /// empty otherwise, and for a stage whose every repeat failed. The calibrated deck holds a value
  /// for each that matches this stage's test, so `demcal calibrate` does not exit 1 for it; the
  /// stages in between ran on the value the deck had before.
  std::string superseded_by;

  /// Counts one failed repeat under its reason (trailing white space dropped: an engine's log line
  /// may end in a newline). Reasons that differ only in their numbers are one reason, written
  /// with N for each number once two such texts met: the 41 plugs of a chicken pile sweep, each
  /// of other pieces at another time, are one line, not 41.
  void add_failure(const std::string& reason);
  /// The first `shown` failure reasons with their counts on one line ("no rebound (x2); ..."),
  /// "" when no repeat failed.
  std::string failures_text(std::size_t shown = 3) const;
  /// A few lines for a log: "sf-chicken-pmma: ok, MESSAGE (90 simulations, 0 from the store,
  /// 12.3 s)", then one line per parameter set ("  PATH 0.308 -> 0.3308") and per failure reason.
  std::string summary() const;
};

/// How summaries and the report name a stage's engine: "bundled", "LIGGGHTS",
/// "LIGGGHTS, 2 MPI ranks".
std::string stage_engine_text(const CampaignStage& s);

/// How summaries and the report write a length of time: "42.0 s", "12.5 min" or "3.91 h".
std::string duration_text(double seconds);
/// A simulation time (StageOutcome::simulation_seconds): duration_text, then " on one core".
std::string simulation_time_text(double seconds);

/// One run of a campaign into its output folder (DIR/runs.json): a campaign run in parts lists
/// each part.
struct CampaignRun {
  std::string started;     ///< UTC, ISO 8601 ("2026-12-25T02:00:00Z")
  double wall_time = 0.0;  ///< s; of a killed run, up to the last rewrite of runs.json (CampaignOptions::runs_interval)
  int jobs = 0;            ///< CampaignOptions::jobs as given (0 = all cores)
  std::string preset;      ///< "" = the whole campaign
  bool finished = false;   ///< false: killed, stopped by an error, or still running
};

struct CampaignResult {
  CampaignFile campaign;            ///< as run (preset applied)
  /// The lab data run_campaign was given, copied: the comparison rows point into it, so the result
  /// stays whole after the caller's LabData is gone.
  io::LabData lab;
  io::Deck initial_deck, final_deck;
  std::vector<StageOutcome> stages;
  int simulations = 0;              ///< over all stages
  int reused = 0;                   ///< simulations found in the store (not simulated again)
  /// Of those, found in a CampaignOptions::reuse folder but not copied into this run's store
  /// (DirectoryRepeatCache::failed_copies): a run without that folder simulates them again.
  int uncopied = 0;
  std::string uncopied_reason;      ///< what the first of them failed on
  int failed_stages = 0;
  int superseded_stages = 0;        ///< of failed_stages, those a later stage superseded (superseded_by)
  double wall_time = 0.0;           ///< s, of this run
  double simulation_seconds = 0.0;  ///< s, over all stages (StageOutcome::simulation_seconds)
  /// Every run into the output folder, this one last: a resumed campaign's earlier parts (from
  /// DIR/runs.json, when resumed), so that what the whole took is known.
  std::vector<CampaignRun> runs;
  std::string runs_error;           ///< why runs.json could not be written ("" = it was)
  /// The sum of the runs' wall times, s.
  double wall_time_all_runs() const;
  std::string output_dir;
  /// The LIGGGHTS executable the liggghts stages ran (resolved path); empty when none did.
  std::string liggghts_executable;

  CampaignResult() = default;
  /// A copy points its outcomes' `stage` and its rows' `lab` into its own campaign and lab data.
  CampaignResult(const CampaignResult& other);
  CampaignResult& operator=(const CampaignResult& other);
  CampaignResult(CampaignResult&&) noexcept = default;  // vectors move their storage: pointers hold
  CampaignResult& operator=(CampaignResult&&) noexcept = default;

  /// Every parameter that changed: path -> (initial, final), SI.
  std::map<std::string, std::pair<double, double>> changes() const;
  /// The summary a terminal shows at the end: stages with status, changed parameters, validation.
  std::string text() const;
  /// results.json: every simulation, fit, design, ANOVA, optimum and comparison.
  std::string json() const;
};

/// Run every stage of the campaign (preset applied) and write the outputs of CampaignOptions.
/// Throws std::invalid_argument for bad options, an unknown preset, a folder that holds earlier
/// simulations while resume is false, a folder another run is writing into (it holds
/// DIR/.demcal.lock; the message names its pid), a folder that cannot be created or written (a
/// file in the way: the message names the folder and what is in the way), a folder whose
/// results.json names another campaign (resume or not; another deck or preset of the same campaign
/// is the same campaign), or a stage on LIGGGHTS (engine="liggghts") when the
/// executable (or, for mpi > 1, mpirun) is not found: refused before anything runs or is written,
/// naming the stage and the package to install, rather than failing that stage hours in. A LIGGGHTS
/// run that fails (its exit status, no dump, an unusable trajectory) is a failed repeat like a
/// bundled one: kept in the store with its reason and counted in StageOutcome::failure_reasons;
/// a LIGGGHTS the shell cannot run (exit code 126, 127) keeps nothing and stops the campaign at
/// that stage: LiggghtsNotRunnable (an std::invalid_argument) naming the stage and the executable.
/// std::runtime_error when an output cannot be written.
CampaignResult run_campaign(const CampaignFile& campaign, const io::Deck& deck, const io::LabData& lab,
                            const CampaignOptions& options);

/// The self-contained HTML report of a campaign (inline SVG plots and tables, no external files):
/// each sweep with its fit and target, each solve, the steepest-ascent path, designs with their
/// ANOVA, predicted vs actual and response-surface contours, the optimum candidates with their
/// confirmation runs, the simulated pile profile against the lab angle, and the final table of lab
/// value, simulated value and relative error for every measurement.
std::string campaign_report_html(const CampaignResult& result);

}  // namespace demcal::calib
