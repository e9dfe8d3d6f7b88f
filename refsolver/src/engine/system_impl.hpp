// System::Impl: everything the engine keeps between steps. Internal; see solver.hpp.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "body_forces/body_force.hpp"
#include "contact/jkr_cohesion.hpp"
#include "contact/contact_law.hpp"
#include "demcal/refsolver/geometry/walls.hpp"
#include "neighbours/neighbours.hpp"
#include "demcal/refsolver/solver.hpp"
#include "engine/thread_pool.hpp"

namespace demcal::refsolver {

/// Result of one sphere-sphere contact, written by the (possibly parallel) compute pass and summed
/// serially in list order.
struct PairSlot {
  Vec3 force, torque_i, torque_j, point;
  double overlap_fraction;
  double roll_i, roll_j;  // deferred rolling limits on the two bodies, N m (0 = none)
};

/// Per candidate pair, the constants of its contact computed once per list rebuild (so the step
/// does not recompute R*, m*, or look up radii and masses): see engine/pairs.cpp.
struct PairConst {
  double sum_r;    // c_i + c_j, m
  double c_i;      // contact radius of sphere i, m
  double inv_r_min;  // 1 / min(c_i, c_j), 1/m (overlap fraction)
  double R_star;   // equivalent radius, m
  double c_n;      // normal damping: F_d = -c_n sqrt(a) v_n, c_n = factor sqrt(2 E* m*)
  double c_t;      // tangential damping: -c_t sqrt(a) v_t, c_t = factor sqrt(8 G* m*)
  double roll_i;   // deferred rolling limit per unit load on i, m (mu_r r_i, or mu_r R* for RVD)
  double roll_j;   // the same on j (0 for standard against a fixed body: it is not integrated)
  double I_red;    // reduced inertia of the bodies, kg m^2 (fixed = infinite): viscous-rolling cap
  const PairLaw* law;
  // JKR pairs (general path): d_c, Newton's start and the pull-out force for this pair's R*, so
  // the contact does not recompute two cube roots and a square root every step.
  contact::JkrConstants jkr;
  bool has_jkr;
  bool fast;       // Hertz (+ EDEM damping, Mindlin, standard/RVD rolling, the diagnosis'
                   // viscoelastic damping, kinetic friction, viscous rolling): the inline kernel
  // Hertz + JKR (+ EDEM damping, Mindlin, standard/RVD rolling, nothing else) with i's body mobile:
  // the general path's operations inline (engine/pairs.cpp), with R* and m* from here.
  bool jkr_fast;
  double m_star;   // equivalent mass, kg (a fixed body counts as infinitely heavy)
  // The sphere is its body's only one, at the centre of mass (sphere centre == body position, as
  // update_sphere_positions copies it): the lever arm follows from n without reading the body's
  // position.
  bool centred_i, centred_j;
};

/// A sphere-sphere contact's deferred rolling friction (standard or RVD), collected in list order.
struct PairRoll {
  int I, J;  // bodies
  RollingKind kind;
  double roll_i, roll_j;  // limits on I and J, N m
};

/// A sphere-wall contact's deferred rolling friction (standard or RVD), applied by
/// System::Impl::rolling_constraints after all other forces are known.
struct WallRoll {
  int body;
  RollingKind kind;
  double limit;      // N m
  Vec3 omega_wall;   // rad/s, world
};

/// A sphere-wall contact that carries history from one step to the next.
struct WallContact {
  int sphere;
  std::uint64_t key;
  bool operator<(const WallContact& o) const {
    return sphere != o.sphere ? sphere < o.sphere : key < o.key;
  }
};

/// A fixed particle that moves rigidly with a geometry: x(t) = R_w(t) x_own + T_w(t).
struct FixedFollower {
  int body;
  int wall;
  Vec3 own_position;     // centre of mass in the geometry's own frame, m
  Quat own_orientation;  // body frame -> the geometry's own frame
};

struct System::Impl {
  // --- set at build (engine/build.cpp) ---
  io::Deck deck;
  Options options;
  std::vector<std::string> type_names;
  State st;
  ContactTable pp, pg;
  Walls walls;
  bool walls_static = true;  // no kinematics: the near-wall filter only expires with the spheres
  std::vector<std::unique_ptr<BodyForce>> body_forces;
  std::vector<double> body_mean_inertia;  // per body, mean principal moment (rolling laws)
  // Bodies with equal principal moments (single spheres): integrated with their world angular
  // momentum L_world (kept here, consistent with st.bodies.angular_momentum = R^T L_world).
  std::vector<unsigned char> isotropic;
  // Per body, the axis of a symmetric top (two equal principal moments; -1 for none or three):
  // rotated exactly in two steps (integrator::rotate_symmetric_top) instead of NO_SQUISH's five.
  std::vector<signed char> top_axis;
  std::vector<Vec3> L_world;
  std::vector<double> sphere_wall_range;  // per sphere, largest wall interaction range
  double dt = 0.0, duration = 0.0, save_interval = 0.0;
  double skin = 0.0;          // m
  double pair_margin = 0.0;   // m, skin + largest sphere-sphere interaction range
  int H = 0;                  // pair history doubles
  int HW = 0;                 // wall history doubles
  long check_every = 1;       // steps between energy checks
  double energy_budget_base = 0.0;  // J: KE0 + floor
  Vec3 gravity = Vec3::Zero();      // m/s^2, deck.simulation.gravity
  double gravity_moment0 = 0.0;     // J: g . sum m x over the mobile bodies at t = 0
  // A turning gravity (deck.simulation.gravity_turn) has no potential: its work is summed from
  // check to check, m g(t) . (x - x at the last check), by gravity_work.
  mutable double turning_work = 0.0;
  mutable std::vector<Vec3> turning_ref_position;
  // Per body: g . m x when first seen, and the largest rise since (J), i.e. energy that walls or
  // contacts gave it against gravity and that it can turn back into kinetic energy (a grain the
  // funnel carried up, then dropped). Updated by check_energy.
  mutable std::vector<double> gravity_moment_first, lift_peak;
  double total_mass = 0.0;
  Summary summary;

  // --- time ---
  double t = 0.0;
  long steps = 0;

  // --- Verlet list (sphere pairs, sorted by key) and its history ---
  CellGrid grid;
  std::vector<Vec3> ref_position;   // sphere positions at the last rebuild
  std::vector<SpherePair> pairs, new_pairs;
  /// The pair search's group of each sphere (rebuild): its body, or -1 for every fixed body's.
  std::vector<int> pair_group;
  /// Bodies whose spheres update_sphere_positions has placed at least once (bodies are only ever
  /// appended): a static fixed body among them is not placed again.
  std::size_t placed_bodies = 0;
  /// Spheres that can move (rebuild): maybe_rebuild's displacement check skips the others.
  std::vector<int> moving_spheres;
  /// Bodies that are not fixed, listed at each rebuild for free_bodies_of bodies (check_finite).
  std::vector<int> free_bodies;
  std::size_t free_bodies_of = 0;
  /// f(i) for every body that is not fixed, in index order: from free_bodies while it covers all
  /// nb bodies (a static cluster board is most of a board test's bodies), else by checking each.
  template <class F>
  void for_each_free_body(std::size_t nb, F&& f) const {
    if (any_fixed && free_bodies_of == nb) {
      for (const int i : free_bodies) f(static_cast<std::size_t>(i));
      return;
    }
    for (std::size_t i = 0; i < nb; ++i)
      if (!any_fixed || !is_fixed(i)) f(i);
  }
  std::vector<PairConst> pair_const;  // per pair, set at rebuild (engine/pairs.cpp)
  bool any_jkr_fast = false;          // some pair_const[k].jkr_fast (the blocked one-thread pass)
  // per pair, (c_i + c_j + range_ij)^2, m^2: beyond it the pair does not interact. Apart from
  // pair_const so that the test of the (many) candidates that do not touch reads 8 bytes.
  std::vector<double> pair_cut2;
  std::vector<double> history, new_history;
  std::vector<unsigned char> touching, new_touching;  // history may be non-zero
  std::vector<PairSlot> slots;               // per pair, written by the parallel pass
  std::vector<unsigned char> slot_active;    // per pair: slot holds a touching contact
  std::vector<PairRoll> pair_rolls;          // touching pairs with deferred rolling, list order
  std::vector<double> scratch_cutoff2;

  // --- walls ---
  // Near-wall filter (engine/step.cpp, refresh_near_wall): wall_spheres lists, in sphere order,
  // the spheres that may touch a wall before the filter expires; wall_forces visits only those
  // (a cluster board's fixed spheres, most of a board test's, ignore walls and are never in it).
  // It was built from the spheres at wall_ref_position and the walls at the poses wall_ref_R,
  // wall_ref_T, with a reach of one skin; it stays valid while a sphere's motion plus a wall's
  // motion, relative to each other, stays below the skin.
  std::vector<int> wall_spheres;
  // Per (sphere s, wall w), at s * walls.size() + w, set by the same refresh: wall_near says wall w
  // may touch sphere s before the filter expires (planes: always, being one-sided; boxes and
  // cylinders: a hit within the skin at the refresh; meshes: a triangle within the skin). For a
  // mesh wall, wall_tri[wall_tri_begin .. wall_tri_end) lists those triangles, the only ones
  // wall_forces tests (Walls::query_wall): the mesh's grid is searched once per refresh instead
  // of every step.
  std::vector<unsigned char> wall_near;
  std::vector<std::uint32_t> wall_tri_begin, wall_tri_end;
  std::vector<int> wall_tri;
  std::vector<unsigned char> wall_is_mesh, wall_is_plane;  // per wall
  std::vector<Vec3> wall_ref_position;          // per sphere, m
  std::vector<Eigen::Matrix3d> wall_ref_R;      // per wall
  std::vector<Vec3> wall_ref_T;                 // per wall, m
  double wall_ref_extent = 0.0;  // m, max |c - T| over spheres and moving walls at the refresh
  double wall_move = 0.0;        // m, bound on the walls' motion since the refresh (this step)
  std::vector<WallHit> hits;
  std::vector<WallContact> wall_contacts, new_wall_contacts;
  std::vector<double> wall_history, new_wall_history;
  double v_wall_max = 0.0;  // fastest wall surface speed met in a contact, m/s
  std::vector<WallRoll> wall_rolls;

  // --- fixed particles ---
  std::vector<FixedFollower> followers;
  bool any_fixed = false;

  // --- rolling stick-slip constraint (engine/rolling.cpp), scratch per step ---
  bool deferred_rolling = false;  // some chain has standard or RVD rolling friction
  std::vector<double> roll_total;  // per body: sum of its contacts' rolling limits, N m, then G_b
  std::vector<Vec3> w_pred;        // per body: angular velocity after a step without rolling

  // --- counters ---
  long contacts_last = 0;
  std::unique_ptr<ThreadPool> pool;

  /// Build everything from the deck (engine/build.cpp).
  void build(const io::Deck& d, const Options& o);
  /// Sphere world positions from body poses.
  void update_sphere_positions();
  /// Poses and velocities of fixed particles that follow a geometry, at the walls' time.
  void move_followers();
  /// Rebuild the Verlet list if some sphere moved more than skin / 2; keeps history by key.
  void maybe_rebuild();
  void rebuild();
  /// Recompute wall_spheres from the current spheres and walls (done by rebuild, and when the walls'
  /// motion since the last refresh uses up the skin).
  void refresh_near_wall();
  /// Upper bound on how far any sphere centre, seen in any moving wall's own frame, can have
  /// moved because the wall moved since the last refresh, m (0 for static walls).
  double wall_motion_bound() const;
  /// Forces and torques of the current state into st.bodies.force / torque.
  void compute_forces();
  void pair_forces();
  /// Constants of candidate pair k (pairs[k]), at rebuild; its cut-off distance^2 into *cut2.
  PairConst pair_constants(std::size_t k, double* cut2) const;
  void wall_forces();
  /// Standard and RVD rolling friction of all contacts as a stick-slip constraint per body.
  void rolling_constraints();
  /// One velocity-Verlet / NO_SQUISH step (engine/step.cpp).
  void step();
  /// Throws InstabilityError if a body's state is non-finite.
  void check_finite() const;
  /// Throws InstabilityError if the kinetic energy ran away.
  void check_energy() const;
  double kinetic_energy() const;
  /// Work done by gravity on the mobile bodies since t = 0, J: sum m g . (x - x0).
  double gravity_work() const;
  bool is_fixed(std::size_t b) const { return st.body_constants.fixed[b] != 0; }
  [[noreturn]] void fail(InstabilityError::Kind kind, long body, double value,
                         const std::string& what) const;
};

}  // namespace demcal::refsolver
