// Closest point of a triangle to a point, with the Voronoi region it falls in (internal).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace demcal::refsolver::geometry {

/// Which feature of triangle (a, b, c) holds the closest point. Edges are named by their vertices.
enum class TriangleRegion { face, edge_ab, edge_bc, edge_ca, vertex_a, vertex_b, vertex_c };

struct TriangleClosest {
  Eigen::Vector3d point;
  TriangleRegion region;
};

/// Closest point of triangle (a, b, c) to p, classified by region. The region test works on the
/// dot products of p - vertex with the two edge vectors at each vertex (sign of the barycentric
/// coordinates of p's projection, and of its projections on the edge lines); a point whose
/// projection lies exactly on an edge or vertex is classified as that edge or vertex, never as the
/// face. The triangle must not be degenerate (the face branch divides by its doubled area squared).
TriangleClosest closest_on_triangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                    const Eigen::Vector3d& b, const Eigen::Vector3d& c);

}  // namespace demcal::refsolver::geometry
