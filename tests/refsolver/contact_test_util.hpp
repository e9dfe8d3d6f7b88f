// Shared helpers of the contact-law tests: a deck built in code, and a tiny 1-D two-body impact
// integrator (semi-implicit Euler: v += F/m dt, then x += v dt, the scheme the engine uses).
#pragma once

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "deck_builders.hpp"
#include "demcal/io/deck.hpp"
#include "contact/contact_law.hpp"

namespace demcal::test {

/// A deck with bulk materials "A" (index 0) and "B" (1) and equipment "W" (2), every pair with the
/// given interaction coefficients, particle types of A and B, a plane of W, and the chain given for
/// both particle-particle and particle-geometry.
inline io::Deck contact_deck(const std::vector<io::Model>& chain, double restitution = 0.5,
                             double mu_s = 0.5, double mu_r = 0.1) {
  io::Deck d;
  using test::material;
  d.materials = {material("A", io::MaterialType::bulk, 0.25, 4e6, 1000.0),
                 material("B", io::MaterialType::bulk, 0.40, 9e6, 1200.0),
                 material("W", io::MaterialType::equipment, 0.30, 7e8, 2500.0)};
  for (const char* a : {"A", "B", "W"})
    for (const char* b : {"A", "B", "W"})
      if (std::string(a) <= std::string(b)) {
        d.interactions.push_back(test::interaction(a, b, restitution, mu_s, mu_r));
      }
  d.physics.particle_particle.models = chain;
  d.physics.particle_geometry.models = chain;
  io::ParticleType ta, tb;
  ta.name = "pa";
  ta.material = "A";
  tb.name = "pb";
  tb.material = "B";
  d.particle_types = {ta, tb};
  io::Geometry g;
  g.name = "floor";
  g.material = "W";
  d.geometries = {g};
  return d;
}

inline io::Model model(const std::string& name, const std::string& type = "") {
  io::Model m;
  m.name = name;
  m.type = type;
  return m;
}

/// Measured figures of one head-on impact.
struct Impact {
  double restitution = 0;   ///< -(v_i - v_j) after / before
  double duration = 0;      ///< s, overlap > 0 (zero crossings interpolated linearly)
  double max_overlap = 0;   ///< m
  double max_force = 0;     ///< N, largest normal force
};

/// Sphere i (radius r_i, mass m_i) hits sphere j (r_j, m_j) or a wall (r_j = m_j = 0) head-on
/// along z at closing speed v, starting at first touch. dt = T_hertz / steps_per_hertz.
inline Impact impact(const refsolver::ContactTable& table, int mat_i, int mat_j, double r_i,
                     double m_i, double r_j, double m_j, double v, double steps_per_hertz = 200) {
  const double R = r_j > 0 ? r_i * r_j / (r_i + r_j) : r_i;
  const double m = m_j > 0 ? m_i * m_j / (m_i + m_j) : m_i;
  const double E = table.pair(mat_i, mat_j).E_star;
  const double T = 2.8683 * std::pow(m * m / (R * E * E * v), 0.2);
  const double dt = T / steps_per_hertz;

  // Relative coordinates suffice in 1-D: gap coordinate x = distance - (r_i + r_j).
  double x = 0.0, vi = -v * (m_j > 0 ? m_j / (m_i + m_j) : 1.0), vj = vi + v;
  std::vector<double> hist(table.history_size(), 0.0);
  refsolver::ContactKinematics k;
  k.normal = Eigen::Vector3d::UnitZ();
  k.r_i = r_i; k.r_j = r_j; k.m_i = m_i; k.m_j = m_j; k.dt = dt;
  Impact out;
  double t = 0.0, d_prev = 0.0;
  bool began = false;
  for (int step = 0; step < 100000; ++step) {
    k.overlap = -x;
    k.v_rel = Eigen::Vector3d(0, 0, vi - vj);
    const auto res = table.compute(mat_i, mat_j, k, hist.data());
    if (step > 0 && !res.active) {
      // Overlap went from d_prev > 0 to -x <= 0 during the last step: interpolate the crossing.
      const double d_now = -x;
      out.duration = t + dt * d_now / (d_prev - d_now);
      break;
    }
    began = began || res.active;
    out.max_overlap = std::max(out.max_overlap, -x);
    out.max_force = std::max(out.max_force, res.normal_force);
    const double f = res.force.z();
    vi += f / m_i * dt;
    if (m_j > 0) vj -= f / m_j * dt;
    d_prev = -x;
    x += (vi - vj) * dt;
    t += dt;
  }
  out.restitution = began ? (vi - vj) / v : 0.0;
  return out;
}

}  // namespace demcal::test
