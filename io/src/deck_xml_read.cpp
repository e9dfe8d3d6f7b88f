// The deck reader: XML text -> Deck (SI) + every problem found, with file and line.
//
// Shape: a check of the raw bytes (empty, binary, too large), tinyxml2's parse (malformed or
// truncated XML), then one function per element kind that reads its attributes through typed
// helpers. Each helper reports what it finds wrong and returns nothing, so reading goes on and every
// problem of the file is reported at once. Items with a bad value are still kept (by name) so that
// one typo does not cascade into "undefined material" errors elsewhere. Whole-deck checks
// (references, duplicates, missing interaction pairs, the model catalogue) are validate_deck's.
// Nothing here throws out of read_deck_string: any exception becomes one diagnostic.
#include <tinyxml2.h>

#include <charconv>
#include <cmath>
#include <filesystem>
#include <set>
#include <string_view>
#include <utility>

#include "deck_xml_internal.hpp"
#include "value_range.hpp"
#include "demcal/io/atomic_file.hpp"
#include "demcal/io/deck_xml.hpp"
#include "demcal/io/model_catalog.hpp"
#include "demcal/io/stl.hpp"
#include "demcal/io/units.hpp"

namespace demcal::io {

namespace {

using tinyxml2::XMLAttribute;
using tinyxml2::XMLElement;

/// Larger decks are refused up front: the reader's memory stays bounded by a small multiple of this.
constexpr std::size_t kMaxDeckBytes = 64u << 20;

std::string quote(std::string_view s) { return quote_found(s); }

using detail::kAny;
using detail::kNonNegative;
using detail::kPoisson;
using detail::kPositive;
using detail::Range;
constexpr Range kRestitution{0.0, 1.0, true, false, "0 < restitution <= 1"};
constexpr Range kFraction{0.0, 1.0, true, false, "a fraction in (0, 1] (e.g. 20 %)"};
constexpr Range kPercent{0.0, 1.0, false, false, "a percentage in [0, 100]"};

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

class DeckReader {
 public:
  DeckReader(std::string file, std::string directory)
      : file_(std::move(file)), directory_(std::move(directory)) {}

  DeckReadResult read(const std::string& text);

 private:
  // ---- reporting ----
  void error(int line, std::string_view element, std::string_view attribute, std::string found,
             std::string expected) {
    diag_.error(file_, line, std::string(element), std::string(attribute), std::move(found),
                std::move(expected));
    if (!attribute.empty()) failed_.insert({line, std::string(attribute)});
  }
  void warning(int line, std::string_view element, std::string_view attribute, std::string found,
               std::string expected) {
    diag_.warning(file_, line, std::string(element), std::string(attribute), std::move(found),
                  std::move(expected));
  }
  /// An attribute problem: reported on the attribute's own line (tags may span lines), and
  /// remembered under the element's line so validate_deck does not report it a second time.
  void attr_error(const XMLElement* e, const XMLAttribute* a, std::string found, std::string expected) {
    diag_.error(file_, a->GetLineNum(), e->Name(), a->Name(), std::move(found), std::move(expected));
    failed_.insert({e->GetLineNum(), a->Name()});
  }

  // ---- structure ----
  /// Warn about attributes not in `known` (a deck from another tool may carry extra content).
  void check_attributes(const XMLElement* e, std::initializer_list<std::string_view> known,
                        const std::vector<std::string_view>& more = {});
  /// Warn about an element that is not known where it stands.
  void unknown_element(const XMLElement* e, std::string_view parent, std::string_view expected) {
    warning(e->GetLineNum(), e->Name(), "", "an unknown element <" + std::string(e->Name()) +
            "> in <" + std::string(parent) + "> (ignored)", std::string(expected));
  }
  void missing(const XMLElement* e, std::string_view attribute, std::string_view what) {
    error(e->GetLineNum(), e->Name(), attribute, "", std::string(what));
  }

  // ---- typed attributes (nullopt when absent or bad; bad and missing-required are reported) ----
  std::optional<std::string> text(const XMLElement* e, const char* name, bool required);
  std::optional<double> scalar(const XMLElement* e, const char* name, Dimension d, Range r,
                               bool required);
  std::optional<Vec3> vector(const XMLElement* e, const char* name, Dimension d, bool required);
  /// A direction: a non-zero vector, normalised (left as is when already unit to round-trip).
  std::optional<Vec3> direction(const XMLElement* e, const char* name, bool required);
  std::optional<Quat> quaternion(const XMLElement* e, const char* name);
  /// An integer of type T >= min_value.
  template <class T>
  std::optional<T> integer(const XMLElement* e, const char* name, T min_value, bool required);
  std::optional<std::string> choice(const XMLElement* e, const char* name,
                                    std::initializer_list<std::string_view> allowed, bool required);

  // ---- sections ----
  void read_deck(const XMLElement* root);
  void read_materials(const XMLElement* e);
  void read_interactions(const XMLElement* e);
  void read_physics(const XMLElement* e);
  void read_chain(const XMLElement* e, PhysicsChain& chain);
  void read_model(const XMLElement* e, Model& m);
  void read_particle_types(const XMLElement* e);
  void read_mass_properties(const XMLElement* e, ParticleType& t);
  void read_size_distribution(const XMLElement* e, SizeDistribution& s);
  void read_geometries(const XMLElement* e);
  void read_geometry(const XMLElement* e, Geometry& g);
  void read_kinematic(const XMLElement* e, Geometry& g);
  void read_particles(const XMLElement* e);
  void read_factory(const XMLElement* e);
  void read_simulation(const XMLElement* e);
  void read_gravity_turn(const XMLElement* e, GravityTurn& g);
  void load_mesh(const XMLElement* e, Geometry& g);

  std::string file_, directory_;
  Diagnostics diag_;
  std::set<std::pair<int, std::string>> failed_;  ///< (element line, attribute) already reported
  Deck deck_;
  detail::SectionLines lines_;
};

// ----------------------------------------------------------------------------------------------
// typed attribute helpers

void DeckReader::check_attributes(const XMLElement* e, std::initializer_list<std::string_view> known,
                                  const std::vector<std::string_view>& more) {
  for (const XMLAttribute* a = e->FirstAttribute(); a != nullptr; a = a->Next()) {
    const std::string_view n = a->Name();
    bool ok = false;
    for (auto k : known) ok = ok || k == n;
    for (auto k : more) ok = ok || k == n;
    if (ok) continue;
    std::string list;
    for (auto k : known) list += (list.empty() ? "" : ", ") + std::string(k);
    for (auto k : more) list += (list.empty() ? "" : ", ") + std::string(k);
    warning(a->GetLineNum(), e->Name(), n, "an unknown attribute (ignored)",
            "one of: " + (list.empty() ? std::string("no attributes") : list));
  }
}

std::optional<std::string> DeckReader::text(const XMLElement* e, const char* name, bool required) {
  const XMLAttribute* a = e->FindAttribute(name);
  if (a == nullptr) {
    if (required) missing(e, name, "a required attribute");
    return std::nullopt;
  }
  std::string v = a->Value();
  if (required && v.empty()) {
    attr_error(e, a, "an empty value", "a non-empty " + std::string(name));
    return std::nullopt;
  }
  return v;
}

std::optional<double> DeckReader::scalar(const XMLElement* e, const char* name, Dimension d,
                                         Range r, bool required) {
  const XMLAttribute* a = e->FindAttribute(name);
  if (a == nullptr) {
    if (required) {
      const std::string dim(dimension_name(d));
      missing(e, name, "a required attribute (" + dim + ")");
    }
    return std::nullopt;
  }
  const ParsedValue p = parse_scalar(a->Value(), d);
  if (!p.value) {
    attr_error(e, a, quote(a->Value()) + " (" + p.problem + ")", p.expected);
    return std::nullopt;
  }
  if (!r.contains(*p.value)) {
    attr_error(e, a, quote(a->Value()), r.text ? r.text : "a finite value");
    return std::nullopt;
  }
  return p.value;
}

std::optional<Vec3> DeckReader::vector(const XMLElement* e, const char* name, Dimension d,
                                       bool required) {
  const XMLAttribute* a = e->FindAttribute(name);
  if (a == nullptr) {
    if (required)
      missing(e, name, "a required attribute (three numbers, " + std::string(dimension_name(d)) + ")");
    return std::nullopt;
  }
  const ParsedVector p = parse_vector(a->Value(), d);
  if (!p.value) {
    attr_error(e, a, quote(a->Value()) + " (" + p.problem + ")", "three numbers, " + p.expected);
    return std::nullopt;
  }
  return p.value;
}

/// Normalise v unless it already has unit length to within rounding, so that a written unit vector
/// reads back bit-identical (dividing by a norm of 1 +- 1 ulp would move it).
template <std::size_t N>
std::array<double, N> normalised(std::array<double, N> v) {
  double n2 = 0;
  for (double x : v) n2 += x * x;
  const double n = std::sqrt(n2);
  if (std::abs(n - 1.0) <= 1e-14) return v;
  for (double& x : v) x /= n;
  return v;
}

std::optional<Vec3> DeckReader::direction(const XMLElement* e, const char* name, bool required) {
  const auto v = vector(e, name, Dimension::dimensionless, required);
  if (!v) return std::nullopt;
  const double n2 = (*v)[0] * (*v)[0] + (*v)[1] * (*v)[1] + (*v)[2] * (*v)[2];
  // n2 may overflow to inf for huge components; such a direction is still a direction.
  if (!(n2 > 0) || !std::isfinite(std::sqrt(n2))) {
    attr_error(e, e->FindAttribute(name), quote(e->Attribute(name)),
               n2 > 0 ? "a direction of moderate magnitude" : "a non-zero direction");
    return std::nullopt;
  }
  return normalised(*v);
}

std::optional<Quat> DeckReader::quaternion(const XMLElement* e, const char* name) {
  const XMLAttribute* a = e->FindAttribute(name);
  if (a == nullptr) return std::nullopt;
  const std::string_view s = a->Value();
  Quat q{};
  std::size_t pos = 0;
  int count = 0;
  bool bad = false;
  while (pos < s.size()) {
    while (pos < s.size() && (s[pos] == ' ' || s[pos] == '\t' || s[pos] == '\n' || s[pos] == '\r')) ++pos;
    if (pos >= s.size()) break;
    std::size_t end = pos;
    while (end < s.size() && s[end] != ' ' && s[end] != '\t' && s[end] != '\n' && s[end] != '\r') ++end;
    const ParsedValue p = parse_scalar(s.substr(pos, end - pos), Dimension::dimensionless);
    if (!p.value || count >= 4) {
      bad = true;
      break;
    }
    q[static_cast<std::size_t>(count++)] = *p.value;
    pos = end;
  }
  if (bad || count != 4) {
    attr_error(e, a, quote(s), "four finite numbers w x y z (a unit quaternion)");
    return std::nullopt;
  }
  double n2 = 0;
  for (double x : q) n2 += x * x;
  if (!(n2 > 0) || !std::isfinite(n2)) {
    attr_error(e, a, quote(s), "a non-zero quaternion w x y z");
    return std::nullopt;
  }
  return normalised(q);
}

template <class T>
std::optional<T> DeckReader::integer(const XMLElement* e, const char* name, T min_value, bool required) {
  const XMLAttribute* a = e->FindAttribute(name);
  if (a == nullptr) {
    if (required) missing(e, name, "a required attribute (an integer)");
    return std::nullopt;
  }
  std::string_view s = a->Value();
  while (!s.empty() && s.front() == ' ') s.remove_prefix(1);
  while (!s.empty() && s.back() == ' ') s.remove_suffix(1);
  T v{};
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  if (s.empty() || r.ec != std::errc() || r.ptr != s.data() + s.size() || v < min_value) {
    attr_error(e, a, quote(a->Value()),
               "a whole number >= " + std::to_string(min_value) + " (no unit)");
    return std::nullopt;
  }
  return v;
}

std::optional<std::string> DeckReader::choice(const XMLElement* e, const char* name,
                                              std::initializer_list<std::string_view> allowed,
                                              bool required) {
  const auto v = text(e, name, required);
  if (!v) return std::nullopt;
  std::string list;
  for (auto k : allowed) {
    if (k == *v) return v;
    list += (list.empty() ? "" : " | ") + std::string(k);
  }
  attr_error(e, e->FindAttribute(name), quote(*v), "one of " + list);
  return std::nullopt;
}

// ----------------------------------------------------------------------------------------------
// sections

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

void DeckReader::read_materials(const XMLElement* section) {
  check_attributes(section, {});
  for (const XMLElement* e = section->FirstChildElement(); e; e = e->NextSiblingElement()) {
    if (std::string_view(e->Name()) != "material") {
      unknown_element(e, "materials", "<material>");
      continue;
    }
    check_attributes(e, {"name", "type", "poisson", "shear_modulus", "youngs_modulus", "density",
                         "work_function"});
    Material m;
    m.source.line = e->GetLineNum();
    const auto name = text(e, "name", true);
    if (const auto t = choice(e, "type", {"bulk", "equipment"}, false))
      m.type = *t == "bulk" ? MaterialType::bulk : MaterialType::equipment;
    const auto nu = scalar(e, "poisson", Dimension::dimensionless, kPoisson, true);
    if (nu) m.poisson = *nu;
    const bool has_g = e->FindAttribute("shear_modulus") != nullptr;
    const bool has_e = e->FindAttribute("youngs_modulus") != nullptr;
    if (has_g && has_e) {
      error(e->FindAttribute("youngs_modulus")->GetLineNum(), "material", "youngs_modulus",
            "both shear_modulus and youngs_modulus", "one of them (E = 2 (1 + nu) G)");
    } else if (has_e) {
      const auto E = scalar(e, "youngs_modulus", Dimension::pressure, kPositive, true);
      if (E && nu) m.shear_modulus = *E / (2.0 * (1.0 + *nu));
    } else {
      const auto G = scalar(e, "shear_modulus", Dimension::pressure, kPositive, false);
      if (G) m.shear_modulus = *G;
      if (!has_g) missing(e, "shear_modulus", "a required attribute (pressure), or youngs_modulus");
    }
    if (const auto rho = scalar(e, "density", Dimension::density, kPositive, true)) m.density = *rho;
    if (const auto w = scalar(e, "work_function", Dimension::energy, kNonNegative, false))
      m.work_function = *w;
    // A material without a name cannot be referred to; its other problems are reported above.
    if (name) {
      m.name = *name;
      deck_.materials.push_back(std::move(m));
    }
  }
}

void DeckReader::read_interactions(const XMLElement* section) {
  lines_.interactions = section->GetLineNum();
  check_attributes(section, {});
  for (const XMLElement* e = section->FirstChildElement(); e; e = e->NextSiblingElement()) {
    if (std::string_view(e->Name()) != "interaction") {
      unknown_element(e, "interactions", "<interaction>");
      continue;
    }
    check_attributes(e, {"a", "b", "restitution", "static_friction", "rolling_friction"});
    Interaction i;
    i.source.line = e->GetLineNum();
    const auto a = text(e, "a", true);
    const auto b = text(e, "b", true);
    if (const auto v = scalar(e, "restitution", Dimension::dimensionless, kRestitution, true))
      i.restitution = *v;
    if (const auto v = scalar(e, "static_friction", Dimension::dimensionless, kNonNegative, true))
      i.static_friction = *v;
    if (const auto v = scalar(e, "rolling_friction", Dimension::dimensionless, kNonNegative, false))
      i.rolling_friction = *v;
    if (a && b) {
      i.a = *a;
      i.b = *b;
      deck_.interactions.push_back(std::move(i));
    }
  }
}

void DeckReader::read_physics(const XMLElement* section) {
  lines_.physics = section->GetLineNum();
  check_attributes(section, {});
  std::set<std::string> seen;
  for (const XMLElement* e = section->FirstChildElement(); e; e = e->NextSiblingElement()) {
    const std::string_view n = e->Name();
    if (n != "particle-particle" && n != "particle-geometry" && n != "body-forces") {
      unknown_element(e, "physics", "<particle-particle>, <particle-geometry> or <body-forces>");
      continue;
    }
    if (!seen.insert(std::string(n)).second)
      error(e->GetLineNum(), n, "", "a second <" + std::string(n) + ">",
            "one per <physics> (its models are read as well)");
    read_chain(e, n == "particle-particle"   ? deck_.physics.particle_particle
                  : n == "particle-geometry" ? deck_.physics.particle_geometry
                                             : deck_.physics.body_forces);
  }
}

void DeckReader::read_chain(const XMLElement* chain_el, PhysicsChain& chain) {
  check_attributes(chain_el, {});
  for (const XMLElement* e = chain_el->FirstChildElement(); e; e = e->NextSiblingElement()) {
    if (std::string_view(e->Name()) != "model") {
      unknown_element(e, chain_el->Name(), "<model>");
      continue;
    }
    Model m;
    m.source.line = e->GetLineNum();
    const auto name = text(e, "name", true);
    if (!name) continue;
    m.name = *name;
    read_model(e, m);
    chain.models.push_back(std::move(m));
  }
}

void DeckReader::read_model(const XMLElement* e, Model& m) {
  const ModelSpec* spec = find_model_spec(m.name);
  // An unknown model is validate_deck's error (with the list of known names); its parameters
  // cannot be parsed without knowing their dimensions, so they are not looked at.
  if (spec == nullptr) return;
  std::vector<std::string_view> names;
  for (const auto& p : spec->params) names.push_back(p.name);
  check_attributes(e, {"name", "type"}, names);
  m.type = text(e, "type", false).value_or("");
  for (const auto& p : spec->params) {
    const std::string pname(p.name);
    if (const auto v = scalar(e, pname.c_str(), p.dimension, kAny, false)) m.params[pname] = *v;
  }
  std::vector<std::string_view> pair_names;
  for (const auto& p : spec->pair_params) pair_names.push_back(p.name);
  for (const XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
    if (std::string_view(c->Name()) != "pair") {
      unknown_element(c, "model", "<pair>");
      continue;
    }
    check_attributes(c, {"a", "b"}, pair_names);
    ModelPair pair;
    pair.source.line = c->GetLineNum();
    const auto a = text(c, "a", true);
    const auto b = text(c, "b", true);
    for (const auto& p : spec->pair_params) {
      const std::string pname(p.name);
      // Required-ness and ranges are the catalogue's, checked by validate_deck.
      if (const auto v = scalar(c, pname.c_str(), p.dimension, kAny, false)) pair.values[pname] = *v;
    }
    if (a && b) {
      pair.a = *a;
      pair.b = *b;
      m.pairs.push_back(std::move(pair));
    }
  }
}

void DeckReader::read_particle_types(const XMLElement* section) {
  check_attributes(section, {});
  for (const XMLElement* e = section->FirstChildElement(); e; e = e->NextSiblingElement()) {
    if (std::string_view(e->Name()) != "particle-type") {
      unknown_element(e, "particle-types", "<particle-type>");
      continue;
    }
    check_attributes(e, {"name", "material"});
    ParticleType t;
    t.source.line = e->GetLineNum();
    const auto name = text(e, "name", true);
    t.material = text(e, "material", true).value_or("");
    bool have_size = false;
    for (const XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
      const std::string_view n = c->Name();
      if (n == "sphere") {
        check_attributes(c, {"position", "radius", "contact_radius"});
        Sphere s;
        s.position = vector(c, "position", Dimension::length, true).value_or(Vec3{0, 0, 0});
        s.radius = scalar(c, "radius", Dimension::length, kPositive, true).value_or(1.0);
        s.contact_radius =
            scalar(c, "contact_radius", Dimension::length, kPositive, false).value_or(s.radius);
        t.spheres.push_back(s);
      } else if (n == "mass-properties") {
        if (t.mass_properties)
          error(c->GetLineNum(), n, "", "a second <mass-properties>", "at most one per particle type");
        read_mass_properties(c, t);
      } else if (n == "size-distribution") {
        if (have_size)
          error(c->GetLineNum(), n, "", "a second <size-distribution>", "at most one per particle type");
        have_size = true;
        read_size_distribution(c, t.size);
      } else {
        unknown_element(c, "particle-type", "<sphere>, <mass-properties> or <size-distribution>");
      }
    }
    if (t.spheres.empty())
      error(e->GetLineNum(), "particle-type", "", "no <sphere>", "at least one <sphere position radius>");
    if (name) {
      t.name = *name;
      deck_.particle_types.push_back(std::move(t));
    }
  }
}

void DeckReader::read_mass_properties(const XMLElement* e, ParticleType& t) {
  check_attributes(e, {"mass", "inertia", "centre_of_mass", "volume", "principal_axes"});
  MassProperties mp;
  mp.mass = scalar(e, "mass", Dimension::mass, kPositive, true).value_or(1.0);
  if (const auto I = vector(e, "inertia", Dimension::inertia, true)) {
    if (!((*I)[0] > 0 && (*I)[1] > 0 && (*I)[2] > 0))
      attr_error(e, e->FindAttribute("inertia"), quote(e->Attribute("inertia")),
                 "three principal moments of inertia > 0");
    else
      mp.principal_inertia = *I;
  }
  mp.centre_of_mass = vector(e, "centre_of_mass", Dimension::length, false).value_or(Vec3{0, 0, 0});
  // m^3, a bare SI number (no volume unit is in the table; EDEM users rarely give it).
  mp.volume = scalar(e, "volume", Dimension::dimensionless, kNonNegative, false).value_or(0.0);
  mp.principal_axes = quaternion(e, "principal_axes").value_or(Quat{1, 0, 0, 0});
  t.mass_properties = mp;
}

void DeckReader::read_size_distribution(const XMLElement* e, SizeDistribution& s) {
  check_attributes(e, {"type", "mean", "std", "min", "max", "scale", "basis"});
  const int line = e->GetLineNum();
  if (const auto k = choice(e, "type", {"fixed", "normal", "lognormal", "uniform", "table"}, false)) {
    s.kind = *k == "fixed" ? SizeDistributionKind::fixed
             : *k == "normal" ? SizeDistributionKind::normal
             : *k == "lognormal" ? SizeDistributionKind::lognormal
             : *k == "uniform" ? SizeDistributionKind::uniform : SizeDistributionKind::table;
  }
  const bool uniform = s.kind == SizeDistributionKind::uniform;
  s.mean = scalar(e, "mean", Dimension::dimensionless, kPositive, false).value_or(1.0);
  s.std = scalar(e, "std", Dimension::dimensionless, kNonNegative, false).value_or(0.0);
  const auto lo = scalar(e, "min", Dimension::dimensionless, uniform ? kPositive : kNonNegative, uniform);
  const auto hi = scalar(e, "max", Dimension::dimensionless, kPositive, uniform);
  if (lo) s.min = *lo;
  if (hi) s.max = *hi;
  if (lo && hi && !(*lo < *hi))
    attr_error(e, e->FindAttribute("max"), quote(e->Attribute("max")),
               "max > min (" + format_number(*lo) + ")");
  if (const auto v = choice(e, "scale", {"radius", "volume"}, false))
    s.scaling = *v == "radius" ? SizeScaling::radius : SizeScaling::volume;
  if (const auto v = choice(e, "basis", {"number", "mass"}, false))
    s.basis = *v == "number" ? SizeBasis::number : SizeBasis::mass;
  if (s.kind == SizeDistributionKind::normal && s.min <= 0 && s.mean - 3 * s.std <= 0)
    error(line, "size-distribution", "min", "a normal distribution reaching scales <= 0 (mean - 3 std = " +
          format_number(s.mean - 3 * s.std) + ")", "a cap min > 0, or a smaller std");

  double total = 0;
  for (const XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
    if (std::string_view(c->Name()) != "entry") {
      unknown_element(c, "size-distribution", "<entry scale percent>");
      continue;
    }
    check_attributes(c, {"scale", "percent"});
    SizeTableEntry entry;
    entry.scale = scalar(c, "scale", Dimension::dimensionless, kPositive, true).value_or(1.0);
    if (const XMLAttribute* a = c->FindAttribute("percent")) {
      const ParsedValue p = parse_percent(a->Value());
      if (!p.value) attr_error(c, a, quote(a->Value()) + " (" + p.problem + ")", p.expected);
      else if (!kPercent.contains(*p.value)) attr_error(c, a, quote(a->Value()), kPercent.text);
      else entry.fraction = *p.value;
    } else {
      missing(c, "percent", "a required attribute (a percentage)");
    }
    total += entry.fraction;
    s.table.push_back(entry);
  }
  if (s.kind == SizeDistributionKind::table) {
    if (s.table.empty())
      error(line, "size-distribution", "", "no <entry> rows", "at least one <entry scale percent> for type table");
    else if (std::abs(total - 1.0) > 0.005)
      error(line, "size-distribution", "", "percentages summing to " + format_percent(total) + " %",
            "a sum of 100 % (+- 0.5)");
  } else if (!s.table.empty()) {
    warning(line, "size-distribution", "", "<entry> rows with type " + quote(e->Attribute("type") ? e->Attribute("type") : "fixed"),
            "entries only with type table (kept, unused)");
  }
}

void DeckReader::read_geometries(const XMLElement* section) {
  check_attributes(section, {});
  for (const XMLElement* e = section->FirstChildElement(); e; e = e->NextSiblingElement()) {
    const std::string_view n = e->Name();
    Geometry g;
    if (n == "plane") g.kind = Geometry::Kind::plane;
    else if (n == "box") g.kind = Geometry::Kind::box;
    else if (n == "cylinder") g.kind = Geometry::Kind::cylinder;
    else if (n == "mesh") g.kind = Geometry::Kind::mesh;
    else {
      unknown_element(e, "geometries", "<plane>, <box>, <cylinder> or <mesh>");
      continue;
    }
    g.source.line = e->GetLineNum();
    const auto name = text(e, "name", true);
    g.material = text(e, "material", true).value_or("");
    read_geometry(e, g);
    for (const XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
      const std::string_view cn = c->Name();
      if (cn == "translation" || cn == "rotation") read_kinematic(c, g);
      else unknown_element(c, n, "<translation> or <rotation>");
    }
    if (name) {
      g.name = *name;
      deck_.geometries.push_back(std::move(g));
    }
  }
}

void DeckReader::read_geometry(const XMLElement* e, Geometry& g) {
  switch (g.kind) {
    case Geometry::Kind::plane:
      check_attributes(e, {"name", "material", "point", "normal"});
      g.point = vector(e, "point", Dimension::length, true).value_or(g.point);
      g.normal = direction(e, "normal", true).value_or(g.normal);
      break;
    case Geometry::Kind::box: {
      check_attributes(e, {"name", "material", "min", "max"});
      const auto lo = vector(e, "min", Dimension::length, true);
      const auto hi = vector(e, "max", Dimension::length, true);
      if (lo) g.min = *lo;
      if (hi) g.max = *hi;
      if (lo && hi && !((*lo)[0] < (*hi)[0] && (*lo)[1] < (*hi)[1] && (*lo)[2] < (*hi)[2]))
        attr_error(e, e->FindAttribute("max"), quote(e->Attribute("max")),
                   "max > min in x, y and z (min " + format_vector(*lo, Dimension::length) + ")");
      break;
    }
    case Geometry::Kind::cylinder:
      check_attributes(e, {"name", "material", "base", "axis", "radius", "height"});
      g.base = vector(e, "base", Dimension::length, true).value_or(g.base);
      g.axis = direction(e, "axis", true).value_or(g.axis);
      g.radius = scalar(e, "radius", Dimension::length, kPositive, true).value_or(1.0);
      g.height = scalar(e, "height", Dimension::length, kPositive, true).value_or(1.0);
      break;
    case Geometry::Kind::mesh: {
      check_attributes(e, {"name", "material", "file", "unit"});
      const auto file = text(e, "file", true);
      if (const auto u = text(e, "unit", false)) {
        if (unit_factor(*u, Dimension::length)) g.unit = *u;
        else attr_error(e, e->FindAttribute("unit"), quote(*u),
                        "a length unit (" + accepted_units(Dimension::length) + ")");
      }
      if (file) {
        g.file = *file;
        load_mesh(e, g);
      }
      break;
    }
  }
}

void DeckReader::load_mesh(const XMLElement* e, Geometry& g) {
  namespace fs = std::filesystem;
  const fs::path p = fs::path(g.file).is_absolute() ? fs::path(g.file) : fs::path(directory_) / g.file;
  // Only regular files: a device (/dev/zero) or a folder would make the STL reader hang or fail oddly.
  std::error_code ec;
  if (!fs::is_regular_file(p, ec)) {
    error(e->GetLineNum(), "mesh", "file", quote(g.file) + (fs::exists(p, ec) ? " (not a regular file)"
                                                                         : " (no such file: " + p.string() + ")"),
          "an STL file, relative to the deck's folder");
    return;
  }
  const StlReadResult r = read_stl(p.string(), *unit_factor(g.unit, Dimension::length));
  // The STL's own problems are reported at the deck's <mesh> line, naming the STL file and its line.
  for (const Diagnostic& d : r.diagnostics.items) {
    std::string found = "in " + quote(g.file);
    if (d.line > 0) found += " line " + std::to_string(d.line);
    found += ": " + d.element + (d.attribute.empty() ? "" : "@" + d.attribute) + " " +
             (d.found.empty() ? std::string("nothing") : d.found);
    if (d.severity == Severity::error)
      diag_.error(file_, e->GetLineNum(), "mesh", "file", found, d.expected);
    else
      diag_.warning(file_, e->GetLineNum(), "mesh", "file", found, d.expected);
  }
  if (r.mesh) g.mesh = *r.mesh;
}

void DeckReader::read_kinematic(const XMLElement* e, Geometry& g) {
  Kinematic k;
  k.source.line = e->GetLineNum();
  if (std::string_view(e->Name()) == "translation") {
    check_attributes(e, {"velocity", "start", "end"});
    k.kind = Kinematic::Kind::translation;
    k.velocity = vector(e, "velocity", Dimension::velocity, true).value_or(k.velocity);
  } else {
    check_attributes(e, {"axis_point", "axis", "angular_velocity", "start", "end"});
    k.kind = Kinematic::Kind::rotation;
    k.axis_point = vector(e, "axis_point", Dimension::length, false).value_or(k.axis_point);
    k.axis = direction(e, "axis", true).value_or(k.axis);
    k.angular_velocity = scalar(e, "angular_velocity", Dimension::angular_velocity, kAny, true).value_or(0.0);
  }
  const auto start = scalar(e, "start", Dimension::time, kNonNegative, false);
  const auto end = scalar(e, "end", Dimension::time, kAny, false);
  if (start) k.start = *start;
  if (end) {
    if (!(*end > k.start))
      attr_error(e, e->FindAttribute("end"), quote(e->Attribute("end")),
                 "end > start (" + format_scalar(k.start, Dimension::time) + ")");
    else
      k.end = *end;
  }
  g.kinematics.push_back(k);
}

void DeckReader::read_particles(const XMLElement* section) {
  check_attributes(section, {});
  for (const XMLElement* e = section->FirstChildElement(); e; e = e->NextSiblingElement()) {
    const std::string_view n = e->Name();
    if (n == "factory") {
      read_factory(e);
      continue;
    }
    if (n != "particle") {
      unknown_element(e, "particles", "<particle> or <factory>");
      continue;
    }
    check_attributes(e, {"type", "position", "orientation", "velocity", "angular_velocity", "scale",
                         "fixed", "follow"});
    ExplicitParticle p;
    p.source.line = e->GetLineNum();
    const auto type = text(e, "type", true);
    p.position = vector(e, "position", Dimension::length, true).value_or(p.position);
    p.orientation = quaternion(e, "orientation").value_or(p.orientation);
    p.velocity = vector(e, "velocity", Dimension::velocity, false).value_or(p.velocity);
    p.angular_velocity =
        vector(e, "angular_velocity", Dimension::angular_velocity, false).value_or(p.angular_velocity);
    p.scale = scalar(e, "scale", Dimension::dimensionless, kPositive, false).value_or(1.0);
    // demcal extension: fixed="true|false" and follow="GEOMETRY" (checked by the validator).
    if (const auto fixed = choice(e, "fixed", {"true", "false"}, false)) p.fixed = *fixed == "true";
    p.follow = text(e, "follow", false).value_or("");
    if (type) {
      p.type = *type;
      deck_.particles.push_back(p);
    }
  }
}

void DeckReader::read_factory(const XMLElement* e) {
  check_attributes(e, {"type", "count", "number", "mass", "seed", "velocity"});
  Factory f;
  f.source.line = e->GetLineNum();
  const auto type = text(e, "type", true);
  const bool has_count = e->FindAttribute("count") != nullptr;
  const bool has_number = e->FindAttribute("number") != nullptr;
  const bool has_mass = e->FindAttribute("mass") != nullptr;
  if (int(has_count) + int(has_number) + int(has_mass) != 1) {
    error(e->GetLineNum(), "factory", has_mass ? "mass" : "count",
          int(has_count) + int(has_number) + int(has_mass) == 0 ? std::string("neither count nor mass")
                                                                : std::string("more than one of count, number, mass"),
          "exactly one of count (or number) and mass");
  } else if (has_mass) {
    f.mass = scalar(e, "mass", Dimension::mass, kPositive, true);
  } else {
    f.count = integer<long>(e, has_count ? "count" : "number", 1L, true);
  }
  f.seed = integer<unsigned long>(e, "seed", 0UL, false).value_or(1UL);
  f.velocity = vector(e, "velocity", Dimension::velocity, false).value_or(f.velocity);
  int regions = 0;
  for (const XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
    const std::string_view n = c->Name();
    if (n != "region-box" && n != "region-cylinder") {
      unknown_element(c, "factory", "<region-box> or <region-cylinder>");
      continue;
    }
    if (++regions > 1) {
      error(c->GetLineNum(), n, "", "a second region", "one region per factory");
      continue;
    }
    Region& r = f.region;
    if (n == "region-box") {
      check_attributes(c, {"min", "max"});
      r.kind = Region::Kind::box;
      const auto lo = vector(c, "min", Dimension::length, true);
      const auto hi = vector(c, "max", Dimension::length, true);
      if (lo) r.min = *lo;
      if (hi) r.max = *hi;
      if (lo && hi && !((*lo)[0] < (*hi)[0] && (*lo)[1] < (*hi)[1] && (*lo)[2] < (*hi)[2]))
        attr_error(c, c->FindAttribute("max"), quote(c->Attribute("max")),
                   "max > min in x, y and z (min " + format_vector(*lo, Dimension::length) + ")");
    } else {
      check_attributes(c, {"base", "axis", "radius", "height"});
      r.kind = Region::Kind::cylinder;
      r.base = vector(c, "base", Dimension::length, true).value_or(r.base);
      r.axis = direction(c, "axis", true).value_or(r.axis);
      r.radius = scalar(c, "radius", Dimension::length, kPositive, true).value_or(1.0);
      r.height = scalar(c, "height", Dimension::length, kPositive, true).value_or(1.0);
    }
  }
  if (regions == 0)
    error(e->GetLineNum(), "factory", "", "no region", "a <region-box> or <region-cylinder> child");
  if (type) {
    f.type = *type;
    deck_.factories.push_back(f);
  }
}

void DeckReader::read_simulation(const XMLElement* e) {
  check_attributes(e, {"gravity", "time_step", "duration", "save_interval", "gravity_turn_axis", "gravity_turn_rate",
                       "gravity_turn_start", "gravity_turn_end"});
  Simulation& s = deck_.simulation;
  s.source.line = e->GetLineNum();
  s.gravity = vector(e, "gravity", Dimension::acceleration, false).value_or(s.gravity);
  if (const XMLAttribute* a = e->FindAttribute("time_step")) {
    std::string_view v = a->Value();
    while (!v.empty() && (v.back() == ' ' || v.back() == '\t')) v.remove_suffix(1);
    const bool percent = !v.empty() && v.back() == '%';
    const auto ts = scalar(e, "time_step", percent ? Dimension::fraction : Dimension::time,
                           percent ? kFraction : kPositive, false);
    if (ts) s.time_step = TimeStep{percent, *ts};
  }
  if (const auto d = scalar(e, "duration", Dimension::time, kPositive, false)) s.duration = *d;
  if (const auto d = scalar(e, "save_interval", Dimension::time, kPositive, false)) s.save_interval = *d;
  read_gravity_turn(e, s.gravity_turn);
}

void DeckReader::read_gravity_turn(const XMLElement* e, GravityTurn& g) {
  const bool any = e->FindAttribute("gravity_turn_axis") || e->FindAttribute("gravity_turn_rate") ||
                   e->FindAttribute("gravity_turn_start") || e->FindAttribute("gravity_turn_end");
  if (!any) return;
  // All four or none: a turn without its rate or its end would be a silent constant gravity.
  g.axis = direction(e, "gravity_turn_axis", true).value_or(g.axis);
  g.rate = scalar(e, "gravity_turn_rate", Dimension::angular_velocity, kAny, true).value_or(0.0);
  g.start = scalar(e, "gravity_turn_start", Dimension::time, kNonNegative, true).value_or(0.0);
  const auto end = scalar(e, "gravity_turn_end", Dimension::time, kNonNegative, true);
  if (end && !(*end > g.start))
    error(e->GetLineNum(), e->Name(), "gravity_turn_end", format_scalar(*end, Dimension::time),
          "a time after gravity_turn_start (" + format_scalar(g.start, Dimension::time) + ")");
  else if (end)
    g.end = *end;
}

// ----------------------------------------------------------------------------------------------

DeckReadResult DeckReader::read(const std::string& text) {
  DeckReadResult result;
  // Raw-bytes checks first: tinyxml2 would stop at a NUL byte and accept invalid UTF-8.
  std::size_t first_text = text.find_first_not_of(" \t\r\n");
  if (first_text == std::string::npos) {
    error(1, "deck", "", text.empty() ? "an empty file" : "a file with only white space",
          "an XML document with a <deck> root element");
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
    // Truncated: the text does not end with the root's end tag, and the parser failed at the
    // last line or on an element left open at the end of the input (XML_ERROR_PARSING).
    std::string_view tail(text);
    while (!tail.empty() && std::string_view(" \t\r\n").find(tail.back()) != std::string_view::npos)
      tail.remove_suffix(1);
    const bool closed = tail.size() >= 1 && tail.back() == '>' &&
                        (tail.ends_with("</deck>") || tail.ends_with("/>") || tail.ends_with("-->"));
    const bool truncated = !closed && (doc.ErrorLineNum() >= last_line ||
                                       doc.ErrorID() == tinyxml2::XML_ERROR_PARSING);
    if (truncated) {
      error(last_line, "deck", "", "the end of the file before </deck>",
            "a complete document (the file looks truncated)");
    } else {
      // ErrorStr(): "Error=NAME ErrorID=n (0xn) Line number=L[: detail]"; keep NAME and detail.
      const std::string s = doc.ErrorStr() ? doc.ErrorStr() : "";
      std::string detail;
      if (const auto k = s.find("Line number="); k != std::string::npos)
        if (const auto c = s.find(": ", k); c != std::string::npos) detail = s.substr(c + 2);
      error(doc.ErrorLineNum(), "xml", "",
            std::string("malformed XML (") + doc.ErrorName() + (detail.empty() ? "" : ", " + detail) + ")",
            "well-formed XML");
    }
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

}  // namespace

DeckReadResult read_deck_string(const std::string& text, const std::string& file_name,
                                const std::string& directory) {
  try {
    DeckReader reader(file_name, directory);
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
