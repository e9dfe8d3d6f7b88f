// Response-surface regression and its ANOVA against independent computations: normal equations,
// refits, leave-one-out, a numerically integrated F density, and the seed paper's Tables 7-8.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <functional>
#include <map>
#include <random>

#include <Eigen/Dense>
#include <nlohmann/json.hpp>

#include "demcal/calib/rsm.hpp"
#include "demcal/calib/surface_optimize.hpp"
#include "demcal/io/atomic_file.hpp"
#include "demcal/io/diagnostics.hpp"

using namespace demcal::calib;

namespace {

/// y = 10 + 2 z1 - z2 + 0.5 z3 + 0.8 z1 z2 - 0.3 z2 z3 + 1.5 z1^2 - 0.7 z3^2 in coded units.
double truth(const Eigen::VectorXd& z) {
  return 10 + 2 * z[0] - z[1] + 0.5 * z[2] + 0.8 * z[0] * z[1] - 0.3 * z[1] * z[2] + 1.5 * z[0] * z[0] -
         0.7 * z[2] * z[2];
}

const std::vector<Factor> kFactors = {{"A", 1.0, 3.0, "mm"}, {"B", -4.0, 0.0, ""}, {"C", 100.0, 300.0, "K"}};

struct Sample {
  Design design;
  Eigen::VectorXd y;
};

/// A rotatable CCD with 6 centre points, the known surface plus N(0, 0.1^2) noise.
Sample sample(std::uint32_t seed = 5) {
  DesignOptions o;
  o.kind = DesignKind::central_composite;
  o.centre_points = 6;
  Sample s{make_design(kFactors, o), {}};
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, 0.1);
  s.y.resize(s.design.runs());
  for (int i = 0; i < s.design.runs(); ++i) s.y[i] = truth(s.design.coded.row(i).transpose()) + noise(rng);
  return s;
}

/// The second-order model matrix built here, column by term name.
Eigen::MatrixXd model_matrix(const Eigen::MatrixXd& z, const std::vector<std::string>& names) {
  Eigen::MatrixXd x(z.rows(), static_cast<Eigen::Index>(names.size()));
  const std::map<std::string, std::function<double(const Eigen::RowVectorXd&)>> column = {
      {"Intercept", [](const Eigen::RowVectorXd&) { return 1.0; }},
      {"A", [](const Eigen::RowVectorXd& r) { return r[0]; }},
      {"B", [](const Eigen::RowVectorXd& r) { return r[1]; }},
      {"C", [](const Eigen::RowVectorXd& r) { return r[2]; }},
      {"A*B", [](const Eigen::RowVectorXd& r) { return r[0] * r[1]; }},
      {"A*C", [](const Eigen::RowVectorXd& r) { return r[0] * r[2]; }},
      {"B*C", [](const Eigen::RowVectorXd& r) { return r[1] * r[2]; }},
      {"A^2", [](const Eigen::RowVectorXd& r) { return r[0] * r[0]; }},
      {"B^2", [](const Eigen::RowVectorXd& r) { return r[1] * r[1]; }},
      {"C^2", [](const Eigen::RowVectorXd& r) { return r[2] * r[2]; }}};
  for (Eigen::Index i = 0; i < z.rows(); ++i)
    for (std::size_t t = 0; t < names.size(); ++t) x(i, static_cast<Eigen::Index>(t)) = column.at(names[t])(z.row(i));
  return x;
}

std::vector<std::string> term_names(const RsmFit& f) {
  std::vector<std::string> n;
  for (const auto& t : f.terms) n.push_back(t.name({"A", "B", "C"}));
  return n;
}

double rss(const Eigen::MatrixXd& x, const Eigen::VectorXd& y) {
  const Eigen::VectorXd b = (x.transpose() * x).llt().solve(x.transpose() * y);
  return (y - x * b).squaredNorm();
}

/// P(F(d1, d2) > f) by Simpson's rule on the density after x = f + s / (1 - s), s in [0, 1).
double f_tail_numeric(double f, double d1, double d2) {
  const double log_beta = std::lgamma(d1 / 2) + std::lgamma(d2 / 2) - std::lgamma((d1 + d2) / 2);
  auto density = [&](double x) {
    return std::exp(0.5 * (d1 * std::log(d1 * x) + d2 * std::log(d2) - (d1 + d2) * std::log(d1 * x + d2)) -
                    std::log(x) - log_beta);
  };
  auto g = [&](double s) {
    const double x = f + s / (1 - s);
    return density(x) / ((1 - s) * (1 - s));
  };
  const int n = 200000;
  const double top = 1 - 1e-7, h = top / n;
  double sum = g(0) + g(top);
  for (int i = 1; i < n; ++i) sum += (i % 2 ? 4 : 2) * g(i * h);
  return sum * h / 3;
}

}  // namespace

TEST_CASE("RSM coefficients equal the normal-equation solution and recover the surface", "[rsm]") {
  const Sample s = sample();
  const RsmFit fit = fit_rsm(kFactors, s.design.actual, s.y, {}, "Y");
  REQUIRE(fit.terms.size() == 10);
  const auto names = term_names(fit);
  CHECK(names == std::vector<std::string>{"Intercept", "A", "B", "C", "A*B", "A*C", "B*C", "A^2", "B^2", "C^2"});
  const Eigen::MatrixXd x = model_matrix(s.design.coded, names);
  const Eigen::VectorXd b = (x.transpose() * x).llt().solve(x.transpose() * s.y);
  CHECK((fit.coefficients - b).cwiseAbs().maxCoeff() < 1e-10);
  const Eigen::VectorXd truth_b = (Eigen::VectorXd(10) << 10, 2, -1, 0.5, 0.8, 0, -0.3, 1.5, 0, -0.7).finished();
  for (int t = 0; t < 10; ++t) {
    INFO(names[t]);
    CHECK(std::abs(fit.coefficients[t] - truth_b[t]) < 4 * fit.std_errors[t]);
  }
  // Standard errors: sqrt(MS_res [(X^T X)^-1]_jj) with MS_res from the residuals computed here.
  const double ms = (s.y - x * b).squaredNorm() / (s.design.runs() - 10);
  const Eigen::MatrixXd inv = (x.transpose() * x).inverse();
  for (int t = 0; t < 10; ++t) CHECK(fit.std_errors[t] == Approx(std::sqrt(ms * inv(t, t))).epsilon(1e-9));
  // The actual-units equation is the same function: evaluate its monomials directly.
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.5, 1.5);
  for (int trial = 0; trial < 20; ++trial) {
    Eigen::Vector3d z(u(rng), u(rng), u(rng)), a;
    for (int j = 0; j < 3; ++j) a[j] = kFactors[j].to_actual(z[j]);
    double poly = 0;
    for (std::size_t t = 0; t < fit.actual_terms.size(); ++t) {
      double m = fit.actual_coefficients[static_cast<Eigen::Index>(t)];
      for (int j = 0; j < 3; ++j) m *= std::pow(a[j], fit.actual_terms[t].powers[j]);
      poly += m;
    }
    CHECK(poly == Approx(fit.predict_coded(z)).epsilon(1e-10));
    CHECK(fit.predict(a) == Approx(fit.predict_coded(z)).epsilon(1e-12));
  }
  CHECK(fit.equation_coded().rfind("Y = ", 0) == 0);
  CHECK(fit.equation_actual().find("A*B") != std::string::npos);
}

TEST_CASE("ANOVA sums of squares and degrees of freedom add up; partial SS equal refits", "[rsm]") {
  const Sample s = sample(11);
  const RsmFit fit = fit_rsm(kFactors, s.design.actual, s.y);
  const AnovaTable& a = fit.anova;
  CHECK(a.model.sum_of_squares + a.residual.sum_of_squares == Approx(a.total.sum_of_squares).epsilon(1e-12));
  CHECK(a.lack_of_fit.sum_of_squares + a.pure_error.sum_of_squares == Approx(a.residual.sum_of_squares).epsilon(1e-10));
  CHECK(a.model.df + a.residual.df == a.total.df);
  CHECK(a.total.df == 19);
  CHECK(std::isnan(a.total.mean_square));
  CHECK(a.residual.df == 10);
  CHECK(a.pure_error.df == 5);  // 6 centre points
  CHECK(a.lack_of_fit.df == 5);
  REQUIRE(a.has_lack_of_fit);
  // Pure error computed here: the centre points' spread about their own mean.
  std::vector<double> centre;
  for (int i = 0; i < s.design.runs(); ++i)
    if (s.design.point_type[i] == "centre") centre.push_back(s.y[i]);
  double m = 0, pe = 0;
  for (const double v : centre) m += v / centre.size();
  for (const double v : centre) pe += (v - m) * (v - m);
  CHECK(a.pure_error.sum_of_squares == Approx(pe).epsilon(1e-10));
  // Each term's partial SS is the growth of the residual sum when that column alone is dropped.
  const auto names = term_names(fit);
  const Eigen::MatrixXd x = model_matrix(s.design.coded, names);
  const double full = rss(x, s.y);
  for (std::size_t t = 1; t < names.size(); ++t) {
    Eigen::MatrixXd reduced(x.rows(), x.cols() - 1);
    for (Eigen::Index c = 0, r = 0; c < x.cols(); ++c)
      if (c != static_cast<Eigen::Index>(t)) reduced.col(r++) = x.col(c);
    INFO(names[t]);
    CHECK(a.terms[t - 1].sum_of_squares == Approx(rss(reduced, s.y) - full).epsilon(1e-8));
    CHECK(a.terms[t - 1].f == Approx(a.terms[t - 1].sum_of_squares / a.residual.mean_square).epsilon(1e-12));
  }
  CHECK(fit.r_squared == Approx(1 - full / a.total.sum_of_squares).epsilon(1e-12));
  CHECK(fit.adjusted_r_squared == Approx(1 - (full / 10) / (a.total.sum_of_squares / 19)).epsilon(1e-12));
  CHECK(fit.cv_percent == Approx(100 * std::sqrt(full / 10) / s.y.mean()).epsilon(1e-12));
  CHECK(fit.adequate_precision ==
        Approx((fit.fitted.maxCoeff() - fit.fitted.minCoeff()) / std::sqrt(10 * full / 10 / 20)).epsilon(1e-12));
}

TEST_CASE("ANOVA p-values match the numerically integrated F density", "[rsm]") {
  const Sample s = sample(2);
  const RsmFit fit = fit_rsm(kFactors, s.design.actual, s.y);
  const AnovaTable& a = fit.anova;
  // The lack-of-fit test (F(5, 5)) and a weak term (B^2, F(1, 10): true coefficient 0).
  CHECK(a.lack_of_fit.p == Approx(f_tail_numeric(a.lack_of_fit.f, 5, 5)).epsilon(1e-6));
  const AnovaRow& b2 = a.terms[7];
  REQUIRE(b2.source == "B^2");
  CHECK(b2.p == Approx(f_tail_numeric(b2.f, 1, 10)).epsilon(1e-5));
  CHECK(a.model.p < 1e-6);
  CHECK(a.model.p == Approx(f_tail_numeric(a.model.f, 9, 10)).margin(1e-9));
}

TEST_CASE("PRESS equals the sum of squared leave-one-out prediction errors", "[rsm]") {
  const Sample s = sample(9);
  const RsmFit fit = fit_rsm(kFactors, s.design.actual, s.y);
  const auto names = term_names(fit);
  const Eigen::MatrixXd x = model_matrix(s.design.coded, names);
  double press = 0;
  for (Eigen::Index out = 0; out < x.rows(); ++out) {
    Eigen::MatrixXd xr(x.rows() - 1, x.cols());
    Eigen::VectorXd yr(x.rows() - 1);
    for (Eigen::Index i = 0, r = 0; i < x.rows(); ++i)
      if (i != out) xr.row(r) = x.row(i), yr[r++] = s.y[i];
    const Eigen::VectorXd b = (xr.transpose() * xr).llt().solve(xr.transpose() * yr);
    press += std::pow(s.y[out] - x.row(out).dot(b), 2);
  }
  CHECK(fit.press == Approx(press).epsilon(1e-9));
  CHECK(fit.predicted_r_squared == Approx(1 - press / fit.anova.total.sum_of_squares).epsilon(1e-9));
}

TEST_CASE("backward elimination drops the null terms and keeps the model hierarchical", "[rsm]") {
  const Sample s = sample(4);
  RsmOptions o;
  o.eliminate_p = 0.05;
  const RsmFit fit = fit_rsm(kFactors, s.design.actual, s.y, o);
  const auto names = term_names(fit);
  // A*C and B^2 have zero true coefficients and F-tests far from significance with this noise.
  CHECK(std::find(names.begin(), names.end(), "A*C") == names.end());
  CHECK(std::find(names.begin(), names.end(), "B^2") == names.end());
  for (const char* kept : {"A", "B", "C", "A*B", "B*C", "A^2", "C^2"})
    CHECK(std::find(names.begin(), names.end(), kept) != names.end());
  CHECK(fit.eliminated.size() == 2);
  for (const auto& row : fit.anova.terms) CHECK(row.p < 0.05);
  // Hierarchy: a null main effect stays while its square does.
  Eigen::VectorXd y = s.y;
  for (int i = 0; i < s.design.runs(); ++i) y[i] -= 0.5 * s.design.coded(i, 2);  // C's linear effect removed
  const RsmFit h = fit_rsm(kFactors, s.design.actual, y, o);
  const auto hn = term_names(h);
  CHECK(std::find(hn.begin(), hn.end(), "C") != hn.end());
  o.hierarchical = false;
  const RsmFit nh = fit_rsm(kFactors, s.design.actual, y, o);
  const auto nhn = term_names(nh);
  CHECK(std::find(nhn.begin(), nhn.end(), "C") == nhn.end());
}

TEST_CASE("explicit terms, first-order models and aliased terms", "[rsm]") {
  const Sample s = sample();
  RsmOptions o;
  o.terms = {"A", "B", "A^2", "A*B"};
  const RsmFit f = fit_rsm(kFactors, s.design.actual, s.y, o);
  CHECK(term_names(f) == std::vector<std::string>{"Intercept", "A", "B", "A*B", "A^2"});
  o.terms = {"A", "D"};
  CHECK_THROWS_WITH(fit_rsm(kFactors, s.design.actual, s.y, o), Catch::Contains("'D' is not a factor"));
  RsmOptions lin;
  lin.order = RsmOptions::Order::linear;
  const RsmFit l = fit_rsm(kFactors, s.design.actual, s.y, lin);
  CHECK(l.terms.size() == 4);
  CHECK(l.linear_coefficients()[0] == Approx(2.0).margin(0.5));
  // A half fraction 2^(3-1) aliases C with A*B: the two-factor-interaction model cannot be fitted.
  DesignOptions half;
  half.kind = DesignKind::fractional_factorial;
  half.centre_points = 4;  // 8 runs for 7 terms: enough runs, but C and A*B share a column
  const Design d = make_design(kFactors, half);
  RsmOptions fi;
  fi.order = RsmOptions::Order::two_factor_interaction;
  CHECK_THROWS_WITH(fit_rsm(kFactors, d.actual, Eigen::VectorXd::LinSpaced(d.runs(), 1.0, 2.0), fi), Catch::Contains("aliased"));
  CHECK_THROWS_AS(fit_rsm(kFactors, d.actual, Eigen::VectorXd::Ones(3)), RsmError);
  // A response the same in every run has no variation to explain (R^2 and F would be 0/0).
  CHECK_THROWS_WITH(fit_rsm(kFactors, d.actual, Eigen::VectorXd::Constant(d.runs(), 0.05), fi, "error"),
                    "the response 'error' is the same (0.05) in every run: nothing to fit");
}

TEST_CASE("the seed paper's Table 7 reproduces its ANOVA (Table 8)", "[rsm]") {
  // Table 7: coded X1, X2, X3 and the relative error |AoR - 29.96| / 29.96 in percent.
  const double rows[17][4] = {{1, 1, 0, 3.35},  {0, 0, 0, 2.01},   {-1, -1, 0, 10.85}, {0, 0, 0, 0.90},  {0, 0, 0, 2.02},
                              {0, -1, -1, 10.47}, {0, 0, 0, 0.13}, {0, 0, 0, 0.71},    {-1, 0, -1, 14.90}, {1, -1, 0, 5.74},
                              {0, -1, 1, 0.77}, {0, 1, -1, 7.33},  {-1, 1, 0, 13.85},  {0, 1, 1, 4.31},  {1, 0, 1, 1.04},
                              {1, 0, -1, 3.61}, {-1, 0, 1, 5.60}};
  const std::vector<Factor> f = {{"X1", 0.4, 0.8, "J/m2"}, {"X2", 0.9, 1.5, "J/m2"}, {"X3", 0.6, 1.4, "J/m2"}};
  Eigen::MatrixXd actual(17, 3);
  Eigen::VectorXd y(17);
  for (int i = 0; i < 17; ++i) {
    for (int j = 0; j < 3; ++j) actual(i, j) = f[j].to_actual(rows[i][j]);
    y[i] = rows[i][3] / 100;
  }
  const RsmFit fit = fit_rsm(f, actual, y, {}, "error");
  const AnovaTable& a = fit.anova;
  // Table 8 prints 3-4 digits; Table 7's errors are rounded to 0.01 %, so allow that much.
  CHECK(a.model.sum_of_squares == Approx(0.0359).margin(0.00006));
  CHECK(a.model.df == 9);
  CHECK(a.residual.df == 7);
  CHECK(a.lack_of_fit.df == 3);
  CHECK(a.pure_error.df == 4);
  CHECK(a.total.sum_of_squares == Approx(0.0362).margin(0.00006));
  CHECK(a.model.f == Approx(96.31).epsilon(0.01));
  CHECK(a.model.p < 1e-4);
  CHECK(fit.r_squared == Approx(0.9920).margin(0.0002));
  CHECK(fit.adjusted_r_squared == Approx(0.9817).margin(0.0003));
  CHECK(a.lack_of_fit.f == Approx(0.0492).epsilon(0.02));
  CHECK(a.lack_of_fit.p == Approx(0.9836).margin(0.001));
  const std::map<std::string, double> f_values = {{"X1", 298.62},   {"X2", 0.3082}, {"X3", 182.56},
                                                  {"X1*X2", 17.56}, {"X1*X3", 27.46}, {"X2*X3", 26.94},
                                                  {"X1^2", 157.13}, {"X2^2", 114.93}, {"X3^2", 14.64}};
  for (const auto& row : a.terms) {
    INFO(row.source);
    CHECK(row.f == Approx(f_values.at(row.source)).epsilon(0.01));
  }
  CHECK(fit.cv_percent == Approx(12.49).epsilon(0.01));
  CHECK(fit.adequate_precision == Approx(28.63).epsilon(0.01));
  // Table 9's five optimised settings (actual units) all predict a relative error within 0.6 %.
  const double table9[5][3] = {{0.653, 1.1, 1.107}, {0.685, 1.265, 1.296}, {0.644, 1.16, 1.089},
                               {0.64, 1.286, 1.257}, {0.671, 1.262, 1.101}};
  for (const auto& r : table9) CHECK(std::abs(fit.predict(Eigen::Vector3d(r[0], r[1], r[2]))) < 0.006);
  // Our optimiser's ranked settings: fully desirable (prediction at or below the smallest observed
  // error, 0.13 %) and distinct, like Table 9.
  ResponseGoal goal;
  goal.model = fit;
  const SurfaceOptimum best = optimize_surface({goal});
  REQUIRE(best.solutions.size() == 5);
  for (const auto& s : best.solutions) {
    CHECK(s.desirability == Approx(1.0));
    CHECK(s.responses[0] <= 0.0013 + 1e-12);
  }
  const std::string text = fit.text();
  for (const char* s : {"Lack of Fit", "Pure Error", "Cor Total", "Adeq Precision", "Predicted R^2",
                        "Equation in actual factors", "< 0.0001"})
    CHECK(text.find(s) != std::string::npos);
  const auto j = nlohmann::json::parse(fit.json());
  CHECK(j["anova"]["terms"].size() == 9);
  CHECK(j["r_squared"].get<double>() == Approx(fit.r_squared));
}

TEST_CASE("read_rsm_csv reads a design table with a response column", "[rsm]") {
  const Sample s = sample();
  std::string csv = s.design.csv();
  // Append a response column to every data row.
  std::string out;
  int row = -1;
  std::size_t start = 0;
  while (start < csv.size()) {
    const auto end = csv.find('\n', start);
    std::string line = csv.substr(start, end - start);
    if (line[0] != '#') line += row < 0 ? ",Y [N]" : "," + std::to_string(s.y[row]);
    if (line[0] != '#') ++row;
    out += line + "\n";
    start = end + 1;
  }
  const std::string tmp = std::filesystem::temp_directory_path() / "demcal_rsm_read.csv";
  demcal::io::write_file_atomic(tmp, out);
  const RsmData d = read_rsm_csv(tmp, {"A", "B", "C"}, "Y");
  CHECK(d.response == "Y");
  REQUIRE(d.actual.rows() == s.design.runs());
  CHECK(d.factors[0].unit == "mm");
  // Ranges from the data span the axial points of the rotatable CCD: alpha times the half range.
  CHECK(d.factors[0].high == Approx(kFactors[0].to_actual(s.design.alpha)));
  const RsmData given = read_rsm_csv(tmp, {"A", "B", "C"}, "Y", kFactors);
  CHECK(given.factors[2].low == 100.0);
  const RsmFit a = fit_rsm(given.factors, given.actual, given.y);
  const RsmFit b = fit_rsm(kFactors, s.design.actual, s.y);
  CHECK((a.coefficients - b.coefficients).cwiseAbs().maxCoeff() < 1e-5);
  CHECK_THROWS_AS(read_rsm_csv(tmp, {"type"}, "Y"), demcal::io::InputError);
}
