// The reader on damaged input (the gcc-built sibling of tests/fuzz): every corpus file, every
// truncation prefix of a good deck, and random byte flips with a fixed seed. For each input:
// read_deck_string returns (never throws), gives a deck exactly when it reports no error, and a
// deck it accepts round-trips through the writer.
#include <catch2/catch.hpp>

#include <filesystem>
#include <random>

#include "demcal/io/atomic_file.hpp"
#include "demcal/io/deck_xml.hpp"

using namespace demcal::io;

namespace {

/// Returns the number of inputs that were accepted as decks.
int check_input(const std::string& text, const std::string& label) {
  DeckReadResult r;
  REQUIRE_NOTHROW(r = read_deck_string(text, label, "/nonexistent-demcal-robustness"));
  if (r.deck.has_value() == r.diagnostics.has_errors()) {
    FAIL_CHECK(label << ": deck present = " << r.deck.has_value() << " with diagnostics\n"
                     << r.diagnostics.format());
  }
  if (!r.diagnostics.has_errors() && r.deck) {
    const std::string w = write_deck_string(*r.deck);
    const DeckReadResult again = read_deck_string(w, std::string(label).append(" rewritten"), "/nonexistent-demcal-robustness");
    if (!again.deck || !(*again.deck == *r.deck)) FAIL_CHECK(label << ": accepted deck does not round-trip");
    return 1;
  }
  // A rejected input always says why, with a non-empty expectation.
  for (const auto& d : r.diagnostics.items)
    if (d.expected.empty()) FAIL_CHECK(label << ": diagnostic without expectation: " << d.format());
  return 0;
}

std::vector<std::filesystem::path> corpus_files() {
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::recursive_directory_iterator(std::string(DEMCAL_TEST_DATA_DIR) + "/decks"))
    if (e.is_regular_file()) files.push_back(e.path());
  std::sort(files.begin(), files.end());
  return files;
}

const std::string kGood = std::string(DEMCAL_TEST_DATA_DIR) + "/decks/kung_pao.xml";

}  // namespace

TEST_CASE("every corpus file reads without throwing", "[deck][robustness]") {
  const auto files = corpus_files();
  REQUIRE(files.size() >= 40);
  for (const auto& f : files) check_input(read_file(f.string()), f.filename().string());
}

TEST_CASE("every truncation prefix of a good deck is rejected cleanly", "[deck][robustness]") {
  const std::string text = read_file(kGood);
  int accepted = 0;
  for (std::size_t n = 0; n < text.size(); ++n) accepted += check_input(text.substr(0, n), std::string("prefix ") + std::to_string(n));
  // Only prefixes that still end with the closing </deck> (the whole deck minus trailing
  // whitespace) may read as a complete deck.
  CHECK(accepted == static_cast<int>(text.size() - text.find_last_not_of(" \n") - 1));
  // A truncated deck says so (rather than some parse error inside).
  const DeckReadResult r = read_deck_string(text.substr(0, text.size() / 2), "half.xml");
  REQUIRE(r.diagnostics.error_count() == 1);
  CHECK(r.diagnostics.items[0].expected == "a complete document (the file looks truncated)");
}

TEST_CASE("random byte flips of good decks never throw", "[deck][robustness]") {
  std::mt19937_64 rng(12345);
  int accepted = 0, total = 0, decks = 0;
  for (const auto& f : corpus_files()) {
    if (f.parent_path().filename() == "broken" || f.extension() != ".xml") continue;
    ++decks;
    const std::string text = read_file(f.string());
    for (int round = 0; round < 400; ++round) {
      std::string m = text;
      const int flips = 1 + static_cast<int>(rng() % 4);
      for (int k = 0; k < flips; ++k) {
        const std::size_t at = rng() % m.size();
        switch (rng() % 4) {
          case 0: m[at] = static_cast<char>(m[at] ^ (1 << (rng() % 8))); break;  // bit flip
          case 1: m[at] = "<>\"=/ &;%0-e."[rng() % 13]; break;                    // syntax
          case 2: m.erase(at, 1 + rng() % 8); break;                              // deletion
          default: m.insert(at, m.substr(rng() % m.size(), 1 + rng() % 16)); break;  // duplication
        }
        if (m.empty()) m = "x";
      }
      accepted += check_input(m, f.filename().string() + std::string(" mutation ") + std::to_string(round));
      ++total;
    }
  }
  // Most mutations break something; some (in comments, in digits) still read. Both must be clean.
  CHECK(decks >= 4);
  CHECK(total == 400 * decks);
  CHECK(accepted < total);
}

TEST_CASE("pathological inputs: deep nesting, huge values, long attributes", "[deck][robustness]") {
  std::string deep = "<deck format=\"demcal-deck\" version=\"1\">";
  for (int i = 0; i < 5000; ++i) deep += "<a>";
  check_input(deep, "deep");
  check_input(std::string(100000, '<'), "angles");
  check_input(std::string("<deck format=\"demcal-deck\" version=\"1\"><materials><material name=\"") + std::string(200000, 'x') +
                  "\" poisson=\"1e-400\" shear_modulus=\"1e400 GPa\" density=\"-0\"/></materials></deck>",
              "long");
  check_input(std::string("<deck format=\"demcal-deck\" version=\"1\"><geometries><mesh name=\"m\" material=\"x\" ") +
                  "file=\"/dev/zero\"/></geometries></deck>",
              "device as mesh");
}
