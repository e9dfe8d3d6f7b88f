// The deck reader: XML text -> Deck (SI) + every problem found, with file and line.
//
// Shape: a check of the raw bytes (empty, binary, too large), tinyxml2's parse (malformed or
// truncated XML), then one function per element kind that reads its attributes through typed
// helpers. Each helper reports what it finds wrong and returns nothing, so reading goes on and every
// problem of the file is reported at once. Items with a bad value are still kept (by name) so that
// one typo does not cascade into "undefined material" errors elsewhere. Whole-deck checks
// (references, duplicates, missing interaction pairs, the model catalogue) are validate_deck's.
// Nothing here throws out of read_deck_string: any exception becomes one diagnostic.
//
// The reader is one class, DeckReader (deck_xml_reader.hpp). This file holds its read() (the raw
// bytes, the parse, the root element) and the entry points; the typed attribute helpers are in
// deck_xml_read_attributes.cpp, the sections in deck_xml_read_materials.cpp (materials,
// interactions, physics) and deck_xml_read_scene.cpp (particle types, geometries, particles,
// simulation).
#include <filesystem>

#include "deck_xml_reader.hpp"
#include "xml_parse_internal.hpp"
#include "demcal/io/atomic_file.hpp"

namespace demcal::io {

namespace {

/// Larger decks are refused up front: the reader's memory stays bounded by a small multiple of this.
constexpr std::size_t kMaxDeckBytes = 64u << 20;

/// Is this the start of a valid UTF-8 sequence? Returns its length, 0 if invalid.
std::size_t utf8_length(const unsigned char* p, std::size_t left) {
  const unsigned char c = p[0];
  std::size_t n = 0;
  if (c < 0x80) return 1;
  if (c >= 0xC2 && c <= 0xDF) n = 2;
  else if (c >= 0xE0 && c <= 0xEF) n = 3;
  else if (c >= 0xF0 && c <= 0xF4) n = 4;
  else return 0;
  if (left < n) return 0;
  for (std::size_t i = 1; i < n; ++i)
    if ((p[i] & 0xC0) != 0x80) return 0;
  if (c == 0xE0 && p[1] < 0xA0) return 0;  // overlong
  if (c == 0xED && p[1] > 0x9F) return 0;  // UTF-16 surrogates
  if (c == 0xF0 && p[1] < 0x90) return 0;  // overlong
  if (c == 0xF4 && p[1] > 0x8F) return 0;  // beyond U+10FFFF
  return n;
}

}  // namespace

namespace detail {

// ----------------------------------------------------------------------------------------------
// the root element; each section goes to its reader

void DeckReader::read_deck(const XMLElement* root) {
  lines_.deck = root->GetLineNum();
  check_attributes(root, {"format", "version", "name"});
  if (const auto f = text(root, "format", true); f && *f != "demcal-deck")
    attr_error(root, root->FindAttribute("format"), quote(*f), "'demcal-deck'");
  if (const auto v = text(root, "version", true); v && *v != "1")
    attr_error(root, root->FindAttribute("version"), quote(*v), "'1' (the version this demcal reads)");
  deck_.name = text(root, "name", false).value_or("");

  std::set<std::string> seen;
  for (const XMLElement* c = root->FirstChildElement(); c; c = c->NextSiblingElement()) {
    const std::string_view n = c->Name();
    static constexpr std::string_view kSections[] = {"materials", "interactions", "physics",
                                                     "particle-types", "geometries", "particles",
                                                     "simulation"};
    bool known = false;
    for (auto s : kSections) known = known || s == n;
    if (!known) {
      unknown_element(c, "deck", "one of <materials>, <interactions>, <physics>, <particle-types>, "
                                 "<geometries>, <particles>, <simulation>");
      continue;
    }
    if (!seen.insert(std::string(n)).second)
      error(c->GetLineNum(), n, "", "a second <" + std::string(n) + ">",
            "one <" + std::string(n) + "> per deck (its content is read as well)");
    if (n == "materials") read_materials(c);
    else if (n == "interactions") read_interactions(c);
    else if (n == "physics") read_physics(c);
    else if (n == "particle-types") read_particle_types(c);
    else if (n == "geometries") read_geometries(c);
    else if (n == "particles") read_particles(c);
    else read_simulation(c);
  }
}

// ----------------------------------------------------------------------------------------------

DeckReadResult DeckReader::read(const std::string& text) {
  DeckReadResult result;
  // Raw-bytes checks first: tinyxml2 would stop at a NUL byte and accept invalid UTF-8.
  if (const std::string empty = detail::empty_text(text); !empty.empty()) {
    error(1, "deck", "", empty, "an XML document with a <deck> root element");
    result.diagnostics = diag_;
    return result;
  }
  if (text.size() > kMaxDeckBytes) {
    error(0, "deck", "", "a file of " + std::to_string(text.size()) + " bytes",
          "a deck of at most " + std::to_string(kMaxDeckBytes) + " bytes");
    result.diagnostics = diag_;
    return result;
  }
  int line = 1;
  for (std::size_t i = 0; i < text.size();) {
    const auto* p = reinterpret_cast<const unsigned char*>(text.data() + i);
    const std::size_t n = *p == 0 ? 0 : utf8_length(p, text.size() - i);
    if (n == 0) {
      error(line, "deck", "", std::string(*p == 0 ? "a NUL byte" : "a byte that is not UTF-8") +
            " at offset " + std::to_string(i) + " (binary data)", "a UTF-8 text file (an XML deck)");
      result.diagnostics = diag_;
      return result;
    }
    if (*p == '\n') ++line;
    i += n;
  }
  const int last_line = line;

  tinyxml2::XMLDocument doc;
  if (doc.Parse(text.data(), text.size()) != tinyxml2::XML_SUCCESS) {
    if (detail::looks_truncated(doc, text, "deck"))
      error(last_line, "deck", "", "the end of the file before </deck>",
            "a complete document (the file looks truncated)");
    else
      error(doc.ErrorLineNum(), "xml", "", detail::malformed_xml(doc), "well-formed XML");
    result.diagnostics = diag_;
    return result;
  }
  const XMLElement* root = doc.RootElement();
  if (root == nullptr) {
    error(last_line, "deck", "", "no element", "a <deck> root element");
    result.diagnostics = diag_;
    return result;
  }
  if (std::string_view(root->Name()) != "deck") {
    error(root->GetLineNum(), root->Name(), "", "root element <" + std::string(root->Name()) + ">",
          "<deck format=\"demcal-deck\" version=\"1\">");
    result.diagnostics = diag_;
    return result;
  }
  for (const XMLElement* e = root->NextSiblingElement(); e; e = e->NextSiblingElement())
    warning(e->GetLineNum(), e->Name(), "", "an element after </deck> (ignored)", "one root element");

  read_deck(root);
  deck_.origin.directory = directory_;

  // Whole-deck checks; a problem already reported on an attribute is not reported twice.
  const Diagnostics v = detail::validate_deck(deck_, file_, lines_);
  for (const Diagnostic& d : v.items)
    if (d.attribute.empty() || !failed_.count({d.line, d.attribute})) diag_.items.push_back(d);

  result.diagnostics = diag_;
  if (!diag_.has_errors()) result.deck = std::move(deck_);
  return result;
}

}  // namespace detail

DeckReadResult read_deck_string(const std::string& text, const std::string& file_name,
                                const std::string& directory) {
  try {
    detail::DeckReader reader(file_name, directory);
    return reader.read(text);
  } catch (const std::exception& ex) {
    // Nothing may escape (bad_alloc, filesystem errors from odd mesh paths, ...): one diagnostic.
    DeckReadResult r;
    r.diagnostics.error(file_name, 0, "deck", "", std::string("an internal error: ") + ex.what(),
                        "a deck the reader can handle");
    return r;
  } catch (...) {
    DeckReadResult r;
    r.diagnostics.error(file_name, 0, "deck", "", "an internal error", "a deck the reader can handle");
    return r;
  }
}

DeckReadResult read_deck(const std::string& path) {
  std::string text;
  try {
    text = read_file(path);
  } catch (const std::exception& ex) {
    DeckReadResult r;
    r.diagnostics.error(path, 0, "deck", "", ex.what(), "a readable deck file");
    return r;
  }
  const std::filesystem::path p(path);
  DeckReadResult r = read_deck_string(text, path, p.has_parent_path() ? p.parent_path().string() : ".");
  if (r.deck) r.deck->origin.file = path;
  return r;
}

Deck read_deck_or_throw(const std::string& path) {
  DeckReadResult r = read_deck(path);
  if (r.deck) return std::move(*r.deck);
  Diagnostics errors;
  for (const auto& d : r.diagnostics.items)
    if (d.severity == Severity::error) errors.items.push_back(d);
  throw InputError(std::move(errors));
}

}  // namespace demcal::io
