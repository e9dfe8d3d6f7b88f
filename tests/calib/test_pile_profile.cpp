// Angle-of-repose extraction (pile_profile.hpp) on synthetic piles of known angle.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include <unordered_map>

#include "demcal/calib/pile_profile.hpp"

namespace {

using demcal::calib::PileProfileOptions;
using demcal::calib::PileSphere;
using demcal::calib::measure_pile_profile;

constexpr double kPi = 3.14159265358979323846;
double deg(double rad) { return rad * 180.0 / kPi; }
double rad(double deg) { return deg * kPi / 180.0; }

// A pile of height H on the plate z = 0 whose surface is z = H - rho tan(alpha), with alpha =
// left_deg where x < 0 and right_deg where x >= 0 (a cone, or two half cones), filled by random
// sequential addition of spheres of radius R (1 +- 0.2) that lie wholly under the surface and above
// the plate. Only a shell `shell` deep under the surface is filled: deeper spheres never reach the
// silhouette. RSA stops adding near a packing fraction of 0.35, so the envelope of the top spheres
// lies a random fraction of a radius under the surface: the "packing noise". RSA spheres need not
// touch, so the tests bridge gaps up to one radius when finding the pile's cluster (connect_gap).
//
// A silhouette of grains is flatter than the surface they fill: near the foot, where the pile is
// wide, more grains at small |y| come close to the line y = 0 than near the narrow top. The bias
// scales with R / H; with H / R = 100 it is about 0.1 deg (0.3 deg at H / R = 50).
std::vector<PileSphere> synthetic_pile(double left_deg, double right_deg, double H, double R,
                                       unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double tl = std::tan(rad(left_deg)), tr = std::tan(rad(right_deg));
  const double rho_max = H / std::min(tl, tr);
  const double shell = 4.0 * R;
  const double cell = 2.4 * R;  // >= the largest diameter
  auto key = [](long i, long j, long k) { return (i * 73856093) ^ (j * 19349663) ^ (k * 83492791); };
  std::unordered_multimap<long, int> grid;
  std::vector<PileSphere> out;
  // Sample uniformly over the plan area and, above each point, over the vertical extent of the
  // shell there (constant on each flank, so the density is uniform on each flank); at least three
  // tries per sphere volume of shell bring RSA close to saturation.
  const double thickest = shell * std::sqrt(1.0 + std::max(tl, tr) * std::max(tl, tr));
  const long attempts = static_cast<long>(3.0 * kPi * rho_max * rho_max * thickest /
                                          (4.0 / 3.0 * kPi * R * R * R));
  for (long a = 0; a < attempts; ++a) {
    const double rho = rho_max * std::sqrt(u(rng)), phi = 2 * kPi * u(rng);
    const double x = rho * std::cos(phi), y = rho * std::sin(phi);
    const double t = x < 0 ? tl : tr;
    const double cos_a = 1.0 / std::sqrt(1.0 + t * t);
    const double z = H - rho * t - (shell / cos_a) * u(rng);
    const double r = R * (0.8 + 0.4 * u(rng));
    const double depth = (H - rho * t - z) * cos_a;  // distance under the surface (meridian plane)
    if (z < r || depth < r) continue;
    const long ci = std::lround(std::floor(x / cell)), cj = std::lround(std::floor(y / cell)),
               ck = std::lround(std::floor(z / cell));
    bool free = true;
    for (long di = -1; di <= 1 && free; ++di)
      for (long dj = -1; dj <= 1 && free; ++dj)
        for (long dk = -1; dk <= 1 && free; ++dk) {
          auto range = grid.equal_range(key(ci + di, cj + dj, ck + dk));
          for (auto it = range.first; it != range.second && free; ++it) {
            const auto& o = out[it->second];
            const double d2 = std::pow(o.centre[0] - x, 2) + std::pow(o.centre[1] - y, 2) +
                              std::pow(o.centre[2] - z, 2);
            if (d2 < std::pow(o.radius + r, 2)) free = false;
          }
        }
    if (!free) continue;
    grid.emplace(key(ci, cj, ck), static_cast<int>(out.size()));
    out.push_back({{x, y, z}, r});
  }
  return out;
}

}  // namespace

TEST_CASE("pile profile: a single sphere's silhouette is its disc's upper edge", "[pile]") {
  PileProfileOptions o;
  o.bin_width = 0.25e-3;
  o.band_low = 0.0;
  o.band_high = 1.0;
  o.min_points = 2;
  o.base_z = 0.5e-3;
  const std::vector<PileSphere> s{{{0.3e-3, 7.0, 2.0e-3}, 1.0e-3}};  // y is irrelevant to the view
  const auto p = measure_pile_profile(s, o);
  REQUIRE(p.r.size() == p.h.size());
  for (std::size_t i = 0; i < p.r.size(); ++i) {
    const double d = p.r[i] - 0.3e-3;
    const double expected = std::abs(d) <= 1e-3 ? 2.0e-3 - 0.5e-3 + std::sqrt(1e-6 - d * d) : 0.0;
    CHECK(p.h[i] == Approx(expected).margin(1e-12));
  }
  // The highest bin centre, r = 0.25 mm, is 0.05 mm from the disc's top.
  CHECK(p.height == Approx(1.5e-3 + std::sqrt(1e-6 - 0.05e-3 * 0.05e-3)).margin(1e-12));
}

TEST_CASE("pile profile: a second view sees the pile from 90 degrees", "[pile]") {
  // Two spheres along y: the first view (r = x) sees one disc, the second (r = y) two.
  PileProfileOptions o;
  o.bin_width = 0.1e-3;
  o.view_count = 2;
  o.band_low = 0.0;
  o.band_high = 1.0;
  o.min_points = 2;
  o.drop_strays = false;
  const std::vector<PileSphere> s{{{0, -5e-3, 1e-3}, 1e-3}, {{0, 5e-3, 1e-3}, 1e-3}};
  const auto p = measure_pile_profile(s, o);
  REQUIRE(p.views.size() == 2);
  CHECK(p.views[1].azimuth == Approx(kPi / 2));
  CHECK(p.r.front() == Approx(-1e-3).margin(1e-9));  // the first view's profile spans one disc
  CHECK(p.r.back() == Approx(1e-3).margin(1e-9));
}

TEST_CASE("pile profile: synthetic cones give their angle within 0.5 deg", "[pile]") {
  const double H = 0.05, R = 0.5e-3;
  for (double angle : {20.0, 30.0, 40.0}) {
    const auto spheres = synthetic_pile(angle, angle, H, R, 7u + static_cast<unsigned>(angle));
    for (int views : {1, 4}) {
      PileProfileOptions o;
      o.view_count = views;
      o.connect_gap = 1.0;
      const auto p = measure_pile_profile(spheres, o);
      INFO("cone " << angle << " deg, " << views << " views, " << spheres.size() << " spheres");
      CHECK(deg(p.left_angle) == Approx(angle).margin(0.5));
      CHECK(deg(p.right_angle) == Approx(angle).margin(0.5));
      CHECK(deg(p.mean_angle) == Approx(angle).margin(0.5));
      CHECK(p.spheres_dropped < 0.01 * spheres.size());  // lone RSA spheres only
      CHECK(p.height == Approx(H).margin(4 * R));  // the top grain sits a little under the apex
      CHECK(p.views.size() == static_cast<std::size_t>(views));
      CHECK(p.views[0].left.points >= 10);
    }
  }
}

TEST_CASE("pile profile: asymmetric piles give each flank its own angle", "[pile]") {
  const double H = 0.05, R = 0.5e-3;
  for (auto [left, right] : {std::pair{25.0, 35.0}, std::pair{38.0, 22.0}}) {
    const auto spheres = synthetic_pile(left, right, H, R, 11u);
    PileProfileOptions o;  // one view along +y: the flanks are the half cones x < 0 and x > 0
    o.connect_gap = 1.0;
    const auto p = measure_pile_profile(spheres, o);
    INFO("left " << left << ", right " << right);
    CHECK(deg(p.left_angle) == Approx(left).margin(0.5));
    CHECK(deg(p.right_angle) == Approx(right).margin(0.5));
    CHECK(deg(p.mean_angle) == Approx(0.5 * (left + right)).margin(0.5));
    CHECK(p.views[0].left.slope > 0);   // rising towards the summit from the left
    CHECK(p.views[0].right.slope < 0);
  }
}

TEST_CASE("pile profile: stray particles away from the pile are ignored", "[pile]") {
  const double H = 0.05, R = 0.5e-3, angle = 30.0;
  auto spheres = synthetic_pile(angle, angle, H, R, 5u);
  PileProfileOptions o;
  o.connect_gap = 1.0;
  const int lone = measure_pile_profile(spheres, o).spheres_dropped;  // lone RSA spheres
  const double foot = H / std::tan(rad(angle));
  // Strays on the plate beyond either foot, one of them a stack of twelve (12 mm, taller than the
  // band's lower edge of 10 mm), and one lying on the plate just beyond the foot on the left.
  std::vector<PileSphere> strays;
  for (int k = 0; k < 12; ++k) strays.push_back({{foot + 0.03, 0, (2 * k + 1) * R}, R});
  strays.insert(strays.end(), {
                                  PileSphere{{-foot - 0.02, 0.01, R}, R},
                                  PileSphere{{-foot - 4 * R, 0, R}, R},
                                  PileSphere{{0.01, foot + 0.05, R}, R}});
  spheres.insert(spheres.end(), strays.begin(), strays.end());
  const auto p = measure_pile_profile(spheres, o);
  CHECK(p.spheres_dropped == lone + static_cast<int>(strays.size()));
  CHECK(deg(p.left_angle) == Approx(angle).margin(0.5));
  CHECK(deg(p.right_angle) == Approx(angle).margin(0.5));
  CHECK(p.r.back() < foot + 0.01);  // the profile ends at the pile's foot, not at the strays

  // Without the connectivity filter the walk from the summit still stops at the foot (the gap
  // before the stack shows the plate), so the angles hold; the profile now reaches the stack.
  o.drop_strays = false;
  const auto q = measure_pile_profile(spheres, o);
  CHECK(deg(q.left_angle) == Approx(angle).margin(0.5));
  CHECK(deg(q.right_angle) == Approx(angle).margin(0.5));
  CHECK(q.r.back() > foot + 0.02);
}

TEST_CASE("pile profile: invalid input is rejected", "[pile]") {
  PileProfileOptions o;
  CHECK_THROWS_AS(measure_pile_profile({}, o), std::invalid_argument);
  o.band_low = 0.8;
  o.band_high = 0.2;
  CHECK_THROWS_AS(measure_pile_profile({{{0, 0, 1e-3}, 1e-3}}, o), std::invalid_argument);
  o = {};
  o.view_count = 0;
  CHECK_THROWS_AS(measure_pile_profile({{{0, 0, 1e-3}, 1e-3}}, o), std::invalid_argument);
  o = {};
  o.connect_gap = -1;
  CHECK_THROWS_AS(measure_pile_profile({{{0, 0, 1e-3}, 1e-3}}, o), std::invalid_argument);
}

TEST_CASE("pile profile: a flank steeper than the bins resolve takes the band's crossings",
          "[pile]") {
  // A plug: a solid cylinder of touching spheres (radius 1 mm, 9 layers, 40 mm across), the shape
  // a very cohesive fill keeps after the funnel is lifted. Its flanks fall from 80 % to 20 % of
  // its height within one disc, so fewer than four bins lie in the band.
  const double R = 1e-3;
  std::vector<PileSphere> s;
  for (int k = 0; k < 9; ++k)
    for (int i = -10; i <= 10; ++i)
      for (int j = -10; j <= 10; ++j)
        if (std::hypot(i, j) <= 10.0) s.push_back({{2 * R * i, 2 * R * j, R + 2 * R * k}, R});
  PileProfileOptions o;
  o.bin_width = 0.5e-3;
  const auto p = measure_pile_profile(s, o);
  CHECK(p.height == Approx(18 * R).margin(1e-9));
  for (const auto* f : {&p.views[0].left, &p.views[0].right}) {
    CHECK_FALSE(f->fitted);
    CHECK(f->points < o.min_points);
    // The silhouette's side is the outermost column of discs (r = +-20 mm): the band's crossings
    // lie on its edge, within one radius of r = +-21 mm, so the flank is steeper than
    // atan(0.6 * 18 mm / 1 mm) = 84.7 deg.
    CHECK(deg(f->angle) > 84.0);
  }
  CHECK(deg(p.mean_angle) <= 90.0);
  CHECK(p.views[0].left.slope > 0);
  CHECK(p.views[0].right.slope < 0);
  // The line passes through the lower crossing: at its height it sits at the plug's edge.
  const auto& L = p.views[0].left;
  CHECK((p.band_low - L.intercept) / L.slope == Approx(-21 * R).margin(R));
}

TEST_CASE("pile profile: frame_spheres places rotated sphere offsets in the world", "[pile]") {
  demcal::refsolver::Trajectory t;
  demcal::refsolver::BodyShape shape;
  shape.id = 0;
  shape.spheres = {{{1e-3, 0, 0}, 0.5e-3, 0.5e-3}, {{-1e-3, 0, 0}, 0.4e-3, 0.4e-3}};
  t.shapes.push_back(shape);
  demcal::refsolver::Frame f;
  demcal::refsolver::BodySample b;
  b.id = 0;
  b.position = {0.1, 0.2, 0.3};
  const double h = std::sqrt(0.5);
  b.orientation = {h, 0, 0, h};  // 90 deg about z: +x -> +y
  f.bodies.push_back(b);
  const auto s = demcal::calib::frame_spheres(t, f);
  REQUIRE(s.size() == 2);
  CHECK(s[0].centre[0] == Approx(0.1).margin(1e-12));
  CHECK(s[0].centre[1] == Approx(0.201).margin(1e-12));
  CHECK(s[0].centre[2] == Approx(0.3).margin(1e-12));
  CHECK(s[1].centre[1] == Approx(0.199).margin(1e-12));
  CHECK(s[1].radius == 0.4e-3);
  f.bodies[0].id = 3;
  CHECK_THROWS_AS(demcal::calib::frame_spheres(t, f), std::runtime_error);
}

TEST_CASE("pile profile: grains held up in a lifted funnel are not the pile", "[pile]") {
  const double H = 0.05, R = 0.5e-3, angle = 30.0;
  auto spheres = synthetic_pile(angle, angle, H, R, 9u);
  const std::size_t pile = spheres.size();
  // A bigger clump (a solid block of touching spheres) far above the pile, as a funnel lifted with
  // an arch of grains in it would carry.
  for (int i = 0; i < 40; ++i)
    for (int j = 0; j < 40; ++j)
      for (int k = 0; k < 40; ++k)
        spheres.push_back({{(i - 20) * 2 * R, (j - 20) * 2 * R, 0.2 + k * 2 * R}, R});
  REQUIRE(spheres.size() - pile > pile);  // the clump is the largest cluster
  PileProfileOptions o;
  o.connect_gap = 1.0;
  const auto p = measure_pile_profile(spheres, o);
  CHECK(p.height == Approx(H).margin(4 * R));
  CHECK(deg(p.mean_angle) == Approx(angle).margin(0.5));
  CHECK(p.spheres_dropped >= 64000);
}
