// The contact laws of the bundled reference solver, composed per material pair.
//
// A physics chain from the deck (particle-particle or particle-geometry) is turned once, by
// ContactTable::build, into a flat table of PairLaw records (one per ordered material pair). The
// engine then calls ContactTable::compute once per contact per step with the contact's kinematics
// and its history; compute does no string look-up, no virtual call and no allocation.
//
// Worked example (the engine's inner loop, one sphere-sphere contact):
//
//   const ContactTable table = ContactTable::build(deck, deck.physics.particle_particle);
//   std::vector<double> history(table.history_size(), 0.0);   // zeroed for a new contact
//   ContactKinematics k;
//   k.normal = (x_i - x_j).normalized();            // from j towards i
//   k.overlap = r_i + r_j - (x_i - x_j).norm();
//   k.v_rel = (v_i + w_i.cross(c - x_i)) - (v_j + w_j.cross(c - x_j));  // c = contact point
//   ...
//   const ContactResult res = table.compute(mat_i, mat_j, k, history.data());
//   F_i += res.force;  F_j -= res.force;
//   T_i += (c - x_i).cross(res.force) + res.torque_i;
//   T_j -= (c - x_j).cross(res.force);  T_j += res.torque_j;
//   if (!res.active) drop the contact and its history.
//
// Common mistakes:
//  - normal must point from j (or the wall) TOWARDS i; v_rel is i minus j. Both reversed gives the
//    same force on i but the wrong sign of every torque term.
//  - history must be zero for a new contact and kept, unchanged, between steps of the same contact.
//    The laws rotate what they store themselves; the engine never touches it.
//  - For a wall pass r_j = 0, m_j = 0, I_j = 0 and the wall's velocity/angular velocity.
//
// The equations, the choices made where EDEM's public material is ambiguous, and how to add a law
// are in docs/contact-laws.md.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "demcal/io/deck.hpp"

namespace demcal::refsolver {

/// Kinematics of one sphere-sphere or sphere-wall contact, computed once per contact per step by
/// the engine. SI units throughout.
struct ContactKinematics {
  /// Unit contact normal, pointing from the other side (sphere j or the wall) towards sphere i.
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  /// r_i + r_j - distance (contact radii), m. > 0 touching, < 0 a gap (laws acting at a distance,
  /// e.g. JKR after first touch). Against a wall: r_i - distance to the wall.
  double overlap = 0.0;
  /// Velocity of i's surface at the contact point minus j's (or the wall's), world frame, m/s.
  Eigen::Vector3d v_rel = Eigen::Vector3d::Zero();
  /// Angular velocities of the two bodies, world frame, rad/s (omega_j = the wall's, 0 if static).
  Eigen::Vector3d omega_i = Eigen::Vector3d::Zero();
  Eigen::Vector3d omega_j = Eigen::Vector3d::Zero();
  /// Contact radii of the two spheres, m (r_j = 0 for a wall). Also the rolling lever arms.
  double r_i = 0.0, r_j = 0.0;
  /// Masses of the BODIES the spheres belong to, kg (m_j = 0 for a wall = infinitely heavy).
  double m_i = 0.0, m_j = 0.0;
  /// Scalar moments of inertia of the two bodies, kg m^2: the mean of the principal moments (exact
  /// for a sphere). Used by the rolling laws only: type C's rolling inertia and the anti-reversal cap
  /// of standard/RVD rolling friction. 0 = infinitely heavy (a wall) or not known; for body i a 0
  /// disables the cap (the torque is then EDEM's uncapped one).
  double I_i = 0.0, I_j = 0.0;
  /// Time step, s.
  double dt = 0.0;
  /// false (default): standard and RVD rolling friction return their torques in torque_i/j, each
  /// capped alone (|tau| dt <= I |w|). true: they return no torque but their limits in
  /// ContactResult::rolling_limit_i/j, and the caller applies them as a stick-slip constraint over
  /// all of a body's contacts (the engine does, see engine/rolling.cpp and docs/contact-laws.md).
  /// Type C is not affected (its spring already holds a body at rest).
  bool defer_rolling = false;
};

/// What the laws produce for one contact.
struct ContactResult {
  /// Force on i applied at the contact point, N (the engine adds -force to j and the lever-arm
  /// torques of both).
  Eigen::Vector3d force = Eigen::Vector3d::Zero();
  /// Pure torques (rolling resistance) on body i and body j, N m, added as they are.
  Eigen::Vector3d torque_i = Eigen::Vector3d::Zero();
  Eigen::Vector3d torque_j = Eigen::Vector3d::Zero();
  /// Signed normal component of the total force on i, N (> 0 repulsive, < 0 attractive).
  double normal_force = 0.0;
  /// True while the sliding (Coulomb) limit of the tangential force is reached.
  bool sliding = false;
  /// False = the contact has ended (or never began): the engine may drop its history.
  bool active = false;
  /// Only with ContactKinematics::defer_rolling, for standard and RVD rolling friction: the
  /// largest rolling torque the contact can exert on body i and on body j, N m (standard:
  /// mu_r L r_i and mu_r L r_j, r_j = 0 for a wall; RVD: mu_r L R* for both). 0 otherwise.
  double rolling_limit_i = 0.0, rolling_limit_j = 0.0;
};

/// The slots of a composed contact law, in the order ContactTable::compute applies them.
/// viscoelastic, kinetic_friction and viscous_rolling are additions to the slot before them
/// (damping, tangential, rolling): they never replace it (docs/contact-laws.md).
enum class Slot : std::uint8_t {
  normal, cohesion, damping, viscoelastic, tangential, kinetic_friction, rolling, viscous_rolling,
  extra
};

/// Normal elastic force. none = no force at all (a pair the chain does not cover).
enum class NormalKind : std::uint8_t { none, hertz };
/// Cohesion: none, or JKR (EDEM's form; reshapes the normal force and contact radius).
enum class CohesionKind : std::uint8_t { none, jkr };
/// Normal and tangential damping: none, or EDEM's Hertz-Mindlin damping (-2 sqrt(5/6) beta ...).
enum class DampingKind : std::uint8_t { none, edem };
/// Tangential force: none, or Mindlin no-slip with an incremental spring and a Coulomb limit.
enum class TangentialKind : std::uint8_t { none, mindlin };
/// Rolling friction: none, EDEM standard (constant directional torque), RVD, or type C (Ai et al.).
enum class RollingKind : std::uint8_t { none, standard, rvd, type_c };
/// Velocity-dependent normal damping added to EDEM's: none, or Kuwabara-Kono / Brilliantov et al.
/// (F = -2 A E* a v_n, contact/viscoelastic_damping.hpp).
enum class ViscoelasticKind : std::uint8_t { none, kuwabara_kono };
/// Kinetic friction: none (the limit is mu_s always), or reduced (mu_k = (1 - r) mu_s while the
/// contact slides, contact/kinetic_friction.hpp).
enum class KineticFrictionKind : std::uint8_t { none, reduced };
/// Viscous rolling resistance added to the rolling model: none, or linear (-F_n t_v R* w_rel,
/// contact/viscous_rolling.hpp).
enum class ViscousRollingKind : std::uint8_t { none, linear };
/// Extra contact forces: none, or the squeeze film of a liquid layer (model "squeeze-film",
/// contact/squeeze_film.hpp), which also acts at a gap below the film thickness.
enum class ExtraKind : std::uint8_t { none, squeeze_film };

/// Everything the kernel needs for one ordered material pair, precomputed once from the deck.
/// No strings; symmetric in (i, j) except where a field says otherwise.
struct PairLaw {
  /// False when the deck defines no interaction for the pair and the chain does not use it; compute
  /// then returns an inactive zero result (normal == none).
  bool defined = false;

  NormalKind normal = NormalKind::none;
  CohesionKind cohesion = CohesionKind::none;
  DampingKind damping = DampingKind::none;
  TangentialKind tangential = TangentialKind::none;
  RollingKind rolling = RollingKind::none;
  ExtraKind extra = ExtraKind::none;

  /// Equivalent Young's modulus, Pa: 1/E* = (1 - nu_i^2)/E_i + (1 - nu_j^2)/E_j.
  double E_star = 0.0;
  /// Equivalent shear modulus, Pa: 1/G* = (2 - nu_i)/G_i + (2 - nu_j)/G_j.
  double G_star = 0.0;
  /// Coefficient of restitution of the pair (from the interaction), 0 < e <= 1.
  double restitution = 1.0;
  /// beta = ln e / sqrt(ln^2 e + pi^2) (<= 0; 0 for e = 1).
  double beta = 0.0;
  /// Damping factor 2 sqrt(5/6) (-beta) >= 0: the damping force is -damping_factor sqrt(S m*) v.
  double damping_factor = 0.0;
  /// Coefficient of static friction (Coulomb limit mu_s * load).
  double mu_s = 0.0;
  /// Coefficient of rolling friction (dimensionless).
  double mu_r = 0.0;
  /// Type C rolling: viscous damping ratio eta of the rolling dashpot (model parameter "damping",
  /// default 0.3 as in Ai et al. 2011).
  double type_c_eta = 0.0;
  /// JKR surface energy gamma, J/m^2 (0 = no adhesion for this pair: plain Hertz).
  double jkr_gamma = 0.0;
  /// Squeeze film (extra == squeeze_film only): viscosity mu, Pa s (> 0); the surface gap below
  /// which it acts, m; and the smallest gap in F = -6 pi mu R*^2 v_n / max(h, min_gap), m (also
  /// the gap used while the surfaces overlap).
  double film_viscosity = 0.0;
  double film_thickness = 0.0;
  double film_min_gap = 0.0;
  double film_surface_tension = 0.0;  ///< N/m, capillary pull of the bridge (0 = none)

  /// Kind of the viscoelastic damping (none unless the pair's time A > 0).
  ViscoelasticKind viscoelastic = ViscoelasticKind::none;
  /// Kuwabara-Kono dissipative time A, s (model "viscoelastic-damping", per pair "time").
  double viscoelastic_time = 0.0;
  /// Kind of the kinetic friction (none unless the pair's reduction r > 0).
  KineticFrictionKind kinetic_friction = KineticFrictionKind::none;
  /// Coefficient of kinetic friction mu_k = (1 - r) mu_s, the Coulomb limit while sliding.
  double mu_k = 0.0;
  /// Kind of the viscous rolling resistance (none unless the pair's time t_v > 0).
  ViscousRollingKind viscous_rolling = ViscousRollingKind::none;
  /// Viscous rolling time t_v, s (model "viscous-rolling", per pair "time").
  double viscous_rolling_time = 0.0;
};

/// Offsets (in doubles) of each law's history inside one contact's history block; -1 = absent.
struct HistoryLayout {
  int tangential = -1;  ///< 3: tangential spring displacement d_t, m, world frame
  int rolling = -1;     ///< 3: type C spring torque M_k, N m, world frame
  int jkr = -1;         ///< 1: 1.0 once the pair has touched (JKR hysteresis), else 0.0
  int kinetic = -1;     ///< 1: 1.0 while the contact slides (kinetic friction), else 0.0
  int size = 0;         ///< total doubles per contact
};

/// A composed contact law chain for all material pairs of a deck.
namespace contact {
struct JkrConstants;  // contact/jkr_cohesion.hpp (engine-internal)
}

class ContactTable {
 public:
  /// Which contacts a chain is for; decides which material pairs must have an interaction.
  enum class ChainKind { particle_particle, particle_geometry };

  /// Build from the deck's physics chain and its materials/interactions; material indices are the
  /// deck's order (deck.materials). The chain kind is deduced from the chain's address:
  /// &deck.physics.particle_geometry means particle-geometry, anything else particle-particle.
  /// Throws std::invalid_argument with a clear message on unknown models or variants, duplicated
  /// slots, a chain without a normal-force model, bad parameters, or a missing interaction for a
  /// pair the chain uses (particle types' materials with each other, or with geometry materials).
  static ContactTable build(const io::Deck& deck, const io::PhysicsChain& chain);
  /// As above with the chain kind given explicitly (for chains not stored in the deck).
  static ContactTable build(const io::Deck& deck, const io::PhysicsChain& chain, ChainKind kind);

  /// Doubles of history per contact (tangential spring 3, type C rolling spring 3, JKR flag 1,
  /// kinetic-friction sliding flag 1).
  int history_size() const { return layout_.size; }
  /// Where each law's history lives inside a contact's block.
  const HistoryLayout& history_layout() const { return layout_; }

  /// Largest gap (m, >= 0) at which a force may act between spheres of radii r_i, r_j (r_j = 0 for
  /// a wall): the larger of |d_c| of JKR and a squeeze film's thickness, 0 for Hertz. The engine
  /// adds it to its neighbour skin.
  double interaction_range(int mat_i, int mat_j, double r_i, double r_j) const;

  /// The force and torques of one contact. history: history_size() doubles, zero-initialised by the
  /// engine for a new contact, updated in place. Stateless otherwise; thread-safe for distinct
  /// histories.
  ContactResult compute(int mat_i, int mat_j, const ContactKinematics& k, double* history) const;
  /// The same, with the pair's JKR constants precomputed for R* of k's radii (the engine keeps them
  /// per neighbour pair; contact/jkr_cohesion.hpp). jkr may be null: then as above. Same bits.
  ContactResult compute(int mat_i, int mat_j, const ContactKinematics& k, double* history,
                        const contact::JkrConstants* jkr) const;

  /// The precomputed law of an ordered material pair (deck order indices).
  const PairLaw& pair(int mat_i, int mat_j) const { return laws_[mat_i * n_ + mat_j]; }
  /// Number of materials (the table is n x n).
  int material_count() const { return n_; }

 private:
  int n_ = 0;
  std::vector<PairLaw> laws_;  // row-major, mat_i * n_ + mat_j
  HistoryLayout layout_;
};

}  // namespace demcal::refsolver
