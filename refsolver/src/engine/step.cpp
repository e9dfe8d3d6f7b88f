// The step loop: kick-drift-kick velocity Verlet with NO_SQUISH rotation (single spheres: the
// exact rotation in the world frame, integrator::rotate_isotropic), contact forces on a Verlet
// list (sphere pairs: engine/pairs.cpp), walls, body forces, and standard/RVD rolling friction as
// a stick-slip constraint once all other torques are known (engine/rolling.cpp). Fixed particles
// are skipped by the integrator; followers take their geometry's pose (move_followers). Nothing
// here allocates once the list sizes have settled (vectors are cleared and refilled within their
// capacity).
//
// Contact kinematics (one sphere-sphere contact, spheres i and j of bodies I and J):
//   n = (p_i - p_j) / |p_i - p_j|  (from j to i),  overlap = c_i + c_j - |p_i - p_j|,
//   contact point c = p_i - (c_i - overlap / 2) n  (middle of the overlap),
//   v_rel = (v_I + w_I x (c - x_I)) - (v_J + w_J x (c - x_J)).
// The force f acts on I at c and -f on J; each body also gets the lever-arm torque about its
// centre of mass and the law's pure torque. Walls are the same with J = the wall (its surface
// velocity at c and its angular velocity; m_J = 0, r_J = 0).
//
// Determinism: pair results go to per-contact slots (in parallel when threads > 1) and are summed
// in list order; wall contacts are computed and summed serially in sphere order. Floating-point
// contraction is off for the whole build (top CMakeLists.txt).
#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "engine/system_impl.hpp"
#include "integrator/rigid_body.hpp"

namespace demcal::refsolver {

void System::Impl::update_sphere_positions() {
  const auto& sc = st.sphere_constants;
  const auto& bc = st.body_constants;
  const std::size_t nb = st.body_count();
  // A fixed body that follows no geometry never moves: its spheres keep the positions its first
  // update gave them (a rolling rig's static cluster board is most of the scene's bodies).
  const std::size_t placed = any_fixed ? placed_bodies : 0;
  for (std::size_t b = 0; b < nb; ++b) {
    if (b < placed && bc.fixed[b] != 0 && bc.follow[b] < 0) continue;
    const int first = bc.first_sphere[b], count = bc.sphere_count[b];
    const Vec3& x = st.bodies.position[b];
    if (count == 1 && sc.offset[first].isZero(0.0)) {
      st.spheres.position[first] = x;
      continue;
    }
    const Eigen::Matrix3d R = st.bodies.orientation[b].toRotationMatrix();
    for (int k = first; k < first + count; ++k) st.spheres.position[k] = x + R * sc.offset[k];
  }
  placed_bodies = nb;
}

void System::Impl::move_followers() {
  auto& b = st.bodies;
  // A geometry's pose is the same for all its followers (a cluster board's hundreds): it is looked
  // up, and its rotation turned into a quaternion, once per run of followers of one geometry
  // instead of once per follower (the same values, so the same bits).
  int pose_of = -1;
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Quat q_R = Quat::Identity();
  Vec3 T = Vec3::Zero(), omega = Vec3::Zero();
  for (const FixedFollower& f : followers) {
    if (f.wall != pose_of) {
      pose_of = f.wall;
      R = walls.rotation(f.wall);
      q_R = Quat(R);
      T = walls.translation(f.wall);
      omega = walls.angular_velocity(f.wall);
    }
    b.position[f.body] = R * f.own_position + T;
    b.orientation[f.body] = (q_R * f.own_orientation).normalized();
    b.velocity[f.body] = walls.velocity_at(f.wall, b.position[f.body]);
    b.angular_velocity[f.body] = omega;
  }
}

void System::Impl::rebuild() {
  const std::size_t ns = st.sphere_count();
  const auto& sc = st.sphere_constants;
  ref_position = st.spheres.position;
  // Two fixed particles never interact: their spheres share one group, so the search skips those
  // pairs as it skips a body's own (a cluster board of overlapping pieces has more of them than
  // of any other kind). The same list as finding them and erasing them after.
  std::span<const int> group = sc.body;
  if (any_fixed) {
    pair_group.resize(ns);
    for (std::size_t s = 0; s < ns; ++s) pair_group[s] = is_fixed(sc.body[s]) ? -1 : sc.body[s];
    group = pair_group;
  }
  // The spheres maybe_rebuild watches: all but those of fixed bodies that follow no geometry
  // (they never move and ignore walls). Bodies are only appended, and always with a rebuild.
  moving_spheres.clear();
  for (std::size_t s = 0; s < ns; ++s)
    if (!any_fixed || !is_fixed(sc.body[s]) || st.body_constants.follow[sc.body[s]] >= 0)
      moving_spheres.push_back(static_cast<int>(s));
  free_bodies.clear();
  free_bodies_of = st.body_count();
  for (std::size_t b = 0; b < free_bodies_of; ++b)
    if (!is_fixed(b)) free_bodies.push_back(static_cast<int>(b));
  if (ns < 64)
    brute_force_pairs(st.spheres.position, sc.contact_radius, group, pair_margin, new_pairs);
  else
    grid.find_pairs(st.spheres.position, sc.contact_radius, group, pair_margin, new_pairs);
  // Carry the history of pairs present in both lists (both sorted by key).
  const std::size_t np = new_pairs.size();
  new_history.assign(np * H, 0.0);
  new_touching.assign(np, 0);
  pair_const.resize(np);
  pair_cut2.resize(np);
  std::size_t o = 0;
  for (std::size_t k = 0; k < np; ++k) {
    const std::uint64_t key = new_pairs[k].key();
    while (o < pairs.size() && pairs[o].key() < key) ++o;
    if (o < pairs.size() && pairs[o].key() == key) {
      std::copy_n(history.begin() + o * H, H, new_history.begin() + k * H);
      new_touching[k] = touching[o];
    }
  }
  pairs.swap(new_pairs);
  any_jkr_fast = false;
  for (std::size_t k = 0; k < np; ++k) {
    pair_const[k] = pair_constants(k, &pair_cut2[k]);
    any_jkr_fast = any_jkr_fast || pair_const[k].jkr_fast;
  }
  history.swap(new_history);
  touching.swap(new_touching);
  slots.resize(np);
  slot_active.resize(np);
  refresh_near_wall();
  ++summary.neighbour_rebuilds;
}

// The near-wall filter. A sphere whose surface was farther than its wall range + one skin from
// every wall at the refresh cannot touch one while its own motion plus the wall's motion,
// relative to each other, stays below that skin: the distance from a point to a fixed surface
// changes at most by as much as the point moves (in the wall's own frame, where Walls::query
// measures it). Without the filter, every sphere would query every wall every step; a funnel
// mesh made that the costliest part of the step (more than the contacts).
void System::Impl::refresh_near_wall() {
  const std::size_t ns = st.sphere_count(), nw = walls.size();
  const auto& sc = st.sphere_constants;
  wall_spheres.clear();
  wall_ref_position = st.spheres.position;
  wall_ref_R.resize(nw);
  wall_ref_T.resize(nw);
  wall_ref_extent = 0.0;
  wall_move = 0.0;
  for (std::size_t w = 0; w < nw; ++w) {
    wall_ref_R[w] = walls.rotation(static_cast<int>(w));
    wall_ref_T[w] = walls.translation(static_cast<int>(w));
  }
  if (nw == 0) return;
  wall_is_mesh.resize(nw);
  wall_is_plane.resize(nw);
  for (std::size_t w = 0; w < nw; ++w) {
    wall_is_mesh[w] = walls.kind(static_cast<int>(w)) == io::Geometry::Kind::mesh;
    wall_is_plane[w] = walls.kind(static_cast<int>(w)) == io::Geometry::Kind::plane;
  }
  wall_near.assign(ns * nw, 0);
  wall_tri_begin.assign(ns * nw, 0);
  wall_tri_end.assign(ns * nw, 0);
  wall_tri.clear();
  for (std::size_t s = 0; s < ns; ++s) {
    if (any_fixed && is_fixed(sc.body[s])) continue;  // fixed particles ignore walls
    const Vec3& p = st.spheres.position[s];
    const double cr = sc.contact_radius[s], reach = sphere_wall_range[s] + skin;
    bool any = false;
    for (std::size_t w = 0; w < nw; ++w) {
      const std::size_t k = s * nw + w;
      hits.clear();
      walls.query_wall(static_cast<int>(w), p, cr, reach, hits);
      any = any || !hits.empty();
      if (wall_is_mesh[w]) {
        // The triangles within the skin: every one that can come within the range while the
        // filter holds (same bound as wall_spheres'). Same tests as the query, at the larger range.
        wall_tri_begin[k] = static_cast<std::uint32_t>(wall_tri.size());
        walls.mesh_candidates(static_cast<int>(w), p, cr + reach, wall_tri);
        wall_tri_end[k] = static_cast<std::uint32_t>(wall_tri.size());
        wall_near[k] = wall_tri_end[k] > wall_tri_begin[k];
      } else {
        // A plane is one-sided: a centre behind it at the refresh has no hit, yet could come in
        // front of it within the skin; it is tested every step, as before the per-wall filter.
        wall_near[k] = wall_is_plane[w] || !hits.empty();
      }
    }
    if (any) wall_spheres.push_back(static_cast<int>(s));
  }
  if (walls_static) return;
  // Lever arm of a wall rotation: the largest distance of a sphere from a wall's origin.
  for (std::size_t s = 0; s < ns; ++s)
    for (std::size_t w = 0; w < nw; ++w)
      wall_ref_extent = std::max(wall_ref_extent, (st.spheres.position[s] - wall_ref_T[w]).norm());
}

// A sphere at c, seen from wall w, is at R^T (c - T). Since the refresh (R0, T0, c0) that moved by
//   R^T (c - c0) + (R - R0)^T (c0 - T0) + R^T (T0 - T),
// so by at most |c - c0| + |R - R0|_F |c0 - T0| + |T - T0|; this returns the last two terms'
// largest value over the walls (|c0 - T0| <= wall_ref_extent).
double System::Impl::wall_motion_bound() const {
  double bound = 0.0;
  for (std::size_t w = 0; w < walls.size(); ++w) {
    const double dT = (walls.translation(static_cast<int>(w)) - wall_ref_T[w]).norm();
    const double dR = (walls.rotation(static_cast<int>(w)) - wall_ref_R[w]).norm();  // Frobenius
    bound = std::max(bound, dT + dR * wall_ref_extent);
  }
  return bound;
}

void System::Impl::maybe_rebuild() {
  if (ref_position.size() != st.sphere_count()) {  // spheres appended since: moving_spheres is stale
    rebuild();
    return;
  }
  const double limit2 = 0.25 * skin * skin;
  // The near-wall filter expires once a sphere's motion plus the walls' motion reaches the skin
  // (refresh_near_wall); 0.999 keeps rounding in the distances from mattering.
  wall_move = walls_static ? 0.0 : wall_motion_bound();
  const double room = 0.999 * skin - wall_move;
  bool refresh = room <= 0.0;
  const double room2 = refresh ? 0.0 : room * room;
  for (const int s : moving_spheres) {
    const Vec3& p = st.spheres.position[s];
    if ((p - ref_position[s]).squaredNorm() > limit2) {
      rebuild();  // refreshes the filter too
      return;
    }
    if (!refresh && (p - wall_ref_position[s]).squaredNorm() >= room2) refresh = true;
  }
  if (refresh) refresh_near_wall();
}

void System::Impl::wall_forces() {
  const std::size_t ns = st.sphere_count();
  if (walls.size() == 0 || ns == 0) return;
  const auto& sc = st.sphere_constants;
  const auto& bc = st.body_constants;
  auto& bs = st.bodies;
  new_wall_contacts.clear();
  new_wall_history.clear();
  std::size_t o = 0;  // cursor in the previous step's contacts (sorted by sphere, key)
  for (const int si : wall_spheres) {
    const auto s = static_cast<std::size_t>(si);
    const double cr = sc.contact_radius[s];
    const Vec3& p = st.spheres.position[s];
    hits.clear();
    // The walls that can touch this sphere (refresh_near_wall): the same hits as a query of all
    // walls, which a wall that is farther than the skin cannot have.
    const std::size_t nw = walls.size();
    for (std::size_t w = 0; w < nw; ++w) {
      const std::size_t k = s * nw + w;
      if (!wall_near[k]) continue;
      if (wall_is_mesh[w])
        walls.query_wall(static_cast<int>(w), p, cr, sphere_wall_range[s], hits,
                         wall_tri.data() + wall_tri_begin[k], wall_tri_end[k] - wall_tri_begin[k]);
      else
        walls.query_wall(static_cast<int>(w), p, cr, sphere_wall_range[s], hits);
    }
    if (hits.empty()) continue;
    std::sort(hits.begin(), hits.end(),
              [](const WallHit& a, const WallHit& b) { return a.key < b.key; });
    const int B = sc.body[s];
    for (const WallHit& hit : hits) {
      const WallContact wc{static_cast<int>(s), hit.key};
      while (o < wall_contacts.size() && wall_contacts[o] < wc) ++o;
      const std::size_t base = new_wall_history.size();
      if (o < wall_contacts.size() && !(wc < wall_contacts[o]))
        new_wall_history.insert(new_wall_history.end(), wall_history.begin() + o * HW,
                                wall_history.begin() + (o + 1) * HW);
      else
        new_wall_history.resize(base + HW, 0.0);
      ContactKinematics kin;
      kin.normal = hit.normal;
      kin.overlap = cr - hit.distance;
      const Vec3 c = p - (cr - 0.5 * kin.overlap) * kin.normal;
      const Vec3 vw = walls.velocity_at(hit.wall, c);
      kin.v_rel = bs.velocity[B] + bs.angular_velocity[B].cross(c - bs.position[B]) - vw;
      kin.omega_i = bs.angular_velocity[B];
      kin.omega_j = walls.angular_velocity(hit.wall);
      kin.r_i = cr;
      kin.m_i = bc.mass[B];
      kin.I_i = body_mean_inertia[B];
      kin.dt = dt;
      kin.defer_rolling = true;
      const ContactResult r = pg.compute(sc.material[s], walls.material(hit.wall), kin,
                                         new_wall_history.data() + base);
      if (!r.active) {
        new_wall_history.resize(base);
        continue;
      }
      new_wall_contacts.push_back(wc);
      bs.force[B] += r.force;
      bs.torque[B] += (c - bs.position[B]).cross(r.force) + r.torque_i;
      if (r.rolling_limit_i > 0.0)
        wall_rolls.push_back({B, pg.pair(sc.material[s], walls.material(hit.wall)).rolling,
                              r.rolling_limit_i, kin.omega_j});
      ++contacts_last;
      v_wall_max = std::max(v_wall_max, vw.norm());
      const double frac = kin.overlap / cr;
      if (frac > summary.max_overlap_fraction) {
        summary.max_overlap_fraction = frac;
        summary.max_overlap_body = bc.id[B];
        summary.max_overlap_time = t;
        if (frac > options.max_overlap_fraction)
          fail(InstabilityError::Kind::overlap, B, frac,
               fmt::format("overlap {:.3g} of the radius with wall '{}' exceeds the limit {:.3g}",
                           frac, deck.geometries[hit.wall].name, options.max_overlap_fraction));
      }
    }
  }
  wall_contacts.swap(new_wall_contacts);
  wall_history.swap(new_wall_history);
}

void System::Impl::compute_forces() {
  const std::size_t nb = st.body_count();
  for (std::size_t b = 0; b < nb; ++b) {
    st.bodies.force[b].setZero();
    st.bodies.torque[b].setZero();
  }
  for (const auto& f : body_forces) f->apply(t, st);
  contacts_last = 0;
  wall_rolls.clear();
  pair_rolls.clear();
  if (!pairs.empty()) pair_forces();
  wall_forces();
  if (deferred_rolling) rolling_constraints();
  summary.contacts_processed += contacts_last;
  if (options.external_forces) options.external_forces(t, st);  // Options::external_forces
}

void System::Impl::step() {
  const std::size_t nb = st.body_count();
  auto& b = st.bodies;
  const auto& bc = st.body_constants;
  const double h = 0.5 * dt;
  // Kick (half step) and drift. A body with equal principal moments is kicked in the world frame
  // (its world angular momentum is constant during the free rotation), so only its body-frame
  // momentum needs one rotation; a symmetric top (two equal moments) turns exactly in two
  // rotations; the others take NO_SQUISH's body-frame path.
  // Values are computed into locals and stored once: reading back a Vec3 just stored (as a 16 +
  // 8 byte pair) through a differently aligned load stalls store forwarding, which made this loop
  // cost as much as the rotations.
  // The free rotations of tops and of the others run kRotationBatch at a time, side by side
  // (integrator::rotate_symmetric_tops, free_rotation_split: the same operations per body, so
  // the same bits however the bodies fall into batches).
  constexpr int kRotationBatch = 4;
  struct Batch {
    Quat* q[kRotationBatch];
    Vec3* L[kRotationBatch];
    const Vec3* inv[kRotationBatch];
    int axis[kRotationBatch];
    int body[kRotationBatch];
    int n = 0;
  };
  Batch tops, others;
  const auto finish = [&](Batch& r, bool top) {
    if (r.n == kRotationBatch && top)
      integrator::rotate_symmetric_tops<kRotationBatch>(r.q, r.L, r.inv, r.axis, dt);
    else if (r.n == kRotationBatch)
      integrator::free_rotation_split<kRotationBatch>(r.q, r.L, r.inv, dt);
    else
      for (int k = 0; k < r.n; ++k)
        if (top)
          integrator::rotate_symmetric_top(*r.q[k], *r.L[k], *r.inv[k], r.axis[k], dt);
        else
          integrator::free_rotation(*r.q[k], *r.L[k], *r.inv[k], dt);
    for (int k = 0; k < r.n; ++k) {
      const int i = r.body[k];
      b.angular_velocity[i] = integrator::world_angular_velocity(
          b.orientation[i], b.angular_momentum[i], bc.inv_inertia[i]);
    }
    r.n = 0;
  };
  for_each_free_body(nb, [&](std::size_t i) {
    const Vec3 v = b.velocity[i] + (h * bc.inv_mass[i]) * b.force[i];
    b.velocity[i] = v;
    b.position[i] += dt * v;
    if (isotropic[i]) {
      // The body-frame momentum is brought up to date in the second half kick (nothing reads it
      // in between: the rolling constraint uses L_world for these bodies).
      const Vec3 L = L_world[i] + h * b.torque[i];
      const Vec3 w = L * bc.inv_inertia[i][0];
      L_world[i] = L;
      b.angular_velocity[i] = w;
      integrator::rotate_isotropic(b.orientation[i], w, dt);
      return;
    }
    integrator::angular_kick(b.orientation[i], b.angular_momentum[i], b.torque[i], h);
    const int axis = top_axis[i];
    Batch& r = axis >= 0 ? tops : others;
    r.q[r.n] = &b.orientation[i];
    r.L[r.n] = &b.angular_momentum[i];
    r.inv[r.n] = &bc.inv_inertia[i];
    r.axis[r.n] = axis;
    r.body[r.n] = static_cast<int>(i);
    if (++r.n == kRotationBatch) finish(r, axis >= 0);
  });
  finish(tops, true);
  finish(others, false);
  ++steps;
  t = static_cast<double>(steps) * dt;
  walls.set_time(t);
  move_followers();
  update_sphere_positions();
  check_finite();
  maybe_rebuild();
  compute_forces();
  // Second half kick with the new forces.
  for_each_free_body(nb, [&](std::size_t i) {
    b.velocity[i] += (h * bc.inv_mass[i]) * b.force[i];
    if (isotropic[i]) {
      const Vec3 L = L_world[i] + h * b.torque[i];
      L_world[i] = L;
      b.angular_velocity[i] = L * bc.inv_inertia[i][0];
      b.angular_momentum[i] = integrator::rotate_to_body(b.orientation[i], L);
      return;
    }
    integrator::angular_kick(b.orientation[i], b.angular_momentum[i], b.torque[i], h);
    b.angular_velocity[i] = integrator::world_angular_velocity(
        b.orientation[i], b.angular_momentum[i], bc.inv_inertia[i]);
  });
  check_finite();
  if (steps % check_every == 0) check_energy();
}

double System::Impl::kinetic_energy() const {
  double e = 0.0;
  const std::size_t nb = st.body_count();
  for (std::size_t i = 0; i < nb; ++i) {
    if (is_fixed(i)) continue;
    const Vec3& L = st.bodies.angular_momentum[i];
    e += 0.5 * st.body_constants.mass[i] * st.bodies.velocity[i].squaredNorm() +
         0.5 * L.cwiseProduct(st.body_constants.inv_inertia[i]).dot(L);
  }
  return e;
}

void System::Impl::check_finite() const {
  const std::size_t nb = st.body_count();
  double sum = 0.0;
  // Fixed bodies are not integrated (a follower's pose comes from its geometry's, finite): the
  // sum runs over the others, listed at each rebuild (a static board is most of the bodies).
  for_each_free_body(nb, [&](std::size_t i) {
    sum += st.bodies.position[i].sum() + st.bodies.velocity[i].sum() + st.bodies.angular_momentum[i].sum();
  });
  if (std::isfinite(sum)) return;
  for (std::size_t i = 0; i < nb; ++i) {
    const Vec3* fields[] = {&st.bodies.position[i], &st.bodies.velocity[i],
                            &st.bodies.angular_momentum[i]};
    const char* names[] = {"position", "velocity", "angular momentum"};
    for (int f = 0; f < 3; ++f)
      if (!fields[f]->allFinite())
        fail(InstabilityError::Kind::non_finite, static_cast<long>(i), fields[f]->norm(),
             fmt::format("{} is not finite ({} {} {})", names[f], (*fields[f])[0], (*fields[f])[1],
                         (*fields[f])[2]));
  }
  // Large finite values whose sum overflowed: report the largest speed.
  fail(InstabilityError::Kind::non_finite, -1, sum, "the state's magnitudes overflow");
}

double System::Impl::gravity_work() const {
  const std::size_t nb = st.body_count();
  if (deck.simulation.gravity_turn.active()) {
    const Vec3 g = gravity_at(deck.simulation, t);
    // A body added since the last check starts from where it appeared (no work yet).
    for (std::size_t i = turning_ref_position.size(); i < nb; ++i) turning_ref_position.push_back(st.bodies.position[i]);
    for (std::size_t i = 0; i < nb; ++i) {
      if (is_fixed(i)) continue;
      turning_work += st.body_constants.mass[i] * g.dot(st.bodies.position[i] - turning_ref_position[i]);
      turning_ref_position[i] = st.bodies.position[i];
    }
    return turning_work;
  }
  double w = 0.0;
  for (std::size_t i = 0; i < nb; ++i)
    if (!is_fixed(i)) w += st.body_constants.mass[i] * gravity.dot(st.bodies.position[i]);
  return w - gravity_moment0;
}

// The kinetic energy can only come from the initial kinetic energy, the work of gravity (positive
// while bodies descend) and the work of moving walls and fixed particles following geometries:
// their push (bounded by 2 M v_w^2: a wall at speed v_w can give a body at most a speed 2 v_w) and
// what they lifted against gravity, which a body gets back as it falls (each body's highest rise,
// summed). Contacts dissipate, except for the elastic energy of initial overlaps (the floor).
void System::Impl::check_energy() const {
  const std::size_t nb = st.body_count();
  if (lift_peak.size() < nb) {
    for (std::size_t i = lift_peak.size(); i < nb; ++i)
      gravity_moment_first.push_back(st.body_constants.mass[i] * gravity.dot(st.bodies.position[i]));
    lift_peak.resize(nb, 0.0);
  }
  double lifted = 0.0;
  for (std::size_t i = 0; i < nb; ++i) {
    if (is_fixed(i)) continue;
    const double rise = gravity_moment_first[i] - st.body_constants.mass[i] * gravity.dot(st.bodies.position[i]);
    lift_peak[i] = std::max(lift_peak[i], rise);
    lifted += lift_peak[i];
  }
  const double budget = energy_budget_base + std::max(0.0, gravity_work()) + lifted +
                        2.0 * total_mass * v_wall_max * v_wall_max;
  const double ke = kinetic_energy();
  if (ke <= options.kinetic_energy_factor * budget) return;
  // Name the body with the largest kinetic energy.
  std::size_t worst = 0;
  double worst_e = -1.0;
  for (std::size_t i = 0; i < st.body_count(); ++i) {
    const double e = 0.5 * st.body_constants.mass[i] * st.bodies.velocity[i].squaredNorm();
    if (e > worst_e) worst_e = e, worst = i;
  }
  fail(InstabilityError::Kind::kinetic_energy, static_cast<long>(worst), ke,
       fmt::format("kinetic energy {:.4g} J exceeds {:.3g} x the energy budget {:.4g} J "
                   "(largest share: this body's {:.4g} J)",
                   ke, options.kinetic_energy_factor, budget, worst_e));
}

void System::Impl::fail(InstabilityError::Kind kind, long body, double value,
                        const std::string& what) const {
  const long id = body >= 0 ? st.body_constants.id[body] : -1;
  const std::string type = body >= 0 ? type_names[st.body_constants.type[body]] : std::string();
  const std::string who = body >= 0 ? fmt::format("body {} ({})", id, type) : "the system";
  throw InstabilityError(
      kind, id, type, t, steps, value,
      fmt::format("unstable at t = {:.6g} s (step {}): {}: {}; reduce the time step (now {:.4g} s)",
                  t, steps, who, what, dt));
}

}  // namespace demcal::refsolver
