// Exit codes of the demcal command, one place.
#pragma once

#include <exception>

namespace demcal::cli {

inline constexpr int exit_ok = 0;
inline constexpr int exit_internal = 1;
inline constexpr int exit_bad_input = 2;
inline constexpr int exit_unstable = 3;

/// Exit code for an exception that escaped a command: unstable simulations give 3, input problems
/// (std::invalid_argument from a library: a deck the solver cannot build) give 2, others 1.
int exit_code_for(const std::exception& e);

}  // namespace demcal::cli
