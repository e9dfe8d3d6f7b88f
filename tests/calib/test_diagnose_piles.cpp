// The pieces of a pile's diagnosis (docs/diagnosis.md, "Piles"): the pile's scatter and
// decorrelation length from simulated profiles, against the values the synthetic profiles were
// drawn with; the sigma that scatter gives; and the grid fit against Ceres on a smooth problem.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <random>

#include "demcal/io/experiment.hpp"
#include "diagnose/catalogue.hpp"
#include "diagnose/grid_fit.hpp"
#include "diagnose/observations.hpp"
#include "diagnose/pile_noise.hpp"

using namespace demcal;
using namespace demcal::calib::diagnose_detail;

namespace {

/// A recording of n points 1 mm apart, a pile 4 mm high between -100 and +100 mm, noise 0.3 mm.
Observations flat_pile(int n) {
  Observations o;
  o.kind = "repose";
  for (int i = 0; i < n; ++i) {
    const double x = (i - n / 2) * 1e-3;
    o.x.push_back(x);
    o.y.push_back(std::abs(x) <= 0.1 ? 4e-3 : 0.0);
    o.sigma.push_back(0.3e-3);
  }
  return o;
}

}  // namespace

TEST_CASE("pile noise: scatter and decorrelation length of AR(1) profiles", "[diagnose][repose]") {
  // 12 profiles of AR(1) deviations, correlation 0.8 between neighbours and 1.5 mm standard
  // deviation, about a common mean. The first lag where 0.8^L < 1/e is L = 5.
  const int n = 400;
  Observations obs = flat_pile(n);
  Prediction p;
  p.y.assign(n, 4e-3);
  std::mt19937_64 rng(7);
  std::normal_distribution<double> normal;
  const double rho = 0.8, sd = 1.5e-3;
  for (int k = 0; k < 12; ++k) {
    std::vector<double> t(n);
    double e = sd * normal(rng);
    for (int i = 0; i < n; ++i) {
      e = rho * e + sd * std::sqrt(1 - rho * rho) * normal(rng);
      t[i] = 4e-3 + e;
    }
    p.trials.push_back(t);
  }
  // The prediction is the trials' own mean, as predict() makes it.
  for (int i = 0; i < n; ++i) {
    double m = 0;
    for (const auto& t : p.trials) m += t[i] / 12.0;
    p.y[i] = m;
  }
  const PileNoise pn = pile_noise(obs, p);
  // The recorded pile: 201 points above 3 sigma, widened by a tenth of its width each side.
  CHECK(pn.pile_points == 241);
  CHECK(pn.scatter == Approx(sd).epsilon(0.1));
  CHECK(pn.correlation == Approx(rho).margin(0.05));
  CHECK(pn.decorrelation_points >= 4);
  CHECK(pn.decorrelation_points <= 6);
  CHECK(pn.effective_points == Approx(241.0 / pn.decorrelation_points));

  // sigma^2 = noise^2 + (1 + 1/R) s^2 with R the piles averaged; the chi-square weight makes the
  // 241 pile points count as the independent ones.
  obs.repeats = 3;
  apply_pile_noise(obs, pn);
  const double expected = std::sqrt(0.3e-3 * 0.3e-3 + (1.0 + 1.0 / 3.0) * pn.scatter * pn.scatter);
  CHECK(obs.sigma.front() == Approx(expected).epsilon(1e-12));
  CHECK(obs.effective_points == pn.effective_points);
  CHECK(obs.chi2_weight == Approx(pn.effective_points / 241.0));
  CHECK(independent_points(obs) == pn.effective_points);
  CHECK(obs.decorrelation == static_cast<int>(std::lround(pn.decorrelation_points)));
}

TEST_CASE("pile noise: needs two profiles; independent points default to every point", "[diagnose][repose]") {
  Observations obs = flat_pile(20);
  CHECK(independent_points(obs) == 20.0);
  Prediction p;
  p.y.assign(20, 0.0);
  p.trials.push_back(p.y);
  CHECK_THROWS_AS(pile_noise(obs, p), std::invalid_argument);
}

TEST_CASE("grid fit: on a smooth problem it lands where Ceres does, with a comparable error",
          "[diagnose][repose]") {
  // The drop-null sample: a pea's bounces, whose residual is smooth in the restitution. Ceres'
  // fit is the reference; the grid (0.5 .. 0.7 by 0.05) refined once by halving must land within
  // a quarter step of it, and its parabola's standard error agree within a factor of 2.
  const io::Experiment ex = io::read_experiment(std::filesystem::path(DEMCAL_SOURCE_DIR) / "samples" /
                                                "diagnosis" / "drop-null" / "experiment.xml");
  const Observations obs = make_observations(ex);
  SimFitProblem prob;
  prob.experiment = &ex;
  prob.observations = &obs;
  prob.deck = ex.deck;
  prob.parameters = base_parameters(ex);
  REQUIRE(prob.parameters.size() == 1);
  prob.jobs = 2;
  const SimFit ceres = fit_simulation(prob, {0.6});
  REQUIRE(ceres.ok);
  std::vector<std::vector<double>> grid;
  for (double e = 0.5; e < 0.7001; e += 0.05) grid.push_back({e});
  const SimFit g = fit_on_grid(prob, grid);
  REQUIRE(g.ok);
  CHECK(g.evaluated.size() == 5);
  const SimFit r = refine_grid_fit(prob, g);
  REQUIRE(r.ok);
  CHECK(r.evaluated.size() == 7);  // halfway to both neighbours
  CHECK(r.chi2 <= g.chi2);
  CHECK(r.values[0] == Approx(ceres.values[0]).margin(0.0125));
  // The grid's parabola spans 0.025 either side, where the chi-square is not quite quadratic.
  CHECK(r.std_errors[0] > 0.5 * ceres.std_errors[0]);
  CHECK(r.std_errors[0] < 2.0 * ceres.std_errors[0]);
  // Refitting on a subset only reads the points already simulated.
  std::vector<char> use(obs.y.size(), 0);
  for (std::size_t i = 0; i < use.size() / 2; ++i) use[i] = 1;
  const SimFit half = refit_on_subset(prob, r, use);
  REQUIRE(half.ok);
  CHECK(half.points == static_cast<int>(use.size() / 2));
  const bool simulated =
      std::any_of(r.evaluated.begin(), r.evaluated.end(), [&](const auto& e) { return e.first == half.values; });
  CHECK(simulated);
}
