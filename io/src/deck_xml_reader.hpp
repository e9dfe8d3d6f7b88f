// DeckReader, the deck reader's class (deck_xml_read.cpp describes its shape), shared by its
// pieces deck_xml_read*.cpp (not installed).
#pragma once

#include <tinyxml2.h>

#include <set>
#include <string_view>
#include <utility>

#include "deck_xml_internal.hpp"
#include "diagnostics_internal.hpp"
#include "value_range.hpp"
#include "demcal/io/deck_xml.hpp"
#include "demcal/io/units.hpp"

namespace demcal::io::detail {

using tinyxml2::XMLAttribute;
using tinyxml2::XMLElement;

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
  /// A bare number is SI; one far outside [low, high] (SI) was most likely written in the unit the
  /// field is usually given in ("1.19" for 1.19 MPa): a warning naming that unit, not an error.
  void warn_implausible_bare(const XMLElement* e, const char* name, Dimension d, double value, double low,
                             double high, std::string_view usual_unit);
  std::optional<Vec3> vector(const XMLElement* e, const char* name, Dimension d, bool required);
  /// A direction: a non-zero vector, normalised (left as is when already unit to round-trip).
  std::optional<Vec3> direction(const XMLElement* e, const char* name, bool required);
  std::optional<Quat> quaternion(const XMLElement* e, const char* name);
  /// An integer of type T >= min_value.
  /// (Defined, and instantiated for long and unsigned long, in deck_xml_read_attributes.cpp.)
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

}  // namespace demcal::io::detail
