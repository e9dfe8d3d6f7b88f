// Moving walls: exact poses from stacked kinematics, velocities, [start, end) windows.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

#include "demcal/refsolver/geometry/walls.hpp"

using demcal::io::Deck;
using demcal::io::Geometry;
using demcal::io::Kinematic;
using demcal::refsolver::WallHit;
using demcal::refsolver::Walls;
using Eigen::Vector3d;

namespace {

Kinematic translation(demcal::io::Vec3 v, double start, double end) {
  Kinematic k;
  k.kind = Kinematic::Kind::translation;
  k.velocity = v;
  k.start = start;
  k.end = end;
  return k;
}

Kinematic rotation(demcal::io::Vec3 point, demcal::io::Vec3 axis, double w, double start, double end) {
  Kinematic k;
  k.kind = Kinematic::Kind::rotation;
  k.axis_point = point;
  k.axis = axis;
  k.angular_velocity = w;
  k.start = start;
  k.end = end;
  return k;
}

Walls one_wall(Geometry g) {
  Deck d;
  d.materials.emplace_back().name = "Steel";
  g.material = "Steel";
  d.geometries.push_back(std::move(g));
  return Walls::build(d);
}

// Reference: integrate dx/dt = sum v + sum w n x (x - a_k(t)) for one material point by RK4 with
// many small steps (independent of the closed form), a_k(t) moved by the earlier translations.
// The right-hand side jumps at window boundaries, so the steps are aligned with them and the
// active set is taken at each piece's start.
Vector3d integrate_point(const std::vector<Kinematic>& ks, Vector3d x, double t, int steps_per_piece) {
  const auto overlap = [](const Kinematic& k, double tau) {
    return std::max(0.0, std::min(k.end, tau) - std::max(k.start, 0.0));
  };
  const auto f = [&](double piece, double tau, const Vector3d& p) {
    Vector3d v = Vector3d::Zero();
    for (std::size_t i = 0; i < ks.size(); ++i) {
      const Kinematic& k = ks[i];
      if (!(k.start <= piece && piece < k.end)) continue;
      if (k.kind == Kinematic::Kind::translation) {
        v += Vector3d(k.velocity.data());
      } else {
        Vector3d a(k.axis_point.data());
        for (std::size_t j = 0; j < i; ++j)
          if (ks[j].kind == Kinematic::Kind::translation) a += Vector3d(ks[j].velocity.data()) * overlap(ks[j], tau);
        v += k.angular_velocity * Vector3d(k.axis.data()).normalized().cross(p - a);
      }
    }
    return v;
  };
  std::vector<double> breaks{0.0, t};
  for (const auto& k : ks)
    for (double b : {k.start, k.end})
      if (b > 0.0 && b < t) breaks.push_back(b);
  std::sort(breaks.begin(), breaks.end());
  for (std::size_t p = 0; p + 1 < breaks.size(); ++p) {
    const double t0 = breaks[p], h = (breaks[p + 1] - t0) / steps_per_piece;
    for (int i = 0; i < steps_per_piece; ++i) {
      const double tau = t0 + i * h;
      const Vector3d k1 = f(t0, tau, x), k2 = f(t0, tau + h / 2, x + h / 2 * k1),
                     k3 = f(t0, tau + h / 2, x + h / 2 * k2), k4 = f(t0, tau + h, x + h * k3);
      x += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    }
  }
  return x;
}

}  // namespace

TEST_CASE("translating plane: pose, velocity and windows [start, end)", "[walls][motion]") {
  Geometry g;
  g.kind = Geometry::Kind::plane;
  g.point = {0, 0, 0};
  g.normal = {0, 0, 1};
  g.kinematics = {translation({0, 0, 0.02}, 1.0, 6.0)};
  Walls w = one_wall(g);
  std::vector<WallHit> h;
  const Vector3d c(0.3, -0.2, 0.15);

  w.set_time(0.5);  // before the window: at rest, in place
  CHECK(w.translation(0).norm() == 0.0);
  CHECK(w.velocity_at(0, c).norm() == 0.0);
  w.set_time(3.5);  // 2.5 s of 20 mm/s
  CHECK(w.translation(0).z() == Approx(0.05).epsilon(1e-14));
  CHECK((w.velocity_at(0, c) - Vector3d(0, 0, 0.02)).norm() < 1e-15);
  CHECK(w.angular_velocity(0).norm() == 0.0);
  w.query(c, 0.2, 0.0, h);
  REQUIRE(h.size() == 1);
  CHECK(h[0].distance == Approx(0.10).epsilon(1e-13));
  CHECK((h[0].point - Vector3d(0.3, -0.2, 0.05)).norm() < 1e-15);
  w.set_time(6.0);  // end is exclusive: stopped, 5 s travelled
  CHECK(w.translation(0).z() == Approx(0.10).epsilon(1e-14));
  CHECK(w.velocity_at(0, c).norm() == 0.0);
  w.set_time(100.0);
  CHECK(w.translation(0).z() == Approx(0.10).epsilon(1e-14));
  w.set_time(1.0);  // start is inclusive: moving, not yet moved
  CHECK(w.translation(0).norm() == 0.0);
  CHECK(w.velocity_at(0, c).z() == Approx(0.02));
}

TEST_CASE("rotating box: a quarter turn is exact, velocity is omega x r", "[walls][motion]") {
  Geometry g;
  g.kind = Geometry::Kind::box;
  g.min = {1, -0.1, -0.1};
  g.max = {2, 0.1, 0.1};  // a bar along +x from x = 1 to 2
  g.kinematics = {rotation({0, 0, 0}, {0, 0, 1}, M_PI / 2, 0.0, 1.0)};
  Walls w = one_wall(g);
  w.set_time(1.0);  // exactly 90 degrees about z, then stopped: the bar lies along +y
  CHECK((w.rotation(0) - Eigen::AngleAxisd(M_PI / 2, Vector3d::UnitZ()).toRotationMatrix()).norm() < 1e-15);
  CHECK(w.translation(0).norm() < 1e-15);
  CHECK(w.angular_velocity(0).norm() == 0.0);
  std::vector<WallHit> h;
  w.query({0, 1.5, 0.3}, 0.25, 0.0, h);  // above the bar's new top face
  REQUIRE(h.size() == 1);
  CHECK((h[0].normal - Vector3d::UnitZ()).norm() < 1e-15);
  CHECK(h[0].distance == Approx(0.2).epsilon(1e-14));
  h.clear();
  w.query({0, 2.1, 0}, 0.25, 0.0, h);  // beyond the bar's far end, which is now at y = 2
  REQUIRE(h.size() == 1);
  CHECK((h[0].normal - Vector3d::UnitY()).norm() < 1e-15);
  CHECK(h[0].distance == Approx(0.1).epsilon(1e-13));

  w.set_time(0.5);  // 45 degrees, still turning: v = omega z x p
  const Vector3d p(1, 1, 0);
  CHECK((w.velocity_at(0, p) - Vector3d(-M_PI / 2, M_PI / 2, 0)).norm() < 1e-15);
  CHECK((w.angular_velocity(0) - Vector3d(0, 0, M_PI / 2)).norm() < 1e-15);
  // Rotation about an axis through (1, 0, 0): a full turn in 4 s returns exactly.
  g.kinematics = {rotation({1, 0, 0}, {0, 1, 0}, M_PI / 2, 0.0, 100.0)};
  Walls full = one_wall(g);
  full.set_time(4.0);
  CHECK((full.rotation(0) - Eigen::Matrix3d::Identity()).norm() < 1e-14);
  CHECK(full.translation(0).norm() < 1e-14);
}

TEST_CASE("stacked kinematics: closed form matches RK4 of the motion ODE", "[walls][motion]") {
  // Overlapping windows: a lift, then a tilt about an axis point carried by the lift, a spin with a
  // different axis overlapping both, a slow tilt (small angle: the series branch).
  const std::vector<Kinematic> ks = {
      translation({0.0, 0.0, 0.05}, 0.2, 1.5),
      rotation({0.1, 0.0, 0.0}, {0, 1, 0}, 0.8, 0.5, 2.0),
      rotation({0.0, 0.2, 0.0}, {1, 1, 0}, -1.3, 1.0, 1.8),
      translation({0.03, -0.01, 0.0}, 0.0, 3.0),
      rotation({0.0, 0.0, 0.0}, {0, 0, 1}, 1e-4, 0.0, 3.0),
  };
  Geometry g;
  g.kind = Geometry::Kind::plane;
  g.point = {0, 0, 0};
  g.normal = {0, 0, 1};
  g.kinematics = ks;
  Walls w = one_wall(g);
  for (double t : {0.1, 0.7, 1.25, 1.9, 2.5}) {
    CAPTURE(t);
    w.set_time(t);
    for (const Vector3d& x0 : {Vector3d(0, 0, 0), Vector3d(0.3, -0.2, 0.1), Vector3d(-0.5, 0.4, 0.0)}) {
      const Vector3d ref = integrate_point(ks, x0, t, 2000);
      const Vector3d got = w.rotation(0) * x0 + w.translation(0);
      CHECK((got - ref).norm() < 1e-9);
    }
    CHECK((w.rotation(0).transpose() * w.rotation(0) - Eigen::Matrix3d::Identity()).norm() < 1e-14);
    // Velocity field: finite difference of the pose of a material point.
    const Vector3d x0(0.2, 0.1, -0.1);
    const double dt = 1e-6;
    Walls a = w, b = w;
    a.set_time(t - dt);
    b.set_time(t + dt);
    const Vector3d xa = a.rotation(0) * x0 + a.translation(0), xb = b.rotation(0) * x0 + b.translation(0);
    const Vector3d x = w.rotation(0) * x0 + w.translation(0);
    CHECK((w.velocity_at(0, x) - (xb - xa) / (2 * dt)).norm() < 1e-7);
  }
}
