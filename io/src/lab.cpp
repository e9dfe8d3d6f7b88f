// Lab data: reader, checks against a deck, writer (see lab.hpp and docs/lab-format.md).
//
// Shape of the reader, as the deck reader's: tinyxml2 parses (malformed XML is one diagnostic),
// then one function per element reads its attributes through typed helpers that report what is
// wrong and return nothing, so reading goes on and every problem of the file is reported at once.
// A measurement with a bad attribute is still read as far as it goes, so one typo gives one message.
#include "demcal/io/lab.hpp"
#include "xml_diagnostics.hpp"

#include <tinyxml2.h>

#include <charconv>
#include <cmath>
#include <fstream>
#include <numbers>
#include <set>
#include <sstream>

#include "deck_xml_internal.hpp"
#include "demcal/io/atomic_file.hpp"
#include "diagnostics_internal.hpp"
#include "value_range.hpp"
#include "demcal/io/units.hpp"

namespace demcal::io {

std::string_view lab_kind_name(LabKind k) {
  switch (k) {
    case LabKind::sliding: return "sliding";
    case LabKind::rolling: return "rolling";
    case LabKind::drop: return "drop";
    case LabKind::repose: return "repose";
  }
  return "sliding";
}

std::optional<LabKind> parse_lab_kind(std::string_view name) {
  for (LabKind k : {LabKind::sliding, LabKind::rolling, LabKind::drop, LabKind::repose})
    if (lab_kind_name(k) == name) return k;
  return std::nullopt;
}

const LabMaterialProperties* LabData::material(const std::string& n) const {
  for (const auto& m : materials)
    if (m.name == n) return &m;
  return nullptr;
}

std::size_t LabData::count(LabKind k) const {
  std::size_t n = 0;
  for (const auto& m : measurements) n += m.kind == k ? 1 : 0;
  return n;
}

const LabMeasurement* LabData::find(LabKind kind, const std::string& particle,
                                    const std::string& surface) const {
  for (const auto& m : measurements)
    if (m.kind == kind && m.particle == particle && m.surface == surface) return &m;
  return nullptr;
}

std::optional<double> derived_restitution(const LabMeasurement& m) {
  const auto h = m.setup.find("drop_height");
  if (m.kind != LabKind::drop || h == m.setup.end() || !(h->second > 0)) return std::nullopt;
  return std::sqrt(m.value / h->second);
}

namespace {

using tinyxml2::XMLAttribute;
using tinyxml2::XMLElement;

/// Blend fractions must sum to 1 within this (0.5 %): fractions written to 3 digits still pass.
constexpr double kBlendSumTolerance = 0.005;

using detail::kAcuteAngle;
using detail::kNonNegative;
using detail::kPoisson;
using detail::kPositive;
using detail::kStartAngle;
using detail::kUnitFraction;
using detail::quote;
using detail::Range;
using detail::SetupSpec;
constexpr Range kBlendFraction{0.0, 1.0, true, false, "a fraction in (0, 1] (or (0, 100] %)"};

/// How a cluster board was laid (a bulk surface; nothing on a plate): the lattice pitch over the
/// pieces' volume-equivalent diameter (bounded, lab.hpp), and the share of pieces glued at random
/// rather than flat.
// The text repeats kBoardPitchMin .. kBoardPitchMax (a constexpr text cannot be formatted).
constexpr Range kBoardPitchRange{kBoardPitchMin, kBoardPitchMax, false, false, "a pitch in [0.5, 4] (times the pieces' equivalent diameter)"};
constexpr SetupSpec kBoardPitch{"board_pitch", Dimension::dimensionless, kBoardPitchRange};
constexpr SetupSpec kBoardRandomShare{"board_random_share", Dimension::fraction, kUnitFraction};

/// The set-up names of each kind (experiment-format.md). Anything else is an error: a misspelt
/// set-up value silently replaced by the rig's default would calibrate against the wrong test.
std::vector<SetupSpec> setup_specs(LabKind k) {
  switch (k) {
    case LabKind::sliding:
      return {{"start_angle", Dimension::angle, kStartAngle},
              {"tilt_rate", Dimension::angular_velocity, kNonNegative},
              kBoardPitch, kBoardRandomShare};
    case LabKind::rolling:
      return {{"ramp_angle", Dimension::angle, kAcuteAngle},
              {"release_distance", Dimension::length, kPositive}, kBoardPitch, kBoardRandomShare};
    case LabKind::drop:
      return {{"drop_height", Dimension::length, kPositive}, kBoardPitch, kBoardRandomShare};
    case LabKind::repose:
      return {{"mass", Dimension::mass, kPositive}, {"lift_speed", Dimension::velocity, kPositive}};
  }
  return {};
}

Dimension value_dimension(LabKind k) {
  return (k == LabKind::sliding || k == LabKind::repose) ? Dimension::angle : Dimension::length;
}

std::string join(const std::vector<std::string>& names) { return join_names(names); }

class LabReader {
 public:
  explicit LabReader(std::string file) : file_(std::move(file)) {}

  LabReadResult read(const std::string& text) {
    tinyxml2::XMLDocument doc;
    const XMLElement* root = xml_.parse(doc, text, "<lab format=\"demcal-lab\">");
    if (!root) return {std::nullopt, diag_};
    read_root(root);
    LabReadResult r;
    r.diagnostics = diag_;
    if (!diag_.has_errors()) r.lab = std::move(lab_);
    return r;
  }

 private:
  void error(const XMLElement* e, const char* attribute, std::string found, std::string expected) {
    xml_.error(e, attribute, std::move(found), std::move(expected));
  }
  void warning(const XMLElement* e, const char* attribute, std::string found,
               std::string expected) {
    xml_.warning(e, attribute, std::move(found), std::move(expected));
  }
  void check_attributes(const XMLElement* e, const std::vector<std::string>& known) {
    xml_.check_attributes(e, known);
  }
  void unknown_element(const XMLElement* e, const char* parent, const char* expected) {
    warning(e, nullptr, "an unknown element <" + std::string(e->Name()) + "> in <" + parent +
            "> (ignored)", expected);
  }

  std::optional<std::string> text(const XMLElement* e, const char* name, bool required) {
    return xml_.text(e, name, required);
  }

  std::optional<double> scalar(const XMLElement* e, const char* name, Dimension d, Range r,
                               bool required) {
    const char* v = e->Attribute(name);
    if (!v) {
      if (required)
        error(e, name, "", std::string("a ") + std::string(dimension_name(d)) + " (" +
                               accepted_units(d) + ")");
      return std::nullopt;
    }
    ParsedValue p = parse_scalar(v, d);
    if (!p.value) {
      error(e, name, quote(v), p.error);
      return std::nullopt;
    }
    if (r.text && !r.contains(*p.value)) {
      error(e, name, quote(v), r.text);
      return std::nullopt;
    }
    return p.value;
  }

  std::optional<int> integer(const XMLElement* e, const char* name, int min_value) {
    const char* v = e->Attribute(name);
    if (!v) return std::nullopt;
    const std::string_view s(v);
    int out = 0;
    auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
    if (ec != std::errc() || end != s.data() + s.size() || out < min_value) {
      error(e, name, quote(s), "an integer >= " + std::to_string(min_value));
      return std::nullopt;
    }
    return out;
  }

  std::optional<bool> boolean(const XMLElement* e, const char* name) {
    const char* v = e->Attribute(name);
    if (!v) return std::nullopt;
    if (std::string_view(v) == "true") return true;
    if (std::string_view(v) == "false") return false;
    error(e, name, quote(v), "true or false");
    return std::nullopt;
  }

  void read_root(const XMLElement* root) {
    if (std::string_view(root->Name()) != "lab") {
      error(root, nullptr, "<" + std::string(root->Name()) + ">", "the root element <lab>");
      return;
    }
    check_attributes(root, {"format", "version", "name", "reference"});
    const auto format = text(root, "format", true);
    if (format && *format != "demcal-lab") error(root, "format", quote(*format), "'demcal-lab'");
    const auto version = text(root, "version", true);
    if (version && *version != "1") error(root, "version", quote(*version), "'1'");
    lab_.name = text(root, "name", false).value_or("");
    lab_.reference = text(root, "reference", false).value_or("");
    for (const XMLElement* e = root->FirstChildElement(); e; e = e->NextSiblingElement()) {
      const std::string_view n = e->Name();
      if (n == "materials") read_materials(e);
      else if (n == "measurements") read_measurements(e);
      else unknown_element(e, "lab", "<materials> or <measurements>");
    }
  }

  void read_materials(const XMLElement* parent) {
    for (const XMLElement* e = parent->FirstChildElement(); e; e = e->NextSiblingElement()) {
      if (std::string_view(e->Name()) != "material") {
        unknown_element(e, "materials", "<material>");
        continue;
      }
      check_attributes(e, {"name", "density", "moisture", "shear_modulus", "poisson"});
      LabMaterialProperties m;
      m.source.line = e->GetLineNum();
      m.name = text(e, "name", true).value_or("");
      if (!m.name.empty() && lab_.material(m.name))
        error(e, "name", quote(m.name), "a material name not used before");
      m.density = scalar(e, "density", Dimension::density, kPositive, false);
      m.moisture = scalar(e, "moisture", Dimension::fraction, kUnitFraction, false);
      m.shear_modulus = scalar(e, "shear_modulus", Dimension::pressure, kPositive, false);
      m.poisson = scalar(e, "poisson", Dimension::dimensionless, kPoisson, false);
      for (const XMLElement* s = e->FirstChildElement(); s; s = s->NextSiblingElement()) {
        if (std::string_view(s->Name()) != "size") {
          unknown_element(s, "material", "<size>");
          continue;
        }
        read_size(s, m);
      }
      lab_.materials.push_back(std::move(m));
    }
  }

  void read_size(const XMLElement* e, LabMaterialProperties& m) {
    check_attributes(e, {"axis", "mean", "std", "cv", "min", "max", "samples"});
    LabSize s;
    if (auto axis = text(e, "axis", true)) {
      if (*axis != "length" && *axis != "width" && *axis != "height")
        error(e, "axis", quote(*axis), "length, width or height");
      for (const auto& other : m.sizes)
        if (other.axis == *axis) error(e, "axis", quote(*axis), "each axis at most once");
      s.axis = *axis;
    }
    const auto mean = scalar(e, "mean", Dimension::length, kPositive, true);
    s.mean = mean.value_or(0.0);
    s.std = scalar(e, "std", Dimension::length, kNonNegative, false);
    if (const auto cv = scalar(e, "cv", Dimension::fraction, kNonNegative, false)) {
      if (e->Attribute("std")) error(e, "cv", quote(e->Attribute("cv")), "std or cv, not both");
      else if (mean) s.std = *cv * *mean;
    }
    s.min = scalar(e, "min", Dimension::length, kPositive, false);
    s.max = scalar(e, "max", Dimension::length, kPositive, false);
    if (mean && s.min && *s.min > *mean)
      error(e, "min", quote(e->Attribute("min")), "min <= mean");
    if (mean && s.max && *s.max < *mean)
      error(e, "max", quote(e->Attribute("max")), "max >= mean");
    s.samples = integer(e, "samples", 1).value_or(0);
    m.sizes.push_back(std::move(s));
  }

  void read_measurements(const XMLElement* parent) {
    for (const XMLElement* e = parent->FirstChildElement(); e; e = e->NextSiblingElement()) {
      if (std::string_view(e->Name()) != "measurement") {
        unknown_element(e, "measurements", "<measurement>");
        continue;
      }
      read_measurement(e);
    }
  }

  void read_measurement(const XMLElement* e) {
    check_attributes(e, {"kind", "particle", "surface", "funnel", "value", "std", "trials", "note"});
    LabMeasurement m;
    m.source.line = e->GetLineNum();
    std::optional<LabKind> kind;
    if (auto k = text(e, "kind", true)) {
      kind = parse_lab_kind(*k);
      if (!kind) error(e, "kind", quote(*k), "sliding, rolling, drop or repose");
    }
    m.particle = text(e, "particle", false).value_or("");
    m.surface = text(e, "surface", true).value_or("");
    m.note = text(e, "note", false).value_or("");
    m.trials = integer(e, "trials", 1).value_or(0);

    const XMLElement* setup = nullptr;
    const XMLElement* blend = nullptr;
    for (const XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
      const std::string_view n = c->Name();
      const XMLElement*& slot = n == "setup" ? setup : blend;
      if (n != "setup" && n != "blend") {
        unknown_element(c, "measurement", "<setup> or <blend>");
      } else if (slot) {
        warning(c, nullptr, "a second <" + std::string(n) + "> (ignored)", "at most one");
      } else {
        slot = c;
      }
    }
    if (!kind) {
      // Without a kind neither the value's dimension nor the set-up names are known; what can be
      // checked without them (the blend) still is.
      if (blend) read_blend(blend, m);
      return;
    }
    m.kind = *kind;
    const Dimension d = value_dimension(m.kind);
    const Range range = d == Dimension::angle ? kAcuteAngle : kPositive;
    const auto value = scalar(e, "value", d, range, true);
    m.value = value.value_or(0.0);
    m.std = scalar(e, "std", d, kNonNegative, false);

    if (m.kind == LabKind::repose) {
      m.funnel = text(e, "funnel", false).value_or("");
      if (blend) read_blend(blend, m);
      if (blend && !m.particle.empty())
        error(e, "particle", quote(m.particle), "a particle or a <blend>, not both");
      if (!blend && m.particle.empty()) error(e, "particle", "", "a particle type or a <blend>");
    } else {
      if (m.particle.empty()) error(e, "particle", "", "a particle type");
      if (e->Attribute("funnel"))
        error(e, "funnel", quote(e->Attribute("funnel")), "no funnel (repose tests only)");
      if (blend)
        error(blend, nullptr, "a <blend> in a " + std::string(lab_kind_name(m.kind)) + " test",
              "a blend in repose tests only");
    }
    if (setup) read_setup(setup, m);
    const auto h = m.setup.find("drop_height");
    if (m.kind == LabKind::drop && value && h != m.setup.end() && *value >= h->second)
      error(e, "value", quote(e->Attribute("value")),
            "a rebound height below the drop height " + format_scalar(h->second, Dimension::length));
    lab_.measurements.push_back(std::move(m));
  }

  void read_setup(const XMLElement* e, LabMeasurement& m) {
    const auto specs = setup_specs(m.kind);
    std::vector<std::string> names;
    for (const auto& s : specs) names.push_back(s.name);
    for (const XMLAttribute* a = e->FirstAttribute(); a; a = a->Next()) {
      const SetupSpec* spec = nullptr;
      for (const auto& s : specs)
        if (std::string_view(s.name) == a->Name()) spec = &s;
      if (!spec) {
        diag_.error(file_, a->GetLineNum(), e->Name(), a->Name(),
                    "a set-up value a " + std::string(lab_kind_name(m.kind)) + " test does not have",
                    "one of " + join(names));
        continue;
      }
      if (auto v = scalar(e, spec->name, spec->dimension, spec->range, false))
        m.setup[spec->name] = *v;
    }
  }

  void read_blend(const XMLElement* e, LabMeasurement& m) {
    check_attributes(e, {"assumed"});
    m.blend_assumed = boolean(e, "assumed").value_or(false);
    double sum = 0.0;
    bool complete = true;  // every fraction read: only then is the sum meaningful
    for (const XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
      if (std::string_view(c->Name()) != "component") {
        unknown_element(c, "blend", "<component>");
        continue;
      }
      check_attributes(c, {"type", "fraction"});
      LabBlendComponent b;
      b.type = text(c, "type", true).value_or("");
      for (const auto& other : m.blend)
        if (!b.type.empty() && other.type == b.type)
          error(c, "type", quote(b.type), "each particle type at most once in a blend");
      const auto f = scalar(c, "fraction", Dimension::fraction, kBlendFraction, true);
      complete = complete && f.has_value();
      b.fraction = f.value_or(0.0);
      sum += b.fraction;
      m.blend.push_back(std::move(b));
    }
    if (m.blend.empty()) {
      error(e, nullptr, "a blend without components", "one <component> per particle type");
    } else if (complete && std::fabs(sum - 1.0) > kBlendSumTolerance) {
      error(e, nullptr, "mass fractions summing to " + format_number(sum),
            "fractions summing to 1 within 0.5 %");
    }
  }

  std::string file_;
  Diagnostics diag_;
  XmlDiagnostics xml_{file_, diag_};
  LabData lab_;
};

// ---- writer ----

std::string attr(const char* name, const std::string& value) {
  return std::string(" ") + name + "=\"" + detail::xml_escape(value) + "\"";
}

}  // namespace

LabReadResult read_lab_string(const std::string& text, const std::string& file_name) {
  try {
    return LabReader(file_name).read(text);
  } catch (const std::exception& ex) {
    // Nothing escapes as an exception (e.g. bad_alloc on a huge file): one diagnostic instead.
    LabReadResult r;
    r.diagnostics.error(file_name, 0, "document", "", ex.what(), "a readable lab file");
    return r;
  }
}

LabReadResult read_lab(const std::string& path) {
  std::string text;
  try {
    text = read_file(path);  // a folder or a missing file: "cannot read 'x': Is a directory"
  } catch (const std::exception& ex) {
    LabReadResult r;
    r.diagnostics.error(path, 0, "document", "", ex.what(), "a readable lab file");
    return r;
  }
  return read_lab_string(text, path);
}

Diagnostics validate_lab_against_deck(const LabData& lab, const Deck& deck,
                                      const std::string& file_name) {
  Diagnostics d;
  for (const auto& m : lab.materials)
    if (!deck.material(m.name))
      d.error(file_name, m.source.line, "material", "name", quote(m.name), "a material of the deck");
  for (const auto& m : lab.measurements) {
    const int line = m.source.line;
    const Material* surface = deck.material(m.surface);
    if (!surface)
      d.error(file_name, line, "measurement", "surface", quote(m.surface), "a material of the deck");
    if (!m.funnel.empty() && !deck.material(m.funnel))
      d.error(file_name, line, "measurement", "funnel", quote(m.funnel), "a material of the deck");
    // A plate has no pieces to lay: a board value there would be reported and do nothing.
    if (surface && surface->type == MaterialType::equipment)
      for (const SetupSpec& b : {kBoardPitch, kBoardRandomShare})
        if (m.setup.count(b.name))
          d.error(file_name, line, "measurement", b.name, quote(m.surface),
                  "a bulk surface (a cluster board): an equipment surface is a plate");
    // The particle types the test puts on the surface: the one tested, or the blend's.
    std::vector<std::pair<std::string, const char*>> types;
    if (!m.particle.empty()) types.push_back({m.particle, "particle"});
    for (const auto& b : m.blend) types.push_back({b.type, "blend"});
    for (const auto& [name, where] : types) {
      const ParticleType* t = deck.particle_type(name);
      if (!t) {
        d.error(file_name, line, "measurement", where, quote(name), "a particle type of the deck");
        continue;
      }
      for (const std::string* other : {&m.surface, &m.funnel}) {
        if (other->empty() || !deck.material(*other)) continue;
        if (!deck.interaction(t->material, *other))
          d.error(file_name, line, "measurement", other == &m.surface ? "surface" : "funnel",
                  quote(*other), "a material the deck has an interaction " + t->material + "-" +
                  *other + " for");
      }
    }
  }
  return d;
}

std::string write_lab_string(const LabData& lab) {
  std::string s = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<lab format=\"demcal-lab\" version=\"1\"";
  s += attr("name", lab.name);
  if (!lab.reference.empty()) s += attr("reference", lab.reference);
  s += ">\n";
  auto opt = [](const char* name, const std::optional<double>& v, Dimension d) {
    if (!v) return std::string();
    return attr(name, d == Dimension::dimensionless ? format_number(*v) : format_scalar(*v, d));
  };
  s += "  <materials>\n";
  for (const auto& m : lab.materials) {
    s += "    <material" + attr("name", m.name) + opt("density", m.density, Dimension::density) +
         opt("moisture", m.moisture, Dimension::fraction) +
         opt("shear_modulus", m.shear_modulus, Dimension::pressure) +
         opt("poisson", m.poisson, Dimension::dimensionless);
    if (m.sizes.empty()) {
      s += "/>\n";
      continue;
    }
    s += ">\n";
    for (const auto& z : m.sizes) {
      s += "      <size" + attr("axis", z.axis) + attr("mean", format_scalar(z.mean, Dimension::length)) +
           opt("std", z.std, Dimension::length) + opt("min", z.min, Dimension::length) +
           opt("max", z.max, Dimension::length);
      if (z.samples > 0) s += attr("samples", std::to_string(z.samples));
      s += "/>\n";
    }
    s += "    </material>\n";
  }
  s += "  </materials>\n  <measurements>\n";
  for (const auto& m : lab.measurements) {
    const Dimension d = value_dimension(m.kind);
    s += "    <measurement" + attr("kind", std::string(lab_kind_name(m.kind)));
    if (!m.particle.empty()) s += attr("particle", m.particle);
    s += attr("surface", m.surface);
    if (!m.funnel.empty()) s += attr("funnel", m.funnel);
    s += attr("value", format_scalar(m.value, d)) + opt("std", m.std, d);
    if (m.trials > 0) s += attr("trials", std::to_string(m.trials));
    if (!m.note.empty()) s += attr("note", m.note);
    if (m.setup.empty() && m.blend.empty()) {
      s += "/>\n";
      continue;
    }
    s += ">\n";
    if (!m.blend.empty()) {
      s += "      <blend" + attr("assumed", m.blend_assumed ? "true" : "false") + ">\n";
      for (const auto& b : m.blend)
        s += "        <component" + attr("type", b.type) +
             attr("fraction", format_scalar(b.fraction, Dimension::fraction)) + "/>\n";
      s += "      </blend>\n";
    }
    if (!m.setup.empty()) {
      s += "      <setup";
      const auto specs = setup_specs(m.kind);
      for (const auto& [name, v] : m.setup) {  // std::map: sorted by name, deterministic
        Dimension sd = Dimension::dimensionless;
        for (const auto& sp : specs)
          if (name == sp.name) sd = sp.dimension;
        s += attr(name.c_str(), sd == Dimension::dimensionless ? format_number(v) : format_scalar(v, sd));
      }
      s += "/>\n";
    }
    s += "    </measurement>\n";
  }
  s += "  </measurements>\n</lab>\n";
  return s;
}

}  // namespace demcal::io
