// Experiment files: the reader of the experiment XML, its deck and its CSV recording
// (experiment.hpp, docs/experiment-format.md).
//
// Shape of the reader, as the lab reader's: every check reports into one Diagnostics and reading
// goes on, so one run shows every problem of the three files. The kind decides everything else (the
// set-up names, the columns and their dimensions, whether time must increase), so the table of
// kinds below is the whole of the format's per-kind rules. The CSV is read by experiment_csv.cpp.
#include "demcal/io/experiment.hpp"

#include <tinyxml2.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <numbers>
#include <sstream>

#include "demcal/io/deck_xml.hpp"
#include "xml_diagnostics.hpp"
#include "experiment_internal.hpp"

namespace demcal::io {

namespace experiment_detail {

using detail::kAcuteAngle;
using detail::kNonNegative;
using detail::kPositive;
using detail::kStartAngle;

const std::vector<KindSpec>& kind_specs() {
  static const std::vector<KindSpec> specs = {
      {"drop",
       {{"drop_height", Dimension::length, kPositive}},
       {{nullptr, Dimension::time, true}, {"z", Dimension::length, true}, {"x", Dimension::length, false}},
       true},
      {"drop-series",
       {},
       {{"drop_height", Dimension::length, true}, {"rebound_height", Dimension::length, true}},
       false},
      {"sliding",
       {{"start_angle", Dimension::angle, kStartAngle},
        {"tilt_rate", Dimension::angular_velocity, kNonNegative}},
       {{nullptr, Dimension::time, true}, {"s", Dimension::length, true}},
       true},
      {"rolling",
       {{"ramp_angle", Dimension::angle, kAcuteAngle},
        {"release_distance", Dimension::length, kPositive}},
       {{nullptr, Dimension::time, true}, {"s", Dimension::length, true}},
       true},
      {"repose",
       // The spec's two, then the funnel a lab reports with its piles (an extension: the repose
       // rig's own set-up values, docs/diagnosis.md; the rig's defaults where they are absent).
       {{"mass", Dimension::mass, kPositive},
        {"lift_speed", Dimension::velocity, kPositive},
        {"funnel_top_diameter", Dimension::length, kPositive},
        {"funnel_outlet_diameter", Dimension::length, kPositive},
        {"funnel_cone_height", Dimension::length, kPositive},
        {"funnel_spout_length", Dimension::length, kNonNegative},
        {"outlet_gap", Dimension::length, kNonNegative},
        {"settle_time", Dimension::time, kNonNegative}},
       {{"r", Dimension::length, true}, {"h", Dimension::length, true}},
       false},
  };
  return specs;
}

const KindSpec* find_kind(std::string_view kind) {
  for (const auto& k : kind_specs())
    if (kind == k.kind) return &k;
  return nullptr;
}

}  // namespace experiment_detail

namespace {

using namespace experiment_detail;
using tinyxml2::XMLAttribute;
using tinyxml2::XMLElement;

/// Blend fractions must sum to 1 within this (0.5 %), as in lab files.
constexpr double kBlendSumTolerance = 0.005;

/// Six significant digits: a sum of fractions as the user would write it (0.9, not 0.8999999999999999).
std::string short_number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

class ExperimentReader {
 public:
  explicit ExperimentReader(std::filesystem::path path) : path_(std::move(path)), file_(path_.string()) {
    exp_.file = path_;
  }

  Experiment read() {
    std::ifstream in(path_, std::ios::binary);
    if (!in) {
      diag_.error(file_, 0, "document", "",
                  "no readable file (tried " + absolute_text(path_) + ")", "an experiment file");
      throw ExperimentError(diag_);
    }
    std::ostringstream text;
    text << in.rdbuf();
    const std::string s = text.str();
    tinyxml2::XMLDocument doc;
    if (const XMLElement* root = xml_.parse(doc, s, "<experiment format=\"demcal-experiment\">"))
      read_root(root);
    if (diag_.has_errors()) throw ExperimentError(diag_);
    exp_.warnings = diag_;
    return std::move(exp_);
  }

 private:
  static std::string absolute_text(const std::filesystem::path& p) {
    std::error_code ec;
    const auto a = std::filesystem::absolute(p, ec);
    return (ec ? p : a).lexically_normal().string();
  }

  void error(const XMLElement* e, const char* attribute, std::string found, std::string expected) {
    xml_.error(e, attribute, std::move(found), std::move(expected));
  }
  void warning(const XMLElement* e, const char* attribute, std::string found, std::string expected) {
    xml_.warning(e, attribute, std::move(found), std::move(expected));
  }
  void check_attributes(const XMLElement* e, const std::vector<std::string>& known) {
    xml_.check_attributes(e, known);
  }
  std::optional<std::string> text(const XMLElement* e, const char* name, bool required,
                                  const char* expected = "a value") {
    return xml_.text(e, name, required, expected);
  }

  void read_root(const XMLElement* root) {
    if (std::string_view(root->Name()) != "experiment") {
      error(root, nullptr, "<" + std::string(root->Name()) + ">", "the root element <experiment>");
      return;
    }
    check_attributes(root, {"format", "version", "name"});
    const auto format = text(root, "format", true, "'demcal-experiment'");
    if (format && *format != "demcal-experiment")
      error(root, "format", quote(*format), "'demcal-experiment'");
    const auto version = text(root, "version", true, "'1'");
    if (version && *version != "1") error(root, "version", quote(*version), "'1'");
    exp_.name = text(root, "name", false).value_or("");

    const XMLElement* deck = nullptr;
    const XMLElement* test = nullptr;
    const XMLElement* recording = nullptr;
    const XMLElement* noise = nullptr;
    for (const XMLElement* e = root->FirstChildElement(); e; e = e->NextSiblingElement()) {
      const std::string_view n = e->Name();
      const XMLElement** slot = n == "deck" ? &deck : n == "test" ? &test
                              : n == "recording" ? &recording : n == "noise" ? &noise : nullptr;
      if (!slot)
        warning(e, nullptr, "an unknown element <" + std::string(n) + "> (ignored)",
                "<deck>, <test>, <recording> or <noise>");
      else if (*slot)
        error(e, nullptr, "a second <" + std::string(n) + ">", "one <" + std::string(n) + ">");
      else
        *slot = e;
    }
    const bool deck_ok = deck ? read_deck_element(deck) : false;
    if (!deck) error(root, nullptr, "no <deck>", "<deck file=\"...\"/>");
    const KindSpec* kind = test ? read_test(test, deck_ok) : nullptr;
    if (!test) error(root, nullptr, "no <test>", "<test kind=\"...\" particle=\"...\" surface=\"...\">");
    if (noise) read_noise(noise);
    if (!recording) {
      error(root, nullptr, "no <recording>", "<recording file=\"...\" time=\"...\"/>");
    } else if (kind) {
      read_recording(recording, *kind);
    } else {
      // Without a kind the columns' meaning is unknown; the file is still looked for.
      check_recording_file(recording);
    }
  }

  /// Reads the deck the element names; true when it read without error.
  bool read_deck_element(const XMLElement* e) {
    check_attributes(e, {"file"});
    const auto file = text(e, "file", true, "the deck file, relative to the experiment file");
    if (!file) return false;
    exp_.deck_file = path_.parent_path() / *file;
    if (!std::filesystem::is_regular_file(exp_.deck_file)) {
      error(e, "file", quote(*file) + ": no such file (tried " + absolute_text(exp_.deck_file) + ")",
            "an existing deck file, relative to the experiment file");
      return false;
    }
    DeckReadResult r = read_deck(exp_.deck_file.string());
    diag_.append(r.diagnostics);
    if (!r.deck) {
      error(e, "file", quote(*file) + " with errors (above)", "a deck that reads without error");
      return false;
    }
    exp_.deck = std::move(*r.deck);
    return true;
  }

  const KindSpec* read_test(const XMLElement* e, bool deck_ok) {
    check_attributes(e, {"kind", "particle", "surface", "blend"});
    std::vector<std::string> kinds(experiment_kinds());
    const KindSpec* kind = nullptr;
    if (auto k = text(e, "kind", true, ("one of " + join_names(kinds)).c_str())) {
      kind = find_kind(*k);
      if (!kind) error(e, "kind", quote(*k), "one of " + join_names(kinds));
      else exp_.kind = *k;
    }
    exp_.particle = text(e, "particle", false).value_or("");
    exp_.surface = text(e, "surface", true, "a material of the deck").value_or("");

    const XMLElement* setup = nullptr;
    for (const XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
      if (std::string_view(c->Name()) != "setup")
        warning(c, nullptr, "an unknown element <" + std::string(c->Name()) + "> (ignored)", "<setup>");
      else if (setup)
        error(c, nullptr, "a second <setup>", "one <setup>");
      else
        setup = c;
    }
    // The spec puts the blend among the repose set-up values; a <test blend=".."> is read as well.
    const XMLElement* blend_at = e->Attribute("blend") ? e : nullptr;
    if (setup && setup->Attribute("blend")) {
      if (blend_at) error(setup, "blend", quote(setup->Attribute("blend")), "one blend, not two");
      blend_at = setup;
    }
    if (blend_at) exp_.blend = blend_at->Attribute("blend");
    if (kind && setup) read_setup(setup, *kind);
    if (!kind) return nullptr;

    if (!exp_.blend.empty() && std::string_view(kind->kind) != "repose")
      error(blend_at, "blend", quote(exp_.blend), "a blend in repose tests only");
    else if (!exp_.blend.empty())
      read_blend(blend_at);
    if (!exp_.blend.empty() && !exp_.particle.empty())
      error(e, "particle", quote(exp_.particle), "a particle or a blend, not both");
    if (exp_.blend.empty() && exp_.particle.empty())
      error(e, "particle", "", "a particle type of the deck");
    if (deck_ok) check_against_deck(e, blend_at);
    return kind;
  }

  void read_setup(const XMLElement* e, const KindSpec& kind) {
    std::vector<std::string> names;
    for (const auto& s : kind.setup) names.push_back(s.name);
    if (std::string_view(kind.kind) == "repose") names.push_back("blend");
    for (const XMLAttribute* a = e->FirstAttribute(); a; a = a->Next()) {
      const std::string_view n = a->Name();
      if (n == "blend") continue;  // read by read_test (an error there outside repose)
      const SetupSpec* spec = nullptr;
      for (const auto& s : kind.setup)
        if (n == s.name) spec = &s;
      if (!spec) {
        diag_.error(file_, a->GetLineNum(), e->Name(), a->Name(),
                    "a set-up value a " + std::string(kind.kind) + " test does not have",
                    names.empty() ? std::string("no set-up values") : "one of " + join_names(names));
        continue;
      }
      ParsedValue p = parse_scalar(a->Value(), spec->dimension);
      if (!p.value) error(e, spec->name, quote(a->Value()), p.error);
      else if (!spec->range.contains(*p.value)) error(e, spec->name, quote(a->Value()), spec->range.text);
      else exp_.setup[spec->name] = *p.value;
    }
  }

  void read_blend(const XMLElement* e) {
    double sum = 0.0;
    bool complete = true;
    for (std::string_view item : split_commas(exp_.blend)) {
      const auto colon = item.find(':');
      LabBlendComponent c;
      c.type = std::string(trim(item.substr(0, colon)));
      const std::optional<double> f =
          colon == std::string_view::npos ? std::nullopt : parse_cell(trim(item.substr(colon + 1)));
      if (c.type.empty() || !f || !(*f > 0.0) || *f > 1.0) {
        error(e, "blend", quote(item), "TYPE:FRACTION with 0 < FRACTION <= 1 (\"Chicken:0.6,Peanut:0.4\")");
        complete = false;
        continue;
      }
      for (const auto& other : exp_.blend_components)
        if (other.type == c.type) error(e, "blend", quote(c.type), "each particle type at most once");
      c.fraction = *f;
      sum += *f;
      exp_.blend_components.push_back(std::move(c));
    }
    if (complete && std::fabs(sum - 1.0) > kBlendSumTolerance)
      error(e, "blend", "mass fractions summing to " + short_number(sum),
            "fractions summing to 1 within 0.5 %");
  }

  void check_against_deck(const XMLElement* test, const XMLElement* blend_at) {
    const Deck& deck = exp_.deck;
    std::vector<std::string> types, materials;
    for (const auto& t : deck.particle_types) types.push_back(t.name);
    for (const auto& m : deck.materials) materials.push_back(m.name);
    const bool surface_ok = !exp_.surface.empty() && deck.material(exp_.surface);
    if (!exp_.surface.empty() && !surface_ok)
      error(test, "surface", quote(exp_.surface),
            "a material of the deck " + exp_.deck_file.filename().string() + " (" +
                join_names(materials) + ")");
    auto check_type = [&](const std::string& name, const XMLElement* e, const char* attribute) {
      const ParticleType* t = deck.particle_type(name);
      if (!t) {
        error(e, attribute, quote(name),
              "a particle type of the deck " + exp_.deck_file.filename().string() + " (" +
                  join_names(types) + ")");
        return;
      }
      if (surface_ok && !deck.interaction(t->material, exp_.surface))
        error(test, "surface", quote(exp_.surface),
              "a material the deck has an interaction " + t->material + "-" + exp_.surface + " for");
    };
    if (!exp_.particle.empty()) check_type(exp_.particle, test, "particle");
    for (const auto& c : exp_.blend_components) check_type(c.type, blend_at, "blend");
  }

  void read_noise(const XMLElement* e) {
    check_attributes(e, {"position", "value"});
    const char* attribute = e->Attribute("position") ? "position" : e->Attribute("value") ? "value" : nullptr;
    if (!attribute) {
      error(e, "position", "", "one standard deviation, absolute (\"0.2 mm\") or relative (\"1 %\")");
      return;
    }
    const std::string v = e->Attribute(attribute);
    exp_.noise.text = v;
    const std::string_view t = trim(v);
    if (!t.empty() && t.back() == '%') {
      const ParsedValue p = parse_percent(trim(t.substr(0, t.size() - 1)));
      if (!p.value || !(*p.value > 0.0))
        error(e, attribute, quote(v), "a relative noise > 0 % (\"1 %\") or a length (\"0.2 mm\")");
      else exp_.noise = {true, *p.value, v};
      return;
    }
    const ParsedValue p = parse_scalar(v, Dimension::length);
    if (!p.value)
      error(e, attribute, quote(v), p.expected + " or a percentage (\"1 %\")");
    else if (!(*p.value > 0.0))
      error(e, attribute, quote(v), "a noise > 0 (\"0.2 mm\", \"1 %\")");
    else exp_.noise = {false, *p.value, v};
  }

  /// The recording's path, or nullopt (reported) when the element names none or it does not exist.
  std::optional<std::filesystem::path> check_recording_file(const XMLElement* e) {
    const auto file = text(e, "file", true, "the recording CSV, relative to the experiment file");
    if (!file) return std::nullopt;
    exp_.recording_file = path_.parent_path() / *file;
    if (!std::filesystem::is_regular_file(exp_.recording_file)) {
      error(e, "file", quote(*file) + ": no such file (tried " + absolute_text(exp_.recording_file) + ")",
            "an existing CSV recording, relative to the experiment file");
      return std::nullopt;
    }
    return exp_.recording_file;
  }

  void read_recording(const XMLElement* e, const KindSpec& kind) {
    check_attributes(e, {"file", "time"});
    if (kind.time_series) {
      exp_.time_column = text(e, "time", false).value_or("t");
      if (exp_.time_column.empty()) error(e, "time", "", "the name of the time column (\"t\")");
    } else if (e->Attribute("time")) {
      warning(e, "time", quote(e->Attribute("time")),
              "no time column: a " + std::string(kind.kind) + " recording is not a time series");
    }
    const auto path = check_recording_file(e);
    if (!path) return;
    exp_.columns = read_recording_csv(*path, kind, exp_.time_column, diag_);
  }

  std::filesystem::path path_;
  std::string file_;
  Diagnostics diag_;
  XmlDiagnostics xml_{file_, diag_};
  Experiment exp_;
};

}  // namespace

const RecordingColumn* Experiment::column(std::string_view name) const {
  for (const auto& c : columns)
    if (c.name == name) return &c;
  return nullptr;
}

const std::vector<std::string>& experiment_kinds() {
  static const std::vector<std::string> kinds = [] {
    std::vector<std::string> k;
    for (const auto& s : experiment_detail::kind_specs()) k.push_back(s.kind);
    return k;
  }();
  return kinds;
}

bool is_time_series_kind(std::string_view kind) {
  const experiment_detail::KindSpec* k = experiment_detail::find_kind(kind);
  return k && k->time_series;
}

Experiment read_experiment(const std::filesystem::path& path) {
  try {
    return ExperimentReader(path).read();
  } catch (const ExperimentError&) {
    throw;
  } catch (const std::exception& ex) {
    // Nothing else escapes for bad input (e.g. bad_alloc on a huge file): one diagnostic instead.
    Diagnostics d;
    d.error(path.string(), 0, "document", "", ex.what(), "a readable experiment file");
    throw ExperimentError(std::move(d));
  }
}

}  // namespace demcal::io
