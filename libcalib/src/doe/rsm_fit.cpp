// fit_rsm: least squares on the coded model matrix, partial sums of squares, lack of fit, PRESS,
// backward elimination, and the model expanded into actual units.
#include <algorithm>
#include <cmath>
#include <map>

#include <Eigen/Dense>
#include <boost/math/distributions/fisher_f.hpp>
#include <boost/math/distributions/students_t.hpp>
#include <fmt/core.h>
#include <fmt/ranges.h>

#include "demcal/calib/rsm.hpp"
#include "design_util.hpp"

namespace demcal::calib {
namespace {

/// Upper tail P(F(df1, df2) > f); 0 for an infinite F (an exact fit's residual is zero).
double f_upper_tail(double f, int df1, int df2) {
  if (df1 <= 0 || df2 <= 0 || std::isnan(f)) return NAN;
  if (std::isinf(f)) return 0.0;
  if (f <= 0) return 1.0;
  return boost::math::cdf(boost::math::complement(boost::math::fisher_f_distribution<double>(df1, df2), f));
}

/// F and p of a source against a denominator mean square.
void test_against(AnovaRow& row, double denominator_ms, int denominator_df) {
  row.mean_square = row.df > 0 ? row.sum_of_squares / row.df : NAN;
  if (row.df <= 0 || denominator_df <= 0) return;
  row.f = denominator_ms > 0 ? row.mean_square / denominator_ms : (row.mean_square > 0 ? INFINITY : NAN);
  row.p = f_upper_tail(row.f, row.df, denominator_df);
}

Eigen::MatrixXd model_matrix(const Eigen::MatrixXd& coded, const std::vector<Term>& terms) {
  Eigen::MatrixXd x(coded.rows(), static_cast<Eigen::Index>(terms.size()));
  for (Eigen::Index i = 0; i < coded.rows(); ++i) {
    const Eigen::VectorXd point = coded.row(i).transpose();
    for (std::size_t t = 0; t < terms.size(); ++t) x(i, static_cast<Eigen::Index>(t)) = terms[t].evaluate(point);
  }
  return x;
}

/// Throw naming the first term whose column is a combination of the ones before it.
void check_rank(const Eigen::MatrixXd& x, const std::vector<Term>& terms, const std::vector<std::string>& names) {
  const double scale = std::max(1.0, x.cwiseAbs().maxCoeff());
  for (Eigen::Index p = 1; p <= x.cols(); ++p) {
    Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(x.leftCols(p));
    qr.setThreshold(1e-10 * scale);
    if (qr.rank() < p)
      throw RsmError(fmt::format("term {} is aliased with the terms before it (the design cannot estimate it); "
                                 "drop it or use a design that supports the model",
                                 terms[static_cast<std::size_t>(p - 1)].name(names)));
  }
}

bool contains(const Term& big, const Term& small) {
  if (big == small) return false;
  for (std::size_t j = 0; j < big.powers.size(); ++j)
    if (small.powers[j] > big.powers[j]) return false;
  return true;
}

/// The model's terms from the options, sorted, intercept first.
std::vector<Term> model_terms(const RsmOptions& o, const std::vector<std::string>& names) {
  const int k = static_cast<int>(names.size());
  std::vector<Term> terms{Term{std::vector<int>(k, 0)}};
  if (!o.terms.empty()) {
    for (const auto& t : o.terms) {
      Term term = parse_term(t, names);
      if (term.degree() == 0) continue;
      if (std::find(terms.begin(), terms.end(), term) != terms.end())
        throw RsmError(fmt::format("term {} is given twice", t));
      terms.push_back(term);
    }
  } else {
    for (int a = 0; a < k; ++a) {
      Term t{std::vector<int>(k, 0)};
      t.powers[a] = 1;
      terms.push_back(t);
      if (o.order == RsmOptions::Order::linear) continue;
      for (int b = a + 1; b < k; ++b) {
        Term ab = t;
        ab.powers[b] = 1;
        terms.push_back(ab);
      }
      if (o.order == RsmOptions::Order::quadratic) {
        Term sq{std::vector<int>(k, 0)};
        sq.powers[a] = 2;
        terms.push_back(sq);
      }
    }
  }
  std::sort(terms.begin(), terms.end());
  return terms;
}

/// Expand sum_t b_t prod_j z_j^p_tj with z_j = (x_j - c_j) / h_j into monomials of x.
void expand_actual(RsmFit& fit) {
  std::map<Term, double> poly;
  const std::size_t k = fit.factors.size();
  for (std::size_t t = 0; t < fit.terms.size(); ++t) {
    // Start from the constant 1 and multiply in (x_j / h_j - c_j / h_j)^p one factor at a time.
    std::map<Term, double> product{{Term{std::vector<int>(k, 0)}, fit.coefficients[static_cast<Eigen::Index>(t)]}};
    for (std::size_t j = 0; j < k; ++j) {
      const int p = fit.terms[t].powers[j];
      if (p == 0) continue;
      const double a = 1.0 / fit.factors[j].half_range(), b = -fit.factors[j].center() / fit.factors[j].half_range();
      std::map<Term, double> next;
      for (const auto& [mono, c] : product)
        for (int m = 0; m <= p; ++m) {
          const double binom = std::tgamma(p + 1.0) / (std::tgamma(m + 1.0) * std::tgamma(p - m + 1.0));
          Term out = mono;
          out.powers[j] += m;
          next[out] += c * binom * std::pow(a, m) * std::pow(b, p - m);
        }
      product = std::move(next);
    }
    for (const auto& [mono, c] : product) poly[mono] += c;
  }
  fit.actual_terms.clear();
  fit.actual_coefficients.resize(static_cast<Eigen::Index>(poly.size()));
  Eigen::Index i = 0;
  for (const auto& [mono, c] : poly) {
    fit.actual_terms.push_back(mono);
    fit.actual_coefficients[i++] = c;
  }
}

/// One least-squares fit of the given terms; everything but elimination.
RsmFit fit_terms(const std::vector<Factor>& factors, const Eigen::MatrixXd& coded, const Eigen::VectorXd& y,
                 std::vector<Term> terms, const RsmOptions& o, const std::string& response) {
  std::vector<std::string> names;
  for (const auto& f : factors) names.push_back(f.name);
  const auto n = coded.rows();
  const auto p = static_cast<Eigen::Index>(terms.size());
  if (n < p)
    throw RsmError(fmt::format("{} runs cannot fit a model of {} terms: add runs or drop terms", n, p));
  const Eigen::MatrixXd x = model_matrix(coded, terms);
  check_rank(x, terms, names);

  RsmFit fit;
  fit.factors = factors;
  fit.response = response;
  fit.terms = std::move(terms);
  fit.coded = coded;
  fit.y = y;
  fit.n = static_cast<int>(n);
  fit.confidence = o.confidence;
  const Eigen::MatrixXd xtx_inv = (x.transpose() * x).ldlt().solve(Eigen::MatrixXd::Identity(p, p));
  fit.coefficients = x.colPivHouseholderQr().solve(y);
  fit.fitted = x * fit.coefficients;
  fit.residuals = y - fit.fitted;
  fit.leverage = (x * xtx_inv).cwiseProduct(x).rowwise().sum();
  fit.mean = y.mean();

  const int df_res = static_cast<int>(n - p);
  AnovaTable& a = fit.anova;
  a.total = {"Cor Total", (y.array() - fit.mean).square().sum(), static_cast<int>(n - 1)};
  a.total.mean_square = NAN;  // not a tested source: left blank like Design-Expert
  a.residual = {"Residual", fit.residuals.squaredNorm(), df_res};
  a.residual.mean_square = df_res > 0 ? a.residual.sum_of_squares / df_res : NAN;
  const double ms_res = a.residual.mean_square;
  a.model = {"Model", std::max(0.0, a.total.sum_of_squares - a.residual.sum_of_squares), static_cast<int>(p - 1)};
  test_against(a.model, ms_res, df_res);
  // Partial (Type III) sum of squares of a one-column term: b^2 / [(X^T X)^-1]_jj, the growth of the
  // residual sum when that column alone is dropped.
  for (Eigen::Index j = 1; j < p; ++j) {
    AnovaRow row{fit.terms[static_cast<std::size_t>(j)].name(names),
                 fit.coefficients[j] * fit.coefficients[j] / xtx_inv(j, j), 1};
    test_against(row, ms_res, df_res);
    a.terms.push_back(row);
  }
  // Pure error: runs at identical coded settings.
  std::vector<int> group(static_cast<std::size_t>(n), -1);
  int groups = 0;
  for (Eigen::Index i = 0; i < n; ++i) {
    if (group[i] >= 0) continue;
    group[i] = groups;
    for (Eigen::Index m = i + 1; m < n; ++m)
      if (group[m] < 0 && (coded.row(i) - coded.row(m)).cwiseAbs().maxCoeff() < o.replicate_tolerance) group[m] = groups;
    ++groups;
  }
  std::vector<double> sum(groups, 0.0), count(groups, 0.0);
  for (Eigen::Index i = 0; i < n; ++i) sum[group[i]] += y[i], count[group[i]] += 1;
  double ss_pe = 0;
  for (Eigen::Index i = 0; i < n; ++i) ss_pe += std::pow(y[i] - sum[group[i]] / count[group[i]], 2);
  a.pure_error = {"Pure Error", ss_pe, static_cast<int>(n - groups)};
  a.pure_error.mean_square = a.pure_error.df > 0 ? ss_pe / a.pure_error.df : NAN;
  a.lack_of_fit = {"Lack of Fit", std::max(0.0, a.residual.sum_of_squares - ss_pe), df_res - a.pure_error.df};
  a.has_lack_of_fit = a.pure_error.df > 0 && a.lack_of_fit.df > 0;
  if (a.lack_of_fit.df > 0) test_against(a.lack_of_fit, a.pure_error.mean_square, a.pure_error.df);
  if (a.lack_of_fit.df <= 0) a.lack_of_fit.mean_square = NAN;

  fit.std_dev = std::sqrt(ms_res);
  fit.std_errors = (ms_res * xtx_inv.diagonal()).cwiseSqrt();
  fit.vif.resize(p);
  for (Eigen::Index j = 0; j < p; ++j) {
    const double spread = (x.col(j).array() - x.col(j).mean()).square().sum();
    fit.vif[j] = j == 0 || spread == 0 ? 1.0 : xtx_inv(j, j) * spread;
  }
  const double t = df_res > 0 ? boost::math::quantile(boost::math::complement(
                                    boost::math::students_t_distribution<double>(df_res), (1 - o.confidence) / 2))
                              : NAN;
  for (Eigen::Index j = 0; j < p; ++j)
    fit.confidence_intervals.emplace_back(fit.coefficients[j] - t * fit.std_errors[j],
                                          fit.coefficients[j] + t * fit.std_errors[j]);
  const double sst = a.total.sum_of_squares;
  if (sst > 0) {
    fit.r_squared = 1 - a.residual.sum_of_squares / sst;
    if (df_res > 0) fit.adjusted_r_squared = 1 - ms_res / (sst / static_cast<double>(n - 1));
  }
  // PRESS: the leave-one-out residual of run i is e_i / (1 - h_i); undefined when a run alone fixes a term.
  if ((fit.leverage.array() < 1 - 1e-10).all()) {
    fit.press = (fit.residuals.array() / (1 - fit.leverage.array())).square().sum();
    if (sst > 0) fit.predicted_r_squared = 1 - fit.press / sst;
  }
  if (fit.mean != 0) fit.cv_percent = 100 * fit.std_dev / std::abs(fit.mean);
  if (df_res > 0 && ms_res > 0)
    fit.adequate_precision = (fit.fitted.maxCoeff() - fit.fitted.minCoeff()) / std::sqrt(p * ms_res / n);
  expand_actual(fit);
  fit.message = "fitted";
  return fit;
}

}  // namespace

int Term::degree() const {
  int d = 0;
  for (const int p : powers) d += p;
  return d;
}

std::string Term::name(const std::vector<std::string>& names) const {
  std::string s;
  for (std::size_t j = 0; j < powers.size(); ++j) {
    if (powers[j] == 0) continue;
    if (!s.empty()) s += "*";
    s += j < names.size() ? names[j] : fmt::format("x{}", j + 1);
    if (powers[j] > 1) s += fmt::format("^{}", powers[j]);
  }
  return s.empty() ? "Intercept" : s;
}

double Term::evaluate(const Eigen::VectorXd& x) const {
  double v = 1.0;
  for (std::size_t j = 0; j < powers.size(); ++j)
    for (int m = 0; m < powers[j]; ++m) v *= x[static_cast<Eigen::Index>(j)];
  return v;
}

bool Term::operator<(const Term& o) const {
  // Design-Expert's order: intercept, linear, interactions, then pure powers; within a group by factor.
  const int d = degree(), od = o.degree();
  if (d != od) return d < od;
  const int m = *std::max_element(powers.begin(), powers.end());
  const int om = *std::max_element(o.powers.begin(), o.powers.end());
  if (m != om) return m < om;
  return powers > o.powers;
}

Term parse_term(const std::string& text, const std::vector<std::string>& names) {
  Term t{std::vector<int>(names.size(), 0)};
  std::size_t start = 0;
  while (start <= text.size()) {
    const auto end = std::min(text.find('*', start), text.size());
    std::string part = text.substr(start, end - start);
    part.erase(std::remove(part.begin(), part.end(), ' '), part.end());
    int power = 1;
    if (const auto caret = part.find('^'); caret != std::string::npos) {
      try {
        power = std::stoi(part.substr(caret + 1));
      } catch (const std::exception&) {
        power = 0;
      }
      if (power < 1 || power > 4) throw RsmError(fmt::format("term '{}': bad power in '{}'", text, part));
      part.erase(caret);
    }
    const auto it = std::find(names.begin(), names.end(), part);
    if (it == names.end())
      throw RsmError(fmt::format("term '{}': '{}' is not a factor (factors: {})", text, part, fmt::join(names, ", ")));
    t.powers[static_cast<std::size_t>(it - names.begin())] += power;
    start = end + 1;
  }
  return t;
}

bool RsmOptions::IsValid(std::string* error) const {
  auto fail = [&](std::string why) {
    if (error) *error = std::move(why);
    return false;
  };
  if (!(eliminate_p >= 0 && eliminate_p < 1)) return fail(fmt::format("eliminate_p = {}: expected 0 <= p < 1", eliminate_p));
  if (!(replicate_tolerance >= 0)) return fail("replicate_tolerance must be >= 0");
  if (!(confidence > 0 && confidence < 1)) return fail(fmt::format("confidence = {}: expected 0 < c < 1", confidence));
  return true;
}

RsmFit fit_rsm(const std::vector<Factor>& factors, const Eigen::MatrixXd& actual, const Eigen::VectorXd& y,
               const RsmOptions& o, const std::string& response) {
  std::string error;
  if (!o.IsValid(&error)) throw RsmError(error);
  try {
    detail::check_factors(factors);
  } catch (const DesignError& e) {
    throw RsmError(e.what());
  }
  if (actual.cols() != static_cast<Eigen::Index>(factors.size()) || actual.rows() != y.size())
    throw RsmError(fmt::format("runs are {} x {} and the response has {} values for {} factors", actual.rows(),
                               actual.cols(), y.size(), factors.size()));
  if (!actual.allFinite() || !y.allFinite()) throw RsmError("runs and responses must be finite numbers");
  if (y.size() > 0 && y.maxCoeff() == y.minCoeff())  // every sum of squares 0: R^2 and F are 0/0
    throw RsmError(fmt::format("the response{} is the same ({:.6g}) in every run: nothing to fit",
                               response.empty() ? "" : " '" + response + "'", y[0]));
  std::vector<std::string> names;
  for (const auto& f : factors) names.push_back(f.name);
  const Eigen::MatrixXd coded = detail::to_coded(factors, actual);
  std::vector<Term> terms = model_terms(o, names);
  std::vector<std::string> eliminated;
  RsmFit fit = fit_terms(factors, coded, y, terms, o, response);
  while (o.eliminate_p > 0 && fit.anova.residual.df > 0) {
    // The worst removable term: not contained in another term when the model must stay hierarchical.
    int worst = -1;
    double worst_p = o.eliminate_p;
    for (std::size_t j = 1; j < fit.terms.size(); ++j) {
      const double pj = fit.anova.terms[j - 1].p;
      if (!(pj > worst_p)) continue;
      const bool needed = o.hierarchical && std::any_of(fit.terms.begin(), fit.terms.end(),
                                                        [&](const Term& t) { return contains(t, fit.terms[j]); });
      if (!needed) worst = static_cast<int>(j), worst_p = pj;
    }
    if (worst < 0) break;
    eliminated.push_back(fmt::format("{} (p = {:.4g})", fit.terms[worst].name(names), worst_p));
    terms = fit.terms;
    terms.erase(terms.begin() + worst);
    fit = fit_terms(factors, coded, y, terms, o, response);
  }
  fit.eliminated = eliminated;
  return fit;
}

double RsmFit::predict_coded(const Eigen::VectorXd& z) const {
  if (z.size() != static_cast<Eigen::Index>(factors.size()))
    throw RsmError(fmt::format("a point of {} values for {} factors", z.size(), factors.size()));
  double v = 0;
  for (std::size_t t = 0; t < terms.size(); ++t) v += coefficients[static_cast<Eigen::Index>(t)] * terms[t].evaluate(z);
  return v;
}

double RsmFit::predict(const Eigen::VectorXd& x) const {
  if (x.size() != static_cast<Eigen::Index>(factors.size()))
    throw RsmError(fmt::format("a point of {} values for {} factors", x.size(), factors.size()));
  Eigen::VectorXd z(x.size());
  for (Eigen::Index j = 0; j < x.size(); ++j) z[j] = factors[static_cast<std::size_t>(j)].to_coded(x[j]);
  return predict_coded(z);
}

Eigen::VectorXd RsmFit::linear_coefficients() const {
  Eigen::VectorXd b = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(factors.size()));
  for (std::size_t t = 0; t < terms.size(); ++t)
    if (terms[t].degree() == 1)
      for (std::size_t j = 0; j < factors.size(); ++j)
        if (terms[t].powers[j] == 1) b[static_cast<Eigen::Index>(j)] = coefficients[static_cast<Eigen::Index>(t)];
  return b;
}

}  // namespace demcal::calib
