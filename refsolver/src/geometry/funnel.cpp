#include "demcal/refsolver/geometry/funnel.hpp"

#include <cmath>
#include <stdexcept>

namespace demcal::refsolver {

io::TriangleMesh make_funnel_mesh(const FunnelShape& s) {
  if (!(s.top_diameter > 0.0) || !(s.outlet_diameter > 0.0) || !(s.cone_height > 0.0) || !(s.spout_length >= 0.0))
    throw std::invalid_argument("funnel: diameters and cone height must be > 0, spout length >= 0");
  if (!(s.outlet_diameter < s.top_diameter)) throw std::invalid_argument("funnel: outlet must be narrower than the top");
  if (s.segments < 3) throw std::invalid_argument("funnel: at least 3 segments");

  // Rings from the bottom up: (z, radius).
  struct Ring {
    double z, r;
  };
  std::vector<Ring> rings;
  if (s.spout_length > 0.0) rings.push_back({0.0, 0.5 * s.outlet_diameter});
  rings.push_back({s.spout_length, 0.5 * s.outlet_diameter});
  rings.push_back({s.spout_length + s.cone_height, 0.5 * s.top_diameter});

  io::TriangleMesh m;
  const int n = s.segments;
  for (const Ring& ring : rings)
    for (int k = 0; k < n; ++k) {
      const double phi = 2.0 * M_PI * k / n;
      m.vertices.push_back({ring.r * std::cos(phi), ring.r * std::sin(phi), ring.z});
    }
  // Quad (k, k+1) between ring i (lower) and i+1 (upper), split into (L_k, U_k, L_k+1) and
  // (L_k+1, U_k, U_k+1). With e_up ~ +z and e_around ~ +phi, e_up x e_around = z x phi = -r: the
  // right-hand normal of both triangles points to the axis.
  for (std::size_t i = 0; i + 1 < rings.size(); ++i) {
    const int lo = static_cast<int>(i) * n, hi = lo + n;
    for (int k = 0; k < n; ++k) {
      const int k1 = (k + 1) % n;
      m.triangles.push_back({lo + k, hi + k, lo + k1});
      m.triangles.push_back({lo + k1, hi + k, hi + k1});
    }
  }
  return m;
}

}  // namespace demcal::refsolver
