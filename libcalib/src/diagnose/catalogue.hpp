// The diagnosis' catalogue: which base parameters a test kind is fitted by, and which missing
// physics may be tried, each with the deck parameter that switches it on (0 = the base model) and
// the probe values its fit may start from. A new effect is one row in catalogue.cpp.
#pragma once

#include <string>
#include <vector>

#include "demcal/io/experiment.hpp"

namespace demcal::calib::diagnose_detail {

/// One free parameter of a fit.
struct FreeParameter {
  std::string path;            ///< param_path.hpp path
  std::string unit;            ///< SI unit for reports ("" dimensionless)
  double lower = 0, upper = 1; ///< bounds, SI
  /// Fitted as log(value): for a parameter whose plausible values span decades (then lower > 0).
  bool log_scale = false;
  /// Start values to try: an effect's fit starts from the best of every combination of its
  /// parameters' probes; a grid fit (a pile, grid_fit.hpp) runs on them, base parameters included.
  std::vector<double> probes;
  /// Other paths that take the same value (a pile's adhesion: the pieces' surface energy with
  /// each other and with the plate).
  std::vector<std::string> tied;
};

/// A catalogue entry: a physical effect the base model leaves out.
struct Effect {
  std::string name;                         ///< experiment-format.md's effect name
  std::vector<FreeParameter> parameters;    ///< its parameters for this experiment's pair
  /// Fixed values set with the effect (path, SI), e.g. buoyancy on with air drag.
  std::vector<std::pair<std::string, double>> settings;
};

/// The base parameters the experiment's kind is sensitive to, for its particle and surface
/// (drop, drop-series: restitution; sliding: static friction; rolling: rolling friction; repose:
/// the particle's own JKR surface energy when its deck has the model, else its rolling friction).
std::vector<FreeParameter> base_parameters(const io::Experiment& experiment);

/// The effects that apply to the experiment's kind, in catalogue order, filtered by `only` (names;
/// empty = all). Throws std::invalid_argument for a name in `only` that is not in the catalogue.
std::vector<Effect> applicable_effects(const io::Experiment& experiment,
                                       const std::vector<std::string>& only);

/// Every effect name, in catalogue order.
std::vector<std::string> effect_names();

}  // namespace demcal::calib::diagnose_detail
