// Helpers shared by the subcommands.
#pragma once

#include <string>

#include "demcal/io/deck.hpp"
#include "demcal/io/diagnostics.hpp"

namespace demcal::cli {

/// Read a deck; print its warnings on stderr; throw io::InputError (exit 2) with every error.
io::Deck load_deck(const std::string& path, io::Diagnostics* warnings = nullptr);

/// Print a result on stdout exactly as given (text or JSON).
void print_result(const std::string& text);

}  // namespace demcal::cli
