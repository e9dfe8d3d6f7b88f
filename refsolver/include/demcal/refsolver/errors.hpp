// Errors the bundled engine throws.
//
// Two kinds: a deck the engine cannot turn into a system (BuildError, e.g. a factory region smaller
// than one particle), and a run that went numerically wrong (InstabilityError). The demcal command
// maps InstabilityError to exit code 3; its message names the body, the time and the value so a
// user can see which particle blew up and why (usually a time step too large for the stiffness).
#pragma once

#include <stdexcept>
#include <string>

namespace demcal::refsolver {

/// The deck cannot be turned into a system of bodies (a check io::validate_deck cannot make, e.g.
/// a factory whose region cannot hold a single particle, or a particle type with no spheres).
struct BuildError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// The run became unstable. Thrown by System::step() and run() (unless
/// Options::throw_on_instability is false, in which case run() reports it in Summary).
struct InstabilityError : std::runtime_error {
  enum class Kind {
    non_finite,       ///< a position, velocity or angular momentum became NaN or infinite
    overlap,          ///< an overlap exceeded Options::max_overlap_fraction of the smaller radius
    kinetic_energy,   ///< kinetic energy exceeded Options::kinetic_energy_factor x the energy budget
  };
  Kind kind;
  long body_id;            ///< particle id (deck order, then factories); -1 when not one body
  std::string body_type;   ///< particle type name; empty when not one body
  double time;             ///< s, simulated time of the step that failed
  long step;               ///< step number (0 = the initial state)
  double value;            ///< the offending value (overlap fraction, kinetic energy in J, ...)

  InstabilityError(Kind k, long id, std::string type, double t, long n, double v,
                   const std::string& message)
      : std::runtime_error(message), kind(k), body_id(id), body_type(std::move(type)), time(t),
        step(n), value(v) {}
};

}  // namespace demcal::refsolver
