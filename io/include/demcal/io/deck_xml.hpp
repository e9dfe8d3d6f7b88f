// Reading and writing the deck as EDEM-style XML (docs/deck-format.md: the deck specification, version 1).
//
// The reader collects every problem of a file (errors and warnings, with file and line) and
// returns the deck only when there is no error. Unknown elements and attributes are warnings, so a
// deck written by another tool with extra content loads. The writer is deterministic (same deck,
// same bytes), writes SI numbers with their unit spelled out and enough digits to read back the
// same double, and writes atomically.
#pragma once

#include <optional>
#include <string>

#include "demcal/io/deck.hpp"
#include "demcal/io/diagnostics.hpp"

namespace demcal::io {

struct DeckReadResult {
  std::optional<Deck> deck;  ///< set when diagnostics has no error
  Diagnostics diagnostics;   ///< warnings and errors, in file order
};

/// Read a deck file. Mesh files are resolved relative to the deck's folder and loaded.
DeckReadResult read_deck(const std::string& path);
/// Read a deck from text; `file_name` is used in messages and `directory` to resolve mesh files.
/// Never throws, for any input (binary junk, truncated or huge text: one clear error each); an
/// unknown physics model name is an error listing the known ones (model_catalog.hpp), because a
/// silently ignored model would change the results. See tests/data/decks/broken for every class.
DeckReadResult read_deck_string(const std::string& text, const std::string& file_name,
                                const std::string& directory = ".");
/// Read or throw InputError with all diagnostics (warnings are dropped).
Deck read_deck_or_throw(const std::string& path);

/// Checks that need the whole deck (references, missing interaction pairs, duplicate names),
/// also run by the reader; useful after a deck was built or changed in code.
Diagnostics validate_deck(const Deck& deck, const std::string& file_name = "<deck>");

struct DeckWriteOptions {
  /// Write mesh file paths relative to this folder (the output deck's folder); "" = as stored.
  std::string relative_to;
};

/// The deck as XML text (deterministic).
std::string write_deck_string(const Deck& deck, const DeckWriteOptions& options = {});
/// Write atomically to `path`. Refuses (std::runtime_error) to overwrite `path` if it is the deck's
/// own source file unless `overwrite_input` is true.
void write_deck(const Deck& deck, const std::string& path, bool overwrite_input = false);

}  // namespace demcal::io
