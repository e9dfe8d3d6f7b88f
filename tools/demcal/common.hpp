// Helpers shared by the subcommands.
#pragma once

#include <string>

#include "demcal/io/deck.hpp"
#include "demcal/io/diagnostics.hpp"

namespace demcal::cli {

/// Read a deck; print its warnings on stderr; throw io::InputError (exit 2) with every error.
io::Deck load_deck(const std::string& path, io::Diagnostics* warnings = nullptr);

/// Refuse, before any simulation, an output the command could not write at the end (UsageError,
/// exit 2, naming the option): for a file, a folder in its place, or a missing folder or a file
/// where its folder should be; for a folder (created if missing), a file in its place or on its
/// path. Nothing is created. An empty path (the option not given) passes.
void check_output_file(const std::string& path, const std::string& option);
void check_output_folder(const std::string& path, const std::string& option);

/// Print a result on stdout exactly as given (text or JSON).
void print_result(const std::string& text);

}  // namespace demcal::cli
