// The mismatch diagnosis: where a lab recording and the simulation differ, which physics the model
// left out, that physics fitted, and the improvement shown (docs/diagnosis.md).
//
//   io::Experiment ex = io::read_experiment("samples/diagnosis/puff-drop/experiment.xml");
//   calib::Diagnosis d = calib::diagnose(ex);           // options: calib::DiagnoseOptions
//   std::cout << d.text();                               // or d.json(), write_diagnosis(d, ex, "out")
//
// The method, in five steps:
//  1. Base fit: the base model's parameters the test is sensitive to (restitution for a drop,
//     static friction for sliding, rolling friction for rolling, ...) are fitted to the recording
//     with Ceres; residuals are weighted by the stated noise; Jacobians are finite differences over
//     simulations that share the rig's seed (common random numbers), so they are smooth. A pile
//     (repose) is chaotic instead: it is fitted on a grid, each point the mean of pile_repeats
//     piles, and one pile's scatter about that mean joins the noise (docs/diagnosis.md, "Piles").
//  2. Locate: the base fit's standardised residuals are split by the simulation's own phases (free
//     fall, each rebound, rest; before and during sliding; ramp, flat, rest; one drop height) and each
//     segment gets a mean test and a runs test; a segment where either is significant (Bonferroni
//     over the segments at `alpha`) is a located window.
//  3. Name: every catalogue effect that applies to the test kind is refitted together with the base
//     parameters, from the best of a few probe values of its own parameter. Its statistic is the
//     extra-sum-of-squares F of the refit against the base fit (a likelihood-ratio test that does
//     not trust the stated noise's scale), with p from the F distribution. An effect is named when
//     p < alpha / (effects tried) and its refit brings the RMS residual to at most
//     `max_rms_ratio` of the base's; the strongest such effect wins. Otherwise the verdict is
//     "consistent" when the base residual is compatible with the noise (chi-square test at alpha, or
//     a standardised RMS within noise_tolerance, or no located window: a residual without structure
//     is noise that was understated), and "missing-physics" with effect "unknown" when it is
//     systematic somewhere but nothing in the catalogue explains it.
//  4-5. The chosen effect's fit is reported with standard errors, RMS before and after, AIC (chi^2 +
//     2 k), and a held-out check: both models fitted on the first part of the recording (or on every
//     other drop height) predict the rest.
//  6. The deck with the fitted base values and the effect added to its physics is returned (and
//     written by write_diagnosis), so the calibration can continue with it.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "demcal/io/deck.hpp"
#include "demcal/io/experiment.hpp"

namespace demcal::calib {

/// Where the diagnosis is (for a progress display).
struct DiagnoseProgress {
  std::string step;      ///< "base fit", "candidate air-drag", "held-out check", ...
  int simulations = 0;   ///< run so far
  double elapsed = 0;    ///< s, wall
};

struct DiagnoseOptions {
  /// Simulations run at once (Jacobian columns, probe values); 0 = all cores. Each simulation is
  /// single-threaded and the results do not depend on this.
  int jobs = 0;
  /// Seed of the rig's scene (orientation and size draw of the particle): a recording is one trial.
  unsigned long seed = 1;
  /// False-alarm rate over the whole catalogue (Bonferroni), and the level of the located windows'
  /// and of the noise-consistency tests.
  double alpha = 0.01;
  /// An effect is named only if its fit brings the RMS residual to at most this fraction of the
  /// base fit's: an effect that changes the fit by less is not worth adding to a deck.
  double max_rms_ratio = 0.8;
  /// With no effect named, the base residual counts as noise (verdict "consistent") when the chi-square
  /// test passes at alpha or the RMS of the standardised residuals is at most this: a recording made by
  /// other means never matches a model to the last percent, and a residual 1.5 times the stated
  /// noise that no physics explains is no finding.
  double noise_tolerance = 1.5;
  /// Ceres iterations per fit.
  int max_iterations = 30;
  /// Repose: simulated piles averaged per evaluation (seeds seed, seed + 1, ...; >= 2). A pile is
  /// chaotic, so a repose diagnosis fits on a grid of parameter values instead of with Ceres, and
  /// the scatter of these piles about their mean joins the tracking noise (docs/diagnosis.md).
  int pile_repeats = 3;
  /// Held-out check: the fraction of the recording's frames (in time order), or of its distinct
  /// conditions (drop heights, every other one), that both models are fitted on.
  double held_out_fraction = 0.6;
  /// Effects to try, by name; empty = every catalogue effect that applies to the test kind.
  std::vector<std::string> effects;
  /// Called after every simulation batch; may be empty.
  std::function<void(const DiagnoseProgress&)> progress;
};

/// A fitted parameter: its path (param_path.hpp), value and standard error, SI.
struct FittedParameter {
  std::string name;
  double value = 0;
  double std_error = 0;
  std::string unit;  ///< SI unit of value, "" for dimensionless
};

/// A window of the recording where the base model's residual is systematic.
struct LocatedWindow {
  double from = 0, to = 0;  ///< in `unit`
  std::string unit;         ///< "s" (time series) or "mm" (drop height, pile radius)
  std::string what;         ///< the simulation's phase, e.g. "rebound 1", "sliding", "flat"
  int points = 0;           ///< recording points in the window
  double mean_z = 0;        ///< mean standardised residual
  double p_value = 1;       ///< smaller of the mean and runs tests' p
};

/// One catalogue effect as tried.
struct CandidateResult {
  std::string effect;       ///< e.g. "air-drag"
  double statistic = 0;     ///< extra-sum-of-squares F against the base fit
  double p_value = 1;
  bool significant = false; ///< p < alpha / effects tried
  double rms = 0;           ///< of the refit, in the report's unit
  double aic = 0;
  std::vector<FittedParameter> parameters;  ///< base and effect parameters of the refit
  std::string failure;      ///< why it could not be fitted (then statistic 0, p 1)
};

/// The held-out check: fitted on a part, predicting the rest.
struct HeldOutCheck {
  std::string what;          ///< "fit on t <= 0.42 s, predict the rest"
  int fit_points = 0, predicted_points = 0;
  double rms_base = 0;       ///< of the predicted part, report's unit
  double rms_extended = 0;
  bool done = false;         ///< false when there was no effect to check or too few points
};

/// The recording and both fitted simulations at the recording's points, display units.
struct DiagnosisSeries {
  std::string x_name, x_unit, y_name, y_unit;
  std::vector<double> x, observed, base, extended;
  std::vector<double> z_base, z_extended;  ///< standardised residuals (sim - observed) / sigma
};

struct Diagnosis {
  std::string experiment;  ///< the experiment's name
  std::string kind;
  std::string verdict;     ///< "consistent" | "missing-physics"
  std::string effect;      ///< "none", a catalogue name, or "unknown"
  std::vector<LocatedWindow> located;
  std::vector<CandidateResult> candidates;  ///< ranked, strongest first
  std::string unit;        ///< of rms_* and noise: the recording's unit, or "fraction"
  double noise = 0;        ///< as read, in `unit`
  double rms_base = 0, rms_extended = 0;
  double chi2_base = 0;    ///< sum of squared standardised residuals of the base fit
  double noise_p_value = 1;  ///< chi-square test of the base residual against the noise
  /// Repose: one simulated pile's scatter about the mean of pile_repeats piles (report's unit), and
  /// the independent points the profile's tests count (0 for other kinds: every point).
  double pile_scatter = 0;
  double independent_points = 0;
  std::vector<FittedParameter> parameters_base, parameters_extended;
  double aic_base = 0, aic_extended = 0;
  double lr_statistic = 0, lr_p_value = 1;  ///< the named effect's F and p (0, 1 for none)
  HeldOutCheck held_out;
  io::Deck deck;           ///< the deck with the base fit and the effect added
  std::string deck_path;   ///< where write_diagnosis wrote it ("" before)
  DiagnosisSeries series;
  int simulations = 0;
  double wall_time = 0;    ///< s

  /// A readable summary (verdict, ranking, parameters, RMS and AIC, windows, held-out check).
  std::string text() const;
  /// The JSON of experiment-format.md ("verdict", "effect", "located", "candidates", "rms_base",
  /// "rms_extended", "noise", "parameters", "aic_base", "aic_extended", "deck") plus the rest.
  std::string json() const;
};

/// The effects the diagnosis knows, in catalogue order (docs/diagnosis.md).
std::vector<std::string> diagnosis_effects();

/// Diagnose an experiment (steps above). Throws std::invalid_argument for an experiment the rigs
/// cannot simulate (unknown set-up name, particle or surface), and std::runtime_error when even
/// the base model cannot be simulated at the deck's values.
Diagnosis diagnose(const io::Experiment& experiment, const DiagnoseOptions& options = {});

/// Write DIR/diagnosis.json, DIR/report.html (self-contained) and the deck (DIR/deck-diagnosed.xml,
/// path stored in d.deck_path), each atomically; creates DIR. Throws std::runtime_error on failure.
void write_diagnosis(Diagnosis& d, const io::Experiment& experiment, const std::string& dir);

}  // namespace demcal::calib
