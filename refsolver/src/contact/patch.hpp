// The contact patch: what the normal and cohesion laws hand to the laws after them.
//
// Shared, plain data so that the laws never reach into each other: the normal law (and a cohesion
// law that reshapes it, JKR) computes the patch once; damping, tangential and rolling laws read it.
#pragma once

namespace demcal::refsolver::contact {

struct Patch {
  bool touching = false;  ///< false = no force acts (no overlap, or past the JKR pull-off)
  double a = 0.0;         ///< contact radius, m (Hertz sqrt(R* d); JKR from d(a) = d)
  double f_elastic = 0.0; ///< elastic (non-dissipative) normal force, N, > 0 repulsive
  double S_n = 0.0;       ///< normal stiffness used by the damping, N/m (2 E* a)
  double load = 0.0;      ///< normal load of the friction and rolling limits, N, >= 0
};

/// Equivalent radius 1/R* = 1/R_i + 1/R_j; against a wall (R_j = 0) R* = R_i.
inline double equivalent_radius(double r_i, double r_j) {
  return r_j > 0.0 ? r_i * r_j / (r_i + r_j) : r_i;
}

/// Equivalent mass 1/m* = 1/m_i + 1/m_j; against a wall (m_j = 0, infinitely heavy) m* = m_i.
inline double equivalent_mass(double m_i, double m_j) {
  return m_j > 0.0 ? m_i * m_j / (m_i + m_j) : m_i;
}

}  // namespace demcal::refsolver::contact
