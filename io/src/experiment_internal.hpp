// Internals of the experiment reader (experiment.hpp), shared by experiment.cpp (the XML and the
// checks against the deck) and experiment_csv.cpp (the recording): the table of kinds, the CSV
// reader and the small text helpers both use.
#pragma once

#include <cmath>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "demcal/io/experiment.hpp"
#include "diagnostics_internal.hpp"
#include "value_range.hpp"

namespace demcal::io::experiment_detail {

using detail::quote;
using detail::Range;
using detail::SetupSpec;

/// A column of a kind's recording.
struct ColumnSpec {
  const char* name;  ///< nullptr for the time column (its name is the recording's `time`)
  Dimension dimension;
  bool required;     ///< false: optional (drop's x)
};

/// One row of the spec's table of kinds.
struct KindSpec {
  const char* kind;
  std::vector<SetupSpec> setup;     ///< the only set-up names accepted
  std::vector<ColumnSpec> columns;  ///< the time column first, where the kind has one
  bool time_series;  ///< time strictly increasing, at least kMinTimeSeriesFrames frames
};

/// The table of kinds (experiment-format.md), in the spec's order.
const std::vector<KindSpec>& kind_specs();
/// The row of a kind, or nullptr.
const KindSpec* find_kind(std::string_view kind);

/// `s` without leading and trailing blanks (spaces, tabs, a carriage return).
std::string_view trim(std::string_view s);
/// The comma-separated cells of a line, each trimmed and unquoted.
std::vector<std::string_view> split_commas(std::string_view line);
/// A finite number, the whole cell (a leading '+' allowed), or nullopt.
std::optional<double> parse_cell(std::string_view cell);

/// Read the recording CSV at `path` for `kind` (the time column of a time series is named
/// `time_column`): every problem into `diag`, with the CSV's file and line. Returns the columns
/// in file order, SI, when the header is usable (columns with an unknown unit are dropped with a
/// warning); empty when it is not.
std::vector<RecordingColumn> read_recording_csv(const std::filesystem::path& path, const KindSpec& kind,
                                                const std::string& time_column, Diagnostics& diag);

}  // namespace demcal::io::experiment_detail
