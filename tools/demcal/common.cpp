#include "common.hpp"

#include <cstdio>

#include "demcal/io/deck_xml.hpp"

namespace demcal::cli {

io::Deck load_deck(const std::string& path, io::Diagnostics* warnings) {
  auto result = io::read_deck(path);
  if (!result.deck) throw io::InputError(result.diagnostics);
  for (const auto& d : result.diagnostics.items) std::fprintf(stderr, "%s\n", d.format().c_str());
  if (warnings) *warnings = result.diagnostics;
  return std::move(*result.deck);
}

void print_result(const std::string& text) {
  std::fwrite(text.data(), 1, text.size(), stdout);
  std::fflush(stdout);
}

}  // namespace demcal::cli
