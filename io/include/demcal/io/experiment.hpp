// An experiment: one lab recording of a bench test and the deck and set-up to simulate it with.
//
// The file format is docs/experiment-format.md (root <experiment format="demcal-experiment"
// version="1">): the deck file, the test kind with its particle type, board material and set-up,
// the CSV recording and the tracking noise. read_experiment reads the experiment file, the deck it
// names (with the deck reader) and the recording, checks them against each other and converts every
// value to SI once:
//
//   Experiment e = read_experiment("samples/diagnosis/drop-null/experiment.xml");  // or throws
//   const RecordingColumn* t = e.column(e.time_column);   // s
//   const RecordingColumn* z = e.column("z");             // m
//   double drop_height = e.setup.at("drop_height");       // m, when the file gives it
//
// All problems of all three files are reported at once, each with file, line, element or column,
// what was found and what was expected (ExperimentError).
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "demcal/io/deck.hpp"
#include "demcal/io/diagnostics.hpp"
#include "demcal/io/lab.hpp"
#include "demcal/io/units.hpp"

namespace demcal::io {

/// One standard deviation of one recorded value, as the <noise> element gives it.
struct ExperimentNoise {
  /// True for a noise relative to the value ("1 %"): value is then a fraction (0.01).
  bool relative = false;
  /// Absolute: SI, of the dimension of the recorded value (m for heights and distances).
  /// Relative: a fraction of the value. 0 when the file gives no noise.
  double value = 0.0;
  /// The text as written ("0.2 mm", "1 %"); empty when the file gives no noise.
  std::string text;
};

/// One column of the recording, converted to SI.
struct RecordingColumn {
  std::string name;                        ///< the header's name without its unit ("t", "z")
  std::string unit;                        ///< the unit as written in brackets ("mm"); "" for none
  Dimension dimension = Dimension::length; ///< the dimension the kind requires of this column
  std::vector<double> values;              ///< SI (s, m), one per data row, in file order
};

/// An experiment file as read and checked. Plain data; every value SI.
struct Experiment {
  std::string name;             ///< the root's name attribute (may be empty)
  std::filesystem::path file;   ///< the experiment file, as given to read_experiment

  std::filesystem::path deck_file;  ///< the deck, resolved against the experiment file's folder
  Deck deck;                        ///< read and validated by the deck reader (read_deck)

  /// One of experiment_kinds(): "drop", "drop-series", "sliding", "rolling", "repose".
  std::string kind;
  std::string particle;  ///< particle type of the deck (empty for a repose test of a blend)
  std::string surface;   ///< material of the deck: the board the particle hits, slides or rolls on
  /// The blend as written ("Chicken:0.6,Peanut:0.4"), repose only; empty when not given.
  std::string blend;
  /// The blend parsed: particle types of the deck with mass fractions summing to 1 (within 0.5 %).
  std::vector<LabBlendComponent> blend_components;
  /// Set-up values given in the file, SI, by the spec's names (drop_height m, start_angle rad,
  /// tilt_rate rad/s, ramp_angle rad, release_distance m, mass kg, lift_speed m/s). A name not
  /// present takes the virtual test's default.
  std::map<std::string, double> setup;

  std::filesystem::path recording_file;  ///< the CSV, resolved against the experiment file's folder
  /// Name of the time column ("t"), for drop, sliding and rolling; "" for drop-series and repose.
  std::string time_column;
  /// Every column of the recording in file order (required ones and any extra, e.g. "x").
  std::vector<RecordingColumn> columns;
  ExperimentNoise noise;
  /// Warnings of the three files (unknown attributes, ignored columns, the deck's own warnings).
  Diagnostics warnings;

  /// The column named `name`, or nullptr.
  const RecordingColumn* column(std::string_view name) const;
  /// Number of data rows of the recording (frames, or trials for drop-series).
  std::size_t rows() const { return columns.empty() ? 0 : columns.front().values.size(); }
};

/// Thrown by read_experiment with every error of the experiment file, its deck and its recording
/// (warnings are kept too). An InputError, so the demcal command maps it to exit code 2.
struct ExperimentError : InputError {
  using InputError::InputError;
};

/// The kinds an experiment may have, in the order of the spec's table.
const std::vector<std::string>& experiment_kinds();
/// True for the kinds whose recording is a time series (drop, sliding, rolling).
bool is_time_series_kind(std::string_view kind);

/// Smallest number of frames of a time series; fewer cannot show where a model deviates.
inline constexpr std::size_t kMinTimeSeriesFrames = 10;
/// Smallest number of trials (rows) of a drop-series.
inline constexpr std::size_t kMinDropSeriesRows = 3;

/// Read an experiment file, the deck and the recording it names (paths relative to the experiment
/// file's folder), and check them (experiment-format.md):
///  - the root, format and version; the kind is one of experiment_kinds(); set-up names are the
///    kind's (drop: drop_height; sliding: start_angle, tilt_rate; rolling: ramp_angle,
///    release_distance; repose: mass, lift_speed; drop-series: none) with the right dimension;
///  - the deck reads without error; `particle` is one of its particle types (the message lists
///    them), `surface` one of its materials, every blend component a particle type;
///  - the recording exists (the message names the path tried), has the kind's columns (drop: t, z;
///    drop-series: drop_height, rebound_height; sliding and rolling: t, s; repose: r, h), each with
///    a unit of the right dimension (a length column in "deg" is an error naming both), every value
///    a finite number; a time series has strictly increasing time (the message names the row) and at
///    least kMinTimeSeriesFrames frames, a drop-series at least kMinDropSeriesRows rows;
///  - the noise parses: an absolute value of the recorded value's dimension or a percentage.
/// Throws ExperimentError with all errors, each naming file, line, element or column, the value
/// found and what was expected. Never throws anything else for bad input.
Experiment read_experiment(const std::filesystem::path& path);

}  // namespace demcal::io
