// Internals shared by the campaign reader, validator and helpers (not installed).
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "demcal/calib/campaign_file.hpp"

namespace demcal::calib::campaign_detail {

/// "'text'", shortened to 60 characters: how found values are quoted in diagnostics.
std::string quote(std::string_view s);
/// "a, b, c".
std::string join(const std::vector<std::string>& names);

/// "a length", "an angle": a dimension's name with its article, for messages.
std::string a_dimension(io::Dimension d);

/// The dimension a unit's spelling belongs to ("deg" -> angle, "J/m2" -> surface_energy);
/// nullopt for an unknown unit. Every spelling of io's unit table has exactly one dimension.
std::optional<io::Dimension> dimension_of_unit(std::string_view unit);

/// Parse "number [unit]" whatever the unit's dimension: SI value and the unit's dimension.
/// `default_unit` is used when the text has no unit of its own (a sweep's FROM and TO take the
/// unit written after STEP). On failure returns nullopt and sets *error to what was expected.
std::optional<Quantity> parse_quantity(std::string_view text, std::string_view default_unit,
                                       std::string* error);
/// The unit part of "number [unit]" ("" for a bare number).
std::string unit_part(std::string_view text);

/// The dimension of the values a lab measurement of `kind` reads (angle or length).
io::Dimension reading_dimension(io::LabKind kind);

/// True when a value written with `unit` (nullopt = bare number) may stand for dimension `d`.
bool unit_fits(const std::optional<io::Dimension>& unit, io::Dimension d);

}  // namespace demcal::calib::campaign_detail
