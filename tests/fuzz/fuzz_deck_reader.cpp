// libFuzzer target for the deck reader. Properties checked on every input:
//  - read_deck_string returns (no throw, no crash, no sanitizer report, bounded time and memory);
//  - a deck that reads without error round-trips: write -> read gives an == deck, and writing
//    that deck again gives the same bytes.
// Mesh files are resolved in a folder that does not exist, so inputs cannot reach the disk's files
// through relative paths (absolute paths are refused unless they name a regular file).
#include <cstdint>
#include <cstdlib>
#include <string>

#include "demcal/io/deck_xml.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace demcal::io;
  const std::string text(reinterpret_cast<const char*>(data), size);
  const DeckReadResult r = read_deck_string(text, "fuzz.xml", "/nonexistent-demcal-fuzz");
  if (r.deck.has_value() == r.diagnostics.has_errors()) std::abort();  // deck iff no error
  if (!r.deck) return 0;
  const std::string written = write_deck_string(*r.deck);
  const DeckReadResult again = read_deck_string(written, "fuzz-rewritten.xml", "/nonexistent-demcal-fuzz");
  if (!again.deck || !(*again.deck == *r.deck)) std::abort();
  if (write_deck_string(*again.deck) != written) std::abort();
  return 0;
}
