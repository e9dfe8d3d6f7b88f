// Body forces: forces that act on whole bodies, independent of contacts (gravity; later drag and
// buoyancy). A new one is a new file with a class and one row in registry.cpp; the engine builds
// every applicable one from the deck once and calls each once per step (one virtual call per
// force per step, never per body or per contact).
#pragma once

#include <memory>
#include <span>
#include <vector>

#include "demcal/io/deck.hpp"
#include "demcal/refsolver/state.hpp"

namespace demcal::refsolver {

class BodyForce {
 public:
  virtual ~BodyForce() = default;
  /// Name used in messages, e.g. "gravity".
  virtual const char* name() const = 0;
  /// Add this force's contribution to state.bodies.force / .torque (world, N and N m) at time t.
  virtual void apply(double t, State& state) const = 0;
};

/// A row of the registration table: a name and a factory that returns nullptr when the deck does
/// not ask for the force (e.g. zero gravity).
struct BodyForceEntry {
  const char* name;
  std::unique_ptr<BodyForce> (*create)(const io::Deck& deck);
};

/// The checked-in table of body forces, in the order they are applied.
std::span<const BodyForceEntry> body_force_registry();

/// Every body force the deck asks for, in registry order.
std::vector<std::unique_ptr<BodyForce>> build_body_forces(const io::Deck& deck);

/// Gravity factory (body_forces/gravity.cpp): F = m g for every body, g = deck.simulation.gravity.
std::unique_ptr<BodyForce> make_gravity(const io::Deck& deck);

}  // namespace demcal::refsolver
