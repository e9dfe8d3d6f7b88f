// Neighbour search: which sphere pairs may touch, in O(N), with a cell grid.
//
// The engine keeps a Verlet list: every pair of spheres of DIFFERENT bodies whose centres are
// closer than r_i + r_j + margin, where margin = skin + the laws' interaction range, found here on
// a uniform grid of cubic cells of edge >= 2 r_max + margin (so only the 27 cells around a sphere
// can hold a partner). The list stays valid until some sphere has moved more than skin / 2 since
// it was built (two spheres approaching each other close the skin together).
//
// Output is sorted by (i, j) with i < j: the engine's contact history is keyed by the ordered pair
// and carried across rebuilds by merging sorted keys; a sorted list also fixes the order in which
// contact forces are summed, which makes runs bitwise reproducible.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include <Eigen/Core>

namespace demcal::refsolver {

/// An ordered pair of sphere indices, i < j.
struct SpherePair {
  int i = 0;
  int j = 0;
  /// (i << 32) | j: sorts like (i, j).
  std::uint64_t key() const {
    return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(i)) << 32) |
           static_cast<std::uint32_t>(j);
  }
  bool operator==(const SpherePair&) const = default;
};

/// A reusable cell grid: keeps its buffers between calls, so repeated searches do not allocate
/// once the sizes have settled.
class CellGrid {
 public:
  /// All pairs (i < j) with group[i] != group[j] and |centre_i - centre_j| < radius_i + radius_j
  /// + margin, sorted by (i, j), written to `out` (cleared first). centres in m, radius in m
  /// (contact radii), margin >= 0 in m, group = owning body. All spans have the same length and
  /// every centre must be finite. The grid cell edge is 2 max(radius) + margin, enlarged if the
  /// spheres' bounding box would need more than 8 cells per sphere (a sparse or exploded system).
  /// Group -1 holds spheres that never pair with each other (the engine's fixed particles: a
  /// cluster board's thousands of spheres): only the other spheres' cells are scanned, so a
  /// search costs the moving spheres' neighbourhoods, not the board's. Same pairs, same order.
  void find_pairs(std::span<const Eigen::Vector3d> centres, std::span<const double> radius,
                  std::span<const int> group, double margin, std::vector<SpherePair>& out);

  /// Cell edge of the last search, m.
  double cell_size() const { return cell_; }

 private:
  double cell_ = 0.0;
  std::vector<int> cell_of_;     // per sphere: its cell
  std::vector<int> cell_start_;  // per cell + 1: prefix sums of occupancy
  std::vector<int> sorted_;      // sphere indices ordered by cell
  std::vector<int> scratch_;     // partners of one sphere before sorting
};

/// The same pairs by checking all N (N - 1) / 2 candidates: the reference the grid is tested
/// against, and what the engine uses below a handful of spheres.
void brute_force_pairs(std::span<const Eigen::Vector3d> centres, std::span<const double> radius,
                       std::span<const int> group, double margin, std::vector<SpherePair>& out);

}  // namespace demcal::refsolver
