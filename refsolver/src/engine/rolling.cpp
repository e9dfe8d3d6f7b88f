// Standard and RVD rolling friction as a stick-slip constraint per body.
//
// Why: a rolling torque capped per contact at I |w| / dt (contact/rolling_standard.hpp) cancels
// the spin a body has, but not the spin the body's OTHER torques add in the same step (the
// tangential force's lever arm on a sphere resting on an incline). The spin then settles at
// tau_other dt / I and the sphere creeps, although the rolling limit mu_r L R exceeds tau_other.
//
// Scheme (after all other forces and torques of the step are known, so the engine's
// ContactTable::compute calls set ContactKinematics::defer_rolling and get only the limits):
//  1. For each body b: M_b = sum of its contacts' rolling limits, and the angular velocity it would
//     have after the next full step without rolling friction (leapfrog: the velocities at force
//     evaluation are half-step ones, and the next half-step momentum is L + dt tau_other):
//         w*_b = R I^-1 R^T (L_b + dt tau_other,b)          (world frame)
//     For a wall or a fixed particle w* is its prescribed angular velocity.
//  2. Each contact c acting on b with limit M_c takes the share s = M_c / M_b of b's inertia,
//     I_c = s I_b (I_b the mean principal moment, as the contact laws use), and exerts
//         standard:  tau_c = capped(w*_b, M_c, I_c)                   on b (each body alone)
//         RVD:       tau_c = capped(w*_i - w*_j, M_c, I_red)  on i, -tau_c on j,
//                    1/I_red = 1/I_c,i + 1/I_c,j (a wall or fixed particle: infinite inertia)
//     with capped(w, M, I) = -min(M, I |w| / dt) w / |w| (contact::capped_rolling_torque; here
//     computed as stick_slip below, the same function with I given through M / I).
// For one body with standard contacts the shares make this exact: if I_b |w*_b| / dt <= M_b every
// contact "sticks" and together they exert -I_b w*_b / dt, which brings the next half-step spin to
// zero exactly (static rolling resistance, like static friction: a constraint torque up to the
// limit); otherwise every contact "slips" and exerts its full limit against w*, EDEM's constant
// torque. For RVD pairs of two mobile bodies the split is Jacobi-like (each contact judged with
// the other contacts' shares), which is exact against walls and fixed particles and keeps the
// pair's torques equal and opposite.
//
// Relation to EDEM: EDEM applies the full limit mu_r L R against the current w, always; a body at
// rest then chatters (w flips every step) and creeps on an incline. The slip branch here is EDEM's
// torque, except that its direction is w* (the current spin plus one step of the other torques,
// an O(dt) difference that vanishes for straight rolling); the stick branch replaces the chatter
// by rest. With no other torque (tau_other = 0, one contact) the scheme reduces to the per-contact
// cap of contact/rolling_standard.hpp.
#include <cmath>

#include "engine/system_impl.hpp"

namespace demcal::refsolver {

namespace {

/// capped_rolling_torque(w, M, I_c, dt) with the contact's inertia share given as I_c = M / G
/// (G = sum over the contact's bodies of M_b / I_b, 0 = infinite inertia): sticks (torque
/// -(I_c / dt) w) iff I_c |w| / dt <= M, i.e. |w|^2 <= (G dt)^2, else slips with -M w / |w|.
/// Written this way one division serves the stick case and the test needs none.
inline Vec3 stick_slip(const Vec3& w, double M, double G, double dt) {
  const double w2 = w.squaredNorm();
  if (w2 == 0.0) return Vec3::Zero();
  const double Gdt = G * dt;
  if (Gdt > 0.0 && w2 <= Gdt * Gdt) return (-M / Gdt) * w;
  return (-M / std::sqrt(w2)) * w;
}

}  // namespace

void System::Impl::rolling_constraints() {
  if (pair_rolls.empty() && wall_rolls.empty()) return;
  const std::size_t nb = st.body_count();
  const auto& bc = st.body_constants;
  auto& bs = st.bodies;
  // roll_total is all zeros between calls: only the entries set here are reset at the end.
  if (roll_total.size() != nb) roll_total.assign(nb, 0.0);
  for (const PairRoll& p : pair_rolls) {
    roll_total[p.I] += p.roll_i;
    roll_total[p.J] += p.roll_j;
  }
  for (const WallRoll& w : wall_rolls) roll_total[w.body] += w.limit;

  // 1. Predicted angular velocities (only bodies with rolling contacts need one), and in
  //    roll_total from here on G_b = M_b / I_b (0 for a fixed body: infinite inertia), so that a
  //    contact's inertia share is I_c = M_c / G_b (RVD: 1 / I_red = sum of the two G / M_c).
  w_pred.resize(nb);
  for (std::size_t b = 0; b < nb; ++b) {
    if (roll_total[b] == 0.0) continue;
    if (is_fixed(b)) {
      w_pred[b] = bs.angular_velocity[b];
      roll_total[b] = 0.0;
      continue;
    }
    roll_total[b] /= body_mean_inertia[b];
    if (isotropic[b]) {
      w_pred[b] = (L_world[b] + dt * bs.torque[b]) * bc.inv_inertia[b][0];
      continue;
    }
    const Quat& q = bs.orientation[b];
    const Vec3 L = bs.angular_momentum[b] + q.conjugate() * (dt * bs.torque[b]);
    w_pred[b] = q * L.cwiseProduct(bc.inv_inertia[b]);
  }
  const std::vector<double>& G = roll_total;

  // 2. Torques, serially in list order (pairs, then walls): deterministic.
  for (const PairRoll& p : pair_rolls) {
    switch (p.kind) {
      case RollingKind::standard:
        if (p.roll_i > 0.0 && !is_fixed(p.I))
          bs.torque[p.I] += stick_slip(w_pred[p.I], p.roll_i, G[p.I], dt);
        if (p.roll_j > 0.0 && !is_fixed(p.J))
          bs.torque[p.J] += stick_slip(w_pred[p.J], p.roll_j, G[p.J], dt);
        break;
      case RollingKind::rvd: {
        const Vec3 tau = stick_slip(w_pred[p.I] - w_pred[p.J], p.roll_i, G[p.I] + G[p.J], dt);
        bs.torque[p.I] += tau;
        bs.torque[p.J] -= tau;
        break;
      }
      case RollingKind::none:
      case RollingKind::type_c:
        break;
    }
  }
  for (const WallRoll& w : wall_rolls) {
    const Vec3 rel =
        w.kind == RollingKind::rvd ? Vec3(w_pred[w.body] - w.omega_wall) : w_pred[w.body];
    bs.torque[w.body] += stick_slip(rel, w.limit, G[w.body], dt);
  }
  for (const PairRoll& p : pair_rolls) roll_total[p.I] = roll_total[p.J] = 0.0;
  for (const WallRoll& w : wall_rolls) roll_total[w.body] = 0.0;
}

}  // namespace demcal::refsolver
