// The engine's state: structure of arrays, double precision.
//
// Bodies are rigid multi-sphere particles. Each field is one contiguous array indexed by body (or
// by sphere), so the step loops stream through memory. Hot arrays (what changes every step) are
// in BodyState and SphereState; constants fixed at build time are in BodyConstants and
// SphereConstants ("cold" arrays, read but never written by the loop).
//
// Frames: the body frame is the principal frame of the particle's template (origin at the centre
// of mass, axes along the principal axes of inertia), so the inertia tensor is diagonal there.
// `orientation` rotates body-frame vectors to the world frame. The deck's and the trajectory's
// orientation is the template frame's (as written in the deck); the two differ by the constant
// rotation BodyConstants::principal_axes (template = principal when the template is already
// aligned, as EDEM expects).
#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace demcal::refsolver {

/// The engine's vectors are Eigen's (arithmetic in the hot loops); the deck's (io::Vec3, io::Quat)
/// are plain arrays, converted once when the scene is built. Same names, two types: with both
/// namespaces open, write refsolver::Vec3 or io::Vec3.
using Vec3 = Eigen::Vector3d;
using Quat = Eigen::Quaterniond;

/// Per-body values the integrator changes every step.
struct BodyState {
  std::vector<Vec3> position;          ///< centre of mass, m, world
  std::vector<Vec3> velocity;          ///< m/s, world
  std::vector<Quat> orientation;       ///< body (principal) frame -> world, unit
  std::vector<Vec3> angular_momentum;  ///< kg m^2/s, body frame (the integrator's variable)
  std::vector<Vec3> angular_velocity;  ///< rad/s, world (derived from angular_momentum)
  std::vector<Vec3> force;             ///< N, world, total of the last force evaluation
  std::vector<Vec3> torque;            ///< N m, world, about the centre of mass
};

/// Per-body constants fixed when the system is built.
struct BodyConstants {
  std::vector<long> id;                 ///< particle id: explicit particles 0.., then factories
  std::vector<int> type;                ///< index into io::Deck::particle_types
  std::vector<double> scale;            ///< size scale factor the particle was created with
  std::vector<double> mass;             ///< kg
  std::vector<double> inv_mass;         ///< 1/kg
  std::vector<Vec3> inertia;            ///< principal moments, kg m^2, body frame
  std::vector<Vec3> inv_inertia;        ///< 1/(kg m^2)
  std::vector<double> bounding_radius;  ///< m, from the centre of mass, over contact radii
  std::vector<int> first_sphere;        ///< index of the body's first sphere
  std::vector<int> sphere_count;        ///< its number of spheres (contiguous)
  /// Rotation principal frame -> template frame (io::MassProperties::principal_axes), so that
  /// template orientation = orientation * principal_axes.inverse().
  std::vector<Quat> principal_axes;
  /// 1 = a fixed particle (io::ExplicitParticle::fixed): not integrated, infinitely heavy in
  /// contacts, left out of the kinetic energy; it keeps its pose or moves with `follow`.
  std::vector<unsigned char> fixed;
  /// Index of the geometry (deck.geometries order) a fixed particle moves with; -1 = none.
  std::vector<int> follow;
};

/// Per-sphere values derived from the body state every step.
struct SphereState {
  std::vector<Vec3> position;  ///< sphere centre, m, world
};

/// Per-sphere constants fixed when the system is built.
struct SphereConstants {
  std::vector<int> body;               ///< owning body
  std::vector<Vec3> offset;            ///< centre relative to the centre of mass, m, body frame
  std::vector<double> radius;          ///< physical radius (scaled), m
  std::vector<double> contact_radius;  ///< contact radius (scaled), m
  std::vector<int> material;           ///< index into io::Deck::materials
};

/// The whole state, read-only to everything but the engine.
struct State {
  BodyState bodies;
  BodyConstants body_constants;
  SphereState spheres;
  SphereConstants sphere_constants;

  std::size_t body_count() const { return body_constants.mass.size(); }
  std::size_t sphere_count() const { return sphere_constants.body.size(); }
};

/// A 64-bit FNV-1a hash of the bytes of every hot array (positions, velocities, orientations,
/// angular momenta): equal hashes mean bitwise identical states (up to hash collisions).
std::uint64_t state_hash(const State& state);

}  // namespace demcal::refsolver
