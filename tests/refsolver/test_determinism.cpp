// Determinism: same deck and seed give bitwise identical states, for any thread count; another
// seed gives another state.
#include <catch2/catch.hpp>

#include "demcal/refsolver/solver.hpp"
#include "refsolver/engine_decks.hpp"

using namespace demcal;
using namespace demcal::refsolver;

namespace {
/// 150 two-sphere bodies and 150 spheres falling into an open box: contacts between bodies and
/// with walls, friction, tumbling. The regions hold all 300 (a 3 cm cube holds only ~90 peanuts:
/// random sequential addition jams near 38 % of the volume), and the run lasts until the pile has
/// formed: the lowest bodies reach the floor after ~0.03 s, the pile has ~160 contacts at 0.08 s.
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
  test::add_box_factory(d, "Peanut", 150, {-0.015, -0.015, 0}, {0.015, 0.015, 0.06}, 3);
  test::add_box_factory(d, "Ball", 150, {-0.015, -0.015, 0.06}, {0.015, 0.015, 0.08}, 4);
  d.simulation.duration = 0.08;
  return d;
}

std::uint64_t final_hash(const io::Deck& d, int threads, unsigned long seed, long* contacts) {
  Options o;
  o.threads = threads;
  o.seed = seed;
  System s(d, o);
  REQUIRE(s.body_count() == 300);
  long counted = 0;  // the counter, recomputed from the per-step contact count
  while (s.time() < d.simulation.duration) {
    s.step();
    counted += s.contact_count();
  }
  // Factories place bodies without overlap, so the build's force evaluation adds no contact and
  // the summary's counter must equal the sum of the steps' counts.
  CHECK(s.summary().contacts_processed == counted);
  if (contacts) *contacts = counted;
  return state_hash(s.state());
}
}  // namespace

TEST_CASE("same deck and seed give bitwise identical states for 1 and 2 threads",
          "[determinism]") {
  const io::Deck d = settling_deck();
  long contacts = 0;
  const std::uint64_t h1 = final_hash(d, 1, 0, &contacts);
  CHECK(contacts > 10000);  // the run really had contacts to order
  CHECK(final_hash(d, 1, 0, nullptr) == h1);
  CHECK(final_hash(d, 2, 0, nullptr) == h1);
  CHECK(final_hash(d, 1, 5, nullptr) != h1);
}

TEST_CASE("run() trajectories repeat exactly", "[determinism]") {
  io::Deck d = settling_deck();
  d.simulation.duration = 0.05;  // past the first impacts
  d.simulation.save_interval = 0.01;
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
