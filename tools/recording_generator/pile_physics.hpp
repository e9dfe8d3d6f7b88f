// The hidden effect of a pile recording (samples/diagnosis/README.md): it acts between every two
// pieces of the pile and between a piece and the plate, not on one body against a board as the
// single-piece laws of hidden_physics.hpp do. Like those, it is an external force in a form the
// diagnosis' candidate laws do not have.
//
//   adhesion: a DMT-like neck between two spheres (of different pieces) or a sphere and the plate
//   z = 0: a constant pull 2 pi R* w along the line of centres from the moment they touch until
//   their gap exceeds `range` (the neck tears there; it does not act on approach). R* is the
//   pair's reduced radius (the sphere's radius against the plate). The contract's candidate is
//   JKR, whose pull depends on the overlap and which tears at a gap set by the energy itself.
#pragma once

#include <functional>

#include "demcal/io/deck.hpp"
#include "demcal/refsolver/state.hpp"
#include "hidden_physics.hpp"

namespace demcal::recgen {

/// The external-force hook of a pile's hidden effect ("none" gives an empty function; "adhesion"
/// takes surface_energy and range). Keeps the necks between calls: one hook per run. Throws
/// std::invalid_argument for another effect or a missing parameter.
std::function<void(double, refsolver::State&)> make_pile_force(const HiddenEffect& effect);

}  // namespace demcal::recgen
