// Surface area of a union of spheres.
//
// On sphere i, use the polar angle about the z axis: the area element is R^2 d(cos t) d(phi), so
// the exposed area is R^2 times the integral over u = cos t in [-1, 1] of the exposed length in
// phi of the ring at u. Another sphere j covers, on sphere i, a spherical cap; on a ring the cap is
// one interval of phi, found exactly from the ring's plane and the cap's plane. The covered part of
// a ring is the union of those intervals (merged exactly), so only the outer integral over u is
// numerical: a midpoint rule on `rings` rings, whose error is O(rings^-1.5) at the kinks where a
// ring first meets a cap (4000 rings: ~1e-5 relative on the templates we use).
#include "demcal/io/sphere_union_area.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace demcal::io {
namespace {

struct Interval {
  double lo, hi;
};

// Total length of the union of intervals within [0, 2 pi).
double covered_length(std::vector<Interval>& iv) {
  std::sort(iv.begin(), iv.end(), [](const Interval& a, const Interval& b) { return a.lo < b.lo; });
  double total = 0, lo = 0, hi = -1;
  for (const auto& x : iv) {
    if (x.lo > hi) {
      if (hi > lo) total += hi - lo;
      lo = x.lo;
      hi = x.hi;
    } else {
      hi = std::max(hi, x.hi);
    }
  }
  if (hi > lo) total += hi - lo;
  return total;
}

}  // namespace

double union_surface_area(const std::vector<Sphere>& spheres, int rings) {
  constexpr double two_pi = 2 * std::numbers::pi;
  double area = 0;
  std::vector<Interval> iv;
  for (std::size_t i = 0; i < spheres.size(); ++i) {
    const auto& si = spheres[i];
    const double R = si.radius;
    bool swallowed = false;
    // A cap of j on sphere i: points p = c_i + R n with |p - c_j| < R_j, i.e. n . d > k where
    // d = (c_j - c_i)/|c_j - c_i| and k = (R^2 + D^2 - R_j^2) / (2 R D).
    struct Cap {
      double dx, dy, dz, k;
    };
    std::vector<Cap> caps;
    for (std::size_t j = 0; j < spheres.size(); ++j) {
      if (j == i) continue;
      const auto& sj = spheres[j];
      const double dx = sj.position[0] - si.position[0], dy = sj.position[1] - si.position[1],
                   dz = sj.position[2] - si.position[2];
      const double D = std::sqrt(dx * dx + dy * dy + dz * dz);
      if (D >= R + sj.radius) continue;  // disjoint
      if (D + R <= sj.radius) {
        // Inside j (for identical spheres only the first of them counts).
        if (D + R < sj.radius || j < i) {
          swallowed = true;
          break;
        }
        continue;
      }
      if (D + sj.radius <= R) continue;  // j inside i: covers nothing of i's surface
      caps.push_back({dx / D, dy / D, dz / D, (R * R + D * D - sj.radius * sj.radius) / (2 * R * D)});
    }
    if (swallowed) continue;
    double exposed = 0;  // integral over u of exposed phi-length
    const double du = 2.0 / rings;
    for (int r = 0; r < rings; ++r) {
      const double u = -1 + (r + 0.5) * du;
      const double s = std::sqrt(std::max(0.0, 1 - u * u));
      iv.clear();
      bool full = false;
      for (const auto& c : caps) {
        // n = (s cos f, s sin f, u): n . d = A cos(f - f0) + u dz with A = s sqrt(dx^2 + dy^2).
        const double A = s * std::sqrt(c.dx * c.dx + c.dy * c.dy);
        const double rhs = c.k - u * c.dz;  // need A cos(f - f0) > rhs
        if (A <= 1e-300) {
          if (rhs < 0) full = true;
          continue;
        }
        const double q = rhs / A;
        if (q >= 1) continue;
        if (q <= -1) {
          full = true;
          break;
        }
        const double half = std::acos(q);
        double f0 = std::atan2(c.dy, c.dx);
        double lo = f0 - half, hi = f0 + half;
        // Map into [0, 2 pi), splitting an interval that wraps.
        while (lo < 0) {
          lo += two_pi;
          hi += two_pi;
        }
        while (lo >= two_pi) {
          lo -= two_pi;
          hi -= two_pi;
        }
        if (hi > two_pi) {
          iv.push_back({lo, two_pi});
          iv.push_back({0, hi - two_pi});
        } else {
          iv.push_back({lo, hi});
        }
      }
      if (full) continue;
      exposed += two_pi - covered_length(iv);
    }
    area += R * R * exposed * du;
  }
  return area;
}

double sphericity(double volume, double area) {
  if (area <= 0) return 0;
  return std::cbrt(std::numbers::pi) * std::pow(6 * volume, 2.0 / 3.0) / area;
}

}  // namespace demcal::io
