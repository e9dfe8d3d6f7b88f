// The several-factor stages: the steepest-ascent path (the paper's Table 5 stepping), Box-Behnken
// and central composite designs with a response surface (Tables 6-8), and the optimum of a surface
// confirmed by simulation (Table 9).
#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>

#include <fmt/format.h>

#include "demcal/calib/param_path.hpp"
#include "stage_context.hpp"

namespace demcal::calib::campaign_run {

namespace {

/// Factor names A, B, C, ... as Design-Expert writes them; the unit label carries the path.
std::string letter(std::size_t j) { return std::string(1, static_cast<char>('A' + j)); }

double response_of(const CampaignStage& s, const Measurement& m, const io::LabMeasurement& lab) {
  if (m.repeats_ok == 0) return std::numeric_limits<double>::quiet_NaN();
  return s.response == Response::relative_error ? relative_error(m, lab) : display(m, m.value);
}

/// How far a response is from what the stage wants (smaller is better).
double badness(const CampaignStage& s, const DesignRun& r, const io::LabMeasurement& lab) {
  if (!r.ok) return std::numeric_limits<double>::infinity();
  return s.response == Response::relative_error ? r.response : std::abs(r.response - display(r.simulated, lab.value));
}

/// Simulate every row of `actual` (factor values, SI) on the stage's deck and measurement.
std::vector<DesignRun> simulate_runs(StageContext& c, const CampaignStage& s, const std::vector<std::string>& paths,
                                     const Eigen::MatrixXd& actual, const io::LabMeasurement& lab, int& simulations) {
  const io::Deck deck = c.stage_deck(s);
  std::vector<TestCase> cases;
  for (Eigen::Index i = 0; i < actual.rows(); ++i) {
    TestCase tc{deck, test_spec(lab)};
    // A replicated setting (a design's centre points) draws new seeds: pure error is the scatter
    // of independent runs. Distinct settings share seeds, so the surface sees no draw-to-draw noise.
    for (Eigen::Index p = 0; p < i; ++p)
      if ((actual.row(p) - actual.row(i)).cwiseAbs().maxCoeff() == 0.0) tc.seed_offset += static_cast<unsigned long>(s.repeats);
    for (std::size_t j = 0; j < paths.size(); ++j) set_parameter(tc.deck, paths[j], actual(i, static_cast<Eigen::Index>(j)));
    cases.push_back(std::move(tc));
  }
  std::vector<Measurement> ms = run_virtual_tests(cases, c.options(s));
  std::vector<DesignRun> runs;
  for (Eigen::Index i = 0; i < actual.rows(); ++i) {
    DesignRun r;
    r.actual = actual.row(i).transpose();
    r.simulated = std::move(ms[static_cast<std::size_t>(i)]);
    simulations += static_cast<int>(r.simulated.repeats.size());
    r.response = response_of(s, r.simulated, lab);
    r.ok = std::isfinite(r.response);
    runs.push_back(std::move(r));
  }
  return runs;
}

/// Design-Expert's warning, when the model F could come from the runs' scatter alone (p >= 0.05):
/// the surface then ranks settings on noise, and only its optimum's confirmation runs can tell.
std::optional<std::string> not_significant(const RsmFit& surface) {
  const double p = surface.anova.model.p;
  if (!(p >= 0.05)) return std::nullopt;
  return fmt::format("the model is not significant (p = {:.3g}: an F this large arises from the runs' scatter alone "
                     "{:.0f} % of the time), so its optimum is a guess",
                     p, 100 * p);
}

std::string unit_label(const io::Deck& deck, const std::string& path) {
  return fmt::format("{} [{}]", path, io::si_unit(parameter_dimension(deck, path)));
}

}  // namespace

void run_ascent_stage(StageContext& c, StageOutcome& out) {
  const CampaignStage& s = *out.stage;
  const io::LabMeasurement& lab = c.lab_of(s.measurements.at(0));
  const auto k = static_cast<Eigen::Index>(s.factors.size());
  std::vector<Factor> factors;
  std::vector<std::string> paths;
  Eigen::VectorXd start(k), step(k);
  for (Eigen::Index j = 0; j < k; ++j) {
    const StageFactor& f = s.factors[static_cast<std::size_t>(j)];
    start(j) = f.start->value;
    step(j) = f.step->value;
    const double end = start(j) + (s.steps - 1) * step(j);
    factors.push_back({letter(static_cast<std::size_t>(j)), std::min(start(j), end), std::max(start(j), end) + (step(j) == 0 ? 1 : 0),
                       unit_label(c.deck, f.path)});
    paths.push_back(f.path);
  }
  out.design = stepping_path(factors, start, step, s.steps);
  if (s.stop == AscentStop::all) {
    out.runs = simulate_runs(c, s, paths, out.design->actual, lab, out.simulations);
  } else {
    // One step at a time: stop after the first step that is worse than the one before it.
    for (int i = 0; i < s.steps; ++i) {
      const Eigen::MatrixXd row = out.design->actual.row(i);
      out.runs.push_back(simulate_runs(c, s, paths, row, lab, out.simulations).front());
      if (i > 0 && badness(s, out.runs[i], lab) > badness(s, out.runs[i - 1], lab)) break;
    }
  }
  std::size_t best = 0;
  for (std::size_t i = 1; i < out.runs.size(); ++i)
    if (badness(s, out.runs[i], lab) < badness(s, out.runs[best], lab)) best = i;
  if (!out.runs[best].ok) {
    out.message = "every step of the path failed (see the runs)";
    return;
  }
  out.best_run = static_cast<int>(best);
  for (std::size_t j = 0; j < paths.size(); ++j) set_result(c, out, paths[j], out.runs[best].actual(static_cast<Eigen::Index>(j)));
  out.ok = true;
  out.message = fmt::format("best step {} of {} ({} {:.4g} {}, relative error {:.3g} %)", best + 1, out.runs.size(),
                            out.runs[best].simulated.quantity, display(out.runs[best].simulated, out.runs[best].simulated.value),
                            out.runs[best].simulated.display_unit, 100 * relative_error(out.runs[best].simulated, lab));
}

void run_design_stage(StageContext& c, StageOutcome& out) {
  const CampaignStage& s = *out.stage;
  const io::LabMeasurement& lab = c.lab_of(s.measurements.at(0));
  std::vector<Factor> factors;
  std::vector<std::string> paths;
  for (std::size_t j = 0; j < s.factors.size(); ++j) {
    const StageFactor& f = s.factors[j];
    double lo = f.low ? f.low->value : 0.0, hi = f.high ? f.high->value : 0.0;
    if (!f.from_stage.empty()) {
      // The steps either side of the path's best step (the paper centred its design there).
      const StageOutcome* path = c.outcome(f.from_stage);
      if (!path || !path->ok || !path->best_run)
        throw std::runtime_error(fmt::format("factor {}: stage '{}' found no best step to centre on", f.path, f.from_stage));
      const CampaignStage& ps = *path->stage;
      const auto it = std::find_if(ps.factors.begin(), ps.factors.end(), [&](const StageFactor& g) { return g.path == f.path; });
      const auto pj = static_cast<Eigen::Index>(it - ps.factors.begin());
      const double centre = path->runs[static_cast<std::size_t>(*path->best_run)].actual(pj);
      // One step either side; halved until every point the design will run (the axial points of a
      // rotatable CCD lie alpha half-ranges out) is a value the parameter accepts.
      const bool rotatable = s.method == StageMethod::ccd && s.alpha == CcdAlpha::rotatable;
      const double reach = rotatable ? std::pow(std::pow(2.0, static_cast<double>(s.factors.size())), 0.25) : 1.0;
      double d = std::abs(it->step->value);
      const auto valid = [&](double v) {
        io::Deck probe = c.deck;
        try {
          set_parameter(probe, f.path, v);
          return true;
        } catch (const std::invalid_argument&) {
          return false;
        }
      };
      int halvings = 0;
      while (halvings < 40 && !(valid(centre - reach * d) && valid(centre + reach * d))) d /= 2, ++halvings;
      if (halvings == 40) throw std::runtime_error(fmt::format("factor {}: no valid range around {}", f.path, centre));
      lo = centre - d;
      hi = centre + d;
    }
    factors.push_back({letter(j), lo, hi, unit_label(c.deck, f.path)});
    paths.push_back(f.path);
  }
  DesignOptions o;
  o.kind = s.method == StageMethod::box_behnken ? DesignKind::box_behnken : DesignKind::central_composite;
  o.centre_points = s.centre_points;
  o.alpha_kind = s.alpha == CcdAlpha::face_centred ? DesignOptions::Alpha::face_centred : DesignOptions::Alpha::rotatable;
  o.inscribed = s.alpha == CcdAlpha::inscribed;
  o.seed = s.seed;
  out.design = make_design(factors, o);
  out.runs = simulate_runs(c, s, paths, out.design->actual, lab, out.simulations);

  std::vector<Eigen::Index> ok;
  for (std::size_t i = 0; i < out.runs.size(); ++i)
    if (out.runs[i].ok) ok.push_back(static_cast<Eigen::Index>(i));
  Eigen::MatrixXd x(static_cast<Eigen::Index>(ok.size()), out.design->actual.cols());
  Eigen::VectorXd y(static_cast<Eigen::Index>(ok.size()));
  for (Eigen::Index r = 0; r < static_cast<Eigen::Index>(ok.size()); ++r) {
    x.row(r) = out.design->actual.row(ok[static_cast<std::size_t>(r)]);
    y(r) = out.runs[static_cast<std::size_t>(ok[static_cast<std::size_t>(r)])].response;
  }
  RsmOptions ro;
  ro.order = s.model == SurfaceModel::linear                   ? RsmOptions::Order::linear
             : s.model == SurfaceModel::two_factor_interaction ? RsmOptions::Order::two_factor_interaction
                                                               : RsmOptions::Order::quadratic;
  const std::string response = s.response == Response::relative_error ? "relative error" : out.runs.front().simulated.quantity;
  try {
    out.surface = fit_rsm(factors, x, y, ro, response);
  } catch (const std::exception& e) {
    out.message = fmt::format("no response surface from {} of {} runs: {}", ok.size(), out.runs.size(), e.what());
    return;
  }
  out.ok = true;
  std::string names;
  for (std::size_t j = 0; j < paths.size(); ++j) names += fmt::format("{}{} = {}", j ? ", " : "", letter(j), paths[j]);
  out.message = fmt::format("{}; {} of {} runs fitted, R^2 {:.4f}, adj. R^2 {:.4f}, model p = {:.3g} ({})",
                            out.design->description, ok.size(), out.runs.size(), out.surface->r_squared,
                            out.surface->adjusted_r_squared, out.surface->anova.model.p, names);
  if (const auto note = not_significant(*out.surface)) out.message += "; " + *note;
}

void run_optimize_stage(StageContext& c, StageOutcome& out) {
  const CampaignStage& s = *out.stage;
  const StageOutcome* design = c.outcome(s.surface_stage);
  if (!design || !design->ok || !design->surface) {
    out.message = fmt::format("stage '{}' has no response surface to optimise", s.surface_stage);
    return;
  }
  const CampaignStage& ds = *design->stage;
  const MeasurementRef& ref = s.measurements.empty() ? ds.measurements.at(0) : s.measurements.at(0);
  const io::LabMeasurement& lab = c.lab_of(ref);
  ResponseGoal goal;
  goal.model = *design->surface;
  if (ds.response == Response::relative_error) {
    goal.goal = ResponseGoal::Goal::minimize;
    goal.lower = 0.0;  // a relative error of 0 is fully desirable
  } else {
    goal.goal = ResponseGoal::Goal::target;
    goal.target = display(design->runs.front().simulated, lab.value);
    goal.lower = std::min(goal.target, design->surface->y.minCoeff());
    goal.upper = std::max(goal.target, design->surface->y.maxCoeff());
  }
  SurfaceOptimizeOptions so;
  so.solutions = std::max(1, s.solutions);
  so.seed = s.seed;
  out.optimum = optimize_surface({goal}, so);
  std::vector<std::string> paths;
  for (const StageFactor& f : ds.factors) paths.push_back(f.path);
  Eigen::MatrixXd actual(static_cast<Eigen::Index>(out.optimum->solutions.size()), static_cast<Eigen::Index>(paths.size()));
  for (std::size_t i = 0; i < out.optimum->solutions.size(); ++i)
    actual.row(static_cast<Eigen::Index>(i)) = out.optimum->solutions[i].actual.transpose();
  // Confirm every candidate by simulation, with this stage's repeats; keep one by the stage's rule.
  CampaignStage confirm = ds;
  confirm.repeats = s.repeats;
  confirm.seed = s.seed;
  // On the deck the surface was fitted on (the design's <set> values), then the optimize stage's own.
  confirm.settings = ds.settings;
  confirm.settings.insert(confirm.settings.end(), s.settings.begin(), s.settings.end());
  out.confirmations = simulate_runs(c, confirm, paths, actual, lab, out.simulations);
  const std::optional<std::size_t> kept = choose_optimum_candidate(out.confirmations, lab.value, s.keep);
  if (!kept) {
    out.message = "every candidate's confirmation run failed";
    return;
  }
  const std::size_t best = *kept;
  out.best_run = static_cast<int>(best);
  for (std::size_t j = 0; j < paths.size(); ++j)
    set_result(c, out, paths[j], out.confirmations[best].actual(static_cast<Eigen::Index>(j)));
  ComparisonRow row;
  row.stage = s.name;
  row.ref = ref;
  row.lab = &lab;
  row.simulated = out.confirmations[best].simulated;
  row.relative_error = relative_error(row.simulated, lab);
  out.ok = true;
  const double u = display(row.simulated, row.simulated.half_width_95());
  const char* why = s.keep == OptimumKeep::closest            ? "the closest reading"
                    : agrees_with_lab(row.simulated, lab.value) ? "the surface's best candidate whose reading agrees with the lab"
                                                                : "no reading agrees with the lab: the closest";
  const std::string spread = row.simulated.repeats_ok > 1 ? fmt::format(" +- {:.2g} {} (95 %)", u, row.simulated.display_unit)
                                                         : fmt::format(" {} (one repeat: no spread)", row.simulated.display_unit);
  out.message = fmt::format("candidate {} of {} kept ({}): simulated {:.4g}{} against the lab's {:.4g} (relative error {:.3g} %)",
                            best + 1, out.confirmations.size(), why, display(row.simulated, row.simulated.value), spread,
                            display(row.simulated, lab.value), 100 * row.relative_error);
  if (const auto note = not_significant(*design->surface))
    out.message += fmt::format("; stage '{}': {}", s.surface_stage, *note);
  out.comparisons.push_back(std::move(row));
}

}  // namespace demcal::calib::campaign_run

namespace demcal::calib {

bool agrees_with_lab(const Measurement& m, double lab) {
  return m.repeats_ok > 0 && std::abs(m.value - lab) <= m.half_width_95();
}

std::optional<std::size_t> choose_optimum_candidate(const std::vector<DesignRun>& confirmations, double lab,
                                                    OptimumKeep rule) {
  std::optional<std::size_t> closest;
  const auto miss = [&](std::size_t i) { return std::abs(confirmations[i].simulated.value - lab); };
  for (std::size_t i = 0; i < confirmations.size(); ++i) {
    const DesignRun& r = confirmations[i];
    if (!r.ok || r.simulated.repeats_ok == 0) continue;
    // In rank order, so the first that agrees is the surface's best that does.
    if (rule == OptimumKeep::consistent && agrees_with_lab(r.simulated, lab)) return i;
    if (!closest || miss(i) < miss(*closest)) closest = i;
  }
  return closest;
}

}  // namespace demcal::calib
