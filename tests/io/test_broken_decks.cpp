// The broken-deck corpus (tests/data/decks/broken): one file per error class, each message with
// the exact file, line, element and attribute, and every error of a file reported at once.
#include <catch2/catch.hpp>

#include <filesystem>
#include <set>

#include "demcal/io/atomic_file.hpp"
#include "demcal/io/deck_xml.hpp"
#include "demcal/io/model_catalog.hpp"

using namespace demcal::io;

namespace {

struct Expected {
  const char* file;
  int line;
  const char* element;
  const char* attribute;
  const char* found_contains;  ///< a piece of the "found" text
};

// Error class -> corpus file, and the diagnostic it must produce.
const Expected kCorpus[] = {
    {"malformed.xml", 4, "xml", "", "XML_ERROR_MISMATCHED_ELEMENT"},
    {"truncated.xml", 9, "deck", "", "end of the file"},
    {"empty.xml", 1, "deck", "", "an empty file"},
    {"binary_nul.xml", 5, "deck", "", "a NUL byte at offset 203"},
    {"invalid_utf8.xml", 4, "deck", "", "not UTF-8"},
    {"wrong_root.xml", 3, "simulation-deck", "", "root element <simulation-deck>"},
    {"wrong_format.xml", 3, "deck", "format", "'edem-deck'"},
    {"wrong_version.xml", 3, "deck", "version", "'2'"},
    {"missing_attribute.xml", 5, "material", "density", ""},
    {"poisson_out_of_range.xml", 5, "material", "poisson", "'0.5'"},
    {"restitution_out_of_range.xml", 9, "interaction", "restitution", "'0'"},
    {"negative_friction.xml", 10, "interaction", "static_friction", "'-0.1'"},
    {"not_finite.xml", 6, "material", "density", "not finite"},
    {"negative_radius.xml", 14, "sphere", "radius", "'-1 mm'"},
    {"unknown_unit.xml", 14, "sphere", "radius", "unknown unit 'furlong'"},
    {"wrong_dimension_unit.xml", 5, "material", "shear_modulus", "unit 'kg' is a mass"},
    {"duplicate_material.xml", 7, "material", "name", "a second material named 'Grain' (first at line 5)"},
    {"duplicate_particle_type.xml", 16, "particle-type", "name", "a second particle type named 'Ball'"},
    {"duplicate_geometry.xml", 19, "box", "name", "a second geometry named 'floor' (first at line 18)"},
    {"duplicate_interaction.xml", 11, "interaction", "", "a second interaction for 'Steel' and 'Grain'"},
    {"undefined_material.xml", 13, "particle-type", "material", "undefined material 'Sand'"},
    // <material> for <materials>: the first reference to a material, once, not at each of them.
    {"misspelt_materials.xml", 13, "particle-type", "material", "undefined material 'Grain'"},
    {"undefined_particle_type.xml", 21, "factory", "type", "undefined particle type 'Pebble'"},
    {"missing_interaction_pair.xml", 8, "interactions", "", "no <interaction> for 'Grain' and 'Steel'"},
    {"zero_quaternion.xml", 21, "particle", "orientation", "'0 0 0 0'"},
    {"jkr_unknown_material.xml", 16, "pair", "b", "undefined material 'Glue'"},
    {"unknown_model.xml", 14, "model", "name", "unknown physics model 'hertz-mindlin-plus'"},
    {"bad_model_type.xml", 15, "model", "type", "'fancy'"},
    {"damping_out_of_range.xml", 15, "model", "damping", "1.5"},
    {"both_moduli.xml", 5, "material", "youngs_modulus", "both shear_modulus and youngs_modulus"},
    {"zero_normal.xml", 18, "plane", "normal", "'0 0 0'"},
    {"box_min_max.xml", 19, "box", "max", "'1 1 0'"},
    {"table_sum.xml", 15, "size-distribution", "", "summing to 90 %"},
    {"time_step_fraction.xml", 20, "simulation", "time_step", "'150 %'"},
    {"zero_duration.xml", 20, "simulation", "duration", "'0 s'"},
    {"factory_count_and_mass.xml", 21, "factory", "mass", "more than one of count, number, mass"},
    {"factory_no_region.xml", 21, "factory", "", "no region"},
    {"no_sphere.xml", 13, "particle-type", "", "no <sphere>"},
    {"duplicate_section.xml", 21, "simulation", "", "a second <simulation>"},
    {"missing_mesh_file.xml", 19, "mesh", "file", "'does-not-exist.stl' (no such file"},
    // The STL reader's own diagnostic, reported at the deck's <mesh> line, naming the STL file.
    {"bad_stl.xml", 19, "mesh", "file", "in 'truncated_binary.stl': stl 134 bytes"},
};

std::string broken(const std::string& name) {
  return std::string(DEMCAL_TEST_DATA_DIR) + "/decks/broken/" + name;
}

}  // namespace

TEST_CASE("each broken deck gives exactly its one error, at the right line and element", "[deck][broken]") {
  for (const Expected& e : kCorpus) {
    const std::string path = broken(e.file);
    const DeckReadResult r = read_deck(path);
    INFO(e.file << "\n" << r.diagnostics.format());
    CHECK_FALSE(r.deck.has_value());
    REQUIRE(r.diagnostics.error_count() == 1);
    const Diagnostic* d = nullptr;
    for (const auto& x : r.diagnostics.items)
      if (x.severity == Severity::error) d = &x;
    CHECK(d->file == path);
    CHECK(d->line == e.line);
    CHECK(d->element == e.element);
    CHECK(d->attribute == e.attribute);
    CHECK(d->found.find(e.found_contains) != std::string::npos);
    CHECK_FALSE(d->expected.empty());
    // The promised text form: file:line: element[@attribute]: found X, expected Y
    std::string prefix = path + (e.line > 0 ? std::string(":") + std::to_string(e.line) : std::string()) + ": " +
                         e.element + (*e.attribute ? std::string("@") + e.attribute : std::string()) + ": found ";
    CHECK(d->format().rfind(prefix, 0) == 0);
    CHECK(d->format().find(", expected " + d->expected) != std::string::npos);
  }
}

TEST_CASE("every file of the broken corpus is covered, and each says what is wrong", "[deck][broken]") {
  std::set<std::string> listed;
  for (const Expected& e : kCorpus) listed.insert(e.file);
  listed.insert("multiple_errors.xml");
  for (const auto& entry : std::filesystem::directory_iterator(broken(""))) {
    const std::string name = entry.path().filename().string();
    if (entry.path().extension() != ".xml") continue;
    INFO(name);
    CHECK(listed.count(name) == 1);
    const std::string text = read_file(entry.path().string());
    // The companion comment: on line 2 (after the declaration) or, for raw junk, as early.
    if (name != "empty.xml") CHECK(text.find("<!--") < 80);
  }
}

TEST_CASE("all errors of a file are reported, not only the first", "[deck][broken]") {
  const DeckReadResult r = read_deck(broken("multiple_errors.xml"));
  INFO(r.diagnostics.format());
  CHECK_FALSE(r.deck);
  REQUIRE(r.diagnostics.error_count() == 4);
  const std::pair<int, std::string> want[] = {
      {5, "material@poisson"}, {6, "material@density"}, {10, "interaction@restitution"}, {14, "sphere@radius"}};
  for (std::size_t i = 0; i < 4; ++i) {
    const Diagnostic& d = r.diagnostics.items[i];
    CHECK(d.line == want[i].first);
    CHECK(d.element + "@" + d.attribute == want[i].second);
  }
  CHECK(r.diagnostics.items[1].found == "'7850 lb/ft3' (unknown unit 'lb/ft3')");
  CHECK(r.diagnostics.items[1].expected == "a density (kg/m3, g/cm3; a bare number is kg/m3)");
}

TEST_CASE("an unknown model is an error that lists the known models", "[deck][broken]") {
  const DeckReadResult r = read_deck(broken("unknown_model.xml"));
  REQUIRE(r.diagnostics.error_count() == 1);
  // The catalogue grows (the diagnosis' laws): the message lists whatever it holds, base models first.
  CHECK(r.diagnostics.items[0].expected == "one of the known models: " + known_model_names());
  CHECK(known_model_names().rfind("hertz-mindlin, jkr, rolling-friction", 0) == 0);
}
