// Determinism: same deck and seed give bitwise identical states, for any thread count; another
// seed gives another state.
#include <catch2/catch.hpp>

#include "demcal/refsolver/solver.hpp"
#include "refsolver/engine_decks.hpp"

using namespace demcal;
using namespace demcal::refsolver;

namespace {
/// 150 two-sphere bodies and 150 spheres falling into an open box: contacts between bodies and
/// with walls, friction, tumbling.
io::Deck settling_deck() {
  io::Deck d = test::engine_deck(5e6, 0.3, 1000, 0.4, 0.5, -9.81);
  test::add_sphere_type(d, "Ball", 0.0015);
  io::ParticleType pea;
  pea.name = "Peanut";
  pea.material = "Bulk";
  pea.spheres = {io::Sphere{{0, 0, -0.001}, 0.0015, 0.0015},
                 io::Sphere{{0, 0, 0.001}, 0.0013, 0.0014}};
  pea.size.kind = io::SizeDistributionKind::uniform;
  pea.size.min = 0.9;
  pea.size.max = 1.1;
  d.particle_types.push_back(pea);
  test::add_open_box(d, 0.015);
  test::add_box_factory(d, "Peanut", 150, {-0.015, -0.015, 0}, {0.015, 0.015, 0.03}, 3);
  test::add_box_factory(d, "Ball", 150, {-0.015, -0.015, 0.03}, {0.015, 0.015, 0.05}, 4);
  d.simulation.duration = 0.04;
  return d;
}

std::uint64_t final_hash(const io::Deck& d, int threads, unsigned long seed, long* contacts) {
  Options o;
  o.threads = threads;
  o.seed = seed;
  System s(d, o);
  while (s.time() < d.simulation.duration) s.step();
  if (contacts) *contacts = s.summary().contacts_processed;
  return state_hash(s.state());
}
}  // namespace

TEST_CASE("same deck and seed give bitwise identical states for 1 and 2 threads",
          "[determinism]") {
  const io::Deck d = settling_deck();
  long contacts = 0;
  const std::uint64_t h1 = final_hash(d, 1, 0, &contacts);
  CHECK(contacts > 5000);  // the run really had contacts to order
  CHECK(final_hash(d, 1, 0, nullptr) == h1);
  CHECK(final_hash(d, 2, 0, nullptr) == h1);
  CHECK(final_hash(d, 1, 5, nullptr) != h1);
}

TEST_CASE("run() trajectories repeat exactly", "[determinism]") {
  io::Deck d = settling_deck();
  d.simulation.duration = 0.01;
  d.simulation.save_interval = 0.005;
  const RunResult a = run(d), b = run(d);
  REQUIRE(a.trajectory.frames.size() == b.trajectory.frames.size());
  for (std::size_t k = 0; k < a.trajectory.frames.size(); ++k)
    for (std::size_t i = 0; i < a.trajectory.frames[k].bodies.size(); ++i) {
      const auto& x = a.trajectory.frames[k].bodies[i];
      const auto& y = b.trajectory.frames[k].bodies[i];
      REQUIRE(x.position == y.position);
      REQUIRE(x.orientation == y.orientation);
      REQUIRE(x.velocity == y.velocity);
      REQUIRE(x.angular_velocity == y.angular_velocity);
    }
}
