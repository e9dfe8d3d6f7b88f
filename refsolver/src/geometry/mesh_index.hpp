// A triangle mesh prepared for sphere queries: welded vertices, smooth patches, a uniform grid,
// and the per-query feature dedup and patch merge described in walls.hpp (internal).
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "demcal/io/deck.hpp"

namespace demcal::refsolver::geometry {

/// One contact of a sphere with a mesh, in the mesh's own frame.
struct MeshContact {
  Eigen::Vector3d point;
  Eigen::Vector3d normal;
  double distance;
  std::uint32_t patch;    ///< smooth patch of the contact's closest member
  std::uint32_t ordinal;  ///< 0, or 1, 2, ... for further contacts with the same patch
};

/// The closest feature a triangle reports: kind 0 face (a = triangle), 1 edge (a < b welded
/// vertices), 2 vertex (a).
struct Feature {
  int kind = 0, a = -1, b = -1;
  bool operator==(const Feature&) const = default;
  bool operator<(const Feature& o) const {
    return kind != o.kind ? kind < o.kind : a != o.a ? a < o.a : b < o.b;
  }
};

class MeshIndex {
 public:
  MeshIndex() = default;
  /// Welds vertices within 1e-9 of the bounding-box diagonal, drops degenerate triangles, builds
  /// patches (triangles joined across edges bent by less than `seam_angle` rad, orientation of
  /// each neighbour taken from the shared edge so inconsistent winding does not split a patch)
  /// and the grid (cells of about the square root of the mean triangle area, at most 128 per axis). Throws
  /// std::invalid_argument for a vertex index out of range or a non-finite coordinate.
  MeshIndex(const io::TriangleMesh& mesh, double seam_angle);

  /// Append to `out` the deduplicated contacts of a sphere at c (own frame) within `range`
  /// (= r + reach) of the surface; r weighs the merge (overlap = r - distance). Deterministic:
  /// sorted by (patch, ordinal).
  void query(const Eigen::Vector3d& c, double r, double range, std::vector<MeshContact>& out) const;

  /// query() over the given triangles (n indices) instead of the grid's: the same contacts, bit for
  /// bit, whenever the list holds every triangle closer than `range` to c (its order does not
  /// matter; each triangle at most once).
  void query(const Eigen::Vector3d& c, double r, double range, std::vector<MeshContact>& out,
             const int* triangles, std::size_t n) const;

  /// Append to `out` every triangle closer than `range` to c (own frame), by the distance tests
  /// query() applies, each once, in no particular order.
  void candidates(const Eigen::Vector3d& c, double range, std::vector<int>& out) const;

  std::size_t triangle_count() const { return tris_.size(); }
  std::size_t vertex_count() const { return verts_.size(); }
  std::uint32_t patch_of(int triangle) const { return patch_[triangle]; }
  std::uint32_t patch_count() const { return patch_count_; }
  const std::vector<Eigen::Vector3d>& vertices() const { return verts_; }
  const std::vector<std::array<int, 3>>& triangles() const { return tris_; }

 private:
  struct Raw {  // one triangle's closest point before dedup
    Feature feature;
    int triangle;
    Eigen::Vector3d point, normal;
    double distance;
    bool alive;
    int cluster;
  };
  /// The box c +- range meets the mesh's (padded) bounds.
  bool in_bounds(const Eigen::Vector3d& c, double range) const;
  /// Triangles listed in the grid cells of the box c +- range, each once (per-thread scratch).
  /// False when the box misses the mesh's bounds.
  bool gather(const Eigen::Vector3d& c, double range, std::vector<int>& candidates) const;
  /// The closest point of each listed triangle within range, into raw.
  void collect(const Eigen::Vector3d& c, double range, const int* triangles, std::size_t n,
               std::vector<Raw>& raw) const;
  /// Steps 1-3 of query() on raw (walls.hpp), appended to out.
  void finish(const Eigen::Vector3d& c, double r, double range, std::vector<Raw>& raw,
              std::vector<MeshContact>& out) const;
  bool shares_vertex(int t, int u) const;
  bool contains(int t, int v) const;

  std::vector<Eigen::Vector3d> verts_;
  std::vector<std::array<int, 3>> tris_;
  std::vector<Eigen::Vector3d> face_normal_;  // unit, right-hand rule of the stored winding
  std::vector<std::uint32_t> patch_;
  std::uint32_t patch_count_ = 0;
  double cos_seam_ = 1.0;
  // Grid: cell (i, j, k) covers lo_ + (i, j, k) * cell_ ... + cell_; each lists the triangles
  // that may cross it (CSR: cell_start_, cell_items_).
  Eigen::Vector3d lo_ = Eigen::Vector3d::Zero(), hi_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d cell_ = Eigen::Vector3d::Ones();
  std::array<int, 3> dims_{0, 0, 0};
  std::vector<int> cell_start_, cell_items_;
};

}  // namespace demcal::refsolver::geometry
