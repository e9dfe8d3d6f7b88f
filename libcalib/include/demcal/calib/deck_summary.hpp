// What `demcal check` reports about a deck: a value type that prints as text and as JSON from the
// same fields.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "demcal/io/deck.hpp"
#include "demcal/io/diagnostics.hpp"

namespace demcal::calib {

struct MaterialSummary {
  std::string name, type;
  double poisson = 0, shear_modulus = 0, youngs_modulus = 0, density = 0;  ///< SI
  /// Rayleigh time (s) at the smallest sphere of this material's particle types (smallest scale of
  /// the size distribution); empty for materials no particle is made of.
  std::optional<double> rayleigh_time;
  double smallest_radius = 0;  ///< m, the radius the Rayleigh time was computed at
};

struct InteractionSummary {
  std::string a, b;
  bool defined = false;  ///< the deck has an <interaction> for the pair
  bool needed = false;   ///< the two materials can touch (particle-particle or particle-geometry)
  double restitution = 0, static_friction = 0, rolling_friction = 0;
};

struct ParticleTypeSummary {
  std::string name, material;
  int spheres = 0;
  bool mass_properties_given = false;   ///< from the deck rather than computed
  double mass = 0, volume = 0;          ///< kg, m^3, at scale 1
  io::Vec3 principal_inertia{};         ///< kg m^2
  io::Vec3 centre_of_mass{};            ///< m, in the template frame as written
  io::Vec3 extent{};                    ///< bounding-box size along the principal axes, m
  double equivalent_diameter = 0;       ///< diameter of the sphere of equal volume, m
  double sphericity = 0;                ///< Wadell: area of the equal-volume sphere / actual area
  std::string size_distribution;        ///< e.g. "normal mean 1 std 0.076 [0.76, 1.22] by radius"
  double smallest_scale = 1, largest_scale = 1;
};

struct FactorySummary {
  std::string type;
  std::string basis;        ///< "count" or "mass"
  double target = 0;        ///< particles, or kg
  double expected_count = 0;  ///< particles the factory makes (exact for count; for mass, the
                              ///< target over the mean particle mass of the size distribution)
};

struct DeckSummary {
  std::string name, file;
  std::vector<MaterialSummary> materials;
  std::vector<InteractionSummary> interactions;  ///< every unordered pair of materials
  std::vector<std::string> particle_particle, particle_geometry;  ///< models, e.g. "rolling-friction (standard)"
  std::vector<ParticleTypeSummary> particle_types;
  std::vector<FactorySummary> factories;
  int explicit_particles = 0;
  int geometries = 0;
  std::optional<double> smallest_rayleigh_time;  ///< s
  std::optional<double> recommended_time_step;   ///< s, 20 % of the smallest Rayleigh time (EDEM's advice)
  std::string time_step;                          ///< the deck's choice, as text ("20 % of Rayleigh = 1.2e-5 s")
  std::optional<double> time_step_used;           ///< s
  int missing_interactions = 0;
  io::Diagnostics diagnostics;  ///< the reader's warnings

  std::string text() const;
  std::string json() const;
};

/// Summarise a valid deck (as read by io::read_deck).
DeckSummary summarize_deck(const io::Deck& deck, const std::string& file = "");

}  // namespace demcal::calib
