// Mass properties of sphere unions against independent integrations:
//  - slices along the axis (collinear spheres: each slice is a disc of the largest chord radius,
//    integrated with 5-point Gauss per smooth piece, exact for the polynomial pieces),
//  - vertical lines (any spheres: the union of z-intervals on a line is exact, the (x, y) plane is
//    a fine midpoint grid whose own error is measured on a single sphere),
//  - the parallel axis theorem for disjoint spheres.
#include <catch2/catch.hpp>

#include <Eigen/Dense>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "demcal/io/mass_properties.hpp"

using namespace demcal::io;
using Eigen::Matrix3d;
using Eigen::Vector3d;

namespace {

constexpr double pi = std::numbers::pi;

Sphere sph(Vector3d p, double r) { return Sphere{{p.x(), p.y(), p.z()}, r, r}; }

Vector3d vec(const Vec3& v) { return {v[0], v[1], v[2]}; }

Matrix3d rotation(const Quat& q) {
  return Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized().toRotationMatrix();
}

/// Inertia tensor (about the centre of mass, template frame) rebuilt from the principal form.
Matrix3d tensor(const MassProperties& m) {
  const Matrix3d r = rotation(m.principal_axes);
  return r * vec(m.principal_inertia).asDiagonal() * r.transpose();
}

/// Reference for spheres centred at x_i u on the line through `origin` along unit `u`.
struct LineRef {
  double volume, com_x, i_axial, i_trans;
};

LineRef slice_integration(const std::vector<double>& xs, const std::vector<double>& rs) {
  // rho²(x) = max_i (r_i² - (x - x_i)²)^+, a single quadratic between the break points below.
  std::vector<double> bp;
  for (std::size_t i = 0; i < xs.size(); ++i) {
    bp.push_back(xs[i] - rs[i]);
    bp.push_back(xs[i] + rs[i]);
    for (std::size_t j = i + 1; j < xs.size(); ++j)
      if (xs[i] != xs[j])  // radical plane: r_i² - (x - x_i)² = r_j² - (x - x_j)²
        bp.push_back((rs[i] * rs[i] - rs[j] * rs[j] + xs[j] * xs[j] - xs[i] * xs[i]) / (2 * (xs[j] - xs[i])));
  }
  std::sort(bp.begin(), bp.end());
  const double gx[5] = {-0.906179845938664, -0.538469310105683, 0.0, 0.538469310105683, 0.906179845938664};
  const double gw[5] = {0.236926885056189, 0.478628670499366, 0.568888888888889, 0.478628670499366,
                        0.236926885056189};
  double v = 0, m1 = 0, s2 = 0, q4 = 0;
  for (std::size_t k = 0; k + 1 < bp.size(); ++k) {
    const double a = bp[k], b = bp[k + 1];
    for (int g = 0; g < 5; ++g) {
      const double x = (a + b) / 2 + (b - a) / 2 * gx[g], w = (b - a) / 2 * gw[g];
      double rho2 = 0;
      for (std::size_t i = 0; i < xs.size(); ++i) rho2 = std::max(rho2, rs[i] * rs[i] - (x - xs[i]) * (x - xs[i]));
      v += w * pi * rho2;
      m1 += w * pi * rho2 * x;
      s2 += w * pi * rho2 * x * x;
      q4 += w * pi * rho2 * rho2 / 4;  // ∫ y² over the disc
    }
  }
  const double c = m1 / v;
  return {v, c, 2 * q4, (s2 - v * c * c) + q4};
}

/// Volume, first and second moments by vertical lines on an n x n grid over the bounding box.
struct GridRef {
  double v;
  Vector3d com;
  Matrix3d inertia;  // per unit density, about the centre of mass
};

GridRef line_integration(const std::vector<Sphere>& s, int n) {
  double lo[2] = {1e300, 1e300}, hi[2] = {-1e300, -1e300};
  for (const auto& b : s)
    for (int k = 0; k < 2; ++k) {
      lo[k] = std::min(lo[k], b.position[k] - b.radius);
      hi[k] = std::max(hi[k], b.position[k] + b.radius);
    }
  const double hx = (hi[0] - lo[0]) / n, hy = (hi[1] - lo[1]) / n;
  double v = 0;
  Vector3d m = Vector3d::Zero();
  Matrix3d S = Matrix3d::Zero();
  std::vector<std::pair<double, double>> iv;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const double x = lo[0] + (i + 0.5) * hx, y = lo[1] + (j + 0.5) * hy;
      iv.clear();
      for (const auto& b : s) {
        const double h2 = b.radius * b.radius - (x - b.position[0]) * (x - b.position[0]) -
                          (y - b.position[1]) * (y - b.position[1]);
        if (h2 > 0) iv.push_back({b.position[2] - std::sqrt(h2), b.position[2] + std::sqrt(h2)});
      }
      std::sort(iv.begin(), iv.end());
      double z0 = -1e300, z1 = -1e300, L0 = 0, L1 = 0, L2 = 0;
      auto flush = [&] {
        if (z1 > z0) {
          L0 += z1 - z0;
          L1 += (z1 * z1 - z0 * z0) / 2;
          L2 += (z1 * z1 * z1 - z0 * z0 * z0) / 3;
        }
      };
      for (auto [a, b] : iv) {
        if (a > z1) { flush(); z0 = a; z1 = b; }
        else z1 = std::max(z1, b);
      }
      flush();
      const double dA = hx * hy;
      v += L0 * dA;
      m += Vector3d(x * L0, y * L0, L1) * dA;
      Matrix3d t;
      t << x * x * L0, x * y * L0, x * L1, x * y * L0, y * y * L0, y * L1, x * L1, y * L1, L2;
      S += t * dA;
    }
  const Vector3d c = m / v;
  const Matrix3d Sc = S - v * c * c.transpose();
  return {v, c, Sc.trace() * Matrix3d::Identity() - Sc};
}

double rel(double a, double b) { return std::abs(a - b) / std::abs(b); }

/// Largest entry of the tensor difference relative to the smallest principal moment.
double tensor_rel(const Matrix3d& a, const Matrix3d& b) {
  const double i_min = Eigen::SelfAdjointEigenSolver<Matrix3d>(b).eigenvalues()[0];
  return (a - b).cwiseAbs().maxCoeff() / i_min;
}

const std::vector<Sphere>& five_spheres() {
  static const std::vector<Sphere> s{sph({0, 0, 0}, 1.0), sph({1.2, 0.3, -0.1}, 0.8),
                                     sph({-0.4, 1.1, 0.5}, 0.7), sph({0.5, -0.6, 1.0}, 0.9),
                                     sph({2.0, 0.5, 0.4}, 0.5)};
  return s;
}

}  // namespace

TEST_CASE("mass properties: one sphere is exact", "[mass]") {
  const double r = 3.5e-3, rho = 1085;
  const auto m = compute_mass_properties({sph({1e-3, -2e-3, 4e-3}, r)}, rho);
  const double v = 4.0 / 3.0 * pi * r * r * r;
  CHECK(rel(m.volume, v) < 1e-14);
  CHECK(rel(m.mass, rho * v) < 1e-14);
  CHECK(m.centre_of_mass[0] == Approx(1e-3).epsilon(1e-14));
  CHECK(m.centre_of_mass[2] == Approx(4e-3).epsilon(1e-14));
  for (double i : m.principal_inertia) CHECK(rel(i, 0.4 * rho * v * r * r) < 1e-13);
  CHECK(m.principal_axes == Quat{1, 0, 0, 0});
}

TEST_CASE("mass properties: two overlapping spheres match slice integration", "[mass]") {
  // Along an oblique axis, so the principal frame is a real rotation.
  const Vector3d u = Vector3d(1, 2, -0.5).normalized();
  const Vector3d o(0.3, -0.2, 0.1);
  for (auto [r1, r2, d] : {std::tuple{1.0, 1.0, 1.2}, std::tuple{1.0, 0.6, 0.9}, std::tuple{0.5, 1.3, 1.0},
                           std::tuple{1.0, 0.4, 0.7}}) {
    const auto m = compute_mass_properties({sph(o, r1), sph(o + d * u, r2)}, 2.0);
    const LineRef ref = slice_integration({0.0, d}, {r1, r2});
    CHECK(rel(m.volume, ref.volume) < 1e-12);
    CHECK((vec(m.centre_of_mass) - (o + ref.com_x * u)).norm() < 1e-12);
    const Matrix3d expect = 2.0 * (ref.i_axial * u * u.transpose() + ref.i_trans * (Matrix3d::Identity() - u * u.transpose()));
    CHECK(tensor_rel(tensor(m), expect) < 1e-11);
    // Ascending order: a chain's axial moment is the smallest, and its axis is ±u.
    CHECK(rel(m.principal_inertia[0], 2.0 * ref.i_axial) < 1e-11);
    CHECK(std::abs(std::abs(rotation(m.principal_axes).col(0).dot(u)) - 1) < 1e-12);
    CHECK(rotation(m.principal_axes).determinant() == Approx(1.0));
  }
}

TEST_CASE("mass properties: disjoint spheres add up by the parallel axis theorem", "[mass]") {
  const std::vector<Sphere> s{sph({0, 0, 0}, 1.0), sph({3, 1, 0}, 0.5), sph({-1, 2.5, 1}, 0.8)};
  Matrix3d about_origin = Matrix3d::Zero();
  double v = 0;
  Vector3d first = Vector3d::Zero();
  for (const auto& b : s) {
    const double vb = 4.0 / 3.0 * pi * std::pow(b.radius, 3);
    const Vector3d p = vec(b.position);
    v += vb;
    first += vb * p;
    about_origin += 0.4 * vb * b.radius * b.radius * Matrix3d::Identity() +
                    vb * (p.squaredNorm() * Matrix3d::Identity() - p * p.transpose());
  }
  const Vector3d c = first / v;
  const Matrix3d expect = about_origin - v * (c.squaredNorm() * Matrix3d::Identity() - c * c.transpose());
  const auto m = compute_mass_properties(s, 1.0, {1e-8});
  CHECK(rel(m.volume, v) < 1e-9);
  CHECK((vec(m.centre_of_mass) - c).norm() < 1e-9);
  CHECK(tensor_rel(tensor(m), expect) < 1e-8);
  // The two-sphere closed form (first two only) agrees with the parallel-axis sum too.
  const auto two = compute_mass_properties({s[0], s[1]}, 1.0);
  CHECK(rel(two.volume, 4.0 / 3.0 * pi * (1.0 + 0.125)) < 1e-14);
}

TEST_CASE("mass properties: three and five spheres in a line match slice integration", "[mass]") {
  const Vector3d u = Vector3d(0.3, -1, 0.7).normalized();
  const std::vector<double> xs{0.0, 1.1, 1.9, 3.0, 3.4}, rs{1.0, 0.8, 0.9, 0.6, 0.5};
  for (std::size_t n : {3u, 5u}) {
    std::vector<Sphere> s;
    for (std::size_t i = 0; i < n; ++i) s.push_back(sph(xs[i] * u, rs[i]));
    const LineRef ref = slice_integration({xs.begin(), xs.begin() + n}, {rs.begin(), rs.begin() + n});
    const Matrix3d expect = ref.i_axial * u * u.transpose() + ref.i_trans * (Matrix3d::Identity() - u * u.transpose());
    for (double tol : {1e-3, 1e-6}) {
      const auto m = compute_mass_properties(s, 1.0, {tol});
      INFO("n = " << n << ", tolerance " << tol << ": volume error " << rel(m.volume, ref.volume)
                  << ", inertia error " << tensor_rel(tensor(m), expect));
      CHECK(rel(m.volume, ref.volume) < tol);
      CHECK(tensor_rel(tensor(m), expect) < tol);
      CHECK((vec(m.centre_of_mass) - ref.com_x * u).norm() < tol * 1.0);
    }
  }
}

TEST_CASE("mass properties: a template symmetric about an axis is a symmetric top", "[mass]") {
  CHECK(symmetric_top_axis({1, 2, 2}) == 0);
  CHECK(symmetric_top_axis({2, 1, 2}) == 1);
  CHECK(symmetric_top_axis({2, 2, 1}) == 2);
  CHECK(symmetric_top_axis({1, 1, 1}) == -1);
  CHECK(symmetric_top_axis({1, 2, 3}) == -1);
  CHECK(symmetric_top_axis({1, 2, 2 * (1 + 1e-12)}) == 0);  // the integration's round-off
  CHECK(symmetric_top_axis({1, 2, 2 * (1 + 1e-6)}) == -1);  // a real asymmetry
  CHECK(symmetric_top_axis({1, 1 + 0.6e-9, 1 + 1.2e-9}) == -1);  // two pairs alike: nearly a sphere
  // Five spheres on a tilted line: the integration leaves the two transverse moments apart by
  // round-off only, and the top's axis is the line.
  const Vector3d u = Vector3d(0.3, -1, 0.7).normalized();
  const std::vector<double> xs{0.0, 1.1, 1.9, 3.0, 3.4}, rs{1.0, 0.8, 0.9, 0.6, 0.5};
  std::vector<Sphere> line;
  for (std::size_t i = 0; i < xs.size(); ++i) line.push_back(sph(xs[i] * u, rs[i]));
  const auto m = compute_mass_properties(line, 1.0);
  const int k = symmetric_top_axis(m.principal_inertia);
  REQUIRE(k >= 0);
  const Eigen::Quaterniond q(m.principal_axes[0], m.principal_axes[1], m.principal_axes[2],
                             m.principal_axes[3]);
  CHECK(std::abs((q * Vector3d::Unit(k)).dot(u)) == Approx(1.0).epsilon(1e-12));
  // A general cluster is not.
  CHECK(symmetric_top_axis(compute_mass_properties(five_spheres(), 1.0).principal_inertia) == -1);
}

TEST_CASE("mass properties: a general 5-sphere cluster matches line integration", "[mass]") {
  const auto& s = five_spheres();
  // The line method's own error, measured on one sphere at the same grid spacing.
  const int n = 1200;
  const GridRef ref = line_integration(s, n);
  const double r = 1.3;
  const GridRef one = line_integration({sph({0, 0, 0}, r)}, static_cast<int>(n * 2 * r / 3.6));
  const double v1 = 4.0 / 3.0 * pi * r * r * r;
  const double grid_err = std::max(rel(one.v, v1), rel(one.inertia(0, 0), 0.4 * v1 * r * r));
  const auto m = compute_mass_properties(s, 1.0, {1e-3});
  const double ev = rel(m.volume, ref.v), ei = tensor_rel(tensor(m), ref.inertia);
  INFO("volume error " << ev << ", inertia error " << ei << ", grid's own error " << grid_err);
  CHECK(grid_err < 2e-5);
  CHECK(ev < 5 * grid_err + 1e-5);
  CHECK(ei < 5 * grid_err + 1e-5);
  CHECK((vec(m.centre_of_mass) - ref.com).norm() < 1e-4);
  // And against its own tight-tolerance result: the requested tolerance is met.
  const auto tight = compute_mass_properties(s, 1.0, {1e-9});
  CHECK(rel(m.volume, tight.volume) < 1e-3);
  CHECK(tensor_rel(tensor(m), tensor(tight)) < 1e-3);
  // A loose request still meets 0.5 %.
  const auto loose = compute_mass_properties(s, 1.0, {5e-3});
  CHECK(rel(loose.volume, tight.volume) < 5e-3);
  CHECK(tensor_rel(tensor(loose), tensor(tight)) < 5e-3);
}

TEST_CASE("mass properties: a rotated template has the same moments and rotated axes", "[mass]") {
  const auto& s = five_spheres();
  const Matrix3d q = Eigen::AngleAxisd(0.7, Vector3d(1, -2, 3).normalized()).toRotationMatrix();
  const Vector3d shift(5, -3, 2);
  std::vector<Sphere> t;
  for (const auto& b : s) t.push_back(sph(q * vec(b.position) + shift, b.radius));
  const auto a = compute_mass_properties(s, 1.0, {1e-8});
  const auto b = compute_mass_properties(t, 1.0, {1e-8});
  CHECK(rel(a.volume, b.volume) < 1e-8);
  CHECK((vec(b.centre_of_mass) - (q * vec(a.centre_of_mass) + shift)).norm() < 1e-8);
  for (int k = 0; k < 3; ++k) CHECK(rel(b.principal_inertia[k], a.principal_inertia[k]) < 1e-8);
  // Distinct moments, so each axis is unique up to sign.
  const Matrix3d ra = rotation(a.principal_axes), rb = rotation(b.principal_axes);
  for (int k = 0; k < 3; ++k) CHECK(std::abs((q * ra.col(k)).dot(rb.col(k))) == Approx(1.0).epsilon(1e-8));
  // The documented convention: right-handed, first two axes' largest component positive.
  CHECK(rb.determinant() == Approx(1.0).epsilon(1e-12));
  for (int k = 0; k < 2; ++k) {
    Eigen::Index i = 0;
    rb.col(k).cwiseAbs().maxCoeff(&i);
    CHECK(rb(i, k) > 0);
  }
  CHECK(b.principal_inertia[0] <= b.principal_inertia[1]);
  CHECK(b.principal_inertia[1] <= b.principal_inertia[2]);
}

TEST_CASE("mass properties: an aligned template keeps identity axes and x, y, z order", "[mass]") {
  // Peanut along z (symmetric): the axial moment is the smallest, but the frame stays the template's.
  const auto m = compute_mass_properties({sph({0, 0, -2e-3}, 3.5e-3), sph({0, 0, 2e-3}, 3.5e-3)}, 1000);
  CHECK(m.principal_axes == Quat{1, 0, 0, 0});
  CHECK(m.principal_inertia[2] < m.principal_inertia[0]);
  CHECK(rel(m.principal_inertia[0], m.principal_inertia[1]) < 1e-12);
}

TEST_CASE("mass properties: contained and duplicate spheres count once", "[mass]") {
  const auto one = compute_mass_properties({sph({0, 0, 0}, 1.0)}, 1.0);
  const auto dup = compute_mass_properties({sph({0, 0, 0}, 1.0), sph({0, 0, 0}, 1.0), sph({0.2, 0.1, 0}, 0.5)}, 1.0);
  CHECK(rel(dup.volume, one.volume) < 1e-14);
  CHECK(rel(dup.principal_inertia[0], one.principal_inertia[0]) < 1e-13);
}

TEST_CASE("mass properties: 20 spheres at 1e-3 are accurate and deterministic", "[mass]") {
  std::mt19937_64 rng(7);
  std::vector<Sphere> s;
  Vector3d p = Vector3d::Zero();
  for (int i = 0; i < 20; ++i) {  // a random walk of overlapping spheres
    const double r = 0.6 + 0.4 * (rng() >> 11) * 0x1p-53;
    s.push_back(sph(p, r));
    p += 0.8 * Vector3d((rng() >> 11) * 0x1p-53 - 0.5, (rng() >> 11) * 0x1p-53 - 0.5, (rng() >> 11) * 0x1p-53 - 0.5)
                   .normalized();
  }
  const auto t0 = std::chrono::steady_clock::now();
  const auto m = compute_mass_properties(s, 1.0, {1e-3});
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  const auto again = compute_mass_properties(s, 1.0, {1e-3});
  const auto tight = compute_mass_properties(s, 1.0, {1e-8});
  WARN("20 spheres at 1e-3: " << ms << " ms; volume error " << rel(m.volume, tight.volume)
                              << ", inertia error " << tensor_rel(tensor(m), tensor(tight)));
  CHECK(m == again);
  CHECK(rel(m.volume, tight.volume) < 1e-3);
  CHECK(tensor_rel(tensor(m), tensor(tight)) < 1e-3);
  // Independently: vertical lines on a 1500² grid (its own error is ~1e-5 at this spacing).
  const GridRef grid = line_integration(s, 1500);
  CHECK(rel(m.volume, grid.v) < 1e-4);
  CHECK(tensor_rel(tensor(m), grid.inertia) < 1e-4);
  // Speed (goal < 50 ms) is reported by the WARN above, not asserted: timed tests fail on busy machines.
}

TEST_CASE("mass properties: deck values win, scaling follows the powers of length", "[mass]") {
  ParticleType type;
  type.spheres = {sph({0, 0, 0}, 1e-3)};
  MassProperties given;
  given.mass = 4.4e-4;
  given.principal_inertia = {1.1e-8, 1.1e-8, 0.8e-8};
  type.mass_properties = given;
  const auto e = effective_mass_properties(type, 1100.0);
  CHECK(e.mass == given.mass);
  CHECK(e.principal_inertia == given.principal_inertia);
  CHECK(e.volume == Approx(4.4e-4 / 1100.0));
  type.mass_properties.reset();
  const auto c = effective_mass_properties(type, 1100.0);
  CHECK(c == compute_mass_properties(type.spheres, 1100.0));

  const auto s2 = scaled(c, 2.0);
  CHECK(s2.mass == Approx(8 * c.mass));
  CHECK(s2.volume == Approx(8 * c.volume));
  CHECK(s2.principal_inertia[0] == Approx(32 * c.principal_inertia[0]));
  // And scaling the spheres themselves agrees.
  const auto direct = compute_mass_properties({sph({0, 0, 0}, 2e-3)}, 1100.0);
  CHECK(direct.principal_inertia[1] == Approx(s2.principal_inertia[1]).epsilon(1e-12));
}

TEST_CASE("mass properties: bad input is rejected", "[mass]") {
  CHECK_THROWS_AS(compute_mass_properties({}, 1.0), std::invalid_argument);
  CHECK_THROWS_AS(compute_mass_properties({sph({0, 0, 0}, 0.0)}, 1.0), std::invalid_argument);
  CHECK_THROWS_AS(compute_mass_properties({sph({0, 0, 0}, 1.0)}, -1.0), std::invalid_argument);
  CHECK_THROWS_AS(compute_mass_properties({sph({NAN, 0, 0}, 1.0)}, 1.0), std::invalid_argument);
}
