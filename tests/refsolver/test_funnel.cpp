// The default funnel mesh: counts, radii, heights, inward winding, and grains touching it inside.
#include <catch2/catch.hpp>

#include <cmath>
#include <map>
#include <random>

#include "demcal/refsolver/geometry/funnel.hpp"
#include "demcal/refsolver/geometry/walls.hpp"
#include "geometry/triangle.hpp"

using demcal::refsolver::FunnelShape;
using demcal::refsolver::make_funnel_mesh;
using Eigen::Vector3d;

TEST_CASE("funnel: default shape, counts, radii and inward winding", "[funnel]") {
  const FunnelShape s;
  CHECK(s.top_diameter == 0.100);
  CHECK(s.outlet_diameter == 0.030);
  const auto m = make_funnel_mesh(s);
  REQUIRE(m.vertices.size() == 3u * 72u);  // outlet ring, cone bottom ring, top ring
  REQUIRE(m.triangles.size() == 4u * 72u);  // spout band + cone band, 2 per segment
  for (std::size_t i = 0; i < m.vertices.size(); ++i) {
    const auto& v = m.vertices[i];
    const double r = std::hypot(v[0], v[1]);
    if (i < 72) {
      CHECK(v[2] == 0.0);
      CHECK(r == Approx(0.015).epsilon(1e-14));
    } else if (i < 144) {
      CHECK(v[2] == Approx(0.020));
      CHECK(r == Approx(0.015).epsilon(1e-14));
    } else {
      CHECK(v[2] == Approx(0.080));
      CHECK(r == Approx(0.050).epsilon(1e-14));
    }
  }
  for (const auto& t : m.triangles) {
    const Vector3d a(m.vertices[t[0]].data()), b(m.vertices[t[1]].data()), c(m.vertices[t[2]].data());
    const Vector3d n = (b - a).cross(c - a);
    Vector3d radial = (a + b + c) / 3;
    radial.z() = 0;
    CHECK(n.dot(radial) < 0);  // towards the axis
  }
  // Open at both ends: every edge of the top and outlet rings has one triangle, all others two.
  std::map<std::pair<int, int>, int> uses;
  for (const auto& t : m.triangles)
    for (int e = 0; e < 3; ++e) ++uses[{std::min(t[e], t[(e + 1) % 3]), std::max(t[e], t[(e + 1) % 3])}];
  int boundary = 0;
  for (const auto& [edge, count] : uses) {
    CHECK(count <= 2);
    boundary += count == 1;
  }
  CHECK(boundary == 2 * 72);

  FunnelShape no_spout;
  no_spout.spout_length = 0.0;
  no_spout.segments = 12;
  CHECK(make_funnel_mesh(no_spout).triangles.size() == 24u);
  FunnelShape bad;
  bad.outlet_diameter = 0.2;
  CHECK_THROWS_AS(make_funnel_mesh(bad), std::invalid_argument);
}

TEST_CASE("funnel: a grain resting on the cone inside gets one contact on the facet-merged surface", "[funnel][walls]") {
  demcal::io::Deck d;
  d.materials.emplace_back().name = "Steel";
  demcal::io::Geometry g;
  g.kind = demcal::io::Geometry::Kind::mesh;
  g.material = "Steel";
  g.mesh = make_funnel_mesh(FunnelShape{});
  d.geometries.push_back(g);
  const auto w = demcal::refsolver::Walls::build(d);
  // Cone: r(z) = 0.015 + (z - 0.02) * 35/60. A sphere of radius 3 mm centred 2.9 mm from the smooth
  // cone, inside, at many angles (across facet seams): one contact each, same key, distance
  // between the smooth-cone value and that less the chord's sag r (1 - cos(2.5 deg)).
  const double slope = 0.035 / 0.060, z = 0.05, rc = 0.015 + (z - 0.02) * slope;
  const double cos_half = 1.0 / std::sqrt(1.0 + slope * slope);  // cone normal's radial component
  std::uint64_t key = 0;
  for (int k = 0; k < 100; ++k) {
    const double phi = 2 * M_PI * k / 100;
    const Vector3d inward(-std::cos(phi), -std::sin(phi), 0);
    const Vector3d normal = (inward + Vector3d(0, 0, slope)).normalized();  // cone normal into the funnel
    const Vector3d surf(rc * std::cos(phi), rc * std::sin(phi), z);
    const Vector3d c = surf + 0.0029 * normal;
    std::vector<demcal::refsolver::WallHit> h;
    w.query(c, 0.003, 0.0, h);
    CAPTURE(phi);
    REQUIRE(h.size() == 1);
    if (k == 0) key = h[0].key;
    CHECK(h[0].key == key);
    const double sag = rc * (1 - std::cos(M_PI / 72)) * cos_half;
    CHECK(h[0].distance >= 0.0029 - sag - 1e-12);  // facets are chords: nearer to a grain inside
    CHECK(h[0].distance <= 0.0029 + 1e-12);
    CHECK(h[0].normal.dot(normal) > std::cos(3.0 * M_PI / 180));
  }
}

TEST_CASE("funnel: the grid finds the brute-force nearest triangle", "[funnel][walls]") {
  demcal::io::Deck d;
  d.materials.emplace_back().name = "Steel";
  demcal::io::Geometry g;
  g.kind = demcal::io::Geometry::Kind::mesh;
  g.material = "Steel";
  g.mesh = make_funnel_mesh(FunnelShape{});
  d.geometries.push_back(g);
  const auto w = demcal::refsolver::Walls::build(d);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-0.06, 0.06), z(-0.01, 0.09);
  int touching = 0;
  for (int i = 0; i < 20000; ++i) {
    const Vector3d c(u(rng), u(rng), z(rng));
    double best = HUGE_VAL;
    for (const auto& t : g.mesh.triangles) {
      const Vector3d a(g.mesh.vertices[t[0]].data()), b(g.mesh.vertices[t[1]].data()), e(g.mesh.vertices[t[2]].data());
      best = std::min(best, (c - demcal::refsolver::geometry::closest_on_triangle(c, a, b, e).point).norm());
    }
    std::vector<demcal::refsolver::WallHit> h;
    w.query(c, 0.003, 0.001, h);
    CAPTURE(c.transpose());
    REQUIRE(h.empty() == !(best < 0.004));
    if (h.empty()) continue;
    ++touching;
    double got = HUGE_VAL;
    for (const auto& x : h) got = std::min(got, x.distance);
    CHECK(got == Approx(best).margin(1e-13));
  }
  CHECK(touching > 1000);
}
