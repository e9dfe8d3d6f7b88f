// The hidden effects of the sample recordings: forces the bundled engine's base model (Hertz-Mindlin,
// EDEM damping, standard rolling friction) does not have, written here as external forces
// (refsolver::Options::external_forces) in functional forms DIFFERENT from the contract's laws
// (docs/contact-laws.md, the diagnosis' candidate models), so that a diagnosis that finds them has
// found the physics, not this code's formula.
//
// Every law acts on body 0, the particle under test in the virtual-test rigs, and reads the scene
// it is in from a Board (where the board's surface is and how it moves). "In contact" is read from
// the engine itself: the engine's total force on the body minus its weight is the contact force,
// non-zero exactly while a contact is active (the law runs after every engine force).
//
//   HiddenEffect e{"air-drag", {{"fluid_density", 1.204}, {"viscosity", 1.81e-5}}};
//   refsolver::Options o;
//   o.external_forces = make_hidden_force(e, board, deck, gravity);
#pragma once

#include <functional>
#include <map>
#include <string>
#include <vector>

#include "demcal/io/deck.hpp"
#include "demcal/refsolver/state.hpp"

namespace demcal::recgen {

/// One hidden effect: its diagnosis name (experiment-format.md) and its true parameters, SI.
struct HiddenEffect {
  /// "none", "air-drag", "liquid-bridge", "velocity-dependent-restitution", "adhesion",
  /// "viscous-rolling-resistance", "kinetic-friction".
  std::string name = "none";
  /// Parameters by name (see hidden_effect_parameters()), SI.
  std::map<std::string, double> params;
};

/// The board the particle meets: a plane through the origin whose unit normal is
/// n(t) = (-sin theta(t), 0, cos theta(t)) with theta(t) = angle + rate t, turning about the y axis
/// through the origin (right-handed about -y, as the sliding rig's board). A level board (drop,
/// the flat of the rolling rig) has angle = rate = 0.
struct Board {
  double angle = 0.0;  ///< rad at t = 0
  double rate = 0.0;   ///< rad/s
};

/// The parameter names each effect takes, with their meaning and unit (for --help and README).
struct ParameterDoc {
  std::string name, unit, meaning;
};
std::vector<ParameterDoc> hidden_effect_parameters(const std::string& effect);

/// The effect's parameter `name`, SI; throws std::invalid_argument when it is missing.
double hidden_effect_parameter(const HiddenEffect& effect, const std::string& name);

/// One line: the functional form of an effect (README, the generator's --truth table).
std::string hidden_effect_formula(const std::string& effect);

/// The external-force hook of an effect for a scene: `deck` is the scene's deck (materials and
/// interactions: kinetic-friction reads the static friction of the particle's material with
/// `surface`), `gravity` the scene's gravity (m/s^2). Returns an empty function for "none".
/// Throws std::invalid_argument for an unknown effect or a missing parameter. The hook keeps
/// state between calls (a liquid bridge or an adhesive neck that has formed), so use one hook per
/// run.
std::function<void(double, refsolver::State&)> make_hidden_force(const HiddenEffect& effect,
                                                                const Board& board,
                                                                const io::Deck& deck,
                                                                const std::string& surface,
                                                                const io::Vec3& gravity);

/// Drag coefficient of a sphere by Clift and Gauvin (1970): 24/Re (1 + 0.15 Re^0.687) +
/// 0.42 / (1 + 42500 Re^-1.16), for Re < 3e5 (the contract's air-drag uses Schiller-Naumann).
double clift_gauvin_cd(double reynolds);

}  // namespace demcal::recgen
