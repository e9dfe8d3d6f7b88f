// Response-surface regression with the analysis of variance Design-Expert users read.
//
// A polynomial in the coded factors (see doe.hpp) is fitted by least squares, then judged term by
// term (partial, "Type III" sums of squares: what the residual sum grows by when the term alone is
// dropped), with lack of fit against pure error from replicated runs, and the usual summary:
//
//   RsmData d = read_rsm_csv("bbd.csv", {"X1", "X2", "X3"}, "error");
//   RsmOptions o;                       // second order, no elimination
//   RsmFit fit = fit_rsm(d.factors, d.actual, d.y, o, d.response);
//   std::cout << fit.text();            // ANOVA table, R^2s, coefficients, both equations
//   double y = fit.predict(Eigen::Vector3d(0.65, 1.1, 1.1));   // actual units
//
// Definitions (n runs, p model terms with the intercept, e residuals, h leverages):
//   SS_total = sum (y - mean y)^2, SS_residual = sum e^2, SS_model = SS_total - SS_residual;
//   SS_pure_error from groups of runs at identical settings, SS_lack_of_fit = SS_residual - SS_pe;
//   F = MS_source / MS_residual (lack of fit: MS_lof / MS_pe), p = P(F(df1, df2) > F) (Boost.Math);
//   R^2 = 1 - SS_res/SS_tot, adjusted 1 - (SS_res/(n-p)) / (SS_tot/(n-1)),
//   PRESS = sum (e_i / (1 - h_i))^2, predicted R^2 = 1 - PRESS/SS_tot;
//   C.V. % = 100 sqrt(MS_res) / mean y; adequate precision = (max yhat - min yhat) / sqrt(p MS_res / n)
//   (the signal to noise ratio Design-Expert reports; above 4 is adequate).
//
// Warnings:
// - Terms are fitted in coded units; the actual-units equation is the same polynomial expanded, so
//   its coefficients are not comparable in size (use the coded ones to rank effects).
// - A model with as many terms as runs has no residual: F and p are NaN.
// - Aliased terms (a singular model matrix) throw RsmError naming them.
#pragma once

#include <cmath>
#include <stdexcept>
#include <utility>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "demcal/calib/doe.hpp"
#include "demcal/io/diagnostics.hpp"  // io::InputError, which read_rsm_csv throws

namespace demcal::calib {

/// Input a response-surface fit cannot work with (exit code 2 in the demcal command).
struct RsmError : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

/// One monomial of the model: the power of each factor (all zero = the intercept).
struct Term {
  std::vector<int> powers;

  int degree() const;
  /// "Intercept", "X1", "X1*X2", "X1^2" with the given factor names.
  std::string name(const std::vector<std::string>& factor_names) const;
  /// The monomial's value at a point (coded or actual, as given).
  double evaluate(const Eigen::VectorXd& x) const;
  bool operator==(const Term& o) const { return powers == o.powers; }
  bool operator<(const Term& o) const;
};

/// Parse "X1", "X1*X2", "X1^2", "X1*X2*X3", "X1^2*X2" against factor names; throws RsmError
/// naming the unknown factor.
Term parse_term(const std::string& text, const std::vector<std::string>& factor_names);

struct RsmOptions {
  /// Model when `terms` is empty: linear (first order), two_factor_interaction (linear plus every
  /// Xi*Xj), quadratic (second order: linear, interactions and squares).
  enum class Order { linear, two_factor_interaction, quadratic };
  Order order = Order::quadratic;

  /// Explicit model terms ("X1", "X1*X2", "X2^2"); the intercept is always included. Overrides
  /// `order` when not empty.
  std::vector<std::string> terms;

  /// Backward elimination: while some term's p-value exceeds this, drop the worst one and refit.
  /// 0 = keep every term. 0.1 is Design-Expert's usual "alpha out".
  double eliminate_p = 0.0;
  /// During elimination keep the model hierarchical: a term stays while a higher term contains it
  /// (X1 stays while X1*X2 or X1^2 does).
  bool hierarchical = true;

  /// Two runs belong to the same pure-error group when all their coded settings differ by less
  /// than this.
  double replicate_tolerance = 1e-6;

  /// Level of the coefficients' confidence intervals (two-sided Student t, residual dof).
  double confidence = 0.95;

  /// True when every field is usable; otherwise false with the reason in *error (may be null).
  bool IsValid(std::string* error) const;
};

/// One row of the ANOVA table. F and p are NaN where they do not apply (residual, total).
struct AnovaRow {
  std::string source;
  double sum_of_squares = 0.0;
  int df = 0;
  double mean_square = 0.0;
  double f = NAN;
  double p = NAN;
};

struct AnovaTable {
  AnovaRow model;                ///< all terms but the intercept together
  std::vector<AnovaRow> terms;   ///< one per non-intercept term, in model order (partial SS)
  AnovaRow residual;
  AnovaRow lack_of_fit;          ///< df = 0 when there is no pure error to test against
  AnovaRow pure_error;           ///< df = 0 without replicated runs
  AnovaRow total;                ///< corrected total (about the mean)
  bool has_lack_of_fit = false;  ///< both pure error and lack of fit have dof > 0
};

/// A fitted response surface. Default-constructed: n = 0 and `message` says fit_rsm was not called.
struct RsmFit {
  std::vector<Factor> factors;       ///< coding of each factor (names, ranges)
  std::string response = "y";
  std::vector<Term> terms;           ///< terms[0] is the intercept
  Eigen::VectorXd coefficients;      ///< coded units, per term
  Eigen::VectorXd std_errors;        ///< sqrt(MS_res (X^T X)^-1 diagonal)
  Eigen::VectorXd vif;               ///< variance inflation factor per term (intercept: 1)
  std::vector<std::pair<double, double>> confidence_intervals;
  double confidence = 0.95;
  std::vector<Term> actual_terms;    ///< the polynomial expanded in actual units
  Eigen::VectorXd actual_coefficients;
  AnovaTable anova;
  int n = 0;                         ///< runs
  double mean = NAN;                 ///< mean of the response
  double std_dev = NAN;              ///< sqrt(MS_residual)
  double r_squared = NAN, adjusted_r_squared = NAN, predicted_r_squared = NAN;
  double press = NAN;
  double cv_percent = NAN;
  double adequate_precision = NAN;
  Eigen::MatrixXd coded;             ///< the runs in coded units (n x k)
  Eigen::VectorXd y, fitted, residuals, leverage;
  std::vector<std::string> eliminated;  ///< terms removed by backward elimination, "X2*X3 (p = 0.41)"
  std::string message = "fit_rsm was not called";

  /// Predicted response at a point in coded units (size = factors).
  double predict_coded(const Eigen::VectorXd& coded_point) const;
  /// Predicted response at a point in actual units.
  double predict(const Eigen::VectorXd& actual_point) const;
  /// The linear coefficients b_1..b_k in coded units (0 for a factor without a linear term): the
  /// gradient steepest_path follows.
  Eigen::VectorXd linear_coefficients() const;
  /// "error = +0.0123 -0.0274 X1 ..." with 4 significant digits per coefficient.
  std::string equation_coded() const;
  std::string equation_actual() const;
  /// The ANOVA table, fit statistics, coefficient table and both equations.
  std::string text() const;
  /// The same fields as JSON (NaN as null).
  std::string json() const;
};

/// Fit a response surface to runs given in actual units (`actual` is n x k, columns in the order of
/// `factors`, whose ranges define the coding). With options.eliminate_p > 0 the reduced model is
/// returned and `eliminated` lists what was dropped. Throws RsmError on invalid options, sizes
/// that differ, non-finite values, fewer runs than terms, or aliased terms.
RsmFit fit_rsm(const std::vector<Factor>& factors, const Eigen::MatrixXd& actual, const Eigen::VectorXd& y,
               const RsmOptions& options = {}, const std::string& response = "y");

/// Runs and one response read from a CSV file, as read_rsm_csv returns them.
struct RsmData {
  std::vector<Factor> factors;  ///< names (without units), units, and ranges
  Eigen::MatrixXd actual;       ///< n x k
  Eigen::VectorXd y;
  std::string response;         ///< response column name (without unit)
  std::vector<int> lines;       ///< 1-based file line of each run, for messages about a row
};

/// Read factor columns and a response column from a CSV file with a header row (the format of
/// read_xy_csv: '#' comments, units in brackets, columns by name or number). Each factor's range is
/// the min and max of its column unless `ranges` gives one for it (same order as `factor_columns`;
/// a Factor with low >= high means "from the data"). Throws io::InputError with file and line on
/// bad cells, RsmError when a factor column is constant.
RsmData read_rsm_csv(const std::string& path, const std::vector<std::string>& factor_columns,
                     const std::string& response_column, const std::vector<Factor>& ranges = {});

}  // namespace demcal::calib
