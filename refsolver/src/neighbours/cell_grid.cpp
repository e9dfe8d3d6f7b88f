// Cell-grid pair search (see neighbours.hpp). Counting sort of spheres into cells, then for each
// sphere a scan of its 27 neighbouring cells keeping partners j > i; each sphere's partners are
// sorted, so the output comes out ordered by (i, j) without a global sort.
#include <algorithm>
#include <cmath>
#include <limits>

#include "neighbours/neighbours.hpp"

namespace demcal::refsolver {

namespace {
bool close(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double reach) {
  return (a - b).squaredNorm() < reach * reach;
}
}  // namespace

void brute_force_pairs(std::span<const Eigen::Vector3d> centres, std::span<const double> radius,
                       std::span<const int> group, double margin, std::vector<SpherePair>& out) {
  out.clear();
  const int n = static_cast<int>(centres.size());
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j)
      if (group[i] != group[j] && close(centres[i], centres[j], radius[i] + radius[j] + margin))
        out.push_back({i, j});
}

void CellGrid::find_pairs(std::span<const Eigen::Vector3d> centres, std::span<const double> radius,
                          std::span<const int> group, double margin, std::vector<SpherePair>& out) {
  out.clear();
  const int n = static_cast<int>(centres.size());
  if (n < 2) return;
  Eigen::Vector3d lo = centres[0], hi = centres[0];
  double r_max = 0.0;
  for (int i = 0; i < n; ++i) {
    lo = lo.cwiseMin(centres[i]);
    hi = hi.cwiseMax(centres[i]);
    r_max = std::max(r_max, radius[i]);
  }
  // Any pair within reach lies in adjacent cells when the edge is at least the largest reach.
  cell_ = std::max(2.0 * r_max + margin, std::numeric_limits<double>::min());
  const Eigen::Vector3d extent = hi - lo;
  long dims[3];
  const double max_cells = 8.0 * n + 64.0;
  for (;;) {
    double total = 1.0;
    for (int a = 0; a < 3; ++a) {
      dims[a] = static_cast<long>(std::floor(extent[a] / cell_)) + 1;
      total *= static_cast<double>(dims[a]);
    }
    if (total <= max_cells) break;
    cell_ *= std::cbrt(total / max_cells) * 1.01;  // a sparse cloud: fewer, larger cells
  }
  const long ncell = dims[0] * dims[1] * dims[2];
  const double inv = 1.0 / cell_;
  cell_of_.resize(n);
  cell_start_.assign(static_cast<std::size_t>(ncell) + 1, 0);
  auto coord = [&](const Eigen::Vector3d& c, int a) {
    const long k = static_cast<long>((c[a] - lo[a]) * inv);
    return std::clamp(k, 0L, dims[a] - 1);
  };
  for (int i = 0; i < n; ++i) {
    const long c = (coord(centres[i], 2) * dims[1] + coord(centres[i], 1)) * dims[0] +
                   coord(centres[i], 0);
    cell_of_[i] = static_cast<int>(c);
    ++cell_start_[c + 1];
  }
  for (long c = 0; c < ncell; ++c) cell_start_[c + 1] += cell_start_[c];
  sorted_.resize(n);
  {
    // Fill positions per cell in increasing sphere order (stable), reusing scratch_ as cursors.
    scratch_.assign(cell_start_.begin(), cell_start_.end() - 1);
    for (int i = 0; i < n; ++i) sorted_[scratch_[cell_of_[i]]++] = i;
  }
  // A sphere of group -1 is never the one scanned: its partners are of other groups, and each
  // finds it from its own side, whatever the order of the two; so the pairs come out of order
  // and are sorted at the end (only then: a list without -1 is ordered as it is built).
  bool any_static = false;
  for (int i = 0; i < n; ++i) {
    if (group[i] == -1) {
      any_static = true;
      continue;
    }
    const long c = cell_of_[i];
    const long cx = c % dims[0], cy = (c / dims[0]) % dims[1], cz = c / (dims[0] * dims[1]);
    scratch_.clear();
    for (long z = std::max(0L, cz - 1); z <= std::min(dims[2] - 1, cz + 1); ++z)
      for (long y = std::max(0L, cy - 1); y <= std::min(dims[1] - 1, cy + 1); ++y)
        for (long x = std::max(0L, cx - 1); x <= std::min(dims[0] - 1, cx + 1); ++x) {
          const long cc = (z * dims[1] + y) * dims[0] + x;
          for (int s = cell_start_[cc]; s < cell_start_[cc + 1]; ++s) {
            const int j = sorted_[s];
            if ((j > i || group[j] == -1) && group[j] != group[i] &&
                close(centres[i], centres[j], radius[i] + radius[j] + margin))
              scratch_.push_back(j);
          }
        }
    std::sort(scratch_.begin(), scratch_.end());
    for (int j : scratch_) out.push_back(j > i ? SpherePair{i, j} : SpherePair{j, i});
  }
  if (any_static)
    std::sort(out.begin(), out.end(), [](const SpherePair& a, const SpherePair& b) { return a.key() < b.key(); });
}

}  // namespace demcal::refsolver
