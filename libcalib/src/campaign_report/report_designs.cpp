// Report sections of the multi-factor methods: the steepest-ascent path (the paper's Table 5), a
// design with its runs, ANOVA, fit statistics, equations, predicted vs actual and contour plots
// (Tables 6-8), and the optimum candidates with their confirmation runs (Table 9).
#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/core.h>

#include "campaign_report/report_internal.hpp"

namespace demcal::calib::report_detail {
namespace {

/// How a stage's response reads: a relative error is a percentage, a value keeps its unit.
struct ResponseView {
  bool relative = true;
  io::Dimension dimension = io::Dimension::angle;
  double scale() const { return relative ? 100.0 : 1.0; }
  std::string label() const { return relative ? "relative error [%]" : "reading [" + display_unit(dimension) + "]"; }
  std::string text(double v) const { return relative ? percent(v) : num(v) + " " + display_unit(dimension); }
};

ResponseView response_view(const CampaignStage* stage) {
  ResponseView v;
  if (!stage) return v;
  v.relative = stage->response == Response::relative_error;
  if (!stage->measurements.empty()) v.dimension = reading_dimension(stage->measurements.front().kind);
  return v;
}

/// "name [unit]" of a factor: the SI unit of the parameter it is, else the factor's own label.
std::string factor_header(const CampaignResult& r, const Factor& f) {
  std::string unit(io::si_unit(parameter_dimension_or_none(r.initial_deck, f.name)));
  if (unit.empty()) unit = f.unit;
  return f.name + (unit.empty() ? "" : " [" + unit + "]");
}

std::string significance(double p) {
  if (std::isnan(p)) return "";
  return p < 0.05 ? "significant" : "not significant";
}

std::vector<std::string> anova_row(const AnovaRow& a, const std::string& source, bool marked) {
  return {source, num(a.sum_of_squares), std::to_string(a.df), num(a.mean_square), std::isnan(a.f) ? "" : num(a.f),
          p_value(a.p), marked ? significance(a.p) : ""};
}

std::string anova_html(const RsmFit& fit) {
  Table t;
  t.caption = "ANOVA for the response surface (partial sums of squares)";
  t.header = {"Source", "Sum of Squares", "df", "Mean Square", "F-value", "p-value", ""};
  t.numeric = {1, 2, 3, 4, 5};
  const AnovaTable& a = fit.anova;
  t.rows.push_back(anova_row(a.model, "Model", true));
  for (const AnovaRow& row : a.terms) t.rows.push_back(anova_row(row, row.source, true));
  t.rows.push_back(anova_row(a.residual, "Residual", false));
  if (a.has_lack_of_fit) {
    t.rows.push_back(anova_row(a.lack_of_fit, "Lack of Fit", true));
    t.rows.push_back(anova_row(a.pure_error, "Pure Error", false));
  }
  t.rows.push_back(anova_row(a.total, "Cor Total", false));
  std::string o = t.html();
  o += facts({{"Std. Dev.", num(fit.std_dev)},
              {"Mean", num(fit.mean)},
              {"C.V. %", num(fit.cv_percent)},
              {"PRESS", num(fit.press)},
              {"R^2", num(fit.r_squared)},
              {"Adjusted R^2", num(fit.adjusted_r_squared)},
              {"Predicted R^2", num(fit.predicted_r_squared)},
              {"Adeq Precision", num(fit.adequate_precision)}});
  Table c;
  const int level = static_cast<int>(std::lround(fit.confidence * 100));
  c.caption = "Coefficients in coded units";
  c.header = {"Term", "Estimate", "Std Error", fmt::format("{} % low", level), fmt::format("{} % high", level), "VIF"};
  c.numeric = {1, 2, 3, 4, 5};
  std::vector<std::string> names;
  for (const Factor& f : fit.factors) names.push_back(f.name);
  for (std::size_t k = 0; k < fit.terms.size(); ++k) {
    const auto i = static_cast<Eigen::Index>(k);
    c.rows.push_back({fit.terms[k].name(names), num(fit.coefficients[i]), num(fit.std_errors[i]),
                      num(fit.confidence_intervals[k].first), num(fit.confidence_intervals[k].second), num(fit.vif[i])});
  }
  o += c.html();
  if (!fit.eliminated.empty()) {
    std::string e;
    for (const auto& s : fit.eliminated) e += (e.empty() ? "" : "; ") + s;
    o += "<p>Eliminated (backward, by p-value): " + escape(e) + "</p>\n";
  }
  o += "<p>Equation in coded factors:</p>\n<p class=\"equation\">" + escape(fit.equation_coded()) + "</p>\n";
  o += "<p>Equation in actual factors:</p>\n<p class=\"equation\">" + escape(fit.equation_actual()) + "</p>\n";
  return o;
}

std::string predicted_vs_actual(const RsmFit& fit, const ResponseView& v) {
  Plot p;
  p.title = "Predicted vs actual: " + fit.response;
  p.x_label = "actual " + v.label();
  p.y_label = "predicted " + v.label();
  std::vector<double> a, f;
  for (Eigen::Index i = 0; i < fit.y.size(); ++i) {
    a.push_back(fit.y[i] * v.scale());
    f.push_back(fit.fitted[i] * v.scale());
  }
  if (a.empty()) return "";
  const double lo = std::min(*std::min_element(a.begin(), a.end()), *std::min_element(f.begin(), f.end()));
  const double hi = std::max(*std::max_element(a.begin(), a.end()), *std::max_element(f.begin(), f.end()));
  p.add_line("predicted = actual", {lo, hi}, {lo, hi}).dashed = true;
  p.add_scatter("runs", a, f);
  return figure(p.svg(), "Predicted against actual response of every run; points on the diagonal are fitted exactly.");
}

/// Contour plots of every factor pair, the other factors held at `slice` (coded).
std::string contours(const CampaignResult& r, const RsmFit& fit, const Design& d, const Eigen::VectorXd& slice,
                     const std::optional<Eigen::VectorXd>& optimum, const ResponseView& v, const std::string& held) {
  const auto k = static_cast<Eigen::Index>(fit.factors.size());
  const double reach = std::max(1.0, d.coded.size() ? d.coded.cwiseAbs().maxCoeff() : 1.0);
  const int n = 41;
  std::string o;
  for (Eigen::Index a = 0; a < k; ++a) {
    for (Eigen::Index b = a + 1; b < k; ++b) {
      const Factor& fa = fit.factors[static_cast<std::size_t>(a)];
      const Factor& fb = fit.factors[static_cast<std::size_t>(b)];
      ContourPlot c;
      c.title = fit.response;  // the factor names are long paths: they go on the axes only
      c.x_label = factor_header(r, fa);
      c.y_label = factor_header(r, fb);
      c.z_label = v.label();
      c.z.resize(n, n);
      for (int i = 0; i < n; ++i) {
        const double t = -reach + 2.0 * reach * i / (n - 1);
        c.x.push_back(fa.to_actual(t));
        c.y.push_back(fb.to_actual(t));
      }
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
          Eigen::VectorXd p = slice;
          p[a] = fa.to_coded(c.x[static_cast<std::size_t>(i)]);
          p[b] = fb.to_coded(c.y[static_cast<std::size_t>(j)]);
          c.z(i, j) = fit.predict_coded(p) * v.scale();
        }
      // Design runs that lie in the plotted slice; when none does (a slice through an optimum
      // between the levels), every run projected onto the plane, so the reader sees the coverage.
      for (Eigen::Index run = 0; run < d.coded.rows(); ++run) {
        bool in_slice = true;
        for (Eigen::Index m = 0; m < k && m < d.coded.cols(); ++m)
          if (m != a && m != b && std::abs(d.coded(run, m) - slice[m]) > 1e-6) in_slice = false;
        if (in_slice) c.points.push_back({d.actual(run, a), d.actual(run, b)});
      }
      const bool projected = c.points.empty();
      if (projected)
        for (Eigen::Index run = 0; run < d.actual.rows(); ++run) c.points.push_back({d.actual(run, a), d.actual(run, b)});
      c.points_label = "design runs";  // the caption says whether they are projected
      if (optimum) c.marker = std::array<double, 2>{fa.to_actual((*optimum)[a]), fb.to_actual((*optimum)[b])};
      o += figure(c.svg(), "Response surface over " + fa.name + " and " + fb.name + ", " + held + "; circles: " +
                               (projected ? "every design run projected onto this plane" : "design runs in this slice") +
                               (optimum ? ", cross: the kept optimum." : "."));
    }
  }
  return o;
}

/// The optimize stage that optimised the surface of stage `name`, with a candidate, or nullptr.
const StageOutcome* optimizer_of(const CampaignResult& r, const std::string& name) {
  for (const StageOutcome& s : r.stages)
    if (s.stage && s.stage->method == StageMethod::optimize && s.stage->surface_stage == name && s.optimum &&
        !s.optimum->solutions.empty())
      return &s;
  return nullptr;
}

}  // namespace

std::string steepest_ascent_html(const CampaignResult& r, const StageOutcome& stage) {
  if (!stage.design) return "<p class=\"message\">No path was run.</p>\n";
  const ResponseView v = response_view(stage.stage);
  Table t;
  t.caption = "Steepest-ascent path (best step highlighted)";
  t.header = {"step"};
  for (const Factor& f : stage.design->factors) t.header.push_back(factor_header(r, f));
  t.header.push_back("simulated reading");
  t.header.push_back(v.relative ? "relative error" : "response");
  for (std::size_t c = 0; c <= stage.design->factors.size(); ++c) t.numeric.push_back(static_cast<int>(c));
  t.numeric.push_back(static_cast<int>(stage.design->factors.size()) + 2);
  for (std::size_t i = 0; i < stage.runs.size(); ++i) {
    const DesignRun& run = stage.runs[i];
    std::vector<std::string> row{std::to_string(i + 1)};
    for (Eigen::Index j = 0; j < run.actual.size(); ++j) row.push_back(num(run.actual[j]));
    row.push_back(measurement_text(run.simulated));
    row.push_back(run.ok ? v.text(run.response) : "failed");
    t.rows.push_back(row);
    if (stage.best_run && *stage.best_run == static_cast<int>(i)) t.highlighted.push_back(static_cast<int>(i));
    if (!run.ok) t.failed.push_back(static_cast<int>(i));
  }
  std::string o = t.html();
  if (stage.best_run) o += "<p>Best step: " + std::to_string(*stage.best_run + 1) + ".</p>\n";
  return o;
}

std::string design_html(const CampaignResult& r, const StageOutcome& stage) {
  if (!stage.design) return "<p class=\"message\">No design was run.</p>\n";
  const Design& d = *stage.design;
  const ResponseView v = response_view(stage.stage);
  std::string o = "<p>" + escape(d.description) + "</p>\n";
  Table lv;
  lv.caption = "Factor levels";
  lv.header = {"factor", "-1", "0", "+1"};
  if (d.alpha != 1.0) lv.header = {"factor", "-alpha", "-1", "0", "+1", "+alpha"};
  // Coded columns go by letter (A, B, ...), as Design-Expert names them: the paths are long.
  const auto letter = [](std::size_t j) {
    return j < 26 ? std::string(1, static_cast<char>('A' + j)) : "F" + std::to_string(j + 1);
  };
  for (std::size_t j = 0; j < d.factors.size(); ++j) {
    const Factor& f = d.factors[j];
    std::vector<std::string> row{letter(j) + " = " + factor_header(r, f)};
    if (d.alpha != 1.0) row.push_back(num(f.to_actual(-d.alpha)));
    for (double c : {-1.0, 0.0, 1.0}) row.push_back(num(f.to_actual(c)));
    if (d.alpha != 1.0) row.push_back(num(f.to_actual(d.alpha)));
    lv.rows.push_back(row);
  }
  o += lv.html();
  Table t;
  t.caption = "Design and responses (run order)";
  t.header = {"run", "std", "type"};
  for (std::size_t j = 0; j < d.factors.size(); ++j) t.header.push_back(letter(j) + " coded");
  for (const Factor& f : d.factors) t.header.push_back(factor_header(r, f));
  t.header.push_back("simulated reading");
  t.header.push_back(v.relative ? "relative error" : "response");
  for (std::size_t c = 0; c < t.header.size(); ++c)
    if (c != 2 && c + 2 != t.header.size()) t.numeric.push_back(static_cast<int>(c));
  for (int i = 0; i < d.runs(); ++i) {
    std::vector<std::string> row{std::to_string(i + 1),
                                 i < static_cast<int>(d.standard_order.size()) ? std::to_string(d.standard_order[i]) : "",
                                 i < static_cast<int>(d.point_type.size()) ? d.point_type[i] : ""};
    for (Eigen::Index j = 0; j < d.coded.cols(); ++j) row.push_back(num(d.coded(i, j)));
    for (Eigen::Index j = 0; j < d.actual.cols(); ++j) row.push_back(num(d.actual(i, j)));
    const DesignRun* run = i < static_cast<int>(stage.runs.size()) ? &stage.runs[static_cast<std::size_t>(i)] : nullptr;
    row.push_back(run ? measurement_text(run->simulated) : "not run");
    row.push_back(run && run->ok ? v.text(run->response) : "failed");
    if (!run || !run->ok) t.failed.push_back(i);
    t.rows.push_back(row);
  }
  o += t.html();
  if (!stage.surface || stage.surface->n == 0)
    return o + "<p class=\"message\">No response surface: " +
           escape(stage.surface ? stage.surface->message : std::string("the runs were not fitted")) + "</p>\n";
  const RsmFit& fit = *stage.surface;
  o += "<h3>Analysis of variance</h3>\n" + anova_html(fit);
  o += "<h3>Predicted vs actual</h3>\n" + predicted_vs_actual(fit, v);
  if (fit.factors.size() >= 2) {
    Eigen::VectorXd slice = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(fit.factors.size()));
    std::optional<Eigen::VectorXd> opt;
    std::string held = "other factors at their centre";
    if (const StageOutcome* o2 = stage.stage ? optimizer_of(r, stage.stage->name) : nullptr) {
      const int kept = kept_candidate(r, *o2).value_or(0);
      opt = o2->optimum->solutions[static_cast<std::size_t>(kept)].coded;
      if (opt->size() == slice.size()) {
        slice = *opt;
        held = "other factors at the optimum of stage " + o2->stage->name;
      } else {
        opt.reset();
      }
    }
    o += "<h3>Response surface contours</h3>\n" + contours(r, fit, d, slice, opt, v, held);
  }
  return o;
}

std::string optimize_html(const CampaignResult& r, const StageOutcome& stage) {
  if (!stage.optimum) return "<p class=\"message\">No optimum was found.</p>\n";
  const SurfaceOptimum& opt = *stage.optimum;
  const StageOutcome* surface = stage.stage ? find_outcome(r, stage.stage->surface_stage) : nullptr;
  const CampaignStage* design_stage = surface ? surface->stage : nullptr;
  const ResponseView v = response_view(design_stage ? design_stage : stage.stage);
  std::string goals;
  for (std::size_t g = 0; g < opt.goals.size(); ++g)
    goals += (g ? "; " : "") + (g < opt.responses.size() ? opt.responses[g] + ": " : "") + opt.goals[g];
  std::string o = facts({{"surface", stage.stage ? stage.stage->surface_stage : ""},
                         {"goals", goals},
                         {"local searches", std::to_string(opt.starts)},
                         {"kept", !stage.stage ? ""
                                  : stage.stage->keep == OptimumKeep::closest
                                      ? "the candidate whose simulated reading is closest to the lab value"
                                      : "the first candidate, in the surface's order, whose simulated reading agrees "
                                        "with the lab value within its 95 % half-width (else the closest)"}});
  // The lab value the confirmation runs are compared with.
  const io::LabMeasurement* lab = nullptr;
  if (stage.stage && !stage.stage->measurements.empty()) lab = find_lab(r, stage.stage->measurements.front());
  if (!lab && design_stage && !design_stage->measurements.empty()) lab = find_lab(r, design_stage->measurements.front());
  const std::optional<int> kept = kept_candidate(r, stage);
  Table t;
  t.caption = "Optimum candidates and confirmation runs (kept one highlighted)";
  t.header = {"No."};
  for (const Factor& f : opt.factors) t.header.push_back(factor_header(r, f));
  for (const std::string& name : opt.responses) t.header.push_back("predicted " + name);
  t.header.insert(t.header.end(), {"desirability", "simulated reading", "relative error"});
  for (std::size_t c = 0; c + 2 < t.header.size(); ++c) t.numeric.push_back(static_cast<int>(c));
  t.numeric.push_back(static_cast<int>(t.header.size()) - 1);
  for (std::size_t i = 0; i < opt.solutions.size(); ++i) {
    const SurfaceSolution& s = opt.solutions[i];
    std::vector<std::string> row{std::to_string(i + 1)};
    for (Eigen::Index j = 0; j < s.actual.size(); ++j) row.push_back(num(s.actual[j]));
    for (double y : s.responses) row.push_back(v.text(y));
    row.push_back(num(s.desirability));
    const DesignRun* c = i < stage.confirmations.size() ? &stage.confirmations[i] : nullptr;
    row.push_back(c ? measurement_text(c->simulated) : "not simulated");
    double err = std::numeric_limits<double>::quiet_NaN();
    if (c && c->ok && lab && lab->value != 0) err = std::abs(c->simulated.value - lab->value) / std::abs(lab->value);
    else if (c && c->ok && v.relative) err = c->response;
    row.push_back(percent(err));
    t.rows.push_back(row);
    if (kept && *kept == static_cast<int>(i)) t.highlighted.push_back(static_cast<int>(i));
    if (c && !c->ok) t.failed.push_back(static_cast<int>(i));
  }
  o += t.html();
  if (lab) o += "<p>Relative errors against the lab value " + escape(reading(lab->value, reading_dimension(lab->kind))) + ".</p>\n";
  if (kept && lab && lab->kind == io::LabKind::repose && static_cast<std::size_t>(*kept) < stage.confirmations.size())
    o += pile_profile_html(stage.confirmations[static_cast<std::size_t>(*kept)].simulated, lab->value,
                           "Pile of the kept candidate against the lab angle of repose.");
  return o;
}

}  // namespace demcal::calib::report_detail
