// Curve fitting and inversion: the calibration's "sweep-fit-invert" step.
//
// A calibration sweeps one deck parameter, measures the virtual test at each value, fits a curve
// through the pairs and reads the parameter off at the lab value. The paper (Song et al. 2025) fits
// the parameter as a function of the measurement and evaluates it at the lab reading:
//
//   // x = simulated sliding angle (deg), y = static friction used in the run
//   FitResult f = fit_curve(theta, mu, CurveModel::quadratic);
//   if (!f.converged) std::cerr << f.message;
//   Prediction p = predict(f, 46.1);          // mu at the lab angle, with its standard error
//   std::cout << f.text();                    // equation, parameters +- std errors, CIs, R^2, AICc
//
// or the other way round, fitting the measurement as a function of the parameter and inverting:
//
//   FitResult g = fit_curve_auto(mu, theta);  // model chosen by AICc
//   Inversion inv = invert_curve(g, 46.1);    // mu at which the curve gives 46.1 deg, +- delta method
//
// Values are used in whatever unit they were given (deg, mm): fitting is unit-agnostic, and the
// paper's equations are written in those units.
//
// Warnings:
// - The covariance, standard errors and intervals are the usual linearised (Wald) ones,
//   s^2 (J^T J)^-1 with s^2 = RSS / (n - p). They are exact for the polynomials and good for the
//   nonlinear models when the noise is small compared to the curvature of the model over the data.
// - With a robust loss the covariance uses the loss's weights at the solution; treat it as approximate.
// - Invalid input (sizes differ, non-finite values, n <= p, power with x <= 0) throws FitError;
//   a fit that ran but did not converge returns converged = false with the reason in `message`.
#pragma once

#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "demcal/io/diagnostics.hpp"  // io::InputError, which read_xy_csv throws

namespace demcal::calib {

/// Input a fit or an inversion cannot work with (maps to exit code 2 in the demcal command).
struct FitError : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

/// The curve families. Parameter names are those of the equations below.
enum class CurveModel {
  linear,       ///< y = a + b x
  quadratic,    ///< y = a + b x + c x^2   (the paper's mu(theta) and e(h))
  cubic,        ///< y = a + b x + c x^2 + d x^3
  exponential,  ///< y = a + b c^x, c > 0  (the paper's mu_r(L))
  power,        ///< y = a x^b, needs every x > 0 (no offset: add one by shifting y yourself)
  logistic      ///< y = d + a / (1 + exp(-b (x - c))), b > 0 (a < 0 for a falling curve)
};

/// Every model, in the order above.
const std::vector<CurveModel>& all_curve_models();
/// "linear", "quadratic", "cubic", "exponential", "power", "logistic".
std::string to_string(CurveModel m);
/// The inverse of to_string, also accepting "line", "poly1", "poly2", "poly3", "exp", "sigmoid"
/// (case-insensitive); nullopt otherwise.
std::optional<CurveModel> curve_model_from_string(std::string_view name);
/// Number of parameters p of the model (2, 3, 4, 3, 2, 4).
int parameter_count(CurveModel m);
/// Names of the parameters in order: {"a", "b", ...}.
std::vector<std::string> parameter_names(CurveModel m);

struct FitOptions {
  /// Models fit_curve_auto tries. Empty = every model that has enough points (n >= p + 1, and for
  /// the AICc n >= p + 3) and whose domain holds the data (power: x > 0).
  std::vector<CurveModel> candidates;

  /// Robust loss on each residual r (Ceres' HuberLoss / CauchyLoss): `none` is least squares;
  /// `huber` is quadratic up to |r| = loss_scale and linear beyond; `cauchy` grows like
  /// log(1 + (r / loss_scale)^2), so a gross outlier has almost no pull. Use one when a sweep has
  /// a few failed runs. R^2, RMSE and AICc are always reported on the plain residuals.
  enum class Loss { none, huber, cauchy };
  Loss loss = Loss::none;

  /// Residual size (in y units) where the robust loss starts to discount a point. 0 = automatic:
  /// 1.345 (huber) or 2.385 (cauchy) times sigma, the noise estimated robustly as
  /// 1.4826 * median(|r|) of a plain least-squares fit (the classic 95 %-efficiency choices).
  double loss_scale = 0.0;

  /// Level of the confidence intervals of the parameters (two-sided, Student t with n - p dof).
  double confidence = 0.95;

  /// How fit_curve_auto ranks the candidates: corrected Akaike (AICc, default, better for the
  /// small samples of a sweep) or Bayesian (BIC, prefers fewer parameters when n is large).
  enum class Criterion { aicc, bic };
  Criterion criterion = Criterion::aicc;

  /// Iteration limit of the Levenberg-Marquardt solve of each start (Ceres' max_num_iterations).
  int max_iterations = 200;

  /// True when every field is usable; otherwise false with the reason in *error (may be null).
  bool IsValid(std::string* error) const;
};

/// One candidate of an automatic choice.
struct CandidateScore {
  CurveModel model = CurveModel::linear;
  bool fitted = false;     ///< false when skipped (too few points, x outside the domain)
  bool converged = false;
  double rss = 0, aicc = 0, bic = 0;
  bool chosen = false;
  std::string message;     ///< why it was skipped, or the solver's message
};

/// A plain record of a fit. Before a fit (default-constructed) converged = false and message says
/// "fit_curve was not called"; numbers are NaN.
struct FitResult {
  CurveModel model = CurveModel::linear;
  std::vector<std::string> parameter_names;
  Eigen::VectorXd parameters, std_errors;  ///< std_errors: sqrt of the covariance's diagonal
  Eigen::MatrixXd covariance;              ///< s^2 (J^T J)^-1, NaN when J is rank deficient
  double confidence = 0.95;                ///< level of confidence_intervals
  std::vector<std::pair<double, double>> confidence_intervals;  ///< per parameter, Student t
  int n = 0;                 ///< points
  int dof = 0;               ///< n - p
  double rss = NAN;          ///< residual sum of squares (plain residuals)
  double tss = NAN;          ///< total sum of squares about the mean of y
  double r_squared = NAN;    ///< 1 - RSS/TSS
  double adjusted_r_squared = NAN;  ///< 1 - (RSS/(n-p)) / (TSS/(n-1))
  double rmse = NAN;         ///< sqrt(RSS/n)
  double residual_std = NAN; ///< s = sqrt(RSS/(n-p)), the noise estimate used for the covariance
  /// n ln(RSS/n) + 2k + 2k(k+1)/(n-k-1) with k = p + 1 (the noise variance counts); +inf when
  /// n <= k + 1. RSS is floored at n (1e-10 max|y|)^2 so that exact fits rank by their penalty.
  double aicc = NAN;
  double bic = NAN;          ///< n ln(RSS/n) + k ln n, same k and floor
  std::vector<double> x, y;          ///< the data, as given
  std::vector<double> residuals;     ///< y_i - f(x_i)
  double x_min = NAN, x_max = NAN;   ///< data range (inversion prefers roots inside it)
  bool converged = false;            ///< the solver reported convergence
  int iterations = 0;                ///< Levenberg-Marquardt iterations of the best start
  std::string loss = "none";         ///< "none", "huber (scale 0.01)", ...
  std::string message = "fit_curve was not called";
  std::vector<CandidateScore> candidates;  ///< fit_curve_auto only, in the order tried

  /// f(x) with the fitted parameters.
  double evaluate(double x) const;
  /// df/dx at x.
  double derivative(double x) const;
  /// df/dp_i at x (the gradient used by predict and invert_curve).
  Eigen::VectorXd parameter_gradient(double x) const;
  /// The fitted equation with 4 significant digits, e.g. "y = -0.023 + 0.013 x + 0.0001 x^2";
  /// `x_name`/`y_name` replace x and y.
  std::string equation(const std::string& x_name = "x", const std::string& y_name = "y") const;
  /// One line: model, R^2, RMSE, AICc, convergence.
  std::string brief() const;
  /// Full report: equation, parameter table (value, std error, CI), statistics, candidates.
  std::string text() const;
  /// The same as JSON (NaN and infinities as null).
  std::string json() const;
};

/// Least-squares (or robust) fit of y = f(x) with the given model. Polynomials start from the
/// exact linear least-squares solution; nonlinear models from a grid over their nonlinear
/// parameter(s) with the linear ones solved exactly (variable projection), refined by Ceres'
/// Levenberg-Marquardt from the best starts. Throws FitError on invalid options or data
/// (sizes differ, non-finite values, n <= p, power with x <= 0).
FitResult fit_curve(const std::vector<double>& x, const std::vector<double>& y, CurveModel model,
                    const FitOptions& options = {});

/// Fit every candidate (options.candidates, or all that apply) and return the best by
/// options.criterion (lowest AICc or BIC, converged fits preferred), with every candidate's score
/// in `candidates`. Throws FitError when no candidate applies.
FitResult fit_curve_auto(const std::vector<double>& x, const std::vector<double>& y,
                         const FitOptions& options = {});

/// The fitted mean at x with its uncertainty (delta method, g^T C g with g = df/dp).
struct Prediction {
  double x = NAN;
  double value = NAN;           ///< f(x)
  double std_error = NAN;       ///< of the fitted mean
  double prediction_std = NAN;  ///< of a new observation: sqrt(std_error^2 + s^2)
  std::pair<double, double> interval{NAN, NAN};  ///< confidence interval of the mean, Student t
  bool inside_data_range = false;
};

/// Evaluate a fit at x (the paper's way: the parameter read off at the lab measurement).
/// `confidence` is the level of `interval`.
Prediction predict(const FitResult& fit, double x, double confidence = 0.95);

/// The x at which the fitted curve equals a target.
struct Inversion {
  double x = NAN;
  double std_error = NAN;  ///< delta method: parameters' covariance plus the target's own std
  std::pair<double, double> interval{NAN, NAN};  ///< x -+ t * std_error (Student t, n - p dof)
  double slope = NAN;      ///< df/dx at the root
  bool inside_data_range = false;
  std::vector<double> other_roots;  ///< further solutions found in the search window
  std::string message;     ///< how the root was chosen
};

/// Solve f(x) = y_target. Roots are searched in the data range and, failing that, up to one data
/// range beyond each end (extrapolation); inside the data range is preferred; among several the
/// one nearest the data point whose y is closest to the target. The standard error combines the
/// fit's covariance through dx/dp = -(df/dp)/(df/dx) with the target's own standard deviation
/// y_target_std / |df/dx|. Throws FitError when no root exists in the window (the message gives
/// the range of y the curve covers there) or the fit has no parameters.
Inversion invert_curve(const FitResult& fit, double y_target, double y_target_std = 0.0,
                       double confidence = 0.95);

/// The monotone sequence closest to y in weighted least squares: non-decreasing when `increasing`,
/// else non-increasing (pool adjacent violators; runs that break the order become their weighted
/// mean). For a response physics says is monotone but the repeats are too few to show: 35.8, 40.0,
/// 41.0, 36.0 with equal weights gives 35.8, 39.0, 39.0, 39.0. Throws FitError when the sizes
/// differ or a weight is not positive.
std::vector<double> isotonic_regression(const std::vector<double>& y, const std::vector<double>& w, bool increasing);

/// Two numeric columns of a CSV file, as read by read_xy_csv.
struct XYData {
  std::vector<double> x, y;
  std::string x_name, y_name;  ///< header names without the unit ("theta")
  std::string x_unit, y_unit;  ///< the bracketed units ("deg"), empty when none
  std::vector<int> lines;      ///< 1-based file line of each point
};

/// Read two columns of a CSV file with a header row. Cells are separated by commas (or by ';' or
/// tabs when the header has no comma); "double-quoted" cells may hold separators; blank lines and
/// lines starting with '#' are skipped. A header cell may carry a unit in brackets, "theta [deg]";
/// a column is selected by its name with or without the unit, or by its 1-based number. Values are
/// taken as written (the unit is a label, no conversion). Every problem of the file (missing
/// column, short row, non-numeric cell) is collected and thrown as io::InputError with file and
/// line ("data.csv:7: row[@theta]: found \"abc\", expected a number").
XYData read_xy_csv(const std::string& path, const std::string& x_column, const std::string& y_column);
/// The same from text; `file_name` is used in messages.
XYData read_xy_csv_string(const std::string& text, const std::string& x_column,
                          const std::string& y_column, const std::string& file_name);

}  // namespace demcal::calib
