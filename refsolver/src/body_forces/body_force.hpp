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
/// not ask for the force (e.g. zero gravity). `name` is also the model's name in the deck's
/// <physics><body-forces> chain, except for gravity (deck.simulation.gravity, not a chain model).
struct BodyForceEntry {
  const char* name;
  std::unique_ptr<BodyForce> (*create)(const io::Deck& deck);
};

/// The checked-in table of body forces, in the order they are applied.
std::span<const BodyForceEntry> body_force_registry();

/// Every body force the deck asks for, in registry order. Throws std::invalid_argument for a model
/// in deck.physics.body_forces that no row implements, or bad parameters of one that does.
std::vector<std::unique_ptr<BodyForce>> build_body_forces(const io::Deck& deck);

/// Gravity at time t: deck.simulation.gravity, turned by its gravity_turn (io::GravityTurn).
Vec3 gravity_at(const io::Simulation& s, double t);
/// Gravity factory (body_forces/gravity.cpp): F = m g(t) for every body, g = gravity_at.
std::unique_ptr<BodyForce> make_gravity(const io::Deck& deck);

/// Air drag factory (body_forces/air_drag.cpp), model "air-drag" of <body-forces>: on every body
///   F = -1/2 rho_f Cd(Re) A |v| v  (- rho_f V g with buoyancy="1"),
/// A and Re = rho_f |v| d / mu from the volume-equivalent sphere d = (6 V / pi)^(1/3), V = the
/// particle type's volume times scale^3; Cd = drag_scale * 24/Re (1 + 0.15 Re^0.687)
/// (Schiller-Naumann) for Re < 1000, drag_scale * 0.44 above. The fluid is at rest. Returns
/// nullptr when the chain has no air-drag or its fluid_density is 0 (no drag, no buoyancy).
/// Throws std::invalid_argument for a negative or non-finite parameter or buoyancy not 0 or 1.
std::unique_ptr<BodyForce> make_air_drag(const io::Deck& deck);

}  // namespace demcal::refsolver
