// Lab data: the Kung Pao sample loads with the paper's values, broken files give line-numbered
// errors, the writer round-trips, and the checks against the deck catch missing names and pairs.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <string>

#include "demcal/io/deck_xml.hpp"
#include "demcal/io/lab.hpp"

using namespace demcal::io;

namespace {

const std::string kSample = std::string(DEMCAL_SOURCE_DIR) + "/samples/kung-pao/lab.xml";
const std::string kDeck = std::string(DEMCAL_SOURCE_DIR) + "/samples/kung-pao/deck.xml";
const std::string kBroken = std::string(DEMCAL_TEST_DATA_DIR) + "/lab/broken/";
constexpr double kDeg = std::numbers::pi / 180.0;

LabData load_sample() {
  LabReadResult r = read_lab(kSample);
  INFO(r.diagnostics.format());
  REQUIRE(r.lab);
  return *r.lab;
}

std::string lab_text(const std::string& measurements) {
  return "<lab format=\"demcal-lab\" version=\"1\" name=\"t\"><measurements>\n" + measurements +
         "\n</measurements></lab>\n";
}

}  // namespace

TEST_CASE("the Kung Pao lab sample holds every measurement of the paper", "[lab]") {
  LabReadResult r = read_lab(kSample);
  INFO(r.diagnostics.format());
  REQUIRE(r.lab);
  CHECK(r.diagnostics.items.empty());  // not even a warning
  const LabData& lab = *r.lab;
  CHECK(lab.name == "kung pao chicken");
  CHECK(lab.count(LabKind::sliding) == 12);
  CHECK(lab.count(LabKind::rolling) == 12);
  CHECK(lab.count(LabKind::drop) == 9);
  CHECK(lab.count(LabKind::repose) == 4);
  CHECK(lab.measurements.size() == 37);

  SECTION("sliding: chicken on PMMA at 18.6 deg, stored in radians") {
    const LabMeasurement* m = lab.find(LabKind::sliding, "Chicken", "PMMA");
    REQUIRE(m);
    CHECK(m->value == Approx(0.32463).margin(5e-6));
    CHECK(m->value == Approx(18.6 * kDeg).epsilon(1e-14));
    CHECK(m->trials == 20);
    CHECK(m->setup.at("start_angle") == 0.0);
    // The paper's lab coefficient is tan(theta): 0.337 for this pair (3.2.1).
    CHECK(std::tan(m->value) == Approx(0.337).margin(5e-4));
    REQUIRE(lab.find(LabKind::sliding, "Scallion", "Scallion"));
    CHECK(lab.find(LabKind::sliding, "Scallion", "Scallion")->value == Approx(44.2 * kDeg));
  }
  SECTION("rolling: 60 deg ramp, released 200 mm up it") {
    const LabMeasurement* m = lab.find(LabKind::rolling, "Peanut", "Scallion");
    REQUIRE(m);
    CHECK(m->value == Approx(0.1125).epsilon(1e-14));
    CHECK(m->setup.at("ramp_angle") == Approx(std::numbers::pi / 3).epsilon(1e-14));
    CHECK(m->setup.at("release_distance") == Approx(0.2).epsilon(1e-14));
  }
  SECTION("drop: peanut on a peanut board rebounds 34.8 mm from 300 mm") {
    const LabMeasurement* m = lab.find(LabKind::drop, "Peanut", "Peanut");
    REQUIRE(m);
    CHECK(m->value == Approx(0.0348).epsilon(1e-14));
    CHECK(m->setup.at("drop_height") == Approx(0.3).epsilon(1e-14));
    // e = sqrt(h / H): Table 4 gives 0.341 measured.
    REQUIRE(derived_restitution(*m));
    CHECK(*derived_restitution(*m) == Approx(0.341).margin(5e-4));
    // Every Table 4 "experimentally measured e" within its rounding (0.165 for peanut-scallion is
    // sqrt(8.2 / 300) = 0.1653).
    CHECK(*derived_restitution(*lab.find(LabKind::drop, "Chicken", "PMMA")) == Approx(0.41).margin(5e-3));
    CHECK(*derived_restitution(*lab.find(LabKind::drop, "Peanut", "Scallion")) == Approx(0.165).margin(5e-4));
    // Not defined for other kinds.
    CHECK_FALSE(derived_restitution(*lab.find(LabKind::sliding, "Chicken", "PMMA")));
  }
  SECTION("repose: the mixture is an assumed blend, the single materials are particles") {
    const LabMeasurement* mix = nullptr;
    for (const auto& m : lab.measurements)
      if (m.kind == LabKind::repose && !m.blend.empty()) mix = &m;
    REQUIRE(mix);
    CHECK(mix->particle.empty());
    CHECK(mix->blend_assumed);
    REQUIRE(mix->blend.size() == 3);
    double sum = 0;
    for (const auto& b : mix->blend) sum += b.fraction;
    CHECK(sum == Approx(1.0).epsilon(1e-15));
    CHECK(mix->value == Approx(29.96 * kDeg));
    CHECK(mix->funnel == "Steel304");
    CHECK(mix->setup.at("mass") == Approx(0.25).epsilon(1e-14));
    CHECK(mix->setup.at("lift_speed") == Approx(0.02).epsilon(1e-14));
    REQUIRE(lab.find(LabKind::repose, "Scallion", "PMMA"));
    CHECK(lab.find(LabKind::repose, "Scallion", "PMMA")->value == Approx(35.89 * kDeg));
  }
  SECTION("intrinsic properties, SI") {
    const LabMaterialProperties* c = lab.material("Chicken");
    REQUIRE(c);
    CHECK(*c->density == 1085.0);
    CHECK(*c->moisture == Approx(0.3529).epsilon(1e-14));
    CHECK(*c->shear_modulus == Approx(1.19e6).epsilon(1e-14));
    CHECK(*c->poisson == 0.45);
    REQUIRE(c->sizes.size() == 3);
    CHECK(c->sizes[0].axis == "length");
    CHECK(c->sizes[0].mean == Approx(0.01732).epsilon(1e-14));
    CHECK(*c->sizes[0].std == Approx(0.00132).epsilon(1e-14));
    CHECK(*c->sizes[0].min == Approx(0.01324).epsilon(1e-14));
    CHECK(c->sizes[0].samples == 50);
    // Scallion length spread given as a CV: std = 5.24 % of 9.43 mm.
    const LabMaterialProperties* s = lab.material("Scallion");
    REQUIRE(s);
    CHECK(*s->sizes[0].std == Approx(0.0524 * 0.00943).epsilon(1e-12));
    CHECK_FALSE(s->sizes[1].std);
  }
}

TEST_CASE("broken lab files give the line and the attribute of the problem", "[lab]") {
  struct Case {
    const char* file;
    int line;
    const char* element;
    const char* attribute;
  };
  // Lines are where the offending attribute (or element) stands in the file; for malformed XML,
  // tinyxml2's: the line of the element left open (<measurement> on line 4, closed by nothing).
  const Case cases[] = {
      {"malformed.xml", 4, "document", ""},
      {"wrong-root.xml", 2, "deck", ""},
      {"bad-version.xml", 3, "lab", "version"},
      {"unknown-kind.xml", 5, "measurement", "kind"},
      {"missing-value.xml", 4, "measurement", "value"},
      {"sliding-length.xml", 5, "measurement", "value"},
      {"drop-angle.xml", 4, "measurement", "value"},
      {"blend-sum.xml", 5, "blend", ""},
      {"setup-of-other-kind.xml", 6, "setup", "drop_height"},
      {"rebound-above-drop.xml", 4, "measurement", "value"},
      {"duplicate-material.xml", 5, "material", "name"},
      {"repose-particle-and-blend.xml", 4, "measurement", "particle"},
      {"bad-poisson.xml", 4, "material", "poisson"},
  };
  for (const Case& c : cases) {
    const std::string path = kBroken + c.file;
    LabReadResult r = read_lab(path);
    INFO(c.file << "\n" << r.diagnostics.format());
    CHECK_FALSE(r.lab);
    REQUIRE(r.diagnostics.error_count() == 1);
    const Diagnostic& d = r.diagnostics.items.front();
    CHECK(d.severity == Severity::error);
    CHECK(d.file == path);
    CHECK(d.line == c.line);
    CHECK(d.element == c.element);
    CHECK(d.attribute == c.attribute);
    CHECK(d.format().rfind(path + ":" + std::to_string(c.line) + ": ", 0) == 0);
  }
}

TEST_CASE("the unit's dimension must match the kind, and the message says both", "[lab]") {
  LabReadResult r = read_lab(kBroken + "sliding-length.xml");
  REQUIRE(r.diagnostics.error_count() == 1);
  const Diagnostic& d = r.diagnostics.items.front();
  CHECK(d.found == "'18.6 mm'");
  CHECK(d.expected.find("angle") != std::string::npos);
  CHECK(d.expected.find("length") != std::string::npos);
}

TEST_CASE("every problem of a file is reported, each on its own line", "[lab]") {
  LabReadResult r = read_lab(kBroken + "several-errors.xml");
  INFO(r.diagnostics.format());
  CHECK_FALSE(r.lab);
  REQUIRE(r.diagnostics.error_count() == 3);
  CHECK(r.diagnostics.items[0].line == 4);
  CHECK(r.diagnostics.items[0].attribute == "value");
  CHECK(r.diagnostics.items[1].line == 5);
  CHECK(r.diagnostics.items[1].attribute == "trials");
  CHECK(r.diagnostics.items[2].line == 6);
  CHECK(r.diagnostics.items[2].attribute == "particle");
}

TEST_CASE("blend fractions may miss 1 by at most 0.5 %", "[lab]") {
  auto blend = [](const char* a, const char* b) {
    return lab_text(std::string("<measurement kind=\"repose\" surface=\"PMMA\" value=\"30 deg\"><blend>") +
                    "<component type=\"Chicken\" fraction=\"" + a + "\"/>" +
                    "<component type=\"Peanut\" fraction=\"" + b + "\"/></blend></measurement>");
  };
  CHECK(read_lab_string(blend("0.5", "0.504"), "t.xml").lab);   // 0.4 % off
  CHECK_FALSE(read_lab_string(blend("0.5", "0.506"), "t.xml").lab);  // 0.6 % off
  CHECK(read_lab_string(blend("60 %", "40 %"), "t.xml").lab);
  // The same type twice is an error even when the fractions sum to 1.
  CHECK_FALSE(read_lab_string(blend("0.5", "0.5").replace(blend("0.5", "0.5").find("Peanut"), 6, "Chicken"),
                              "t.xml").lab);
}

TEST_CASE("a board's layout is a set-up value of the board tests, not of the pile", "[lab]") {
  // One measurement of `kind` on `surface` with the set-up attributes `setup`.
  const auto read = [](const char* kind, const char* surface, const char* value, const char* setup) {
    return read_lab_string(lab_text(std::string("<measurement kind=\"") + kind +
                                    "\" particle=\"Peanut\" surface=\"" + surface + "\" value=\"" +
                                    value + "\"><setup " + setup + "/></measurement>"),
                           "t.xml");
  };
  LabReadResult r = read("rolling", "Peanut", "94 mm", "board_pitch=\"1.2\" board_random_share=\"50 %\"");
  INFO(r.diagnostics.format());
  REQUIRE(r.lab);
  CHECK(r.lab->measurements[0].setup.at("board_pitch") == Approx(1.2).epsilon(1e-14));
  CHECK(r.lab->measurements[0].setup.at("board_random_share") == Approx(0.5).epsilon(1e-14));
  // A share above 100 %, a pitch below half a diameter, and a board layout on a pile (its plate
  // is PMMA), are errors.
  for (const auto& [bad, attribute] :
       {std::pair{read("drop", "Peanut", "34.8 mm", "board_random_share=\"1.5\""), "board_random_share"},
        std::pair{read("drop", "Peanut", "34.8 mm", "board_pitch=\"0.01\""), "board_pitch"},
        std::pair{read("repose", "PMMA", "28 deg", "board_pitch=\"1.2\""), "board_pitch"}}) {
    CHECK_FALSE(bad.lab);
    REQUIRE(bad.diagnostics.error_count() == 1);
    CHECK(bad.diagnostics.items[0].attribute == attribute);
  }
}

TEST_CASE("unknown attributes and elements are warnings, not errors", "[lab]") {
  LabReadResult r = read_lab_string(
      lab_text("<measurement kind=\"drop\" particle=\"Chicken\" surface=\"PMMA\" value=\"50.5 mm\" "
               "operator=\"HS\"><camera fps=\"500\"/></measurement>"),
      "t.xml");
  INFO(r.diagnostics.format());
  REQUIRE(r.lab);
  CHECK(r.diagnostics.warning_count() == 2);
  CHECK(r.lab->measurements.size() == 1);
}

TEST_CASE("the lab writer is deterministic and reads back the same data", "[lab]") {
  const LabData lab = load_sample();
  const std::string text = write_lab_string(lab);
  CHECK(write_lab_string(lab) == text);
  LabReadResult back = read_lab_string(text, "written.xml");
  INFO(back.diagnostics.format());
  REQUIRE(back.lab);
  CHECK(back.diagnostics.items.empty());
  CHECK(*back.lab == lab);  // every double bit-identical: operator== compares them exactly
  CHECK(write_lab_string(*back.lab) == text);
}

TEST_CASE("lab data are checked against the deck they calibrate", "[lab]") {
  const LabData lab = load_sample();
  DeckReadResult dr = read_deck(kDeck);
  INFO(dr.diagnostics.format());
  REQUIRE(dr.deck);
  const Deck& deck = *dr.deck;
  CHECK(validate_lab_against_deck(lab, deck, "lab.xml").items.empty());

  SECTION("an unknown particle and surface are errors at the measurement's line") {
    LabData bad = lab;
    bad.measurements[0].particle = "Tofu";
    bad.measurements[1].surface = "Wok";
    Diagnostics d = validate_lab_against_deck(bad, deck, "lab.xml");
    INFO(d.format());
    REQUIRE(d.error_count() == 2);
    CHECK(d.items[0].attribute == "particle");
    CHECK(d.items[0].line == lab.measurements[0].source.line);
    CHECK(d.items[0].line > 0);
    CHECK(d.items[1].attribute == "surface");
    CHECK(d.items[1].found == "'Wok'");
  }
  SECTION("a blend component must be a particle type, the funnel a material") {
    LabData bad = lab;
    for (auto& m : bad.measurements)
      if (!m.blend.empty()) {
        m.blend[1].type = "Cashew";
        m.funnel = "Copper";
      }
    Diagnostics d = validate_lab_against_deck(bad, deck, "lab.xml");
    INFO(d.format());
    CHECK(d.error_count() == 2);
  }
  SECTION("a measurement whose pair the deck does not define is an error") {
    Deck no_pair = deck;
    std::erase_if(no_pair.interactions, [](const Interaction& i) { return i.same_pair("Peanut", "Scallion"); });
    Diagnostics d = validate_lab_against_deck(lab, no_pair, "lab.xml");
    INFO(d.format());
    // Peanut on a scallion board: sliding, rolling, drop; scallion on a peanut board: sliding,
    // rolling; the mixture pile does not touch the pair through the surface (PMMA).
    CHECK(d.error_count() == 5);
  }
  SECTION("a board layout on a plate is an error at the measurement's line") {
    LabData bad = lab;
    auto& m = bad.measurements[0];  // sliding, chicken on PMMA
    REQUIRE(m.surface == "PMMA");
    m.setup["board_random_share"] = 0.2;
    Diagnostics d = validate_lab_against_deck(bad, deck, "lab.xml");
    INFO(d.format());
    REQUIRE(d.error_count() == 1);
    CHECK(d.items[0].attribute == "board_random_share");
    CHECK(d.items[0].line == m.source.line);
    CHECK_THAT(d.format(), Catch::Contains("a bulk surface"));
  }
}
