// A conical funnel as a triangle mesh, for the angle-of-repose rig.
#pragma once

#include "demcal/io/deck.hpp"

namespace demcal::refsolver {

/// Dimensions of a funnel: a cone frustum from the top opening down to the outlet, then a short
/// cylindrical spout. The seed paper gives no funnel dimensions; these defaults are demcal's
/// default funnel for food-grain angle-of-repose tests (a lab funnel of 100 mm).
struct FunnelShape {
  /// Diameter of the top opening, m.
  double top_diameter = 0.100;
  /// Diameter of the outlet (cone bottom and spout), m. Must be < top_diameter.
  double outlet_diameter = 0.030;
  /// Vertical height of the cone part, m.
  double cone_height = 0.060;
  /// Length of the cylindrical spout below the cone, m (0: no spout).
  double spout_length = 0.020;
  /// Number of segments around the axis (>= 3).
  int segments = 72;
};

/// The funnel surface in metres, axis = +z, the spout's lower end (the outlet) at z = 0, the cone's
/// lower end at z = spout_length, the top opening at z = spout_length + cone_height. Open at both
/// ends, no thickness. Vertices: one ring of `segments` vertices per level (outlet, cone bottom if
/// spout_length > 0, top), the vertex k of a ring at angle 2 pi k / segments from +x; two triangles
/// per segment per band. Winding: counter-clockwise seen from the axis, so the right-hand normal of
/// every triangle points inwards, towards the axis (the side the grains are on). Throws
/// std::invalid_argument on non-positive sizes, outlet >= top or segments < 3.
io::TriangleMesh make_funnel_mesh(const FunnelShape& shape = FunnelShape{});

}  // namespace demcal::refsolver
