// Sphere-sphere contact forces: per-pair constants at list rebuild, and the per-step pass.
//
// Three paths compute one candidate pair, with the same equations (docs/contact-laws.md):
//  - the inline kernel (PairConst::fast) for the laws almost every deck uses: Hertz normal force,
//    EDEM damping, Mindlin tangential force, standard or RVD rolling friction (deferred to
//    engine/rolling.cpp), and the diagnosis' viscoelastic damping, kinetic friction and viscous
//    rolling (each one branch on the pair's kind, so a pair without them runs the same
//    operations as before they existed). It reads R*, m* and the damping coefficients from the
//    pair's constants (computed once per rebuild instead of per contact per step), takes
//    sqrt(S m*) as c sqrt(a) with c = factor sqrt(2 E* m*) (or sqrt(8 G* m*)), and compares the
//    tangential spring force with the Coulomb limit squared (a square root only when sliding);
//  - the JKR kernel (PairConst::jkr_fast: Hertz + JKR with EDEM damping, Mindlin and standard/RVD
//    rolling, i's body mobile, i.e. every food pair of the Kung Pao deck): ContactTable::compute's
//    operations written out, with R* and m* from the pair's constants; the one-thread pass solves
//    the JKR contact radii of 8 contacts together (contact::jkr_contact_radius_lanes);
//  - ContactTable::compute for everything else (other JKR pairs, type C rolling, pairs without a
//    normal law, a squeeze film, which also acts at a gap: ContactTable::interaction_range gives
//    the pair's cut-off and compute returns the film force alone while the surfaces are apart).
// All produce the same PairSlot (force on i, total torques on both bodies including lever arms),
// summed in list order, so results are bitwise identical for any thread count.
//
// Fixed particles are infinitely heavy: m* is the mobile body's mass. ContactTable::compute reads
// that on side j only, so the general path swaps the roles when i's body is fixed (the kernel
// needs no swap: its m* is precomputed).
#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "contact/edem_damping.hpp"
#include "contact/jkr_cohesion.hpp"
#include "contact/kinetic_friction.hpp"
#include "contact/mindlin_tangential.hpp"
#include "contact/patch.hpp"
#include "contact/rolling_rvd.hpp"
#include "contact/viscoelastic_damping.hpp"
#include "contact/viscous_rolling.hpp"
#include "engine/system_impl.hpp"

namespace demcal::refsolver {
namespace {

// JKR's contact radius out of line for the one-pair kernel: inlined into it, the Newton loop (the
// costliest part of a JKR contact) ran short of registers and moved its iterate through integer
// registers.
[[gnu::noinline]] double jkr_radius_of(const contact::JkrConstants& c, double R_star, double d) {
  return contact::jkr_contact_radius(c, R_star, d);
}

}  // namespace

PairConst System::Impl::pair_constants(std::size_t k, double* cut2) const {
  const auto& sc = st.sphere_constants;
  const auto& bc = st.body_constants;
  const int i = pairs[k].i, j = pairs[k].j;
  const int mi = sc.material[i], mj = sc.material[j];
  const int I = sc.body[i], J = sc.body[j];
  const double ci = sc.contact_radius[i], cj = sc.contact_radius[j];
  const PairLaw& law = pp.pair(mi, mj);
  PairConst c{};
  const double cut = ci + cj + pp.interaction_range(mi, mj, ci, cj);
  *cut2 = cut * cut;
  c.sum_r = ci + cj;
  c.c_i = ci;
  c.inv_r_min = 1.0 / std::min(ci, cj);
  c.R_star = contact::equivalent_radius(ci, cj);
  const bool fi = is_fixed(I), fj = is_fixed(J);
  const double m_star = fi ? bc.mass[J] : fj ? bc.mass[I] : contact::equivalent_mass(bc.mass[I], bc.mass[J]);
  const double factor = law.damping == DampingKind::edem ? law.damping_factor : 0.0;
  c.c_n = factor * std::sqrt(2.0 * law.E_star * m_star);
  c.c_t = factor * std::sqrt(8.0 * law.G_star * m_star);
  switch (law.rolling) {
    case RollingKind::standard:
      c.roll_i = law.mu_r * ci;
      c.roll_j = law.mu_r * cj;
      break;
    case RollingKind::rvd:
      c.roll_i = c.roll_j = law.mu_r * c.R_star;
      break;
    case RollingKind::none:
    case RollingKind::type_c:
      break;
  }
  // The viscous rolling cap's inertia (a fixed body counts as infinitely heavy).
  c.I_red = contact::reduced_inertia(fi ? 0.0 : body_mean_inertia[I],
                                     fj ? 0.0 : body_mean_inertia[J]);
  c.law = &law;
  c.has_jkr = law.cohesion == CohesionKind::jkr && law.jkr_gamma > 0.0;
  if (c.has_jkr) c.jkr = contact::jkr_constants(law.E_star, c.R_star, law.jkr_gamma);
  c.centred_i = bc.sphere_count[I] == 1 && sc.offset[i].isZero(0.0);
  c.centred_j = bc.sphere_count[J] == 1 && sc.offset[j].isZero(0.0);
  c.fast = law.normal == NormalKind::hertz && law.cohesion == CohesionKind::none &&
           law.extra == ExtraKind::none && law.rolling != RollingKind::type_c;
  c.m_star = m_star;
  c.jkr_fast = law.normal == NormalKind::hertz && c.has_jkr && !fi &&
               law.viscoelastic == ViscoelasticKind::none &&
               law.kinetic_friction == KineticFrictionKind::none &&
               law.viscous_rolling == ViscousRollingKind::none && law.extra == ExtraKind::none &&
               law.rolling != RollingKind::type_c;
  return c;
}

void System::Impl::pair_forces() {
  const auto& sc = st.sphere_constants;
  const auto& bc = st.body_constants;
  const auto& bs = st.bodies;
  const Vec3* P = st.spheres.position.data();
  const double step_dt = dt;
  const int t_off = pp.history_layout().tangential;
  const int k_off = pp.history_layout().kinetic;  // kinetic-friction flag (-1: no such model)
  auto clear = [&](std::size_t k) {
    if (touching[k]) {
      std::fill_n(history.data() + k * H, H, 0.0);
      touching[k] = 0;
    }
  };

  // The inline kernel (see the top of the file); the same operations as ContactTable::compute.
  auto fast = [&](std::size_t k, const PairConst& pc, double dist2, const Vec3& d,
                  PairSlot& slot) -> bool {
    const double dist = std::sqrt(dist2);
    const double overlap = pc.sum_r - dist;
    if (!(overlap > 0.0)) {
      clear(k);
      return false;
    }
    const int i = pairs[k].i;
    const int I = sc.body[i], J = sc.body[pairs[k].j];
    const PairLaw& p = *pc.law;
    // 1/dist as dist / dist2: the division runs alongside the square root instead of after it.
    const Vec3 n = dist > 0 ? Vec3(d * (dist * (1.0 / dist2))) : Vec3::UnitZ();
    const double li = pc.c_i - 0.5 * overlap;  // from p_i to the contact point, m
    const Vec3 c = P[i] - li * n;
    // Lever arms c - x; for a centred single sphere p = x, so c - x_I = -li n and
    // c - x_J = (dist - li) n = (c_j - overlap / 2) n.
    const Vec3 rI = pc.centred_i ? Vec3(-li * n) : Vec3(c - bs.position[I]);
    const Vec3 rJ = pc.centred_j ? Vec3((dist - li) * n) : Vec3(c - bs.position[J]);
    const Vec3 v_rel = (bs.velocity[I] + bs.angular_velocity[I].cross(rI)) -
                       (bs.velocity[J] + bs.angular_velocity[J].cross(rJ));
    const double a = std::sqrt(pc.R_star * overlap);  // Hertz contact radius
    const double sa = std::sqrt(a);
    const double f_el = 4.0 / 3.0 * p.E_star * a * overlap;
    const double vn = n.dot(v_rel);
    double f_n = f_el - pc.c_n * sa * vn;  // elastic + EDEM damping, not clipped
    if (p.viscoelastic != ViscoelasticKind::none)  // + Kuwabara-Kono
      f_n += contact::kuwabara_kono_force(p.viscoelastic_time, p.E_star, a, vn);
    Vec3 F = f_n * n;
    if (p.tangential == TangentialKind::mindlin) {
      double* h = history.data() + k * H + t_off;
      Vec3 s(h[0], h[1], h[2]);
      // Turn the spring with the contact: project onto the tangent plane, keep its magnitude.
      // The rescale sqrt(mag2 / proj2) = 1 / sqrt(1 - delta), delta = 1 - proj2 / mag2, is the
      // series 1 + delta/2 + 3 delta^2/8 + 5 delta^3/16 while delta < 1e-4 (the normal turns by
      // less than 0.6 degrees in a step: always, in practice); the first omitted term,
      // 35 delta^4 / 128, is below 3e-17. That keeps a dependent division and square root off
      // the critical path (1 / mag2 is computed alongside).
      const double mag2 = s.squaredNorm();
      if (mag2 != 0.0) {
        const double inv_mag2 = 1.0 / mag2;
        s -= s.dot(n) * n;
        const double proj2 = s.squaredNorm();
        const double delta = (mag2 - proj2) * inv_mag2;
        if (delta < 1e-4)
          s *= 1.0 + delta * (0.5 + delta * (0.375 + delta * 0.3125));
        else if (proj2 > 1e-24 * mag2)
          s *= std::sqrt(mag2 / proj2);
        else
          s.setZero();
      }
      const Vec3 v_t = v_rel - vn * n;
      s += v_t * step_dt;
      const double S_t = 8.0 * p.G_star * a;
      const Vec3 f_s = -S_t * s;
      // Kinetic friction: mu_k while the contact slid in the previous step (its history flag).
      double* slid = p.kinetic_friction != KineticFrictionKind::none
                         ? history.data() + k * H + k_off
                         : nullptr;
      const double limit =
          (slid ? contact::kinetic_friction_coefficient(p.mu_s, p.mu_k, slid) : p.mu_s) * f_el;
      const double fm2 = f_s.squaredNorm();
      Vec3 f_t;
      const bool sliding = fm2 > limit * limit;
      if (sliding) {  // slide: the spring force scaled to the limit, no damping
        f_t = f_s * (limit / std::sqrt(fm2));
        s = S_t > 0.0 ? Vec3(-f_t / S_t) : Vec3::Zero();
      } else {
        f_t = f_s - pc.c_t * sa * v_t;
      }
      if (slid) contact::kinetic_friction_update(sliding, v_t.norm(), slid);
      h[0] = s.x();
      h[1] = s.y();
      h[2] = s.z();
      F += f_t;
    }
    touching[k] = 1;
    slot.force = F;
    slot.torque_i = rI.cross(F);
    slot.torque_j = -rJ.cross(F);
    if (p.viscous_rolling != ViscousRollingKind::none) {  // load = the elastic Hertz force
      const Vec3 tau = contact::viscous_rolling_torque(
          n, bs.angular_velocity[I] - bs.angular_velocity[J], f_el, p.viscous_rolling_time,
          pc.R_star, pc.I_red, step_dt);
      slot.torque_i += tau;
      slot.torque_j -= tau;
    }
    slot.point = c;
    slot.overlap_fraction = overlap * pc.inv_r_min;
    slot.roll_i = pc.roll_i * f_el;  // load = the elastic Hertz force
    slot.roll_j = pc.roll_j * f_el;
    return true;
  };

  // ContactTable::compute, with the roles swapped when i's body is fixed.
  auto general = [&](std::size_t k, double dist2, const Vec3& d, PairSlot& slot) -> bool {
    const int i = pairs[k].i, j = pairs[k].j;
    const double dist = std::sqrt(dist2);
    const bool swap = any_fixed && is_fixed(sc.body[i]);
    const int a = swap ? j : i, b = swap ? i : j;
    const int A = sc.body[a], B = sc.body[b];
    const double ca = sc.contact_radius[a], cb = sc.contact_radius[b];
    ContactKinematics kin;
    kin.normal = dist > 0 ? Vec3((swap ? -d : d) / dist) : Vec3::UnitZ();
    kin.overlap = ca + cb - dist;
    const Vec3 c = P[a] - (ca - 0.5 * kin.overlap) * kin.normal;
    const Vec3 rA = c - bs.position[A], rB = c - bs.position[B];
    kin.v_rel = (bs.velocity[A] + bs.angular_velocity[A].cross(rA)) -
                (bs.velocity[B] + bs.angular_velocity[B].cross(rB));
    kin.omega_i = bs.angular_velocity[A];
    kin.omega_j = bs.angular_velocity[B];
    kin.r_i = ca;
    kin.r_j = cb;
    kin.m_i = bc.mass[A];
    const bool b_fixed = any_fixed && is_fixed(B);
    kin.m_j = b_fixed ? 0.0 : bc.mass[B];
    kin.I_i = body_mean_inertia[A];
    kin.I_j = b_fixed ? 0.0 : body_mean_inertia[B];
    kin.dt = step_dt;
    kin.defer_rolling = true;
    double* h = history.data() + k * H;
    const PairConst& pc = pair_const[k];
    const ContactResult r =
        pp.compute(sc.material[a], sc.material[b], kin, h, pc.has_jkr ? &pc.jkr : nullptr);
    if (!r.active) {
      if (touching[k]) std::fill_n(h, H, 0.0);
      touching[k] = 0;
      return false;
    }
    touching[k] = 1;
    const Vec3 f = swap ? Vec3(-r.force) : r.force;
    const Vec3& rI = swap ? rB : rA;
    const Vec3& rJ = swap ? rA : rB;
    slot.force = f;
    slot.torque_i = rI.cross(f) + (swap ? r.torque_j : r.torque_i);
    slot.torque_j = (swap ? r.torque_i : r.torque_j) - rJ.cross(f);
    slot.point = c;
    slot.overlap_fraction = kin.overlap / std::min(ca, cb);
    slot.roll_i = swap ? r.rolling_limit_j : r.rolling_limit_i;
    slot.roll_j = swap ? r.rolling_limit_i : r.rolling_limit_j;
    return true;
  };

  // ContactTable::compute's operations for a JKR pair whose i is mobile (PairConst::jkr_fast),
  // written out as the general path runs them, in the same order and with the same expressions,
  // so the results are the same bits: it skips the Hertz patch that JKR's replaces, the two
  // divisions of R* and m* (from the pair's constants: the same products and sums, which commute
  // exactly), and building the ContactKinematics and ContactResult. The zero torques compute
  // adds (no pure-torque law here) are added too: x + 0 turns -0 into +0. In three parts so that
  // the one-thread pass can solve several contacts' radii together (contact radius in between).
  //
  // 1. jkr_patch's flag and cut-off: true when the contact acts (its radius is needed), else the
  //    history is cleared.
  const int jkr_off = pp.history_layout().jkr;
  auto jkr_begin = [&](std::size_t k, const PairConst& pc, double overlap) -> bool {
    double* h = history.data() + k * H;
    double* flag = h + jkr_off;
    if (overlap > 0.0) *flag = 1.0;
    if (*flag != 0.0 && !(overlap < pc.jkr.critical_overlap)) return true;
    std::fill_n(h, H, 0.0);
    touching[k] = 0;
    return false;
  };
  // 3. The patch of contact radius a and everything after it.
  auto jkr_end = [&](std::size_t k, const PairConst& pc, double dist, double overlap, const Vec3& d,
                     double a, PairSlot& slot) {
    const int i = pairs[k].i, j = pairs[k].j;
    const int I = sc.body[i], J = sc.body[j];
    const double ci = sc.contact_radius[i], cj = sc.contact_radius[j];
    const PairLaw& p = *pc.law;
    double* h = history.data() + k * H;
    const double f_el = contact::jkr_force(pc.jkr, a);
    const double S_n = 2.0 * p.E_star * a;
    const double load = std::max(0.0, f_el + pc.jkr.pullout2);
    const Vec3 n = dist > 0 ? Vec3(d / dist) : Vec3::UnitZ();
    const Vec3 c = P[i] - (ci - 0.5 * overlap) * n;
    const Vec3 rI = c - bs.position[I], rJ = c - bs.position[J];
    const Vec3 v_rel = (bs.velocity[I] + bs.angular_velocity[I].cross(rI)) -
                       (bs.velocity[J] + bs.angular_velocity[J].cross(rJ));
    const double m = pc.m_star;
    double f_n = f_el;
    if (p.damping == DampingKind::edem)
      f_n += contact::damping_force(p.damping_factor, S_n, m, n.dot(v_rel));
    Vec3 F = f_n * n;
    if (p.tangential == TangentialKind::mindlin) {
      const double factor = p.damping == DampingKind::edem ? p.damping_factor : 0.0;
      const auto t = contact::mindlin_tangential(n, v_rel, step_dt, p.G_star, a, m, factor,
                                                 p.mu_s * load, h + t_off);
      F += t.force;
    }
    double roll_i = 0.0, roll_j = 0.0;
    if (p.rolling == RollingKind::standard) {
      roll_i = p.mu_r * load * ci;
      roll_j = p.mu_r * load * cj;
    } else if (p.rolling == RollingKind::rvd) {
      roll_i = roll_j = p.mu_r * load * pc.R_star;
    }
    touching[k] = 1;
    slot.force = F;
    slot.torque_i = rI.cross(F) + Vec3::Zero();
    slot.torque_j = Vec3::Zero() - rJ.cross(F);
    slot.point = c;
    slot.overlap_fraction = overlap / std::min(ci, cj);
    slot.roll_i = roll_i;
    slot.roll_j = roll_j;
  };
  // The three parts for one pair (2. is contact::jkr_contact_radius).
  auto jkr = [&](std::size_t k, const PairConst& pc, double dist2, const Vec3& d,
                 PairSlot& slot) -> bool {
    const double dist = std::sqrt(dist2);
    const double overlap = sc.contact_radius[pairs[k].i] + sc.contact_radius[pairs[k].j] - dist;
    if (!jkr_begin(k, pc, overlap)) return false;
    jkr_end(k, pc, dist, overlap, d, jkr_radius_of(pc.jkr, pc.R_star, overlap), slot);
    return true;
  };

  // One candidate pair: false when it does not touch (history cleared), else its result in slot.
  auto compute = [&](std::size_t k, PairSlot& slot) -> bool {
    const Vec3 d = P[pairs[k].i] - P[pairs[k].j];
    const double dist2 = d.squaredNorm();
    if (dist2 >= pair_cut2[k]) {
      clear(k);
      return false;
    }
    const PairConst& pc = pair_const[k];
    if (pc.fast) return fast(k, pc, dist2, d, slot);
    return pc.jkr_fast ? jkr(k, pc, dist2, d, slot) : general(k, dist2, d, slot);
  };

  // Add one touching pair's result to its bodies; called in list order (deterministic).
  auto& F = st.bodies.force;
  auto& T = st.bodies.torque;
  auto accumulate = [&](std::size_t k, const PairSlot& s) {
    const int I = sc.body[pairs[k].i], J = sc.body[pairs[k].j];
    F[I] += s.force;
    F[J] -= s.force;
    T[I] += s.torque_i;
    T[J] += s.torque_j;
    ++contacts_last;
    if (s.roll_i > 0.0 || s.roll_j > 0.0)
      pair_rolls.push_back({I, J, pair_const[k].law->rolling, s.roll_i, s.roll_j});
    if (any_fixed)  // a moving fixed particle does work like a moving wall
      for (const int X : {I, J})
        if (is_fixed(X) && bc.follow[X] >= 0)
          v_wall_max = std::max(
              v_wall_max,
              (bs.velocity[X] + bs.angular_velocity[X].cross(s.point - bs.position[X])).norm());
    if (s.overlap_fraction > summary.max_overlap_fraction) {
      summary.max_overlap_fraction = s.overlap_fraction;
      summary.max_overlap_body = bc.id[I];
      summary.max_overlap_time = t;
      if (s.overlap_fraction > options.max_overlap_fraction)
        fail(InstabilityError::Kind::overlap, I, s.overlap_fraction,
             fmt::format("overlap {:.3g} of the smaller radius with body {} exceeds the limit {:.3g}",
                         s.overlap_fraction, bc.id[J], options.max_overlap_fraction));
    }
  };

  const std::size_t np = pairs.size();
  if (pool->threads() > 1) {
    // Parallel into per-pair slots, then the serial sum in list order: the same values added in
    // the same order as the one-thread path below, so the same bits for any thread count.
    pool->parallel_for(np, [&](std::size_t b, std::size_t e) {
      for (std::size_t k = b; k < e; ++k) slot_active[k] = compute(k, slots[k]) ? 1 : 0;
    });
    for (std::size_t k = 0; k < np; ++k)
      if (slot_active[k]) accumulate(k, slots[k]);
  } else if (!any_jkr_fast) {
    // One thread, no JKR pair to solve together: each pair computed and added at once.
    PairSlot slot;
    for (std::size_t k = 0; k < np; ++k)
      if (compute(k, slot)) accumulate(k, slot);
  } else {
    // One thread: blocks of kBlock pairs into their slots, then added in list order (the same
    // values in the same order as above). The JKR contacts of a block that act solve their
    // contact radii kLanes at a time (contact::jkr_contact_radius_lanes: the same bits).
    constexpr std::size_t kBlock = 64;
    constexpr int kLanes = 8;
    struct Pending {
      std::size_t k;
      double dist, overlap;
    };
    Pending pending[kBlock];
    for (std::size_t b0 = 0; b0 < np; b0 += kBlock) {
      const std::size_t e0 = std::min(np, b0 + kBlock);
      int waiting = 0;
      for (std::size_t k = b0; k < e0; ++k) {
        slot_active[k] = 0;
        const Vec3 d = P[pairs[k].i] - P[pairs[k].j];
        const double dist2 = d.squaredNorm();
        if (dist2 >= pair_cut2[k]) {
          clear(k);
          continue;
        }
        const PairConst& pc = pair_const[k];
        if (pc.fast || !pc.jkr_fast) {
          const bool acts = pc.fast ? fast(k, pc, dist2, d, slots[k]) : general(k, dist2, d, slots[k]);
          slot_active[k] = acts ? 1 : 0;
          continue;
        }
        const double dist = std::sqrt(dist2);
        const double overlap = sc.contact_radius[pairs[k].i] + sc.contact_radius[pairs[k].j] - dist;
        if (jkr_begin(k, pc, overlap)) pending[waiting++] = {k, dist, overlap};
      }
      for (int g = 0; g < waiting; g += kLanes) {
        const contact::JkrConstants* lane_c[kLanes];
        double lane_R[kLanes], lane_d[kLanes], lane_a[kLanes];
        bool live[kLanes];
        for (int l = 0; l < kLanes; ++l) {
          live[l] = g + l < waiting;
          const PairConst& pc = pair_const[pending[live[l] ? g + l : g].k];
          lane_c[l] = &pc.jkr;
          lane_R[l] = pc.R_star;
          lane_d[l] = pending[live[l] ? g + l : g].overlap;
        }
        contact::jkr_contact_radius_lanes<kLanes>(lane_c, lane_R, lane_d, live, lane_a);
        for (int l = 0; l < kLanes && live[l]; ++l) {
          const Pending& w = pending[g + l];
          const Vec3 d = P[pairs[w.k].i] - P[pairs[w.k].j];
          jkr_end(w.k, pair_const[w.k], w.dist, w.overlap, d, lane_a[l], slots[w.k]);
          slot_active[w.k] = 1;
        }
      }
      for (std::size_t k = b0; k < e0; ++k)
        if (slot_active[k]) accumulate(k, slots[k]);
    }
  }
}

}  // namespace demcal::refsolver
