// The walls of a scene: planes, boxes, cylinders and triangle meshes with their prescribed motion,
// and the contacts a sphere makes with them.
//
// Usage (the engine's step loop):
//
//   Walls walls = Walls::build(deck);          // once
//   std::vector<WallHit> hits;                 // kept by the caller, reused every step
//   walls.set_time(t);                         // once per step
//   hits.clear();
//   walls.query(centre, contact_radius, skin, hits);
//   for (const WallHit& h : hits) {
//     double overlap = contact_radius - h.distance;   // > 0: in contact
//     Eigen::Vector3d v_wall = walls.velocity_at(h.wall, h.point);
//     ...history keyed by (sphere, h.key)...
//   }
//
// Frames. Every geometry is given in the deck in its pose at t = 0 (its "own frame"); the motion
// maps it to world as x_world = R(t) x_own + T(t). Queries transform the sphere centre into the own
// frame, so meshes build their acceleration grid once.
//
// Contacts are counted once per touching surface patch: a sphere above the shared edge or vertex of
// two or six triangles gets ONE hit; see query() for the mesh rules and the history key.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "demcal/io/deck.hpp"

namespace demcal::refsolver {

/// One contact of a sphere with a wall, deduplicated.
struct WallHit {
  /// Index of the geometry in deck.geometries order.
  int wall = -1;
  /// Closest point on the wall surface, world frame, m.
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  /// Unit contact normal, world frame, from the wall surface towards the sphere centre.
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  /// Centre-to-surface distance along `normal`, m; overlap = r - distance. Always >= 0, except for a
  /// centre inside a solid box, where it is minus the depth below the nearest face (so the overlap
  /// r - distance still pushes the sphere out through that face).
  double distance = 0.0;
  /// Stable identity for contact history (see Walls::query): bits 40..63 the wall index, bits
  /// 32..39 an ordinal that separates two contacts of one sphere with the same patch, bits 0..31
  /// the patch (0 for plane, box and cylinder; the smooth-patch id for meshes).
  std::uint64_t key = 0;
};

/// Two mesh faces whose normals differ by less than this angle (rad) are one smooth surface: they
/// share a history patch, and hits on them within one query merge into one contact. 30 degrees
/// keeps a 72-segment funnel or a faceted drum one patch, and the 90-degree faces of a box apart.
inline constexpr double kSmoothSeamAngle = 30.0 * 3.14159265358979323846 / 180.0;

class Walls {
 public:
  Walls();
  Walls(const Walls&);
  Walls(Walls&&) noexcept;
  Walls& operator=(const Walls&);
  Walls& operator=(Walls&&) noexcept;
  ~Walls();

  /// All geometries of the deck (plane, box, cylinder, mesh) with their kinematics, at t = 0.
  /// Material index = index of the geometry's material in deck.materials. Throws
  /// std::invalid_argument for an unknown material, a zero normal/axis, a box with min > max, a
  /// cylinder with radius or height <= 0, or a mesh index out of range. Meshes are welded again
  /// (vertices within 1e-9 of the mesh size) and degenerate triangles dropped.
  static Walls build(const io::Deck& deck);

  /// Move every wall to its pose at time t (s; t < 0 is taken as 0). Each kinematic acts in its
  /// [start, end) window; all active ones act together:
  ///   dx/dt = sum_translations v_j + sum_rotations w_k n_k x (x - a_k(t)),
  /// where a_k(t) is the rotation's axis point moved by the translations listed BEFORE it in the
  /// deck (the axis direction n_k stays fixed in world). Between window boundaries this ODE has
  /// constant coefficients and is solved in closed form, so the pose at t is exact (no Euler sum):
  /// a quarter turn at w = pi/2 rad/s for 1 s is exactly 90 degrees. Cost: O(windows) per wall.
  void set_time(double t);

  /// Time of the current pose (s), as last given to set_time (0 after build).
  double time() const;

  /// Append to `out` every contact of a sphere (centre c in world, m; contact radius r, m) with any
  /// wall whose surface is closer than r + reach (reach >= 0, m: the neighbour skin). Hits come in
  /// wall order, then by patch. No allocation beyond growing `out` (the caller clears it) and
  /// per-thread scratch that stops growing after warm-up; safe to call from several threads.
  ///
  /// - plane: infinite and one-sided: only a centre on the normal side (0 <= d < r + reach) touches.
  /// - box: solid block (min, max in its own frame): the closest point of its surface (face, edge
  ///   or corner), one contact. A centre inside is pushed out through the nearest face (distance < 0).
  /// - cylinder: a thin lateral wall, no caps: touched from inside (normal towards the axis) or from
  ///   outside; beyond the rims the closest point is on the rim circle (edge contact).
  /// - mesh: thin two-sided shell of triangles (winding does not matter for contact). Per triangle
  ///   the closest point (face, edge or vertex region); then, with features named by welded vertex
  ///   indices:
  ///   1. one hit per feature (an edge reported by both its triangles, a vertex by its fan);
  ///   2. an edge or vertex hit is kept only if it is a local minimum of the distance over the
  ///      surface: it is dropped when a triangle containing that edge or vertex is closer elsewhere
  ///      (distance is convex over a triangle, so that triangle's own closest point beats it). This
  ///      is what removes the neighbour's edge hit next to a face hit, and a cube edge's hit from
  ///      the far triangle of the adjacent face;
  ///   3. the remaining hits of triangles that share a vertex and whose normals differ by less than
  ///      kSmoothSeamAngle merge into one contact: distance = smallest distance, normal = the
  ///      overlap-weighted mean of the members' normals (the smallest-distance member's normal while
  ///      none overlaps), point = c - distance * normal. On a flat patch this is exactly the plane;
  ///      on a gently concave faceted surface (inside a funnel) a sphere touching two facets is not
  ///      pushed twice. Sharper concave corners (> 30 degrees) give one contact per face.
  ///   History key: the smooth patch (connected triangles across edges bent by < kSmoothSeamAngle,
  ///   computed once at build) of the smallest-distance member, so a sphere rolling across a flat or
  ///   gently bent seam keeps its key and its tangential spring; crossing a sharp edge (a cube's)
  ///   changes patch and starts a new spring.
  void query(const Eigen::Vector3d& c, double r, double reach, std::vector<WallHit>& out) const;

  /// The hits of one wall alone: exactly what query() appends for `wall` (query() is this for
  /// every wall in order), with the same arguments and units.
  ///
  /// For a mesh wall, `triangles` (`count` indices into the mesh as built), when not null, stands in
  /// for the mesh's grid: only those triangles are tested, by the same tests in the same way, so
  /// whenever the list holds every triangle closer than r + reach to c the hits are the same, bit
  /// for bit (the hits are sorted by feature and triangle before the dedup, so the list's order
  /// does not matter). A list from mesh_candidates() taken at r + reach + s while the centre, seen
  /// in the wall's own frame, has since moved less than s is such a list (the distance to a
  /// triangle changes at most by as much as the point moves). Ignored for other kinds.
  void query_wall(int wall, const Eigen::Vector3d& c, double r, double reach,
                  std::vector<WallHit>& out, const int* triangles = nullptr,
                  std::size_t count = 0) const;

  /// Mesh wall: append to `out` every triangle of the mesh (index as built) whose closest point is
  /// closer than `range` (m) to the world point c, each once, in no particular order; the same
  /// distance tests query() applies. Nothing for other kinds.
  void mesh_candidates(int wall, const Eigen::Vector3d& c, double range, std::vector<int>& out) const;

  /// Kind of wall w (plane, box, cylinder, mesh), as in the deck.
  io::Geometry::Kind kind(int wall) const;

  /// Velocity (m/s, world) of wall w's surface material at world point p at the current time:
  /// sum of active translations + sum of active w_k n_k x (p - a_k(t)).
  Eigen::Vector3d velocity_at(int wall, const Eigen::Vector3d& point) const;
  /// Angular velocity (rad/s, world) of wall w at the current time: sum of active w_k n_k.
  Eigen::Vector3d angular_velocity(int wall) const;
  /// Rotation own frame -> world of wall w at the current time.
  Eigen::Matrix3d rotation(int wall) const;
  /// Translation of wall w at the current time (m): x_world = rotation * x_own + translation.
  Eigen::Vector3d translation(int wall) const;
  /// Index of wall w's material in deck.materials.
  int material(int wall) const;
  /// Number of walls (= deck.geometries.size()).
  std::size_t size() const;

  /// Triangulated surface of wall w at the current pose, world frame, m (for VTK output):
  /// a plane as a square of side `plane_extent` (m) centred on its point; a box as 12 outward
  /// triangles; a cylinder's lateral wall with `segments` segments (>= 3); a mesh as given.
  io::TriangleMesh surface(int wall, double plane_extent, int segments = 48) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace demcal::refsolver
