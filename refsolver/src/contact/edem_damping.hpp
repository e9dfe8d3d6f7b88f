// EDEM's Hertz-Mindlin damping (normal and tangential), after Tsuji et al. (1992).
//
//   beta  = ln e / sqrt(ln^2 e + pi^2)                 (<= 0)
//   F_n^d = -2 sqrt(5/6) beta sqrt(S_n m*) v_n^rel     (EDEM's sign convention: beta < 0 and the
//   F_t^d = -2 sqrt(5/6) beta sqrt(S_t m*) v_t^rel      force opposes the relative velocity)
//
// Here the force on i is written as -c sqrt(S m*) v with c = 2 sqrt(5/6) (-beta) >= 0 and v the
// velocity of i relative to j, so it always opposes the relative motion.
//
// The total normal force is NOT clipped at zero: it turns slightly attractive just before
// separation, and that is what makes this damping reproduce the input restitution (clipping raises
// e = 0.1 to about 0.25). Reference: EDEM Hertz-Mindlin help page; Tsuji, Tanaka, Ishida, Powder
// Technol. 71 (1992) 239.
#pragma once

#include <cmath>
#include <numbers>

namespace demcal::refsolver::contact {

/// beta = ln e / sqrt(ln^2 e + pi^2) for 0 < e <= 1.
inline double damping_beta(double restitution) {
  const double l = std::log(restitution);
  return l / std::sqrt(l * l + std::numbers::pi * std::numbers::pi);
}

/// c = 2 sqrt(5/6) (-beta) >= 0, the factor of -c sqrt(S m*) v.
inline double damping_factor(double restitution) {
  return 2.0 * std::sqrt(5.0 / 6.0) * -damping_beta(restitution);
}

/// Damping force component, N, along a direction where i moves at v (m/s) relative to j, for
/// stiffness S (N/m) and equivalent mass m* (kg).
inline double damping_force(double factor, double S, double m_star, double v) {
  return -factor * std::sqrt(S * m_star) * v;
}

}  // namespace demcal::refsolver::contact
