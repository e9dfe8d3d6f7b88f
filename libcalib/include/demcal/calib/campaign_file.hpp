// The campaign file: a whole calibration written down as stages, read and checked before anything
// runs (format: docs/campaign-format.md, example samples/kung-pao/campaign.xml).
//
// A campaign names its deck and its lab file and lists stages in the order they run. Each stage
// calibrates some deck parameters from some lab measurements by one method (a sweep and a curve
// fit, a direct solve, two alternative measurements of which the closer is kept, a steepest-ascent
// path, a Box-Behnken or central composite design, the optimum of a fitted surface) or re-runs
// measurements to validate the result. A stage starts from the deck as the earlier stages left it.
//
//   CampaignLoadResult r = load_campaign("samples/kung-pao/campaign.xml");
//   if (!r.campaign) { std::cerr << r.diagnostics.format(); return 2; }
//   CampaignFile quick = apply_preset(*r.campaign, "quick");   // fewer repeats and points
//   for (const CampaignStage& s : quick.stages)
//     for (const MeasurementRef& m : s.measurements) {
//       const io::LabMeasurement* lab = find_lab_measurement(*r.lab, m);  // unique after validation
//       TestSpec spec = test_spec(*lab);                                    // what to simulate
//     }
//
// Values are SI in every struct; the file's units ("0.2 J/m2", "0.5 deg", "5 %") are converted by
// the reader. A parameter value's dimension depends on the deck (a JKR energy is a surface energy),
// so the reader records the dimension of the unit written and validate_campaign checks it against
// the deck; a bare number is SI and fits any dimension.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "demcal/calib/fit.hpp"
#include "demcal/calib/sweep.hpp"
#include "demcal/calib/virtual_test.hpp"
#include "demcal/io/deck.hpp"
#include "demcal/io/diagnostics.hpp"
#include "demcal/io/lab.hpp"
#include "demcal/io/units.hpp"

namespace demcal::calib {

/// How a stage finds its parameters.
enum class StageMethod {
  sweep,            ///< run the test at each value of one parameter, fit a curve, read it at the lab value
  solve,            ///< find the parameter value whose simulated reading equals the lab value (root finding)
  pick_closer,      ///< sweep one parameter against two alternative measurements, keep the closer result
  compromise,       ///< sweep one parameter through several tests it moves, keep the value missing them least
  steepest_ascent,  ///< walk several factors in fixed steps along a path until the error stops falling
  box_behnken,      ///< Box-Behnken design on 3 or more factors, then a response surface
  ccd,              ///< central composite design on 2 or more factors, then a response surface
  optimize,         ///< optimum of an earlier design stage's surface, confirmed by simulation
  validate          ///< run measurements with the final deck and report the errors
};

/// "sweep", "solve", "pick-closer", "compromise", "steepest-ascent", "box-behnken", "ccd", "optimize",
/// "validate".
std::string_view stage_method_name(StageMethod m);
/// The inverse of stage_method_name; nullopt for any other text.
std::optional<StageMethod> parse_stage_method(std::string_view name);

/// A value as written: SI, and the dimension of the unit it was written with (nullopt for a bare
/// number, which is SI and fits any dimension).
struct Quantity {
  double value = 0.0;
  std::optional<io::Dimension> unit_dimension;
  std::string text;  ///< as written, for messages
  bool operator==(const Quantity&) const = default;
};

/// A tolerance on a reading: absolute (SI, the reading's dimension) or relative to the lab value.
struct Tolerance {
  double value = 0.0;     ///< SI (rad, m) when absolute; a fraction (0.05 = 5 %) when relative
  bool relative = false;  ///< written with "%"
  bool operator==(const Tolerance&) const = default;
};

/// Selects one lab measurement: kind + particle (or blend) + surface, optionally funnel. Which
/// one it is, its value, spread and set-up come from the lab file (find_lab_measurement).
struct MeasurementRef {
  io::LabKind kind = io::LabKind::sliding;
  std::string particle;            ///< empty when `blend` is given
  std::vector<std::string> blend;  ///< component types of a mixture, sorted; matched as a set
  std::string surface;             ///< empty = any surface (then the lab must have one match only)
  std::string funnel;              ///< empty = any funnel
  /// Validate stages: the largest acceptable difference between simulation and lab; nullopt = the
  /// stage's `tolerance`, or report only. Compromise stages: the miss that counts as one (the
  /// weight of this test), nullopt = the stage's.
  std::optional<Tolerance> tolerance;
  /// Compromise stages: repeats of this test at each swept value; nullopt = the stage's (a roll
  /// scatters more than a pile and costs a thousandth as much).
  std::optional<int> repeats;
  /// Validate stages: the cap of this row's repeats while it is undecided; nullopt = the stage's
  /// `max-repeats`. A mixture pile (6 deg between seeds) needs some 140 piles to decide where a
  /// peanut pile beside it, at twice the cost, decides at 10.
  std::optional<int> max_repeats;
  io::SourceLine source;
  bool operator==(const MeasurementRef&) const = default;

  /// "sliding Chicken on PMMA", "repose Chicken+Peanut+Scallion on PMMA", for messages and reports.
  std::string text() const;
};

/// A deck value fixed for the runs of one stage only (<set path value/>), e.g. a coefficient the
/// paper set to zero while it calibrated another one.
struct ParameterSetting {
  std::string path;
  Quantity value;
  io::SourceLine source;
  bool operator==(const ParameterSetting&) const = default;
};

/// The parameter of a sweep, pick-closer or solve stage (<parameter>).
struct StageParameter {
  std::string path;
  /// sweep, pick-closer: the values to run, FROM:TO:STEP expanded (FROM and TO included), SI.
  std::vector<double> values;
  std::optional<io::Dimension> unit_dimension;  ///< of the unit the values were written with
  std::string values_text;                      ///< as written
  /// solve: the bracket searched.
  std::optional<Quantity> min, max;
  io::SourceLine source;
  bool operator==(const StageParameter&) const = default;
};

/// A factor of a steepest-ascent or design stage (<factor>).
struct StageFactor {
  std::string path;
  std::optional<Quantity> start, step;  ///< steepest ascent: step k (0-based) runs start + k step
  std::optional<Quantity> low, high;    ///< designs: the range coded -1 .. +1, given
  /// Designs: instead of low/high, the name of an earlier steepest-ascent stage with the same factor;
  /// the range is the steps either side of its best step (the best step +- one step at an end).
  std::string from_stage;
  io::SourceLine source;
  bool operator==(const StageFactor&) const = default;
};

/// The curve fit of a sweep or pick-closer stage (<fit>).
struct FitSpec {
  /// The curve family; nullopt = automatic choice (fit_curve_auto, by AICc).
  std::optional<CurveModel> model;
  /// The fit's independent variable. `measurement` is the paper's way: parameter = f(reading),
  /// evaluated at the lab reading. `parameter`: reading = f(parameter), inverted at the lab reading.
  enum class Abscissa { measurement, parameter };
  Abscissa x = Abscissa::measurement;
  FitOptions::Loss loss = FitOptions::Loss::none;
  /// Fit only the values where every repeat succeeded (`points="complete"`), as
  /// SweepOptions::complete_points.
  bool complete_points = false;
  /// What physics says of the response (`trend="rising"`: a pile's angle does not fall as
  /// cohesion rises), as SweepOptions::trend. Needs x = parameter.
  SweepOptions::Trend trend = SweepOptions::Trend::none;
  bool operator==(const FitSpec&) const = default;
};

/// What a pick-closer stage compares (precise definitions in docs/campaign-format.md).
enum class CloserRule {
  /// The paper's Tables 2 and 3: each alternative's calibrated value against the value the lab
  /// reading gives by the closed form of its test (sliding mu = tan(angle), drop e = sqrt(h / H)),
  /// relative error |calibrated - closed form| / closed form; the smaller wins. Not for rolling.
  closed_form,
  /// Each alternative's calibrated value is run in the other alternative's test; relative error of
  /// that reading against the other's lab value; the smaller wins.
  cross_check
};

/// The response a steepest-ascent or design stage records for each run.
enum class Response {
  relative_error,  ///< |simulated - lab| / lab, the paper's Tables 5, 7, 8 (minimised)
  value            ///< the simulated reading itself (an optimum brings it to the lab value)
};

/// When a steepest-ascent path stops.
enum class AscentStop {
  all,        ///< run every one of `steps`
  first_rise  ///< stop after the first step whose error is above the previous step's
};

/// Which confirmed candidate an optimize stage writes into the deck (`keep`).
enum class OptimumKeep {
  /// The first candidate in the surface's order (desirability, ties by the search's) whose
  /// confirmation agrees with the lab value: the lab value lies within the confirmation mean's
  /// 95 % half-width. None agrees: the closest. The confirmation's noise then only rejects a
  /// candidate; it does not pick one, so the kept one's reading is not flattered by the choice.
  /// Where the candidates tie on the surface (all reach the goal), the order among them is the
  /// search's, not a preference.
  consistent,
  /// The candidate whose confirmation mean is closest to the lab value (the paper's Table 9). Of
  /// several readings that cannot be told apart, this keeps the one that read nearest by chance,
  /// and its reading flatters it.
  closest
};

/// The polynomial fitted to a design's runs (Design-Expert's names).
enum class SurfaceModel { linear, two_factor_interaction, quadratic };

/// Where a central composite design puts its axial points (doe.hpp's DesignOptions).
enum class CcdAlpha {
  rotatable,     ///< alpha = (2^k)^(1/4) coded: axial points beyond low and high
  face_centred,  ///< alpha = 1: axial points on the faces of the cube, three levels per factor
  inscribed      ///< rotatable, shrunk by 1/alpha: axial points at low and high, the cube inside
};

struct CampaignStage {
  std::string name;  ///< unique; letters, digits, '-', '_', '.'
  StageMethod method = StageMethod::sweep;
  /// Repeats of every simulated test of the stage (the stage's attribute, else the defaults').
  int repeats = 1;
  /// Seed of repeat 0 (repeat k uses seed + k; the same seeds for every run of the stage).
  unsigned long seed = 1;
  std::string note;  ///< free text
  /// Engine every simulated test of the stage runs on (TestOptions::engine): "bundled" (the
  /// reference solver) or "liggghts" (LIGGGHTS 3.8, liggghts_engine.hpp); the stage's attribute,
  /// else the defaults'.
  std::string engine = "bundled";
  /// MPI ranks of each LIGGGHTS simulation (TestOptions::mpi_ranks, >= 1; > 1 runs mpirun -np N):
  /// the stage's `mpi`, else the defaults' when the stage runs on LIGGGHTS; always 1 on the
  /// bundled engine.
  int mpi_ranks = 1;
  std::vector<ParameterSetting> settings;     ///< <set>: fixed for this stage's runs only
  std::vector<MeasurementRef> measurements;   ///< one; two for pick-closer; two or more for compromise; one or more for validate
  std::optional<StageParameter> parameter;    ///< sweep, pick-closer, compromise, solve
  FitSpec fit;                                ///< sweep, pick-closer, compromise (x = parameter)
  CloserRule closer = CloserRule::closed_form;  ///< pick-closer
  /// solve: stop when |simulated - lab| <= tolerance (default 1 % of the lab value, as
  /// solve.hpp's); validate: the acceptance of measurements without their own (nullopt = report only);
  /// compromise: the weight of measurements without their own.
  std::optional<Tolerance> tolerance;
  int max_evaluations = 24;  ///< solve: simulated parameter values at most (solve.hpp's default)
  /// solve: an earlier pick-closer stage (`way-of`). The solve then takes that stage's two
  /// measurements and solves on the one it kept, whichever that turns out to be on this deck.
  std::string way_of;
  /// validate: a row left undecided by `repeats` (ComparisonRow::Verdict) is run again with the
  /// repeats that would know its mean to the tolerance (plus a fifth), up to this many; 0 = never.
  /// A measurement's own `max-repeats` (MeasurementRef::max_repeats) wins.
  int max_repeats = 0;
  std::vector<StageFactor> factors;  ///< steepest-ascent, box-behnken, ccd
  Response response = Response::relative_error;  ///< steepest-ascent, box-behnken, ccd
  int steps = 5;                                 ///< steepest ascent: path length at most
  AscentStop stop = AscentStop::all;             ///< steepest ascent
  /// box-behnken, ccd: replicated centre runs; default 5 (box-behnken, the paper's Table 7) or
  /// 6 (ccd), doe.hpp's usual numbers.
  int centre_points = 5;
  SurfaceModel model = SurfaceModel::quadratic;  ///< box-behnken, ccd
  CcdAlpha alpha = CcdAlpha::rotatable;          ///< ccd
  std::string surface_stage;  ///< optimize: the design stage whose surface is optimised
  int solutions = 5;          ///< optimize: candidate optima simulated (one is kept, by `keep`)
  OptimumKeep keep = OptimumKeep::consistent;  ///< optimize: which candidate is kept
  io::SourceLine source;
  bool operator==(const CampaignStage&) const = default;
};

/// <defaults>: what a stage does not say.
struct CampaignDefaults {
  int repeats = 10;        ///< the paper's 10 simulations per point
  unsigned long seed = 1;
  /// Time step of every simulation as a fraction of the Rayleigh time (simulation:time_step_fraction);
  /// nullopt = the deck's.
  std::optional<double> time_step_fraction;
  /// Engine of the stages that do not name one: "bundled" or "liggghts".
  std::string engine = "bundled";
  /// MPI ranks of the LIGGGHTS stages that do not say (>= 1; given only with engine "liggghts").
  int mpi_ranks = 1;
  bool operator==(const CampaignDefaults&) const = default;
};

/// <preset>: a cheaper variant of the same campaign (e.g. "quick", a first look). Each limit caps
/// the stage's own value; unset = unchanged.
struct CampaignPreset {
  std::string name;
  std::optional<int> repeats;        ///< repeats of every stage at most
  std::optional<int> points;         ///< sweep points at most (evenly thinned, both ends kept)
  std::optional<int> centre_points;  ///< design centre points at most
  std::optional<int> solutions;      ///< optimum candidates at most
  std::optional<int> steps;          ///< steepest-ascent steps at most
  std::optional<double> time_step_fraction;  ///< replaces the defaults' (fraction of Rayleigh time)
  /// Stages the preset runs, by name, in file order; empty = every stage. A first look can skip the
  /// expensive piles; a kept stage may not depend on a skipped one.
  std::vector<std::string> stages;
  io::SourceLine source;
  bool operator==(const CampaignPreset&) const = default;
};

struct CampaignFile {
  std::string file;       ///< the path as given to read_campaign (used in messages)
  std::string name;
  std::string deck_href;  ///< as written, relative to the campaign file's folder
  std::string lab_href;
  std::string deck_path;  ///< deck_href resolved against the campaign file's folder
  std::string lab_path;
  io::SourceLine deck_source, lab_source;
  CampaignDefaults defaults;
  std::vector<CampaignPreset> presets;
  std::vector<CampaignStage> stages;  ///< in the order they run
  bool operator==(const CampaignFile&) const = default;

  /// The stage called `n`, or nullptr.
  const CampaignStage* stage(const std::string& n) const;
  /// The preset called `n`, or nullptr.
  const CampaignPreset* preset(const std::string& n) const;
};

struct CampaignReadResult {
  std::optional<CampaignFile> campaign;  ///< set when diagnostics has no error
  io::Diagnostics diagnostics;           ///< warnings and errors, in file order
};

/// Read a campaign file. Reports every problem of the file with file and line: malformed XML, wrong
/// root, format or version, a missing deck or lab, unknown methods, missing or unparsable
/// attributes, an attribute or element of another method, a stage without what its method needs,
/// duplicate stage, preset or factor names, a reference to a stage that is not an earlier stage of
/// the right method, a sweep grid that is not FROM:TO:STEP or has fewer points than its fit needs
/// (also after a preset's thinning), the closed-form rule on a test without a closed form, an
/// engine other than bundled or liggghts, MPI ranks (`mpi`) for the bundled engine. Unknown
/// elements and attributes are warnings. Nothing outside the file is read: see validate_campaign and load_campaign.
CampaignReadResult read_campaign(const std::string& path);
/// Read campaign text; `file_name` is used in messages and hrefs resolve against its folder.
CampaignReadResult read_campaign_string(const std::string& text, const std::string& file_name);

/// Checks of a campaign against its deck and lab data, each error on the line of the offending
/// element: every parameter path exists in the deck (list_parameters), every value has the
/// parameter's dimension and lies in its valid range, ranges are ordered (lo < hi), every
/// measurement reference selects exactly one lab measurement whose particles and surfaces the deck
/// has, every point of a steepest-ascent path and every axial point of a rotatable CCD is a valid
/// value. A pair parameter whose materials the stage's test does not bring together is a warning.
io::Diagnostics validate_campaign(const CampaignFile& campaign, const io::Deck& deck,
                                  const io::LabData& lab);

struct CampaignLoadResult {
  std::optional<CampaignFile> campaign;  ///< set with deck and lab when diagnostics has no error
  std::optional<io::Deck> deck;
  std::optional<io::LabData> lab;
  io::Diagnostics diagnostics;  ///< of the campaign, the deck, the lab and their checks, in that order
};

/// read_campaign, then read_deck and read_lab of its hrefs, validate_lab_against_deck and
/// validate_campaign: a campaign ready to run, or every reason it is not.
/// `deck_path`, when not empty, is read instead of the campaign's <deck href> (as given, relative
/// to the working folder; the command's --deck): the same stages on another deck, such as the
/// validation stages on a calibrated one. The campaign's deck_href and deck_path then name it.
CampaignLoadResult load_campaign(const std::string& path, const std::string& deck_path = {});

/// The lab measurements `ref` selects (kind, particle or blend as a set, surface and funnel when
/// given), in lab order. A valid campaign's references select exactly one.
std::vector<const io::LabMeasurement*> match_lab_measurements(const io::LabData& lab,
                                                              const MeasurementRef& ref);
/// The one lab measurement `ref` selects, or nullptr when none or several match.
const io::LabMeasurement* find_lab_measurement(const io::LabData& lab, const MeasurementRef& ref);

/// The virtual test of a lab measurement: its kind, particle or blend, surface and set-up values.
TestSpec test_spec(const io::LabMeasurement& m);

/// The campaign as preset `name` runs it: only the preset's stages when it names some; each stage's repeats, centre points, solutions and steps
/// capped by the preset's, every sweep thinned to at most `points` values (evenly spaced over the
/// written values, both ends kept), the time-step fraction replaced. Throws std::invalid_argument
/// for an unknown preset name (listing the presets of the file).
CampaignFile apply_preset(const CampaignFile& campaign, const std::string& name);

/// `values` thinned to at most `points` (>= 2) entries: indices round(i (n - 1) / (points - 1)),
/// so both ends are kept and the spacing stays as even as the grid allows. Unchanged when n <= points.
std::vector<double> thin_values(const std::vector<double>& values, int points);

/// The fewest sweep points a fit can use: p + 1 for a fixed model with p parameters (one degree of
/// freedom left for the error), 5 for the automatic choice (the AICc of a 2-parameter model needs
/// n >= p + 3).
int minimum_sweep_points(const FitSpec& fit);

}  // namespace demcal::calib
