#include "demcal/refsolver/geometry/walls.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "geometry/mesh_index.hpp"
#include "geometry/motion.hpp"

namespace demcal::refsolver {
namespace {

using geometry::MeshContact;
using geometry::MeshIndex;
using geometry::Motion;

Eigen::Vector3d vec(const io::Vec3& v) { return {v[0], v[1], v[2]}; }

// Any unit vector perpendicular to n (deterministic).
Eigen::Vector3d perpendicular(const Eigen::Vector3d& n) {
  const Eigen::Vector3d e = std::abs(n.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  return n.cross(e).normalized();
}

std::uint64_t make_key(int wall, std::uint32_t ordinal, std::uint32_t patch) {
  return (static_cast<std::uint64_t>(wall) << 40) | (static_cast<std::uint64_t>(std::min(ordinal, 255u)) << 32) |
         static_cast<std::uint64_t>(patch);
}

struct WallData {
  io::Geometry::Kind kind = io::Geometry::Kind::plane;
  int material = -1;
  Motion motion{{}};
  // Own-frame shape.
  Eigen::Vector3d point = Eigen::Vector3d::Zero(), normal = Eigen::Vector3d::UnitZ();  // plane
  Eigen::Vector3d bmin = Eigen::Vector3d::Zero(), bmax = Eigen::Vector3d::Zero();      // box
  Eigen::Vector3d base = Eigen::Vector3d::Zero(), axis = Eigen::Vector3d::UnitZ();     // cylinder
  Eigen::Vector3d radial0 = Eigen::Vector3d::UnitX();  // cylinder: direction used for a centre on the axis
  double radius = 0, height = 0;
  std::shared_ptr<const MeshIndex> mesh;  // immutable, shared by copies of Walls
  // World-frame plane, refreshed by set_time.
  Eigen::Vector3d world_point = Eigen::Vector3d::Zero(), world_normal = Eigen::Vector3d::UnitZ();
};

}  // namespace

struct Walls::Impl {
  std::vector<WallData> walls;
  double time = 0.0;
};

Walls::Walls() : impl_(std::make_unique<Impl>()) {}
Walls::Walls(const Walls& o) : impl_(std::make_unique<Impl>(*o.impl_)) {}
Walls::Walls(Walls&&) noexcept = default;
Walls& Walls::operator=(const Walls& o) {
  if (this != &o) impl_ = std::make_unique<Impl>(*o.impl_);
  return *this;
}
Walls& Walls::operator=(Walls&&) noexcept = default;
Walls::~Walls() = default;

Walls Walls::build(const io::Deck& deck) {
  Walls result;
  for (const auto& g : deck.geometries) {
    const auto fail = [&](const std::string& what) {
      throw std::invalid_argument("geometry '" + g.name + "': " + what);
    };
    int material = -1;
    for (std::size_t i = 0; i < deck.materials.size(); ++i)
      if (deck.materials[i].name == g.material) material = static_cast<int>(i);
    if (material < 0) fail("unknown material '" + g.material + "'");
    WallData w;
    w.kind = g.kind;
    w.material = material;
    try {
      w.motion = Motion(g.kinematics);
    } catch (const std::invalid_argument& e) {
      fail(e.what());
    }
    switch (g.kind) {
      case io::Geometry::Kind::plane:
        if (!(vec(g.normal).norm() > 0.0)) fail("plane normal is zero");
        w.point = vec(g.point);
        w.normal = vec(g.normal).normalized();
        break;
      case io::Geometry::Kind::box:
        w.bmin = vec(g.min);
        w.bmax = vec(g.max);
        if (!(w.bmin.array() <= w.bmax.array()).all()) fail("box min > max");
        break;
      case io::Geometry::Kind::cylinder:
        if (!(vec(g.axis).norm() > 0.0)) fail("cylinder axis is zero");
        if (!(g.radius > 0.0) || !(g.height > 0.0)) fail("cylinder radius and height must be > 0");
        w.base = vec(g.base);
        w.axis = vec(g.axis).normalized();
        w.radial0 = perpendicular(w.axis);
        w.radius = g.radius;
        w.height = g.height;
        break;
      case io::Geometry::Kind::mesh:
        try {
          w.mesh = std::make_shared<const MeshIndex>(g.mesh, kSmoothSeamAngle);
        } catch (const std::invalid_argument& e) {
          fail(e.what());
        }
        break;
    }
    result.impl_->walls.push_back(std::move(w));
  }
  result.set_time(0.0);
  return result;
}

void Walls::set_time(double t) {
  impl_->time = std::max(t, 0.0);
  for (auto& w : impl_->walls) {
    if (w.motion.moves()) w.motion.set_time(impl_->time);
    if (w.kind == io::Geometry::Kind::plane) {
      w.world_point = w.motion.rotation() * w.point + w.motion.translation();
      w.world_normal = w.motion.rotation() * w.normal;
    }
  }
}

double Walls::time() const { return impl_->time; }

void Walls::query(const Eigen::Vector3d& c, double r, double reach, std::vector<WallHit>& out) const {
  for (std::size_t wi = 0; wi < impl_->walls.size(); ++wi) query_wall(static_cast<int>(wi), c, r, reach, out);
}

void Walls::query_wall(int id, const Eigen::Vector3d& c, double r, double reach, std::vector<WallHit>& out,
                       const int* triangles, std::size_t count) const {
  const double range = r + reach;
  const WallData& w = impl_->walls[static_cast<std::size_t>(id)];
  if (w.kind == io::Geometry::Kind::plane) {
    const double d = (c - w.world_point).dot(w.world_normal);
    if (d >= 0.0 && d < range) out.push_back({id, c - d * w.world_normal, w.world_normal, d, make_key(id, 0, 0)});
    return;
  }
  const Eigen::Matrix3d& R = w.motion.rotation();
  const Eigen::Vector3d& T = w.motion.translation();
  const Eigen::Vector3d cb = R.transpose() * (c - T);  // centre in the wall's own frame
  const auto emit = [&](const Eigen::Vector3d& q, const Eigen::Vector3d& n, double d, std::uint64_t key) {
    out.push_back({id, R * q + T, R * n, d, key});
  };
  switch (w.kind) {
    case io::Geometry::Kind::box: {
      const Eigen::Vector3d q = cb.cwiseMax(w.bmin).cwiseMin(w.bmax);
      const Eigen::Vector3d diff = cb - q;
      const double d2 = diff.squaredNorm();
      if (d2 > 0.0) {
        if (d2 < range * range) {
          const double d = std::sqrt(d2);
          emit(q, diff / d, d, make_key(id, 0, 0));
        }
        break;
      }
      // Inside (or on) the block: out through the nearest face, lowest axis and min side first.
      int axis = 0;
      double depth = HUGE_VAL, side = -1.0;
      for (int a = 0; a < 3; ++a) {
        if (cb[a] - w.bmin[a] < depth) { depth = cb[a] - w.bmin[a]; axis = a; side = -1.0; }
        if (w.bmax[a] - cb[a] < depth) { depth = w.bmax[a] - cb[a]; axis = a; side = 1.0; }
      }
      Eigen::Vector3d p = cb, n = Eigen::Vector3d::Zero();
      p[axis] = side > 0 ? w.bmax[axis] : w.bmin[axis];
      n[axis] = side;
      emit(p, n, -depth, make_key(id, 0, 0));
      break;
    }
    case io::Geometry::Kind::cylinder: {
      const Eigen::Vector3d rel = cb - w.base;
      const double h = rel.dot(w.axis);
      const Eigen::Vector3d radial = rel - h * w.axis;
      const double rho = radial.norm();
      // Cheap reject before the closest point: too far radially from the wall or beyond a rim.
      if (std::abs(rho - w.radius) >= range || h <= -range || h >= w.height + range) break;
      const Eigen::Vector3d e = rho > 0.0 ? Eigen::Vector3d(radial / rho) : w.radial0;
      const Eigen::Vector3d q = w.base + std::clamp(h, 0.0, w.height) * w.axis + w.radius * e;
      const Eigen::Vector3d diff = cb - q;
      const double d = diff.norm();
      if (!(d < range)) break;
      // On the wall itself there is no direction to the centre: take the outward radial.
      emit(q, d > 0.0 ? Eigen::Vector3d(diff / d) : e, d, make_key(id, 0, 0));
      break;
    }
    case io::Geometry::Kind::mesh: {
      thread_local std::vector<MeshContact> mesh_hits;
      mesh_hits.clear();
      if (triangles)
        w.mesh->query(cb, r, range, mesh_hits, triangles, count);
      else
        w.mesh->query(cb, r, range, mesh_hits);
      for (const MeshContact& m : mesh_hits) emit(m.point, m.normal, m.distance, make_key(id, m.ordinal, m.patch));
      break;
    }
    case io::Geometry::Kind::plane: break;
  }
}

void Walls::mesh_candidates(int wall, const Eigen::Vector3d& c, double range, std::vector<int>& out) const {
  const WallData& w = impl_->walls.at(wall);
  if (w.kind != io::Geometry::Kind::mesh) return;
  w.mesh->candidates(w.motion.rotation().transpose() * (c - w.motion.translation()), range, out);
}

io::Geometry::Kind Walls::kind(int wall) const { return impl_->walls.at(wall).kind; }

Eigen::Vector3d Walls::velocity_at(int wall, const Eigen::Vector3d& point) const {
  return impl_->walls.at(wall).motion.velocity_at(point);
}
Eigen::Vector3d Walls::angular_velocity(int wall) const { return impl_->walls.at(wall).motion.omega(); }
Eigen::Matrix3d Walls::rotation(int wall) const { return impl_->walls.at(wall).motion.rotation(); }
Eigen::Vector3d Walls::translation(int wall) const { return impl_->walls.at(wall).motion.translation(); }
int Walls::material(int wall) const { return impl_->walls.at(wall).material; }
std::size_t Walls::size() const { return impl_->walls.size(); }

io::TriangleMesh Walls::surface(int wall, double plane_extent, int segments) const {
  const WallData& w = impl_->walls.at(wall);
  const Eigen::Matrix3d& R = w.motion.rotation();
  const Eigen::Vector3d& T = w.motion.translation();
  io::TriangleMesh m;
  const auto add = [&](const Eigen::Vector3d& own) {
    const Eigen::Vector3d p = R * own + T;
    m.vertices.push_back({p.x(), p.y(), p.z()});
  };
  switch (w.kind) {
    case io::Geometry::Kind::plane: {
      const Eigen::Vector3d u = perpendicular(w.normal), v = w.normal.cross(u);
      const double h = 0.5 * plane_extent;
      add(w.point - h * u - h * v);
      add(w.point + h * u - h * v);
      add(w.point + h * u + h * v);
      add(w.point - h * u + h * v);
      m.triangles = {{0, 1, 2}, {0, 2, 3}};  // counter-clockwise about the normal (u x v = n)
      break;
    }
    case io::Geometry::Kind::box: {
      for (int i = 0; i < 8; ++i)  // corner i: bit 0 -> x max, bit 1 -> y max, bit 2 -> z max
        add({(i & 1) ? w.bmax.x() : w.bmin.x(), (i & 2) ? w.bmax.y() : w.bmin.y(), (i & 4) ? w.bmax.z() : w.bmin.z()});
      m.triangles = {{0, 2, 3}, {0, 3, 1}, {4, 5, 7}, {4, 7, 6},   // z min, z max
                     {0, 1, 5}, {0, 5, 4}, {2, 6, 7}, {2, 7, 3},   // y min, y max
                     {0, 4, 6}, {0, 6, 2}, {1, 3, 7}, {1, 7, 5}};  // x min, x max
      break;
    }
    case io::Geometry::Kind::cylinder: {
      segments = std::max(segments, 3);
      const Eigen::Vector3d u = w.radial0, v = w.axis.cross(u);
      for (int ring = 0; ring < 2; ++ring)
        for (int k = 0; k < segments; ++k) {
          const double phi = 2.0 * M_PI * k / segments;
          add(w.base + ring * w.height * w.axis + w.radius * (std::cos(phi) * u + std::sin(phi) * v));
        }
      for (int k = 0; k < segments; ++k) {  // outward normals: counter-clockwise seen from outside
        const int a = k, b = (k + 1) % segments;
        m.triangles.push_back({a, b, b + segments});
        m.triangles.push_back({a, b + segments, a + segments});
      }
      break;
    }
    case io::Geometry::Kind::mesh: {
      for (const auto& p : w.mesh->vertices()) add(p);
      m.triangles = w.mesh->triangles();
      break;
    }
  }
  return m;
}

}  // namespace demcal::refsolver
