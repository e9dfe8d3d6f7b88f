// Building the contact table from a deck: registry look-up, slots, history, errors.
#include <catch2/catch.hpp>
#include <stdexcept>

#include "contact_test_util.hpp"

using namespace demcal;
using refsolver::ContactTable;
using Catch::Matchers::Contains;

TEST_CASE("table layout: history offsets per law, pair parameters from the interactions",
          "[contact][table]") {
  auto deck = test::contact_deck({test::model("hertz-mindlin")}, 0.41, 0.308, 0.042);
  for (auto& it : deck.interactions)
    if (it.same_pair("A", "W")) it.restitution = 0.7;
  auto t = ContactTable::build(deck, deck.physics.particle_geometry);
  CHECK(t.material_count() == 3);
  CHECK(t.history_size() == 3);
  CHECK(t.history_layout().tangential == 0);
  CHECK(t.history_layout().rolling == -1);
  CHECK(t.history_layout().jkr == -1);
  CHECK(t.pair(0, 2).restitution == 0.7);
  CHECK(t.pair(2, 0).restitution == 0.7);
  CHECK(t.pair(0, 0).restitution == 0.41);
  CHECK(t.pair(0, 0).mu_s == 0.308);
  CHECK(t.pair(0, 0).rolling == refsolver::RollingKind::none);
  CHECK(t.pair(0, 0).mu_r == 0.0);  // no rolling model: the coefficient is not used
  CHECK(t.interaction_range(0, 2, 1e-3, 0) == 0.0);

  auto chain = std::vector<io::Model>{test::model("rolling-friction", "type-c"),
                                      test::model("jkr"), test::model("hertz-mindlin")};
  deck = test::contact_deck(chain);
  t = ContactTable::build(deck, deck.physics.particle_particle);
  // Offsets in slot order (cohesion, tangential, rolling), whatever the deck's order.
  CHECK(t.history_size() == 7);
  CHECK(t.history_layout().jkr == 0);
  CHECK(t.history_layout().tangential == 1);
  CHECK(t.history_layout().rolling == 4);
  CHECK(t.pair(1, 1).rolling == refsolver::RollingKind::type_c);
  CHECK(t.pair(1, 1).type_c_eta == 0.3);  // Ai et al.'s default when the deck gives none
  CHECK(t.pair(1, 1).mu_r == 0.1);
}

TEST_CASE("rolling-friction without a type is EDEM's standard model", "[contact][table]") {
  const auto deck = test::contact_deck({test::model("hertz-mindlin"), test::model("rolling-friction")});
  const auto t = ContactTable::build(deck, deck.physics.particle_particle);
  CHECK(t.pair(0, 1).rolling == refsolver::RollingKind::standard);
}

TEST_CASE("unknown or incompatible models are rejected with clear messages", "[contact][table]") {
  auto expect_error = [](const std::vector<io::Model>& chain, const std::string& what) {
    const auto deck = test::contact_deck(chain);
    CHECK_THROWS_WITH(ContactTable::build(deck, deck.physics.particle_particle), Contains(what));
  };
  expect_error({test::model("hertz-mindlin"), test::model("magic-glue")},
               "unknown contact model 'magic-glue'");
  expect_error({test::model("hertz-mindlin"), test::model("rolling-friction", "type-d")},
               "model 'rolling-friction' has no type 'type-d'; known types: rvd, standard, type-c");
  expect_error({test::model("jkr")}, "no normal-force model");
  expect_error({test::model("hertz-mindlin"), test::model("hertz-mindlin")}, "appears twice");
  expect_error({test::model("hertz-mindlin"), test::model("rolling-friction", "rvd"),
                test::model("rolling-friction", "standard")},
               "appears twice");
  auto bad = test::model("rolling-friction", "standard");
  bad.params["damping"] = 0.3;  // only type-c has a damping
  expect_error({test::model("hertz-mindlin"), bad}, "has no parameter 'damping'");
  auto neg = test::model("rolling-friction", "type-c");
  neg.params["damping"] = -1;
  expect_error({test::model("hertz-mindlin"), neg}, "damping -1 is not >= 0");
  auto jkr = test::model("jkr");
  jkr.pairs.push_back({"A", "Nowhere", {{"surface_energy", 0.1}}, {}});
  expect_error({test::model("hertz-mindlin"), jkr}, "unknown material 'Nowhere'");
  auto jkr2 = test::model("jkr");
  jkr2.pairs.push_back({"A", "B", {{"cohesion", 0.1}}, {}});
  expect_error({test::model("hertz-mindlin"), jkr2}, "no per-pair value 'cohesion'");
}

TEST_CASE("a used pair without an interaction is an error naming the pair", "[contact][table]") {
  auto deck = test::contact_deck({test::model("hertz-mindlin")});
  std::erase_if(deck.interactions, [](const io::Interaction& i) { return i.same_pair("B", "W"); });
  // Particle-particle contacts never meet W: fine, and the B-W entry is simply undefined.
  const auto t = ContactTable::build(deck, deck.physics.particle_particle);
  CHECK_FALSE(t.pair(1, 2).defined);
  CHECK(t.pair(0, 1).defined);
  refsolver::ContactKinematics k;
  k.overlap = 1e-5; k.r_i = 1e-3; k.m_i = 1e-6; k.dt = 1e-6;
  double h[3] = {0, 0, 0};
  CHECK_FALSE(t.compute(1, 2, k, h).active);
  CHECK_THROWS_WITH(ContactTable::build(deck, deck.physics.particle_geometry),
                    Contains("particle-geometry chain: no interaction for material pair 'B'-'W'"));
}
