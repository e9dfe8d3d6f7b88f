// Verification through the engine: determinism. The same deck run twice, and with 1 or 2 threads,
// gives byte-identical particles.csv (solver.hpp promises bitwise identical results).
#include <catch2/catch.hpp>
#include <string>

#include "demcal/refsolver/output.hpp"
#include "demcal/refsolver/solver.hpp"
#include "test_verify_scene.hpp"

using namespace demcal;

namespace {

/// 300 spheres poured by a seeded factory into a 6 cm square box: enough for the cell grid
/// (>= 64 spheres), many contacts, friction and rolling friction.
io::Deck pour_deck() {
  verify::SceneSpec spec;
  spec.restitution = 0.3;
  spec.friction = 0.5;
  spec.rolling_friction = 0.1;
  spec.rolling = true;
  spec.gravity = {0, 0, -9.81};
  spec.time_step = 5e-5;
  spec.duration = 0.15;
  spec.save_interval = 0.01;
  io::Deck d = verify::make_deck(spec);
  const double L = 0.06;
  verify::add_plane(d, {0, 0, 0}, {0, 0, 1});
  verify::add_plane(d, {0, 0, 0}, {1, 0, 0});
  verify::add_plane(d, {L, 0, 0}, {-1, 0, 0});
  verify::add_plane(d, {0, 0, 0}, {0, 1, 0});
  verify::add_plane(d, {0, L, 0}, {0, -1, 0});
  io::Factory f;
  f.type = "ball";
  f.count = 300;
  f.seed = 7;
  f.region.kind = io::Region::Kind::box;
  f.region.min = {0, 0, 0.002};
  f.region.max = {L, L, 0.12};
  d.factories.push_back(f);
  return d;
}

std::string csv_of(const io::Deck& d, int threads) {
  refsolver::Options o;
  o.threads = threads;
  const auto r = refsolver::run(d, o);
  std::string csv = std::string(refsolver::particles_csv_header()) + "\n";
  for (const auto& f : r.trajectory.frames) csv += refsolver::particles_csv_rows(f, r.trajectory.type_names);
  return csv;
}

}  // namespace

TEST_CASE("verify: the same deck gives byte-identical particles.csv, for 1 and 2 threads",
          "[verify][determinism]") {
  const io::Deck d = pour_deck();
  const std::string a = csv_of(d, 1);
  REQUIRE(a.size() > 300 * 16 * 10);  // 16 saved frames of 300 rows
  CHECK(csv_of(d, 1) == a);
  CHECK(csv_of(d, 2) == a);
  // A different seed really changes the result (the comparison above can fail).
  io::Deck other = d;
  other.factories[0].seed = 8;
  CHECK(csv_of(other, 1) != a);
}
