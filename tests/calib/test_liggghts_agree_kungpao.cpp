// Where the engines' physics differ, on the Kung Pao sample (samples/kung-pao/deck.xml), with the
// numbers of docs/liggghts.md ("Where the engines differ, on the Kung Pao sample"):
//  (a) JKR (bundled, the deck's model) against the SJKR the export writes: for each cohesive pair
//      the pull-off force and the net normal force at a typical overlap (the Hertz overlap that
//      carries the lighter piece's weight), JKR from the bundled engine's own law
//      (contact/jkr_cohesion.hpp), SJKR from the cohesionEnergyDensity in the exported script.
//      No LIGGGHTS run needed.
//  (b) EDEM standard rolling friction (bundled) against cdt (LIGGGHTS): the rolling test of the
//      three foods on PMMA, the deck as it is, one repeat (seed 1) on each engine.
//  (c) The rolling models' own difference between two pieces, where it shows: standard against
//      RVD (the bundled twin of cdt, agreeing with LIGGGHTS to 0.76 % in test_liggghts_engine.cpp)
//      for a chicken rolling on a chicken cluster board, 30 seeds on the bundled engine.
#include <catch2/catch.hpp>

#include <cmath>
#include <map>
#include <numbers>
#include <sstream>

#include <fmt/format.h>

#include "contact/jkr_cohesion.hpp"
#include "demcal/calib/liggghts_engine.hpp"
#include "liggghts_test_support.hpp"
#include "demcal/calib/param_path.hpp"
#include "demcal/calib/virtual_test.hpp"
#include "demcal/io/deck_xml.hpp"
#include "demcal/io/liggghts_export.hpp"
#include "demcal/io/mass_properties.hpp"

namespace {

using namespace demcal;
constexpr double kPi = std::numbers::pi;

const std::string kDeck = std::string(DEMCAL_SOURCE_DIR) + "/samples/kung-pao/deck.xml";

/// The numbers after `key` on the line of `script` that starts with `prefix`.
std::vector<double> numbers_after(const std::string& script, const std::string& prefix, const std::string& key) {
  std::istringstream in(script);
  std::string l;
  while (std::getline(in, l))
    if (l.rfind(prefix, 0) == 0) {
      std::istringstream ns(l.substr(l.find(key) + key.size()));
      std::vector<double> v;
      for (double x; ns >> x;) v.push_back(x);
      return v;
    }
  return {};
}

/// One row of docs/liggghts.md's JKR / SJKR table on the Kung Pao sample (values as tabled).
struct Row {
  const char *a, *b;
  double pull_off_mN;  // EDEM's stated 3/2 pi gamma R* = SJKR's largest pull
  double jkr_max_mN;   // the tensile maximum along the bundled JKR curve, 3 pi gamma R*
  double overlap_um;   // typical overlap: Hertz carries the lighter piece's weight
  double jkr_mN;       // bundled JKR net normal force there (> 0 repulsive)
  double sjkr_mN;      // Hertz + SJKR there
};
// Tabled from the computation below (printed with -s); the check is that the code, the export and
// the table say the same, and the physics statements of the documentation hold.
const Row kRows[] = {
    {"Chicken", "Chicken", 13.747, 27.494, 33.64, 11.59, -13.61},
    {"Peanut", "Peanut", 3.317, 6.635, 1.523, -3.04, -2.58},
    {"Scallion", "Scallion", 13.416, 26.831, 3.612, -17.18, -7.87},
    {"Chicken", "Peanut", 7.192, 14.385, 4.269, -9.53, -4.00},
    {"Chicken", "Scallion", 11.718, 23.435, 7.369, -14.32, -7.32},
    {"Peanut", "Scallion", 9.175, 18.350, 1.877, -12.89, -4.52},
};

}  // namespace

TEST_CASE("liggghts on Kung Pao: JKR against the exported SJKR, pair by pair", "[liggghts][kungpao]") {
  const io::Deck deck = io::read_deck_or_throw(kDeck);
  const io::LiggghtsExport ex = io::export_liggghts(deck);
  const std::string& script = ex.files.at(ex.main_file);
  const std::vector<double> k = numbers_after(script, "fix m_cohesionEnergyDensity ", "peratomtypepair");
  const std::size_t n = deck.materials.size();
  REQUIRE(k.size() == 1 + n * n);
  auto index = [&](const std::string& m) {
    for (std::size_t i = 0; i < n; ++i)
      if (deck.materials[i].name == m) return i;
    FAIL("no material " << m);
    return n;
  };
  // Each food's largest sphere (the export's R*) and its piece's mass at scale 1.
  std::map<std::string, double> radius, mass;
  for (const auto& t : deck.particle_types) {
    for (const auto& s : t.spheres) radius[t.material] = std::max(radius[t.material], s.contact_radius);
    mass[t.material] = io::effective_mass_properties(t, deck.material(t.material)->density).mass;
  }
  const io::Model* jkr = deck.physics.particle_particle.find("jkr");
  REQUIRE(jkr != nullptr);
  std::string table;
  for (const Row& row : kRows) {
    INFO(row.a << "-" << row.b);
    const io::Material &ma = *deck.material(row.a), &mb = *deck.material(row.b);
    const double e_star = 1.0 / ((1 - ma.poisson * ma.poisson) / ma.youngs_modulus() +
                                 (1 - mb.poisson * mb.poisson) / mb.youngs_modulus());
    const double r_star = radius[row.a] * radius[row.b] / (radius[row.a] + radius[row.b]);
    double gamma = 0.0;
    for (const auto& p : jkr->pairs)
      if ((p.a == row.a && p.b == row.b) || (p.a == row.b && p.b == row.a)) gamma = p.values.at("surface_energy");
    REQUIRE(gamma > 0);
    const double kk = k[1 + index(row.a) * n + index(row.b)];
    // The export's k is the one whose largest pull is EDEM's stated pull-off.
    const double pull = refsolver::contact::jkr_pullout_force(r_star, gamma);
    CHECK(io::sjkr_pull_off(kk, e_star, r_star) == Approx(pull).epsilon(1e-9));
    // Typical overlap: Hertz alone carries the lighter piece's weight, m g = 4/3 E* sqrt(R*) d^1.5.
    const double w = std::min(mass[row.a], mass[row.b]) * 9.81;
    const double d = std::pow(3.0 * w / (4.0 * e_star * std::sqrt(r_star)), 2.0 / 3.0);
    const double a = refsolver::contact::jkr_contact_radius(e_star, r_star, gamma, d);
    const double f_jkr = refsolver::contact::jkr_force(e_star, r_star, gamma, a);
    const double f_sjkr = 4.0 / 3.0 * e_star * std::sqrt(r_star) * std::pow(d, 1.5) - kk * 2.0 * kPi * r_star * d;
    // The bundled JKR's tensile maximum along its curve: the minimum of F over a, 3 pi gamma R*.
    double f_min = 0.0;
    for (int i = 1; i <= 20000; ++i) {
      const double ai = 1e-7 * i;  // up to 2 mm of contact radius
      f_min = std::min(f_min, refsolver::contact::jkr_force(e_star, r_star, gamma, ai));
    }
    table += fmt::format("| {}-{} | {:.3f} | {:.3f} | {:.4g} | {:.2f} | {:.2f} |\n", row.a, row.b, pull * 1e3,
                         -f_min * 1e3, d * 1e6, f_jkr * 1e3, f_sjkr * 1e3);
    CHECK(pull * 1e3 == Approx(row.pull_off_mN).epsilon(5e-4));
    CHECK(-f_min * 1e3 == Approx(row.jkr_max_mN).epsilon(5e-4));
    CHECK(-f_min == Approx(2.0 * pull).epsilon(1e-4));  // twice the stated pull-off
    CHECK(d * 1e6 == Approx(row.overlap_um).epsilon(5e-3));
    CHECK(f_jkr * 1e3 == Approx(row.jkr_mN).epsilon(5e-3));
    CHECK(f_sjkr * 1e3 == Approx(row.sjkr_mN).epsilon(5e-3));
    // What the documentation says of it: SJKR always pulls at a resting contact, and less than
    // JKR wherever JKR pulls; a resting chicken-chicken contact is pushed apart by JKR (its
    // weight's overlap of 34 um is past JKR's balance) but still pulled together by SJKR.
    CHECK(f_sjkr < 0);
    if (f_jkr < 0) CHECK(std::abs(f_sjkr) < std::abs(f_jkr));
    else CHECK(std::string(row.a) + row.b == "ChickenChicken");
  }
  // Shown with -s: the rows of the table in docs/liggghts.md.
  SUCCEED("JKR / SJKR on Kung Pao (pair | pull-off mN | JKR max mN | overlap um | JKR mN | SJKR mN):\n" << table);
}

namespace {

using test::have_liggghts;

/// The rolling test of `food` on PMMA, seed 1, on both engines (docs/liggghts.md's table). On PMMA
/// standard rolling friction and cdt (torsionTorque on) are the same torque: the differences are
/// the tumbling of a multi-sphere piece on the 60 deg ramp, decided by where LIGGGHTS inserts it
/// (a random point of a 0.5 mm cube) and by rounding, not by the model. Measured (one repeat):
///   food      distance bundled / LIGGGHTS      foot speed bundled / LIGGGHTS
///   Chicken   215.2 / 106.3 mm (ratio 0.49)    1.541 / 1.537 m/s (-0.3 %)
///   Peanut     92.1 /  38.9 mm (ratio 0.42)    1.509 / 1.373 m/s (-9.0 %)
///   Scallion  290.9 / 282.2 mm (ratio 0.97)    1.405 / 1.550 m/s (+10.3 %)
/// Over 5 seeds a chicken's distance spreads over 86-215 mm bundled, 98-211 mm LIGGGHTS, so single repeats
/// compare only within that spread: the bound is a factor 3 either way for the distance, 15 % for
/// the foot speed (the ramp phase, where a piece tumbles less). The values themselves are not
/// pinned: a tumble is chaotic, so any change of rounding in either engine (a faster contact
/// loop, another LIGGGHTS build) moves them within that spread.
void rolling_on_pmma(const std::string& food) {
  if (!have_liggghts()) return;
  const io::Deck deck = io::read_deck_or_throw(kDeck);
  calib::TestSpec spec;
  spec.kind = "rolling";
  spec.particle = food;
  spec.surface = "PMMA";
  calib::TestOptions options;
  options.jobs = 1;
  const calib::Measurement b = calib::run_virtual_test(deck, spec, options);
  options.engine = "liggghts";
  const calib::Measurement l = calib::run_virtual_test(deck, spec, options);
  INFO(b.text() << "\n" << l.text() << (l.repeats.empty() ? "" : l.repeats[0].failure));
  REQUIRE(b.repeats_ok == 1);
  REQUIRE(l.repeats_ok == 1);
  const double ratio = l.value / b.value;
  CHECK(ratio > 1.0 / 3.0);
  CHECK(ratio < 3.0);
  CHECK(l.extras.at("foot_speed") == Approx(b.extras.at("foot_speed")).epsilon(0.15));
}

}  // namespace

TEST_CASE("liggghts on Kung Pao: chicken rolling on PMMA, standard vs cdt", "[liggghts][kungpao]") {
  rolling_on_pmma("Chicken");
}

TEST_CASE("liggghts on Kung Pao: peanut rolling on PMMA, standard vs cdt", "[liggghts][kungpao]") {
  // No piece of the deck's first material (Chicken) in the scene: the peanut's drop and sliding
  // scenes stopped LIGGGHTS ("Atom types must start from 1") before the export added its unused
  // type-1 distribution.
  rolling_on_pmma("Peanut");
}

TEST_CASE("liggghts on Kung Pao: scallion rolling on PMMA, standard vs cdt", "[liggghts][kungpao]") {
  rolling_on_pmma("Scallion");
}

TEST_CASE("Kung Pao: standard rolling friction against RVD (cdt's twin) between two pieces", "[kungpao]") {
  // On a cluster board the board piece is fixed, so both models resist the rolling piece's own
  // spin; standard with the contact distance R_i, RVD / cdt with R* = R_i R_j / (R_i + R_j), half of
  // it between two equal spheres. The export maps standard to cdt (docs/liggghts.md), so on
  // LIGGGHTS a piece rolling on a board of its own kind meets about half the rolling torque.
  // Measured (chicken on a chicken board, jkr off as in the rolling stages, seeds 1-30):
  // standard 44.6 +- 4.4 mm, RVD 64.6 +- 6.4 mm (mean +- standard error), ratio 1.45; peanut 24.3
  // -> 35.6 mm (1.47), scallion 132 -> 151 mm (1.14, within its spread), on the boards of
  // rig_util::lab_board_options; a chicken pile on PMMA
  // 31.2 +- 1.8 -> 24.1 +- 1.2 deg without cohesion, 38.1 +- 2.7 -> 28.0 +- 1.8 deg with the
  // deck's 0.88 J/m2 (16 seeds each; docs/liggghts.md). The bound: RVD rolls farther by a ratio in
  // [1.2, 2.0] (the torque ratio is 2 at most; the measured 1.45 with a standard error of ~0.2).
  io::Deck deck = io::read_deck_or_throw(kDeck);
  calib::set_parameter(deck, "jkr:Chicken:Chicken:surface_energy", 0.0);
  calib::TestSpec spec;
  spec.kind = "rolling";
  spec.particle = "Chicken";
  spec.surface = "Chicken";
  calib::TestOptions options;
  options.repeats = 30;
  options.jobs = 1;
  for (auto* chain : {&deck.physics.particle_particle, &deck.physics.particle_geometry})
    chain->find("rolling-friction")->type = "standard";
  const calib::Measurement standard = calib::run_virtual_test(deck, spec, options);
  for (auto* chain : {&deck.physics.particle_particle, &deck.physics.particle_geometry})
    chain->find("rolling-friction")->type = "rvd";
  const calib::Measurement rvd = calib::run_virtual_test(deck, spec, options);
  INFO(standard.text() << "\n" << rvd.text());
  REQUIRE(standard.repeats_ok == 30);
  REQUIRE(rvd.repeats_ok == 30);
  CHECK(rvd.value / standard.value > 1.2);
  CHECK(rvd.value / standard.value < 2.0);
}
