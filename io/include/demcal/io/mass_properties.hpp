// Mass properties of a multi-sphere template: the union of its spheres, overlaps counted once.
#pragma once

#include <vector>

#include "demcal/io/deck.hpp"

namespace demcal::io {

struct MassPropertiesOptions {
  /// Relative accuracy goal for volume and each principal moment.
  double tolerance = 1e-3;
};

/// Volume, mass (density * volume), centre of mass and principal inertia of the union of the
/// spheres' physical radii, at scale 1. How: see mass_properties.cpp (exact for one sphere and for
/// two overlapping spheres; otherwise surface integrals over the exposed sphere caps, exact in
/// azimuth, adaptive Gauss-Kronrod in polar angle with an error estimate). Principal frame:
/// identity with moments in x, y, z order when the tensor is already diagonal in the template
/// frame; otherwise ascending moments, axes 1 and 2 with their largest component positive,
/// axis 3 = axis 1 x axis 2. Throws std::invalid_argument for no spheres, radius <= 0,
/// non-finite positions, density <= 0 or tolerance <= 0.
MassProperties compute_mass_properties(const std::vector<Sphere>& spheres, double density,
                                       const MassPropertiesOptions& options = {});

/// Mass properties used for a particle type: the deck's when given, otherwise computed.
MassProperties effective_mass_properties(const ParticleType& type, double density);

/// The principal axis (0, 1, 2) of a symmetric top: when exactly one pair of the three moments
/// agrees to 1 part in 1e9, the axis of the third moment; else -1 (no pair, or more: nearly a
/// sphere, which the solver turns as it turns any other body). A
/// template laid out symmetrically about an axis (spheres on a line, a ring) has two equal
/// moments, which compute_mass_properties leaves about 1e-12 apart. The reference solver turns a
/// symmetric top by its exact free rotation, with those two moments made equal.
int symmetric_top_axis(const Vec3& principal_inertia);

/// Mass properties at a scale s: mass and volume * s^3, inertia * s^5, centre of mass * s.
MassProperties scaled(const MassProperties& m, double s);

}  // namespace demcal::io
