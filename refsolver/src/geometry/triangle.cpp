#include "geometry/triangle.hpp"

namespace demcal::refsolver::geometry {

// Derivation. Write the projection of p as a + v ab + w ac. Vertex a's region is where p - a makes
// an obtuse angle with both edges leaving a (d1 = ab.ap <= 0, d2 = ac.ap <= 0); likewise for b and
// c with their own edge vectors. Edge ab's region is where p projects inside segment ab and lies
// outside the triangle across ab, i.e. the barycentric coordinate of c, vc = d1 d4 - d3 d2 (a 2x2
// determinant of the dot products, proportional to the signed area of (a, b, proj p)), is <= 0.
// What is left is the face: v = vb / (va + vb + vc), w = vc / (va + vb + vc).
TriangleClosest closest_on_triangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                    const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const Eigen::Vector3d ab = b - a, ac = c - a;
  const Eigen::Vector3d ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0.0 && d2 <= 0.0) return {a, TriangleRegion::vertex_a};

  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0.0 && d4 <= d3) return {b, TriangleRegion::vertex_b};

  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) {
    const double v = d1 / (d1 - d3);
    return {a + v * ab, TriangleRegion::edge_ab};
  }

  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0.0 && d5 <= d6) return {c, TriangleRegion::vertex_c};

  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) {
    const double w = d2 / (d2 - d6);
    return {a + w * ac, TriangleRegion::edge_ca};
  }

  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0) {
    const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return {b + w * (c - b), TriangleRegion::edge_bc};
  }

  const double inv = 1.0 / (va + vb + vc);
  const double v = vb * inv, w = vc * inv;
  return {a + v * ab + w * ac, TriangleRegion::face};
}

}  // namespace demcal::refsolver::geometry
