// Parameters by path: the one way calibration code reads and changes a deck.
//
// Syntax (names are case-sensitive, material order in a pair is free):
//   material:NAME:FIELD            FIELD = poisson | shear_modulus | youngs_modulus | density | work_function
//   interaction:A:B:FIELD          FIELD = restitution | static_friction | rolling_friction
//   MODEL:A:B:PARAM                a per-pair parameter of a physics model, e.g. jkr:Chicken:Peanut:surface_energy;
//                                  the particle-geometry chain when A or B is an equipment material, else particle-particle
//   physics:CHAIN:MODEL:PARAM      a model-wide parameter, CHAIN = particle-particle | particle-geometry
//                                  | body-forces, e.g. physics:particle-particle:rolling-friction:damping,
//                                  physics:body-forces:air-drag:fluid_density
//   particle-type:NAME:FIELD       FIELD = size_mean | size_std | size_min | size_max
//   simulation:FIELD               FIELD = duration | save_interval | time_step (seconds, fixes the step)
//                                  | time_step_fraction (of the Rayleigh time)
// Values are SI; set_parameter_text accepts a unit ("0.88 J/m2", "1.19 MPa", "18.6 deg").
// Setting a model pair parameter that has no row yet adds the row (a JKR energy for a new pair).
// A model the chain lacks can be named too (every catalogue model of that chain except the base
// models hertz-mindlin and rolling-friction): it reads as the base (pair values 0, or for an
// optional one such as squeeze-film's film_thickness the model-wide default; model-wide values
// their catalogue default), and setting a value appends the model to the chain under its
// catalogue name, so the diagnosis can switch an effect on by path (squeeze-film:A:B:viscosity).
// An unknown path throws ParameterPathError whose message lists the deck's five paths nearest it
// (list_parameters gives them all).
#pragma once

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "demcal/io/deck.hpp"
#include "demcal/io/units.hpp"

namespace demcal::calib {

struct ParameterPathError : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

/// A parsed parameter path (what it addresses), independent of any deck.
struct ParameterPath {
  enum class Kind { material, interaction, model_pair, model_param, particle_type, simulation };
  Kind kind = Kind::material;
  std::string text;   ///< the path as written
  std::string a, b;   ///< material / type names (b empty when unused)
  std::string model;  ///< model name for model_pair / model_param
  std::string chain;  ///< "particle-particle" | "particle-geometry" | "body-forces" for model_param
  std::string field;  ///< field or parameter name
};

/// Parse the syntax above; throws ParameterPathError on malformed text (not on unknown names).
ParameterPath parse_parameter_path(const std::string& text);

/// Whether two paths name one parameter: as written, or a pair's materials in the other order
/// (free in a path: interaction:A:B:... is interaction:B:A:...). A malformed path is compared as
/// written.
bool same_parameter(const std::string& x, const std::string& y);

/// Dimension of the value a path holds (for unit parsing and display).
io::Dimension parameter_dimension(const io::Deck& deck, const std::string& path);

/// Current value (SI) of a parameter. A model pair parameter without a row reads as 0 (an optional
/// one as the model-wide value); a parameter of a model the chain lacks as described above.
double get_parameter(const io::Deck& deck, const std::string& path);

/// Set a parameter (SI). Range checks as the deck reader's (e.g. 0 < restitution <= 1); throws
/// std::invalid_argument naming the path, the value and the range on violation.
void set_parameter(io::Deck& deck, const std::string& path, double value);

/// Without a deck: why `value` (SI) is one the parameter at `path` can never take (the range
/// set_parameter checks, e.g. 0 < restitution <= 1), or nullopt when it can, or when `path` is not
/// a parameter path (a design's plain factor name) or names no known field.
std::optional<std::string> parameter_value_problem(const std::string& path, double value);

/// Set from text with an optional unit, e.g. "0.5", "1.19 MPa", "20 deg".
void set_parameter_text(io::Deck& deck, const std::string& path, const std::string& value_text);

/// "PATH=VALUE" as given on the command line (--set).
void apply_assignment(io::Deck& deck, const std::string& assignment);

/// Every path that exists in the deck, in a stable order (for messages and `demcal check`): the
/// chains' models first, then per chain the catalogue models a path may add to it.
std::vector<std::string> list_parameters(const io::Deck& deck);

}  // namespace demcal::calib
