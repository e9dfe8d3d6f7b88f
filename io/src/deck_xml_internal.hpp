// Internals shared by the deck reader, writer and validator (not installed).
#pragma once

#include <string>

#include "demcal/io/deck.hpp"
#include "demcal/io/diagnostics.hpp"

namespace demcal::io::detail {

/// Lines of section elements the Deck structs do not keep (0 = unknown, e.g. a deck built in code).
struct SectionLines {
  int deck = 0;          ///< the <deck> element
  int interactions = 0;  ///< the <interactions> element; missing pairs are reported here
  int physics = 0;       ///< the <physics> element
};

/// validate_deck with the section lines the reader knows.
Diagnostics validate_deck(const Deck& deck, const std::string& file_name, const SectionLines& lines);

/// Escape text for a double-quoted XML attribute value (&, <, >, ", and tab/newline/CR as
/// character references so that they survive attribute-value normalisation).
std::string xml_escape(const std::string& s);

}  // namespace demcal::io::detail
