// Wall contacts: primitives against hand computations, meshes against the primitives they model.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "demcal/refsolver/geometry/walls.hpp"

using demcal::io::Deck;
using demcal::io::Geometry;
using demcal::io::TriangleMesh;
using demcal::refsolver::WallHit;
using demcal::refsolver::Walls;
using Eigen::Vector3d;

namespace {

Deck deck_with(std::vector<Geometry> geometries) {
  Deck d;
  d.materials.emplace_back().name = "Steel";
  d.materials.emplace_back().name = "PMMA";
  for (auto& g : geometries) {
    if (g.material.empty()) g.material = "PMMA";
    d.geometries.push_back(std::move(g));
  }
  return d;
}

Geometry plane(demcal::io::Vec3 point, demcal::io::Vec3 normal) {
  Geometry g;
  g.kind = Geometry::Kind::plane;
  g.point = point;
  g.normal = normal;
  return g;
}

Geometry box(demcal::io::Vec3 min, demcal::io::Vec3 max) {
  Geometry g;
  g.kind = Geometry::Kind::box;
  g.min = min;
  g.max = max;
  return g;
}

Geometry mesh(TriangleMesh m) {
  Geometry g;
  g.kind = Geometry::Kind::mesh;
  g.mesh = std::move(m);
  return g;
}

std::vector<WallHit> hits(const Walls& w, const Vector3d& c, double r, double reach = 0.0) {
  std::vector<WallHit> out;
  w.query(c, r, reach, out);
  return out;
}

void check_hit(const WallHit& h, const Vector3d& point, const Vector3d& normal, double distance) {
  CHECK((h.point - point).norm() < 1e-12);
  CHECK((h.normal - normal).norm() < 1e-12);
  CHECK(h.distance == Approx(distance).margin(1e-12));
}

// Square [-1, 1]^2 at z = 0 cut into n x n quads, each split along its (min, min)-(max, max)
// diagonal; n = 1 gives 2 triangles, n = 2 gives 8.
TriangleMesh square(int n) {
  TriangleMesh m;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) m.vertices.push_back({-1.0 + 2.0 * i / n, -1.0 + 2.0 * j / n, 0.0});
  const auto id = [n](int i, int j) { return j * (n + 1) + i; };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      m.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      m.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  return m;
}

// Closed unit cube [0, 1]^3, 12 outward triangles.
TriangleMesh cube() {
  TriangleMesh m;
  for (int i = 0; i < 8; ++i) m.vertices.push_back({double(i & 1), double((i >> 1) & 1), double((i >> 2) & 1)});
  m.triangles = {{0, 2, 3}, {0, 3, 1}, {4, 5, 7}, {4, 7, 6}, {0, 1, 5}, {0, 5, 4},
                 {2, 6, 7}, {2, 7, 3}, {0, 4, 6}, {0, 6, 2}, {1, 3, 7}, {1, 7, 5}};
  return m;
}

}  // namespace

TEST_CASE("plane: distance, normal, one-sided, reach", "[walls]") {
  const Walls w = Walls::build(deck_with({plane({0, 0, 1}, {0, 0, 2})}));
  REQUIRE(w.size() == 1);
  CHECK(w.material(0) == 1);
  auto h = hits(w, {1, 2, 1.3}, 0.5);
  REQUIRE(h.size() == 1);
  check_hit(h[0], {1, 2, 1}, {0, 0, 1}, 0.3);
  CHECK(h[0].wall == 0);
  CHECK(hits(w, {1, 2, 0.9}, 0.5).empty());          // fell through: one-sided
  CHECK(hits(w, {1, 2, 1.6}, 0.5).empty());          // 0.6 > r
  CHECK(hits(w, {1, 2, 1.6}, 0.5, 0.11).size() == 1);  // within r + reach

  const Walls tilted = Walls::build(deck_with({plane({0, 0, 0}, {1, 1, 0})}));
  h = hits(tilted, {1, 0, 0}, 1.0);
  REQUIRE(h.size() == 1);
  check_hit(h[0], {0.5, -0.5, 0}, Vector3d(1, 1, 0).normalized(), std::sqrt(0.5));
}

TEST_CASE("box: face, edge, corner and inside", "[walls]") {
  const Walls w = Walls::build(deck_with({box({0, 0, 0}, {1, 1, 1})}));
  auto h = hits(w, {0.5, 0.5, 1.2}, 0.25);
  REQUIRE(h.size() == 1);
  check_hit(h[0], {0.5, 0.5, 1}, {0, 0, 1}, 0.2);
  h = hits(w, {1.3, 0.5, 1.4}, 0.6);  // edge x = 1, z = 1: 3-4-5 triangle
  REQUIRE(h.size() == 1);
  check_hit(h[0], {1, 0.5, 1}, {0.6, 0, 0.8}, 0.5);
  h = hits(w, {1.2, 1.2, 1.2}, 0.4);  // corner
  REQUIRE(h.size() == 1);
  check_hit(h[0], {1, 1, 1}, Vector3d(1, 1, 1).normalized(), 0.2 * std::sqrt(3.0));
  CHECK(hits(w, {1.2, 1.2, 1.2}, 0.34).empty());  // 0.346 > 0.34
  h = hits(w, {0.5, 0.5, 0.9}, 0.05);  // inside: out through the top face, 0.1 deep
  REQUIRE(h.size() == 1);
  check_hit(h[0], {0.5, 0.5, 1}, {0, 0, 1}, -0.1);
  h = hits(w, {0.05, 0.5, 0.5}, 0.05);  // inside near x = 0
  REQUIRE(h.size() == 1);
  check_hit(h[0], {0, 0.5, 0.5}, {-1, 0, 0}, -0.05);
}

TEST_CASE("cylinder: inside, outside, rims, tilted axis", "[walls]") {
  Geometry g;
  g.kind = Geometry::Kind::cylinder;
  g.base = {0, 0, 0};
  g.axis = {0, 0, 1};
  g.radius = 1.0;
  g.height = 2.0;
  const Walls w = Walls::build(deck_with({g}));
  auto h = hits(w, {0.7, 0, 1}, 0.4);  // inside: normal towards the axis
  REQUIRE(h.size() == 1);
  check_hit(h[0], {1, 0, 1}, {-1, 0, 0}, 0.3);
  h = hits(w, {0, 1.2, 1}, 0.4);  // outside
  REQUIRE(h.size() == 1);
  check_hit(h[0], {0, 1, 1}, {0, 1, 0}, 0.2);
  h = hits(w, {1.3, 0, 2.4}, 0.6);  // above the top rim, outside
  REQUIRE(h.size() == 1);
  check_hit(h[0], {1, 0, 2}, {0.6, 0, 0.8}, 0.5);
  h = hits(w, {0, -0.7, -0.4}, 0.6);  // below the bottom rim, inside
  REQUIRE(h.size() == 1);
  check_hit(h[0], {0, -1, 0}, {0, 0.6, -0.8}, 0.5);
  CHECK(hits(w, {0, 0, 1}, 0.9).empty());   // on the axis, 1 from the wall
  CHECK(hits(w, {0, 0, 2.5}, 0.9).empty());  // no caps: nothing above the opening

  g.base = {0, 0, 0};
  g.axis = {2, 0, 0};  // along x, not unit
  g.height = 1.0;
  const Walls tw = Walls::build(deck_with({g}));
  h = hits(tw, {0.5, 0, 0.6}, 0.5);
  REQUIRE(h.size() == 1);
  check_hit(h[0], {0.5, 0, 1}, {0, 0, -1}, 0.4);
}

TEST_CASE("mesh: flat square of 2 triangles, sphere over the shared diagonal", "[walls][mesh]") {
  const Walls w = Walls::build(deck_with({mesh(square(1))}));
  auto h = hits(w, {0.3, 0.3, 0.2}, 0.25);  // exactly over the diagonal
  REQUIRE(h.size() == 1);
  check_hit(h[0], {0.3, 0.3, 0}, {0, 0, 1}, 0.2);
  h = hits(w, {-1.0, -1.0, 0.2}, 0.25);  // over the diagonal's end vertex (a corner of both)
  REQUIRE(h.size() == 1);
  check_hit(h[0], {-1, -1, 0}, {0, 0, 1}, 0.2);
  // Below: a thin shell is touched from both sides.
  h = hits(w, {0.3, 0.3, -0.2}, 0.25);
  REQUIRE(h.size() == 1);
  check_hit(h[0], {0.3, 0.3, 0}, {0, 0, -1}, 0.2);
}

TEST_CASE("mesh: a sphere sliding across flat squares keeps one contact and one key", "[walls][mesh]") {
  for (int n : {1, 2}) {
    CAPTURE(n);
    const Walls w = Walls::build(deck_with({mesh(square(n))}));
    const Walls ref = Walls::build(deck_with({plane({0, 0, 0}, {0, 0, 1})}));
    std::uint64_t key = 0;
    // Paths across the diagonals, the n = 2 grid lines and the centre vertex (shared by 6
    // triangles for n = 2), sampled finely and at seams +- 1 ulp-ish offsets.
    for (double y : {0.1, 0.0, -0.37}) {
      for (int i = 0; i <= 400; ++i) {
        for (double off : {0.0, 1e-15, -1e-15}) {
          const Vector3d c(-0.9 + 1.8 * i / 400 + off, y, 0.2);
          CAPTURE(c.transpose());
          const auto h = hits(w, c, 0.25);
          const auto p = hits(ref, c, 0.25);
          REQUIRE(h.size() == 1);
          REQUIRE(p.size() == 1);
          CHECK((h[0].point - p[0].point).norm() < 1e-12);
          CHECK((h[0].normal - p[0].normal).norm() < 1e-12);
          CHECK(h[0].distance == Approx(p[0].distance).margin(1e-12));
          if (key == 0) key = h[0].key;
          CHECK(h[0].key == key);
        }
      }
    }
  }
}

TEST_CASE("mesh: a vertex shared by 6 triangles gives one contact, flat or peaked", "[walls][mesh]") {
  for (double apex : {0.0, 0.1}) {  // flat fan, then a tent whose apex is a convex vertex
    CAPTURE(apex);
    TriangleMesh m;
    m.vertices.push_back({0, 0, apex});
    for (int k = 0; k < 6; ++k) m.vertices.push_back({std::cos(k * M_PI / 3), std::sin(k * M_PI / 3), 0});
    for (int k = 0; k < 6; ++k) m.triangles.push_back({0, 1 + k, 1 + (k + 1) % 6});
    const Walls w = Walls::build(deck_with({mesh(m)}));
    const auto h = hits(w, {0, 0, apex + 0.2}, 0.25);
    REQUIRE(h.size() == 1);
    check_hit(h[0], {0, 0, apex}, {0, 0, 1}, 0.2);
  }
}

TEST_CASE("mesh: welding makes a triangle soup behave like the welded mesh", "[walls][mesh]") {
  const TriangleMesh welded = square(2);
  TriangleMesh soup;
  for (const auto& t : welded.triangles) {
    const int base = static_cast<int>(soup.vertices.size());
    for (int v : t) soup.vertices.push_back(welded.vertices[v]);
    soup.triangles.push_back({base, base + 1, base + 2});
  }
  const Walls w = Walls::build(deck_with({mesh(soup)}));
  for (const Vector3d& c : {Vector3d(0, 0, 0.1), Vector3d(0.5, 0.5, 0.1), Vector3d(0, 0.5, 0.1)}) {
    const auto h = hits(w, c, 0.2);
    REQUIRE(h.size() == 1);
    check_hit(h[0], {c.x(), c.y(), 0}, {0, 0, 1}, 0.1);
  }
}

TEST_CASE("mesh: a closed cube mesh gives the box primitive's contacts outside", "[walls][mesh]") {
  const Walls w = Walls::build(deck_with({mesh(cube()), box({0, 0, 0}, {1, 1, 1})}));
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-0.4, 1.4);
  int touching = 0, edges_or_corners = 0;
  for (int i = 0; i < 20000; ++i) {
    const Vector3d c(u(rng), u(rng), u(rng));
    if ((c.array() >= 0.0).all() && (c.array() <= 1.0).all()) continue;  // inside: mesh is a shell
    CAPTURE(c.transpose());
    const auto h = hits(w, c, 0.3);
    std::vector<WallHit> m, b;
    for (const auto& x : h) (x.wall == 0 ? m : b).push_back(x);
    REQUIRE(m.size() == b.size());
    if (b.empty()) continue;
    REQUIRE(b.size() == 1);
    ++touching;
    const Vector3d q = c.cwiseMax(Vector3d::Zero()).cwiseMin(Vector3d::Ones());
    if (((c - q).array().abs() > 0).count() > 1) ++edges_or_corners;
    CHECK((m[0].point - b[0].point).norm() < 1e-12);
    CHECK((m[0].normal - b[0].normal).norm() < 1e-12);
    CHECK(m[0].distance == Approx(b[0].distance).margin(1e-12));
  }
  CHECK(touching > 3000);         // the sample covers faces ...
  CHECK(edges_or_corners > 500);  // ... and edges and corners
}

TEST_CASE("mesh: concave faceted wall merges neighbouring facets, sharp corners do not", "[walls][mesh]") {
  // Two rectangles meeting along the y axis, bent up by angle a on each side (a valley).
  const auto valley = [](double a) {
    TriangleMesh m;
    const double cx = std::cos(a), sz = std::sin(a);
    m.vertices = {{-cx, -1, sz}, {0, -1, 0}, {0, 1, 0}, {-cx, 1, sz}, {cx, -1, sz}, {cx, 1, sz}};
    m.triangles = {{0, 1, 2}, {0, 2, 3}, {1, 4, 5}, {1, 5, 2}};
    return m;
  };
  // 5 degrees each side (a 10-degree seam): a sphere at the bottom touches both facets, equally;
  // one contact, normal straight up, distance to either facet.
  const double a = 5.0 * M_PI / 180.0;
  Walls w = Walls::build(deck_with({mesh(valley(a))}));
  auto h = hits(w, {0, 0, 0.2}, 0.25);
  REQUIRE(h.size() == 1);
  CHECK((h[0].normal - Vector3d::UnitZ()).norm() < 1e-12);
  CHECK(h[0].distance == Approx(0.2 * std::cos(a)).epsilon(1e-12));
  // Off-centre: still one contact, at the nearer facet's distance.
  h = hits(w, {0.1, 0, 0.2}, 0.25);
  REQUIRE(h.size() == 1);
  const Vector3d n_right(-std::sin(a), 0, std::cos(a));
  CHECK(h[0].distance == Approx((Vector3d(0.1, 0, 0.2) - Vector3d(0, 0, 0)).dot(n_right)).epsilon(1e-12));

  // 45 degrees each side: a right-angled groove, two real contacts with distinct keys.
  w = Walls::build(deck_with({mesh(valley(M_PI / 4))}));
  h = hits(w, {0, 0, 0.2}, 0.2);
  REQUIRE(h.size() == 2);
  CHECK(h[0].key != h[1].key);
  for (const auto& x : h) CHECK(x.distance == Approx(0.2 / std::sqrt(2.0)).epsilon(1e-12));
}

TEST_CASE("build rejects bad geometry", "[walls]") {
  Geometry g = plane({0, 0, 0}, {0, 0, 0});
  CHECK_THROWS_AS(Walls::build(deck_with({g})), std::invalid_argument);
  g = plane({0, 0, 0}, {0, 0, 1});
  g.material = "Unobtainium";
  CHECK_THROWS_AS(Walls::build(deck_with({g})), std::invalid_argument);
  CHECK_THROWS_AS(Walls::build(deck_with({box({0, 0, 0}, {1, -1, 1})})), std::invalid_argument);
  TriangleMesh bad = square(1);
  bad.triangles[0][2] = 99;
  CHECK_THROWS_AS(Walls::build(deck_with({mesh(bad)})), std::invalid_argument);
}

TEST_CASE("surface: triangulations for output", "[walls]") {
  Geometry g;
  g.kind = Geometry::Kind::cylinder;
  g.radius = 0.5;
  g.height = 2.0;
  const Walls w = Walls::build(deck_with({plane({0, 0, 1}, {0, 0, 1}), box({0, 0, 0}, {1, 2, 3}), g}));
  const auto p = w.surface(0, 4.0);
  REQUIRE(p.vertices.size() == 4);
  for (const auto& v : p.vertices) {
    CHECK(v[2] == Approx(1.0));
    CHECK(std::max(std::abs(v[0]), std::abs(v[1])) == Approx(2.0));
  }
  // Every surface triangle's right-hand normal points away from the solid (box) / the axis.
  const auto b = w.surface(1, 0.0);
  REQUIRE(b.triangles.size() == 12);
  for (const auto& t : b.triangles) {
    const Vector3d a(b.vertices[t[0]].data()), q(b.vertices[t[1]].data()), r(b.vertices[t[2]].data());
    CHECK(((q - a).cross(r - a)).dot((a + q + r) / 3 - Vector3d(0.5, 1, 1.5)) > 0);
  }
  const auto c = w.surface(2, 0.0, 16);
  REQUIRE(c.vertices.size() == 32);
  REQUIRE(c.triangles.size() == 32);
  for (const auto& t : c.triangles) {
    const Vector3d a(c.vertices[t[0]].data()), q(c.vertices[t[1]].data()), r(c.vertices[t[2]].data());
    Vector3d mid = (a + q + r) / 3;
    mid.z() = 0;
    CHECK(((q - a).cross(r - a)).dot(mid) > 0);
  }
  for (const auto& v : c.vertices) CHECK(std::hypot(v[0], v[1]) == Approx(0.5));
}
