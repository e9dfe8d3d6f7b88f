// System::Impl: everything the engine keeps between steps. Internal; see solver.hpp.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "body_forces/body_force.hpp"
#include "demcal/refsolver/contact/contact_law.hpp"
#include "demcal/refsolver/geometry/walls.hpp"
#include "demcal/refsolver/neighbours.hpp"
#include "demcal/refsolver/solver.hpp"
#include "engine/thread_pool.hpp"

namespace demcal::refsolver {

/// Result of one sphere-sphere contact, written by the (possibly parallel) compute pass and summed
/// serially in list order.
struct PairSlot {
  Vec3 force, torque_i, torque_j, point;
  double overlap_fraction;
  bool active;
};

/// A sphere-wall contact that carries history from one step to the next.
struct WallContact {
  int sphere;
  std::uint64_t key;
  bool operator<(const WallContact& o) const {
    return sphere != o.sphere ? sphere < o.sphere : key < o.key;
  }
};

struct System::Impl {
  // --- set at build (engine/build.cpp) ---
  io::Deck deck;
  Options options;
  std::vector<std::string> type_names;
  State st;
  ContactTable pp, pg;
  Walls walls;
  bool walls_static = true;  // no kinematics: the near-wall filter is valid between rebuilds
  std::vector<std::unique_ptr<BodyForce>> body_forces;
  std::vector<double> body_mean_inertia;  // per body, mean principal moment (rolling laws)
  std::vector<double> sphere_wall_range;  // per sphere, largest wall interaction range
  double dt = 0.0, duration = 0.0, save_interval = 0.0;
  double skin = 0.0;          // m
  double pair_margin = 0.0;   // m, skin + largest sphere-sphere interaction range
  int H = 0;                  // pair history doubles
  int HW = 0;                 // wall history doubles
  long check_every = 1;       // steps between energy checks
  double energy_budget_base = 0.0;  // J: KE0 + potential energy + floor
  double total_mass = 0.0;
  Summary summary;

  // --- time ---
  double t = 0.0;
  long steps = 0;

  // --- Verlet list (sphere pairs, sorted by key) and its history ---
  CellGrid grid;
  std::vector<Vec3> ref_position;   // sphere positions at the last rebuild
  std::vector<SpherePair> pairs, new_pairs;
  std::vector<double> pair_cutoff2;  // (c_i + c_j + range_ij)^2, m^2
  std::vector<double> history, new_history;
  std::vector<unsigned char> touching, new_touching;  // history may be non-zero
  std::vector<PairSlot> slots;
  std::vector<double> scratch_cutoff2;

  // --- walls ---
  std::vector<unsigned char> near_wall;  // sphere may touch a static wall before the next rebuild
  std::vector<WallHit> hits;
  std::vector<WallContact> wall_contacts, new_wall_contacts;
  std::vector<double> wall_history, new_wall_history;
  double v_wall_max = 0.0;  // fastest wall surface speed met in a contact, m/s

  // --- counters ---
  long contacts_last = 0;
  std::unique_ptr<ThreadPool> pool;

  /// Build everything from the deck (engine/build.cpp).
  void build(const io::Deck& d, const Options& o);
  /// Sphere world positions from body poses.
  void update_sphere_positions();
  /// Rebuild the Verlet list if some sphere moved more than skin / 2; keeps history by key.
  void maybe_rebuild();
  void rebuild();
  /// Forces and torques of the current state into st.bodies.force / torque.
  void compute_forces();
  void pair_forces();
  void wall_forces();
  /// One velocity-Verlet / NO_SQUISH step (engine/step.cpp).
  void step();
  /// Throws InstabilityError if a body's state is non-finite.
  void check_finite() const;
  /// Throws InstabilityError if the kinetic energy ran away.
  void check_energy() const;
  double kinetic_energy() const;
  [[noreturn]] void fail(InstabilityError::Kind kind, long body, double value,
                         const std::string& what) const;
};

}  // namespace demcal::refsolver
