// The campaign report: the contour renderer against closed-form iso-lines, and the HTML of a
// campaign result built by hand (a fitted sweep, a Box-Behnken design of a known quadratic, its
// optimum, validation rows) checked for its numbers, its structure and its self-containment.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <regex>
#include <string>
#include <vector>

#include <fmt/core.h>

#include "campaign_report/report_internal.hpp"
#include "demcal/calib/param_path.hpp"
#include "demcal/io/deck_xml.hpp"

using namespace demcal;
using namespace demcal::calib;
namespace rd = demcal::calib::report_detail;

namespace {

constexpr double deg = M_PI / 180.0;

int count(const std::string& s, const std::string& what) {
  int n = 0;
  for (std::size_t p = s.find(what); p != std::string::npos; p = s.find(what, p + what.size())) ++n;
  return n;
}

std::vector<double> grid(double lo, double hi, int n) {
  std::vector<double> g;
  for (int i = 0; i < n; ++i) g.push_back(lo + (hi - lo) * i / (n - 1));
  return g;
}

/// A measurement of `values` (SI), one repeat each, as run_virtual_test reports it.
Measurement measured(const std::string& kind, const std::string& quantity, io::Dimension d, const std::string& unit,
                     const std::vector<double>& values) {
  Measurement m;
  m.kind = kind;
  m.quantity = quantity;
  m.dimension = d;
  m.display_unit = unit;
  double sum = 0, sq = 0;
  for (std::size_t i = 0; i < values.size(); ++i) {
    RepeatResult r;
    r.seed = 1 + i;
    r.ok = true;
    r.result.value = values[i];
    m.repeats.push_back(r);
    sum += values[i];
  }
  m.value = sum / values.size();
  for (double v : values) sq += (v - m.value) * (v - m.value);
  m.std_dev = values.size() > 1 ? std::sqrt(sq / (values.size() - 1)) : 0.0;
  m.std_error = m.std_dev / std::sqrt(static_cast<double>(values.size()));
  m.repeats_ok = static_cast<int>(values.size());
  return m;
}

/// A repose repeat whose silhouette is an exact cone of `angle` and height `top` (m).
Measurement cone_pile(double angle, double top) {
  Measurement m = measured("repose", "angle of repose", io::Dimension::angle, "deg", {angle, angle});
  std::vector<double> r, h;
  for (int i = -60; i <= 60; ++i) {
    r.push_back(i * 1e-3);
    h.push_back(std::max(0.0, top - std::abs(i * 1e-3) * std::tan(angle)));
  }
  m.repeats[0].result.series["profile_r"] = r;
  m.repeats[0].result.series["profile_h"] = h;
  m.repeats[0].result.extras["left_angle"] = angle;
  m.repeats[0].result.extras["right_angle"] = angle;
  return m;
}

MeasurementRef ref(io::LabKind kind, std::string particle, std::string surface) {
  MeasurementRef r;
  r.kind = kind;
  r.particle = std::move(particle);
  r.surface = std::move(surface);
  return r;
}

/// The known surface of the design: y = 0.05 + 0.02 x1 - 0.01 x2 + 0.03 x1^2 + 0.015 x2^2 +
/// 0.02 x3^2 + 0.01 x1 x3 (coded), plus a small deterministic wobble so that there is pure error.
double known_surface(const Eigen::VectorXd& c, int run) {
  return 0.05 + 0.02 * c[0] - 0.01 * c[1] + 0.03 * c[0] * c[0] + 0.015 * c[1] * c[1] + 0.02 * c[2] * c[2] +
         0.01 * c[0] * c[2] + 0.001 * std::sin(7.0 * run);
}

struct Fixture {
  std::vector<io::LabMeasurement> labs;
  CampaignResult result;
  FitResult sweep_fit;
  RsmFit surface;
  SurfaceOptimum optimum;
};

const std::string mu_path = "interaction:Chicken:PMMA:static_friction";
const std::vector<std::string> jkr = {"jkr:Chicken:Peanut:surface_energy", "jkr:Chicken:Scallion:surface_energy",
                                      "jkr:Peanut:Scallion:surface_energy"};

void build(Fixture& fx) {
  CampaignResult& r = fx.result;
  r.initial_deck = io::read_deck_or_throw(std::string(DEMCAL_SOURCE_DIR) + "/samples/kung-pao/deck.xml");
  r.final_deck = r.initial_deck;
  r.campaign.name = "Kung Pao <test> & \"friends\"";
  r.campaign.file = "campaign.xml";
  fx.labs.reserve(8);
  auto lab = [&](io::LabKind k, std::string particle, double v, std::optional<double> sd) {
    io::LabMeasurement m;
    m.kind = k;
    m.particle = std::move(particle);
    m.surface = "PMMA";
    m.value = v;
    m.std = sd;
    fx.labs.push_back(m);
    return &fx.labs.back();
  };
  const io::LabMeasurement* lab_slide = lab(io::LabKind::sliding, "Chicken", 18.6 * deg, 0.4 * deg);
  const io::LabMeasurement* lab_pile = lab(io::LabKind::repose, "Chicken", 29.96 * deg, 0.8 * deg);
  const io::LabMeasurement* lab_drop = lab(io::LabKind::drop, "Chicken", 50.5e-3, 2e-3);

  auto stage = [&](std::string name, StageMethod m) {
    CampaignStage s;
    s.name = std::move(name);
    s.method = m;
    s.repeats = 2;
    r.campaign.stages.push_back(s);
  };
  stage("mu-sweep", StageMethod::sweep);
  stage("ascent", StageMethod::steepest_ascent);
  stage("bbd", StageMethod::box_behnken);
  stage("opt", StageMethod::optimize);
  stage("check", StageMethod::validate);
  auto& st = r.campaign.stages;
  st[0].note = "<script>alert(\"x\") & more</script>";
  st[0].measurements = {ref(io::LabKind::sliding, "Chicken", "PMMA")};
  for (int i : {1, 2, 3}) st[static_cast<std::size_t>(i)].measurements = {ref(io::LabKind::repose, "Chicken", "PMMA")};
  st[3].surface_stage = "bbd";
  st[4].measurements = {ref(io::LabKind::sliding, "Chicken", "PMMA"), ref(io::LabKind::drop, "Chicken", "PMMA")};

  // Sweep: mu against the sliding angle of a block on a plane, tan(theta) = mu, fitted by a quadratic.
  SweepResult s;
  s.parameter = mu_path;
  s.quantity = "sliding angle";
  s.measurement_unit = "deg";
  s.measurement_dimension = io::Dimension::angle;
  s.spec.kind = "sliding";
  std::vector<double> theta, mu;
  for (double m = 0.1; m < 0.51; m += 0.05) {
    SweepPoint p;
    p.parameter = m;
    p.measurement = measured("sliding", "sliding angle", io::Dimension::angle, "deg",
                             {std::atan(m) - 0.002, std::atan(m) + 0.002});
    p.fitted = true;
    s.points.push_back(p);
    theta.push_back(p.measurement.value / deg);
    mu.push_back(m);
  }
  s.fit = fit_curve(theta, mu, CurveModel::quadratic);
  fx.sweep_fit = s.fit;
  s.target_si = 18.6 * deg;
  const Prediction at = predict(s.fit, 18.6);
  s.estimate_si = at.value;
  s.estimate_std_error_si = at.std_error;
  s.estimate_interval_si = at.interval;
  s.estimate_inside_range = true;
  StageOutcome o0;
  o0.stage = &st[0];
  o0.ok = true;
  o0.message = "mu = " + fmt::format("{:.4g}", at.value) + " at 18.6 deg (x < y)";
  o0.sweeps = {s};
  o0.before[mu_path] = get_parameter(r.initial_deck, mu_path);
  o0.set[mu_path] = at.value;
  set_parameter(r.final_deck, mu_path, at.value);
  o0.simulations = 18;
  o0.wall_time = 12.5;
  r.stages.push_back(o0);

  // Steepest ascent: five steps, the third the best (the paper's Table 5 errors).
  std::vector<Factor> path_factors;
  for (const auto& p : jkr) path_factors.push_back({p, 0.2, 1.8, "J/m2"});
  StageOutcome o1;
  o1.stage = &st[1];
  o1.ok = true;
  o1.design = stepping_path(path_factors, Eigen::Vector3d(0.2, 0.6, 0.2), Eigen::Vector3d(0.2, 0.3, 0.4), 5);
  const double errors[] = {0.1419, 0.0631, 0.0107, 0.1311, 0.1842};
  for (int i = 0; i < 5; ++i) {
    DesignRun run;
    run.actual = o1.design->actual.row(i).transpose();
    run.simulated = measured("repose", "angle of repose", io::Dimension::angle, "deg", {29.96 * deg * (1 + errors[i])});
    run.response = errors[i];
    run.ok = true;
    o1.runs.push_back(run);
  }
  o1.best_run = 2;
  r.stages.push_back(o1);

  // Box-Behnken on the three energies, the known quadratic as the response.
  std::vector<Factor> f = {{jkr[0], 0.4, 0.8, "J/m2"}, {jkr[1], 0.9, 1.5, "J/m2"}, {jkr[2], 0.6, 1.4, "J/m2"}};
  StageOutcome o2;
  o2.stage = &st[2];
  o2.ok = true;
  o2.design = make_design(f);
  Eigen::VectorXd y(o2.design->runs());
  for (int i = 0; i < o2.design->runs(); ++i) {
    y[i] = known_surface(o2.design->coded.row(i).transpose(), i);
    DesignRun run;
    run.actual = o2.design->actual.row(i).transpose();
    run.simulated = measured("repose", "angle of repose", io::Dimension::angle, "deg", {29.96 * deg * (1 + y[i])});
    run.response = y[i];
    run.ok = true;
    o2.runs.push_back(run);
  }
  o2.surface = fit_rsm(f, o2.design->actual, y, {}, "relative error");
  fx.surface = *o2.surface;
  r.stages.push_back(o2);

  // Optimum of that surface, three candidates confirmed, the first kept.
  ResponseGoal g;
  g.model = fx.surface;
  SurfaceOptimizeOptions oo;
  oo.solutions = 3;
  StageOutcome o3;
  o3.stage = &st[3];
  o3.ok = true;
  o3.optimum = optimize_surface({g}, oo);
  fx.optimum = *o3.optimum;
  for (std::size_t i = 0; i < o3.optimum->solutions.size(); ++i) {
    DesignRun run;
    run.actual = o3.optimum->solutions[i].actual;
    run.simulated = i == 0 ? cone_pile(30.0 * deg, 0.03)
                           : measured("repose", "angle of repose", io::Dimension::angle, "deg", {31.0 * deg});
    run.response = std::abs(run.simulated.value - lab_pile->value) / lab_pile->value;
    run.ok = true;
    o3.confirmations.push_back(run);
  }
  o3.best_run = 0;
  for (std::size_t j = 0; j < jkr.size(); ++j) {
    o3.before[jkr[j]] = get_parameter(r.initial_deck, jkr[j]);
    o3.set[jkr[j]] = o3.optimum->solutions[0].actual[static_cast<Eigen::Index>(j)];
    set_parameter(r.final_deck, jkr[j], o3.set[jkr[j]]);
  }
  ComparisonRow pile;
  pile.stage = "opt";
  pile.ref = st[3].measurements[0];
  pile.lab = lab_pile;
  pile.simulated = o3.confirmations[0].simulated;
  pile.relative_error = o3.confirmations[0].response;
  o3.comparisons.push_back(pile);
  r.stages.push_back(o3);

  // Validation: the sliding angle within its tolerance, the rebound height not.
  StageOutcome o4;
  o4.stage = &st[4];
  o4.ok = true;
  ComparisonRow a;
  a.stage = "check";
  a.ref = st[4].measurements[0];
  a.lab = lab_slide;
  a.simulated = measured("sliding", "sliding angle", io::Dimension::angle, "deg", {18.8 * deg, 19.0 * deg});
  a.relative_error = std::abs(a.simulated.value - lab_slide->value) / lab_slide->value;
  a.tolerance = 0.5 * deg;
  a.within_tolerance = true;
  a.verdict = ComparisonRow::Verdict::pass;
  // The same measurement from two repeats 4 deg apart: the mean 19.0 deg is known to +- 3.9 deg,
  // wider than the 0.5 deg tolerance.
  ComparisonRow c = a;
  c.simulated = measured("sliding", "sliding angle", io::Dimension::angle, "deg", {17.0 * deg, 21.0 * deg});
  c.uncertainty = 1.959963984540054 * c.simulated.std_error;
  c.verdict = judge_comparison(std::abs(c.simulated.value - lab_slide->value), c.uncertainty, *c.tolerance);
  ComparisonRow b = a;
  b.ref = st[4].measurements[1];
  b.lab = lab_drop;
  b.simulated = measured("drop", "rebound height", io::Dimension::length, "mm", {45.0e-3});
  b.relative_error = std::abs(45.0e-3 - 50.5e-3) / 50.5e-3;
  b.tolerance = 1e-3;
  b.within_tolerance = false;
  b.verdict = ComparisonRow::Verdict::fail;
  o4.comparisons = {a, b, c};
  r.stages.push_back(o4);
  r.simulations = 61;
}

}  // namespace

TEST_CASE("marching squares: the iso-line of x^2 + y^2 is the circle of that radius", "[campaign_report]") {
  const auto x = grid(-1, 1, 81), y = grid(-1, 1, 81);
  Eigen::MatrixXd z(81, 81);
  for (int i = 0; i < 81; ++i)
    for (int j = 0; j < 81; ++j) z(i, j) = x[static_cast<std::size_t>(i)] * x[static_cast<std::size_t>(i)] +
                                           y[static_cast<std::size_t>(j)] * y[static_cast<std::size_t>(j)];
  const double radius = 0.71;  // not tangent to a grid line (0.7 is one)
  const auto segs = rd::marching_squares(x, y, z, radius * radius);
  REQUIRE(segs.size() > 100);
  double length = 0;
  std::map<std::array<double, 2>, int> ends;  // a closed curve uses each endpoint exactly twice
  for (const auto& s : segs) {
    for (const auto& p : {s.a, s.b}) {
      // Linear interpolation of x^2 + y^2 along a cell edge of h = 0.025 misses the root by
      // (h^2 / 4) / |f'| along the edge, h^2 / (8 r) radially to first order; twice that allowed.
      CHECK(std::hypot(p[0], p[1]) == Approx(radius).margin(0.025 * 0.025 / (4 * radius)));
      ++ends[p];
    }
    length += std::hypot(s.b[0] - s.a[0], s.b[1] - s.a[1]);
  }
  // An inscribed polygon with chords of about one cell: within 0.1 % of the circumference.
  CHECK(length == Approx(2 * M_PI * radius).epsilon(1e-3));
  for (const auto& [p, n] : ends) CHECK(n == 2);
}

TEST_CASE("marching squares: crossings of x*y are exact (linear along every cell edge), saddles resolved",
          "[campaign_report]") {
  const auto x = grid(-1, 1, 21), y = grid(-1, 1, 21);
  Eigen::MatrixXd z(21, 21);
  for (int i = 0; i < 21; ++i)
    for (int j = 0; j < 21; ++j) z(i, j) = x[static_cast<std::size_t>(i)] * y[static_cast<std::size_t>(j)];
  for (const double level : {0.2, -0.35}) {
    const auto segs = rd::marching_squares(x, y, z, level);
    REQUIRE(!segs.empty());
    for (const auto& s : segs) {
      CHECK(s.a[0] * s.a[1] == Approx(level).margin(1e-12));
      CHECK(s.b[0] * s.b[1] == Approx(level).margin(1e-12));
    }
  }
  // One saddle cell: corners 1, -1, 1, -1 around it; the centre (mean 0) is not above the level 0,
  // so the two corners above are cut off separately: two segments, one near each of them.
  Eigen::MatrixXd saddle(2, 2);
  saddle << 1, -1, -1, 1;  // z(0,0) = 1, z(1,0) = -1, z(0,1) = -1, z(1,1) = 1
  const auto two = rd::marching_squares({0, 1}, {0, 1}, saddle, 0.0);
  REQUIRE(two.size() == 2);
  for (const auto& s : two) {
    const double mx = 0.5 * (s.a[0] + s.b[0]), my = 0.5 * (s.a[1] + s.b[1]);
    // Each segment cuts off corner (0,0) or (1,1): its midpoint is at (0.25, 0.25) or (0.75, 0.75).
    CHECK(std::abs(mx - my) < 1e-12);
    CHECK(std::abs(mx - 0.5) == Approx(0.25));
  }
  CHECK_THROWS_AS(rd::marching_squares({0, 1, 2}, {0, 1}, saddle, 0.0), std::invalid_argument);
}

TEST_CASE("contour plot: balanced SVG with the levels labelled and the points drawn", "[campaign_report]") {
  rd::ContourPlot c;
  c.x = grid(0, 2, 31);
  c.y = grid(10, 20, 31);
  c.z.resize(31, 31);
  for (int i = 0; i < 31; ++i)
    for (int j = 0; j < 31; ++j) c.z(i, j) = c.x[static_cast<std::size_t>(i)] + 0.1 * c.y[static_cast<std::size_t>(j)];
  c.points = {{1.0, 15.0}, {0.0, 10.0}};
  c.marker = std::array<double, 2>{1.5, 12.0};
  c.x_label = "a < b";
  const auto lv = c.used_levels();
  REQUIRE(lv.size() >= 4);
  for (double l : lv) CHECK((l > 1.0 && l < 4.0));  // strictly inside the range of z (1 .. 4)
  const std::string svg = c.svg();
  CHECK(count(svg, "<svg") == 1);
  CHECK(count(svg, "</svg>") == 1);
  CHECK(count(svg, "<circle") == 3);  // two points and the legend's sample
  CHECK(svg.find("a &lt; b") != std::string::npos);
  for (double l : lv) CHECK(svg.find(">" + fmt::format("{:.4g}", l) + "</text>") != std::string::npos);
}

TEST_CASE("campaign report: numbers of every stage, escaped text, balanced and self-contained HTML",
          "[campaign_report]") {
  Fixture fx;
  build(fx);
  const std::string html = campaign_report_html(fx.result);

  SECTION("document structure") {
    CHECK(html.rfind("<!DOCTYPE html>\n<html lang=\"en\">", 0) == 0);
    CHECK(html.find("<meta charset=\"utf-8\">") != std::string::npos);
    CHECK(count(html, "<section") == 6);  // five stages and the final section
    CHECK(count(html, "</section>") == 6);
    CHECK(count(html, "<table>") == count(html, "</table>"));
    CHECK(count(html, "<tr") == count(html, "</tr>"));
    // Every <svg> closed before the next opens (no nesting, no truncation), no XML prolog inline.
    const int svgs = count(html, "<svg");
    CHECK(svgs == count(html, "</svg>"));
    std::size_t at = 0;
    for (int i = 0; i < svgs; ++i) {
      const std::size_t open = html.find("<svg", at), close = html.find("</svg>", open);
      REQUIRE(close != std::string::npos);
      CHECK(html.find("<svg", open + 4) > close);
      at = close;
    }
    // sweep plot, predicted vs actual, 3 contours, pile profile
    CHECK(svgs == 6);
    CHECK(html.find("<?xml") == std::string::npos);
  }

  SECTION("self-contained: no script, no external reference") {
    std::string rest = html;
    const std::string ns = "xmlns=\"http://www.w3.org/2000/svg\"";
    for (std::size_t p; (p = rest.find(ns)) != std::string::npos;) rest.erase(p, ns.size());
    CHECK(rest.find("http") == std::string::npos);
    CHECK(rest.find("<script") == std::string::npos);
    CHECK(rest.find("<link") == std::string::npos);
    CHECK(rest.find("src=") == std::string::npos);
  }

  SECTION("text is escaped") {
    CHECK(html.find("&lt;script&gt;alert(&quot;x&quot;) &amp; more&lt;/script&gt;") != std::string::npos);
    CHECK(html.find("Kung Pao &lt;test&gt; &amp; &quot;friends&quot;") != std::string::npos);
    CHECK(html.find("(x &lt; y)") != std::string::npos);
  }

  SECTION("sweep: fit, target and estimate") {
    CHECK(html.find(fx.sweep_fit.equation()) != std::string::npos);
    CHECK(html.find("<dd>" + fmt::format("{:.4g}", fx.sweep_fit.r_squared) + "</dd>") != std::string::npos);
    const double est = predict(fx.sweep_fit, 18.6).value;
    CHECK(est == Approx(std::tan(18.6 * deg)).epsilon(0.01));  // the closed form of the test
    CHECK(html.find("<dd>" + fmt::format("{:.4g}", est) + " +- ") != std::string::npos);
    CHECK(html.find("<dd>18.6 deg</dd>") != std::string::npos);
  }

  SECTION("steepest ascent: the best step highlighted") {
    const std::size_t kept = html.find("<tr class=\"kept\"><td class=\"num\">3</td>");
    REQUIRE(kept != std::string::npos);
    CHECK(html.substr(kept, html.find("</tr>", kept) - kept).find("1.07 %") != std::string::npos);
  }

  SECTION("design: ANOVA as RsmFit prints it, statistics and equations") {
    const std::string f_model = fmt::format("{:.4g}", fx.surface.anova.model.f);
    REQUIRE(fx.surface.text().find(f_model) != std::string::npos);
    const std::size_t model = html.find("<td>Model</td>");
    REQUIRE(model != std::string::npos);
    const std::string row = html.substr(model, html.find("</tr>", model) - model);
    CHECK(row.find("<td class=\"num\">" + f_model + "</td>") != std::string::npos);
    CHECK(row.find(">9</td>") != std::string::npos);  // 9 model df of a full quadratic in 3 factors
    CHECK(row.find("<td>significant</td>") != std::string::npos);
    for (const char* s : {"<td>Lack of Fit</td>", "<td>Pure Error</td>", "<td>Cor Total</td>", "<td>Residual</td>"})
      CHECK(html.find(s) != std::string::npos);
    CHECK(html.find("<dd>" + fmt::format("{:.4g}", fx.surface.adequate_precision) + "</dd>") != std::string::npos);
    CHECK(html.find(rd::escape(fx.surface.equation_coded())) != std::string::npos);
    CHECK(html.find(rd::escape(fx.surface.equation_actual())) != std::string::npos);
    // The fit recovers the known surface (the wobble is 0.001): coded coefficient of X1^2 near 0.03,
    // and that coefficient is in the HTML's coefficient table.
    const auto sq = std::find(fx.surface.terms.begin(), fx.surface.terms.end(), Term{{2, 0, 0}});
    REQUIRE(sq != fx.surface.terms.end());
    const double b11 = fx.surface.coefficients[sq - fx.surface.terms.begin()];
    CHECK(b11 == Approx(0.03).margin(0.002));
    CHECK(html.find("<td class=\"num\">" + fmt::format("{:.4g}", b11) + "</td>") != std::string::npos);
    CHECK(count(html, "Response surface over ") == 3);
    CHECK(html.find("other factors at the optimum of stage opt") != std::string::npos);
  }

  SECTION("optimize: candidates with confirmations, the kept one highlighted") {
    const auto& best = fx.optimum.solutions.front();
    const std::size_t kept = html.find("<tr class=\"kept\"><td class=\"num\">1</td>");
    REQUIRE(kept != std::string::npos);
    const std::string row = html.substr(kept, html.find("</tr>", kept) - kept);
    CHECK(row.find(">" + fmt::format("{:.4g}", best.actual[0]) + "</td>") != std::string::npos);
    CHECK(row.find(">" + fmt::format("{:.4g}", best.desirability) + "</td>") != std::string::npos);
    CHECK(row.find(fmt::format("{:.2f} %", 100 * std::abs(30.0 - 29.96) / 29.96)) != std::string::npos);
  }

  SECTION("final table and changed parameters") {
    const std::size_t fin = html.find("<section id=\"final\">");
    REQUIRE(fin != std::string::npos);
    const std::string f = html.substr(fin);
    CHECK(f.find("<td>pass</td>") != std::string::npos);
    CHECK(f.find("<tr class=\"failed\"><td>check</td><td>drop Chicken on PMMA</td><td class=\"num\">50.5 mm +- 2</td>") !=
          std::string::npos);
    CHECK(f.find("<td>FAIL</td>") != std::string::npos);
    // Two repeats known to +- 3.92 deg; 2 (3.92 / 0.5)^2 = 122.9 repeats for +- 0.5 deg.
    const std::string undecided =
        "undecided: mean known to +- 3.92 deg, tolerance 0.5 deg (about 123 repeats would know it to the tolerance)";
    CHECK(f.find("<td>" + undecided + "</td>") != std::string::npos);
    CHECK(fx.result.text().find(undecided) != std::string::npos);
    CHECK(fx.result.json().find("\"verdict\": \"undecided\"") != std::string::npos);
    CHECK(f.find("10.89 %") != std::string::npos);  // |45 - 50.5| / 50.5
    const auto changes = fx.result.changes();
    REQUIRE(changes.size() == 4);
    for (const auto& [path, v] : changes) {
      CHECK(f.find("<td>" + path + "</td>") != std::string::npos);
      CHECK(f.find(fmt::format("{:.4g}", v.second)) != std::string::npos);
    }
    CHECK(f.find("J/m2") != std::string::npos);  // surface energies carry their SI unit
  }
}

TEST_CASE("pile profile: the lab lines have the lab slope on equal axes and meet the cone's summit",
          "[campaign_report]") {
  const Measurement pile = cone_pile(30.0 * deg, 0.03);
  const std::string html = rd::pile_profile_html(pile, 30.0 * deg, "cone");
  REQUIRE(!html.empty());
  // The two dashed lab lines (Plot writes "M x,y L x,y").
  const std::regex line("<path d=\"M([-0-9.]+),([-0-9.]+) L([-0-9.]+),([-0-9.]+) \" fill=\"none\" stroke=\"#D55E00\"");
  int lines = 0;
  for (auto it = std::sregex_iterator(html.begin(), html.end(), line); it != std::sregex_iterator(); ++it, ++lines) {
    const double x0 = std::stod((*it)[1]), y0 = std::stod((*it)[2]), x1 = std::stod((*it)[3]), y1 = std::stod((*it)[4]);
    CHECK(std::atan(std::abs((y1 - y0) / (x1 - x0))) / deg == Approx(30.0).margin(0.1));
    // The end at the pile's height sits over the axis (the plot's horizontal centre, 78 + 658 / 2 px).
    const double top_x = y0 < y1 ? x0 : x1;
    CHECK(top_x == Approx(407.0).margin(0.6));
  }
  CHECK(lines == 2);
  CHECK(html.find("left 30 deg, right 30 deg") != std::string::npos);
  Measurement none = measured("repose", "angle of repose", io::Dimension::angle, "deg", {0.5});
  CHECK(rd::pile_profile_html(none, 0.5, "none").empty());
}

TEST_CASE("the comparison table names what the lab file assumed: a board's layout, a blend",
          "[campaign_report]") {
  io::LabMeasurement board;
  board.kind = io::LabKind::rolling;
  board.particle = "Peanut";
  board.surface = "Peanut";
  board.value = 0.094;
  board.setup = {{"ramp_angle", 60.0 * deg}, {"board_random_share", 0.2}};
  io::LabMeasurement mixture;
  mixture.kind = io::LabKind::repose;
  mixture.surface = "PMMA";
  mixture.value = 29.96 * deg;
  mixture.blend_assumed = true;
  io::LabMeasurement plain = board;
  plain.setup = {{"ramp_angle", 60.0 * deg}, {"board_pitch", 1.0}, {"board_random_share", 0.0}};  // the defaults, written out
  ComparisonRow a, b, c;
  a.lab = &board;
  a.ref.kind = io::LabKind::rolling;
  a.ref.particle = "Peanut";
  a.ref.surface = "Peanut";
  a.simulated = measured("rolling", "rolling distance", io::Dimension::length, "mm", {0.095});
  b = a;
  b.lab = &mixture;
  c = a;
  c.lab = &plain;
  const std::string html = rd::comparisons_html({&a, &b, &c}, false);
  INFO(html);
  CHECK(count(html, "(board_random_share 20 %)") == 1);
  CHECK(count(html, "(blend assumed)") == 1);
  CHECK(count(html, "ramp_angle") == 0);  // a set-up value the lab measured is not an assumption
  CHECK(count(html, "board_pitch") == 0);  // nor is the rigs' own board, written out
}
