// Exposed surface area of a union of spheres (for sphericity in `demcal check`).
#pragma once

#include <vector>

#include "demcal/io/deck.hpp"

namespace demcal::io {

/// Area (m^2) of the outer surface of the union of the spheres' physical radii: each sphere's
/// surface minus the parts inside another sphere. `rings` sets the accuracy (see the .cpp; the
/// default gives better than 1e-4 relative on typical templates).
double union_surface_area(const std::vector<Sphere>& spheres, int rings = 4000);

/// Wadell's sphericity: area of the sphere of equal volume / actual area (1 for a sphere).
double sphericity(double volume, double area);

}  // namespace demcal::io
