// The engine's per-sphere wall candidate lists (Walls::mesh_candidates, Walls::query_wall with a
// triangle list) against the plain query over the mesh grid: on a moving, rotating funnel, every
// centre that has moved less than the skin (in the funnel's own frame) since its list was taken
// gets exactly the same hits, bit for bit; and query() is query_wall() over the walls in order.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include <vector>

#include "demcal/refsolver/geometry/funnel.hpp"
#include "demcal/refsolver/geometry/walls.hpp"

using demcal::refsolver::WallHit;
using demcal::refsolver::Walls;
using Eigen::Vector3d;

namespace {

// Bitwise equality of two hit lists (== on doubles: the same values; -0 == 0 is checked apart by
// the sign bit of the distance, the only field that can be zero).
void require_same(const std::vector<WallHit>& a, const std::vector<WallHit>& b) {
  REQUIRE(a.size() == b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    CHECK(a[i].wall == b[i].wall);
    CHECK(a[i].key == b[i].key);
    CHECK(a[i].distance == b[i].distance);
    CHECK(std::signbit(a[i].distance) == std::signbit(b[i].distance));
    for (int c = 0; c < 3; ++c) {
      CHECK(a[i].point[c] == b[i].point[c]);
      CHECK(a[i].normal[c] == b[i].normal[c]);
    }
  }
}

// A funnel (72 segments, the rig's default shape) that rises at 20 mm/s and turns slowly about a
// tilted axis, a plate under it and a cylinder hopper above: every kind the repose rig uses.
demcal::io::Deck funnel_deck() {
  demcal::io::Deck d;
  d.materials.emplace_back().name = "Steel";
  demcal::io::Geometry plate;
  plate.kind = demcal::io::Geometry::Kind::plane;
  plate.material = "Steel";
  plate.point = {0, 0, 0};
  plate.normal = {0, 0, 1};
  d.geometries.push_back(plate);
  demcal::io::Geometry g;
  g.kind = demcal::io::Geometry::Kind::mesh;
  g.material = "Steel";
  g.mesh = demcal::refsolver::make_funnel_mesh(demcal::refsolver::FunnelShape{});
  demcal::io::Kinematic lift;
  lift.kind = demcal::io::Kinematic::Kind::translation;
  lift.velocity = {0, 0, 0.02};
  demcal::io::Kinematic turn;
  turn.kind = demcal::io::Kinematic::Kind::rotation;
  turn.axis_point = {0.001, 0, 0};
  turn.axis = {0.1, 0.2, std::sqrt(1.0 - 0.05)};
  turn.angular_velocity = 0.5;
  g.kinematics = {lift, turn};
  d.geometries.push_back(g);
  demcal::io::Geometry hopper;
  hopper.kind = demcal::io::Geometry::Kind::cylinder;
  hopper.material = "Steel";
  hopper.base = {0, 0, 0.08};
  hopper.axis = {0, 0, 1};
  hopper.radius = 0.05;
  hopper.height = 0.05;
  d.geometries.push_back(hopper);
  return d;
}

}  // namespace

TEST_CASE("wall candidates: a list taken within the skin gives the grid query's hits, bit for bit",
          "[walls][funnel]") {
  Walls w = Walls::build(funnel_deck());
  REQUIRE(w.kind(1) == demcal::io::Geometry::Kind::mesh);
  const double r = 0.003, reach = 0.0005, skin = 0.002;
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  long compared = 0, with_hits = 0, listed_total = 0;
  for (int trial = 0; trial < 400; ++trial) {
    // A centre near the funnel surface (inside or outside, at any height of cone and spout).
    const double z = 0.001 + 0.078 * (0.5 + 0.5 * u(rng));
    const double rc = z < 0.02 ? 0.015 : 0.015 + (z - 0.02) * 0.035 / 0.060;
    const double phi = M_PI * u(rng), rho = rc + 0.006 * u(rng);
    const double t0 = 0.05 * (1.0 + u(rng));
    w.set_time(t0);
    // The funnel's own frame at t0 mapped to world: the funnel has risen and turned.
    const Vector3d own(rho * std::cos(phi), rho * std::sin(phi), z);
    const Vector3d c0 = w.rotation(1) * own + w.translation(1);
    std::vector<int> list;
    w.mesh_candidates(1, c0, r + reach + skin, list);
    listed_total += static_cast<long>(list.size());
    const Vector3d own0 = w.rotation(1).transpose() * (c0 - w.translation(1));
    // Later: the centre moved, the funnel moved; compare while the relative motion is < skin.
    for (int later = 0; later < 10; ++later) {
      w.set_time(t0 + 0.004 * later);
      const Vector3d c = c0 + 0.0012 * Vector3d(u(rng), u(rng), u(rng));
      const Vector3d own1 = w.rotation(1).transpose() * (c - w.translation(1));
      if (!((own1 - own0).norm() < 0.999 * skin)) continue;
      std::vector<WallHit> grid, listed;
      w.query_wall(1, c, r, reach, grid);
      w.query_wall(1, c, r, reach, listed, list.data(), list.size());
      require_same(grid, listed);
      ++compared;
      with_hits += grid.empty() ? 0 : 1;
    }
  }
  // The comparison must have exercised real contacts, and the lists must be short.
  CHECK(compared > 1000);
  CHECK(with_hits > 300);
  CHECK(static_cast<double>(listed_total) / 400.0 < 40.0);  // of the funnel's 288 triangles
}

TEST_CASE("wall candidates: an empty list means no hit; a list far from the centre finds none",
          "[walls][funnel]") {
  Walls w = Walls::build(funnel_deck());
  w.set_time(0.0);
  std::vector<int> list;
  const Vector3d centre_of_outlet(0, 0, 0.01);  // 15 mm from the spout: nothing within 5.5 mm
  w.mesh_candidates(1, centre_of_outlet, 0.0055, list);
  CHECK(list.empty());
  w.mesh_candidates(0, centre_of_outlet, 1.0, list);  // a plane has no triangles
  CHECK(list.empty());
  // On the spout wall: some triangles listed, all of them within the range.
  const Vector3d on_spout(0.0149, 0, 0.01);
  w.mesh_candidates(1, on_spout, 0.003, list);
  CHECK(!list.empty());
  std::vector<WallHit> hits;
  w.query_wall(1, on_spout, 0.003, 0.0, hits, list.data(), 0);  // an empty list: no triangle
  CHECK(hits.empty());
}

TEST_CASE("wall candidates: query is query_wall over the walls in order", "[walls]") {
  Walls w = Walls::build(funnel_deck());
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  long nonempty = 0;
  for (int trial = 0; trial < 300; ++trial) {
    w.set_time(0.1 * (1.0 + u(rng)));
    const Vector3d c(0.05 * u(rng), 0.05 * u(rng), 0.07 + 0.07 * u(rng));
    std::vector<WallHit> all, parts;
    w.query(c, 0.004, 0.002, all);
    for (int k = 0; k < static_cast<int>(w.size()); ++k) w.query_wall(k, c, 0.004, 0.002, parts);
    require_same(all, parts);
    nonempty += all.empty() ? 0 : 1;
  }
  CHECK(nonempty > 10);
}
