// The diagnosis' steps (diagnose.hpp): base fit, locate, name (every applicable effect refitted),
// choose, held-out check, the deck with the effect.
#include "demcal/calib/diagnose.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <optional>
#include <stdexcept>

#include <boost/math/distributions/chi_squared.hpp>
#include <boost/math/distributions/fisher_f.hpp>
#include <fmt/format.h>

#include "demcal/calib/param_path.hpp"
#include "demcal/calib/virtual_test.hpp"
#include "diagnose/catalogue.hpp"
#include "diagnose/grid_fit.hpp"
#include "diagnose/locate.hpp"
#include "diagnose/observations.hpp"
#include "diagnose/pile_noise.hpp"
#include "diagnose/sim_fit.hpp"

namespace demcal::calib {

using namespace diagnose_detail;

namespace {

/// RMS of (sim - observed) over the points in use, in the report's unit (the recording's display
/// unit, or a fraction of the value for a relative noise).
double rms_of(const Observations& o, const std::vector<double>& sim, const std::vector<char>& use, bool invert = false) {
  double s = 0;
  int n = 0;
  for (std::size_t i = 0; i < o.y.size(); ++i) {
    const bool in = use.empty() || (use[i] != 0) != invert;
    if (!in) continue;
    double d = sim[i] - o.y[i];
    d = o.relative_noise ? d / std::max(std::abs(o.y[i]), 1e-12) : d * o.y_factor;
    s += d * d;
    ++n;
  }
  return n ? std::sqrt(s / n) : 0.0;
}

std::vector<double> standardised(const Observations& o, const std::vector<double>& sim) {
  std::vector<double> z;
  for (std::size_t i = 0; i < o.y.size(); ++i) z.push_back((sim[i] - o.y[i]) / o.sigma[i]);
  return z;
}

std::vector<FittedParameter> fitted(const std::vector<FreeParameter>& ps, const SimFit& f) {
  std::vector<FittedParameter> out;
  for (std::size_t j = 0; j < ps.size(); ++j) out.push_back({ps[j].path, f.values[j], f.std_errors[j], ps[j].unit});
  return out;
}

double clamp_into(const FreeParameter& p, double v) { return std::clamp(v, p.lower, p.upper); }

/// The held-out mask: the first fraction of a time series' frames, or every other distinct
/// condition (drop height) of a drop-series; empty when there are too few points either side.
std::vector<char> held_out_mask(const Observations& o, double fraction, std::string& what) {
  const std::size_t n = o.y.size();
  std::vector<char> use(n, 0);
  if (o.kind == "drop-series") {
    std::vector<double> heights = o.x;
    std::sort(heights.begin(), heights.end());
    heights.erase(std::unique(heights.begin(), heights.end()), heights.end());
    if (heights.size() < 4) return {};
    for (std::size_t i = 0; i < n; ++i) {
      const auto k = std::lower_bound(heights.begin(), heights.end(), o.x[i]) - heights.begin();
      use[i] = k % 2 == 0;
    }
    what = "fitted on every other drop height, predicting the others";
  } else {
    const std::size_t m = static_cast<std::size_t>(std::floor(fraction * static_cast<double>(n)));
    if (m < 5 || n - m < 5) return {};
    for (std::size_t i = 0; i < m; ++i) use[i] = 1;
    what = fmt::format("fitted on {} <= {:.4g} {} ({} of {} points), predicting the rest", o.x_name,
                       o.x[m - 1] * o.x_factor, o.x_unit, m, n);
  }
  return use;
}

/// Base values read off the recording where the kind allows it, as a second start for the
/// candidates' fits: a sliding recording's onset angle gives the static friction directly
/// (mu_s = tan of the board angle when the piece has moved 1 mm), which a base fit that compromised
/// between onset and slide does not.
std::optional<std::vector<double>> recording_start(const io::Experiment& ex, const Observations& obs,
                                                   const std::vector<FreeParameter>& base) {
  if (ex.kind != "sliding" || base.size() != 1) return std::nullopt;
  const Rig& rig = *find_rig("sliding");
  TestSpec spec;
  spec.kind = "sliding";
  spec.setup = ex.setup;
  const double start_angle = setup_value(rig, spec, "start_angle"), rate = setup_value(rig, spec, "tilt_rate"),
               threshold = setup_value(rig, spec, "slide_threshold");
  for (std::size_t i = 1; i < obs.y.size(); ++i)
    if (obs.y[i] > threshold) {
      const double w = (threshold - obs.y[i - 1]) / (obs.y[i] - obs.y[i - 1]);
      const double t = obs.x[i - 1] + std::clamp(w, 0.0, 1.0) * (obs.x[i] - obs.x[i - 1]);
      const double mu = std::tan(start_angle + rate * t);
      if (!(mu > base[0].lower && mu < base[0].upper)) return std::nullopt;
      return std::vector<double>{mu};
    }
  return std::nullopt;
}

/// The real noise over the stated one, from successive differences of the standardised residuals
/// in x order: var(z_i - z_(i-1)) = 2 for white noise of the stated sigma, while a smooth
/// systematic deviation (what the diagnosis looks for) nearly cancels in the differences. At least 1.
double noise_scale(const Observations& o, const std::vector<double>& z) {
  std::vector<std::size_t> order(z.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](auto a, auto b) { return o.x[a] < o.x[b]; });
  double s = 0;
  for (std::size_t k = 1; k < order.size(); ++k) {
    const double d = z[order[k]] - z[order[k - 1]];
    s += d * d;
  }
  return order.size() > 2 ? std::max(1.0, std::sqrt(s / (2.0 * static_cast<double>(order.size() - 1)))) : 1.0;
}

/// Every combination of the parameters' probe values (a grid: a few values per parameter).
std::vector<std::vector<double>> probe_grid(const std::vector<FreeParameter>& ps) {
  std::vector<std::vector<double>> grid{{}};
  for (const auto& p : ps) {
    std::vector<std::vector<double>> next;
    for (const auto& g : grid)
      for (double v : p.probes) {
        next.push_back(g);
        next.back().push_back(v);
      }
    grid = std::move(next);
  }
  return grid;
}

}  // namespace

std::vector<std::string> diagnosis_effects() { return effect_names(); }

Diagnosis diagnose(const io::Experiment& ex, const DiagnoseOptions& opt) {
  const auto t0 = std::chrono::steady_clock::now();
  Diagnosis d;
  d.experiment = ex.name.empty() ? ex.file.string() : ex.name;
  d.kind = ex.kind;
  Observations obs = make_observations(ex);
  const std::size_t n = obs.y.size();
  // A pile is chaotic: no two simulated piles, nor a pile and the recorded one, agree grain by
  // grain, so its fits run on grids over the mean of several piles (pile_noise.hpp).
  const bool chaotic = ex.kind == "repose";
  if (chaotic) obs.repeats = std::max(2, opt.pile_repeats);
  d.unit = obs.relative_noise ? "fraction" : obs.y_unit;
  d.noise = obs.relative_noise ? ex.noise.value : ex.noise.value * obs.y_factor;

  std::atomic<int> sims{0};
  std::string step;
  auto report = [&] {
    if (opt.progress)
      opt.progress({step, sims.load(), std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count()});
  };
  SimFitProblem base;
  base.experiment = &ex;
  base.observations = &obs;
  base.deck = ex.deck;
  base.parameters = base_parameters(ex);
  base.seed = opt.seed;
  base.jobs = opt.jobs;
  base.max_iterations = opt.max_iterations;
  base.simulations = &sims;
  base.after_batch = report;

  // 1. Base fit, from the deck's values.
  step = "base fit";
  report();
  std::vector<double> start;
  for (const auto& p : base.parameters) start.push_back(clamp_into(p, get_parameter(ex.deck, p.path)));
  SimFit bf;
  if (chaotic) {
    std::vector<std::string> failures;
    const std::vector<Prediction> at_start = simulate_batch(base, {start}, &failures);
    if (at_start.front().y.empty())
      throw std::runtime_error(fmt::format("{}: the piles at the deck's values failed: {}", ex.file.string(), failures.front()));
    const PileNoise pn = pile_noise(obs, at_start.front());
    apply_pile_noise(obs, pn);
    d.pile_scatter = pn.scatter * obs.y_factor;
    d.independent_points = obs.effective_points;
    std::vector<std::vector<double>> grid{start};
    for (const auto& g : probe_grid(base.parameters)) grid.push_back(g);
    bf = refine_grid_fit(base, fit_on_grid(base, grid, &at_start.front()));
  } else {
    bf = fit_simulation(base, start);
  }
  if (!bf.ok) throw std::runtime_error(fmt::format("{}: the base model could not be fitted: {}", ex.file.string(), bf.failure));
  const int kb = static_cast<int>(base.parameters.size());
  // The tests count independent points, and a chi-square of that many (observations.hpp).
  const double n_ind = independent_points(obs), w = obs.chi2_weight;
  d.parameters_base = fitted(base.parameters, bf);
  d.chi2_base = bf.chi2;
  d.rms_base = rms_of(obs, bf.prediction.y, {});
  d.aic_base = w * bf.chi2 + 2.0 * kb;
  const double dof_base = std::max(1.0, n_ind - kb);
  d.noise_p_value = boost::math::cdf(boost::math::complement(boost::math::chi_squared(dof_base), w * bf.chi2));

  // 2. Locate.
  const std::vector<double> zb = standardised(obs, bf.prediction.y);
  d.located = locate(obs, bf.prediction.phases, zb, opt.alpha, noise_scale(obs, zb));

  // 3. Name: refit each applicable effect with the base parameters, from its best probe.
  const double base_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const bool cheap = base_seconds < 0.02 * std::max(1, sims.load());  // under 20 ms a simulation
  const std::vector<Effect> effects = applicable_effects(ex, opt.effects);
  std::vector<SimFit> fits(effects.size());
  std::vector<SimFitProblem> problems;
  for (std::size_t e = 0; e < effects.size(); ++e) {
    step = "candidate " + effects[e].name;
    report();
    SimFitProblem cp = base;
    cp.deck = bf.deck;
    for (const auto& [path, value] : effects[e].settings) set_parameter(cp.deck, path, value);
    cp.parameters = base.parameters;
    for (const auto& p : effects[e].parameters) cp.parameters.push_back(p);
    // Starts: the effect's probe values, each with the base fit's values and with the base values
    // read off the recording directly where the kind allows it; the best by chi-square is refined.
    std::vector<std::vector<double>> base_starts{bf.values};
    if (start != bf.values && !chaotic) base_starts.push_back(start);  // the deck's own (calibrated) values
    if (auto alt = recording_start(ex, obs, base.parameters)) base_starts.push_back(*alt);
    const std::vector<std::vector<double>> effect_grid = probe_grid(effects[e].parameters);
    std::vector<std::vector<double>> probes;
    for (const auto& b : base_starts)
      for (const auto& g : effect_grid) {
        std::vector<double> v = b;
        v.insert(v.end(), g.begin(), g.end());
        probes.push_back(v);
      }
    CandidateResult cr;
    cr.effect = effects[e].name;
    if (chaotic) {
      fits[e] = fit_on_grid(cp, probes);
      if (fits[e].ok) {
        for (std::size_t j = 0; j < base.parameters.size(); ++j) fits[e].std_errors[j] = bf.std_errors[j];
      } else {
        cr.failure = fits[e].failure;
      }
    } else {
      std::vector<std::string> failures;
      const std::vector<Prediction> pp = simulate_batch(cp, probes, &failures);
      std::vector<std::pair<double, std::size_t>> ranked;
      for (std::size_t k = 0; k < pp.size(); ++k)
        if (!pp[k].y.empty()) ranked.push_back({chi_square(obs, pp[k], {}), k});
      std::sort(ranked.begin(), ranked.end());
      if (ranked.empty()) {
        cr.failure = "every probe value failed: " + failures.front();
      } else {
        // The landscape of an effect can be rugged (several parameters, a threshold like a
        // capture): refine the best three probes where simulations are cheap, else the best one.
        const std::size_t starts = std::min<std::size_t>(ranked.size(), cheap ? 3 : 1);
        for (std::size_t r = 0; r < starts; ++r) {
          SimFit f = fit_simulation(cp, probes[ranked[r].second]);
          if (f.ok && (!fits[e].ok || f.chi2 < fits[e].chi2)) fits[e] = std::move(f);
          else if (!f.ok && !fits[e].ok) fits[e].failure = f.failure;
        }
        if (!fits[e].ok) cr.failure = fits[e].failure;
      }
    }
    problems.push_back(cp);
    d.candidates.push_back(std::move(cr));
  }
  // A grid fit refines only the strongest candidate (by chi-square): each refinement costs
  // simulations of several piles, and the weaker ones would not be named anyway.
  if (chaotic) {
    int strongest = -1;
    for (std::size_t e = 0; e < fits.size(); ++e)
      if (fits[e].ok && (strongest < 0 || fits[e].chi2 < fits[strongest].chi2)) strongest = static_cast<int>(e);
    if (strongest >= 0) {
      step = "refining " + effects[strongest].name;
      report();
      const std::vector<double> base_se(bf.std_errors);
      fits[strongest] = refine_grid_fit(problems[strongest], std::move(fits[strongest]));
      // Along the base parameters the candidate's grid has one value; the base fit's errors stand.
      for (std::size_t j = 0; j < base_se.size(); ++j)
        if (fits[strongest].std_errors[j] == 0.0) fits[strongest].std_errors[j] = base_se[j];
    }
  }
  for (std::size_t e = 0; e < effects.size(); ++e) {
    CandidateResult& cr = d.candidates[e];
    const SimFitProblem& cp = problems[e];
    if (cr.failure.empty()) {
      const SimFit& f = fits[e];
      const int k = static_cast<int>(effects[e].parameters.size());
      const double dof = n_ind - kb - k;
      const double gain = std::max(0.0, bf.chi2 - f.chi2);
      if (dof >= 1 && f.chi2 > 0) {
        cr.statistic = (gain / k) / (f.chi2 / dof);  // w cancels
        cr.p_value = boost::math::cdf(boost::math::complement(boost::math::fisher_f(k, dof), cr.statistic));
      } else if (gain > 0) {
        cr.statistic = std::numeric_limits<double>::infinity();
        cr.p_value = 0.0;
      }
      cr.rms = rms_of(obs, f.prediction.y, {});
      cr.aic = w * f.chi2 + 2.0 * (kb + k);
      cr.parameters = fitted(cp.parameters, f);
    } else {
      cr.rms = d.rms_base;
      cr.aic = d.aic_base;
    }
  }
  const double level = opt.alpha / std::max<std::size_t>(1, effects.size());
  int chosen = -1;
  for (std::size_t e = 0; e < d.candidates.size(); ++e) {
    CandidateResult& c = d.candidates[e];
    c.significant = c.failure.empty() && c.p_value < level;
    const bool worth = c.significant && c.rms <= opt.max_rms_ratio * d.rms_base;
    // Among the effects that pass, the best model by AIC: it weighs the fit against the
    // parameters spent, where F alone favours the effect with fewer parameters.
    if (worth && (chosen < 0 || c.aic < d.candidates[chosen].aic)) chosen = static_cast<int>(e);
  }

  // 4-5. The verdict, the chosen effect's figures, the held-out check.
  d.rms_extended = d.rms_base;
  d.aic_extended = d.aic_base;
  d.parameters_extended = d.parameters_base;
  d.deck = bf.deck;
  std::vector<double> ext_y = bf.prediction.y;
  if (chosen >= 0) {
    const CandidateResult& c = d.candidates[chosen];
    d.verdict = "missing-physics";
    d.effect = c.effect;
    d.rms_extended = c.rms;
    d.aic_extended = c.aic;
    d.lr_statistic = c.statistic;
    d.lr_p_value = c.p_value;
    d.parameters_extended = c.parameters;
    d.deck = fits[chosen].deck;
    ext_y = fits[chosen].prediction.y;

    step = "held-out check";
    report();
    std::string what;
    const std::vector<char> use = held_out_mask(obs, opt.held_out_fraction, what);
    if (!use.empty()) {
      SimFitProblem hb = base;
      hb.use = use;
      SimFitProblem he = base;
      he.deck = bf.deck;
      he.parameters = problems[chosen].parameters;
      he.use = use;
      // Both start at their full fit, a few steps from the part's optimum: 10 iterations are
      // plenty (the check reports a prediction, not a parameter).
      hb.max_iterations = he.max_iterations = std::min(opt.max_iterations, 10);
      // A grid fit refits on the part from the points it simulated; Ceres fits again.
      const SimFit hbf = chaotic ? refit_on_subset(hb, bf, use) : fit_simulation(hb, bf.values);
      const SimFit hef = chaotic ? refit_on_subset(he, fits[chosen], use) : fit_simulation(he, fits[chosen].values);
      if (hbf.ok && hef.ok) {
        d.held_out.done = true;
        d.held_out.what = what;
        d.held_out.fit_points = static_cast<int>(std::count(use.begin(), use.end(), 1));
        d.held_out.predicted_points = static_cast<int>(n) - d.held_out.fit_points;
        d.held_out.rms_base = rms_of(obs, hbf.prediction.y, use, true);
        d.held_out.rms_extended = rms_of(obs, hef.prediction.y, use, true);
      } else {
        d.held_out.what = "not done: " + (hbf.ok ? hef.failure : hbf.failure);
      }
    }
  } else {
    const double z_rms = std::sqrt(w * bf.chi2 / n_ind);
    // A residual larger than the stated noise but without structure (no located window: every
    // phase passes the mean and runs tests) is noise that was understated, not missing physics.
    const bool noise_like = d.noise_p_value >= opt.alpha || z_rms <= opt.noise_tolerance || d.located.empty();
    d.verdict = noise_like ? "consistent" : "missing-physics";
    d.effect = d.verdict == "consistent" ? "none" : "unknown";
  }
  // Ranked: the named effect first, then by p-value (then F, for p-values that underflow to 0).
  const std::string named = d.effect;
  std::stable_sort(d.candidates.begin(), d.candidates.end(), [&](const CandidateResult& a, const CandidateResult& b) {
    if ((a.effect == named) != (b.effect == named)) return a.effect == named;
    if (a.p_value != b.p_value) return a.p_value < b.p_value;
    return a.statistic > b.statistic;
  });

  // The series for the report, in display units.
  DiagnosisSeries& s = d.series;
  s.x_name = obs.x_name;
  s.x_unit = obs.x_unit;
  s.y_name = obs.y_name;
  s.y_unit = obs.y_unit;
  for (std::size_t i = 0; i < n; ++i) {
    s.x.push_back(obs.x[i] * obs.x_factor);
    s.observed.push_back(obs.y[i] * obs.y_factor);
    s.base.push_back(bf.prediction.y[i] * obs.y_factor);
    s.extended.push_back(ext_y[i] * obs.y_factor);
  }
  s.z_base = zb;
  s.z_extended = standardised(obs, ext_y);
  d.deck.name = ex.deck.name.empty() ? "diagnosed" : ex.deck.name + " (diagnosed)";
  d.simulations = sims.load();
  d.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  step = "done";
  report();
  return d;
}

}  // namespace demcal::calib
