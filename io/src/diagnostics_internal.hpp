// The readers' shorthand for diagnostics.hpp (not installed): deck, lab and experiment readers
// quote a found value in their messages through quote().
#pragma once

#include <string>
#include <string_view>

#include "demcal/io/diagnostics.hpp"

namespace demcal::io::detail {

inline std::string quote(std::string_view s) { return quote_found(s); }

}  // namespace demcal::io::detail
