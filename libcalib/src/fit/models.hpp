// The curve families as templated value functions (internal to libcalib's fitting).
//
// Each model is a struct with its parameter count fixed at compile time and one function
// `eval(p, x)` templated on the scalar, so the same code gives values (double), Ceres' residual
// Jacobians (ceres::Jet inside AutoDiffCostFunction) and the gradients df/dp, df/dx used for the
// covariance, predictions and inversion (a Jet with p + 1 derivatives).
#pragma once

#include <Eigen/Core>
#include <ceres/jet.h>

#include <cmath>
#include <vector>

#include "demcal/calib/fit.hpp"

namespace demcal::calib::fit_detail {

struct Linear {
  static constexpr int kParams = 2;
  static constexpr CurveModel kModel = CurveModel::linear;
  template <class T>
  static T eval(const T* p, const T& x) { return p[0] + p[1] * x; }
};

struct Quadratic {
  static constexpr int kParams = 3;
  static constexpr CurveModel kModel = CurveModel::quadratic;
  template <class T>
  static T eval(const T* p, const T& x) { return p[0] + x * (p[1] + x * p[2]); }
};

struct Cubic {
  static constexpr int kParams = 4;
  static constexpr CurveModel kModel = CurveModel::cubic;
  template <class T>
  static T eval(const T* p, const T& x) { return p[0] + x * (p[1] + x * (p[2] + x * p[3])); }
};

/// y = a + b c^x written as exp(x ln c): defined for c > 0 (Ceres keeps c above a lower bound).
struct Exponential {
  static constexpr int kParams = 3;
  static constexpr CurveModel kModel = CurveModel::exponential;
  template <class T>
  static T eval(const T* p, const T& x) {
    using std::exp;
    using std::log;
    return p[0] + p[1] * exp(x * log(p[2]));
  }
};

/// y = a x^b for x > 0.
struct Power {
  static constexpr int kParams = 2;
  static constexpr CurveModel kModel = CurveModel::power;
  template <class T>
  static T eval(const T* p, const T& x) {
    using std::exp;
    using std::log;
    return p[0] * exp(p[1] * log(x));
  }
};

/// y = d + a / (1 + exp(-b (x - c))), with the sigmoid evaluated on the side where exp cannot
/// overflow (an overflowing exp would turn the Jacobian into NaN far from the mid-point).
struct Logistic {
  static constexpr int kParams = 4;
  static constexpr CurveModel kModel = CurveModel::logistic;
  template <class T>
  static T eval(const T* p, const T& x) {
    using std::exp;
    const T z = p[1] * (x - p[2]);
    T s;
    if (z >= T(0.0)) {
      s = T(1.0) / (T(1.0) + exp(-z));
    } else {
      const T e = exp(z);
      s = e / (T(1.0) + e);
    }
    return p[3] + p[0] * s;
  }
};

/// Call f(ModelStruct{}) for the model; every branch must return the same type.
template <class F>
decltype(auto) visit_model(CurveModel m, F&& f) {
  switch (m) {
    case CurveModel::linear: return f(Linear{});
    case CurveModel::quadratic: return f(Quadratic{});
    case CurveModel::cubic: return f(Cubic{});
    case CurveModel::exponential: return f(Exponential{});
    case CurveModel::power: return f(Power{});
    case CurveModel::logistic: break;
  }
  return f(Logistic{});
}

/// Value, df/dp (size p) and df/dx of model M at x, by forward-mode differentiation.
template <class M>
double value_and_gradients(const double* p, double x, double* dfdp, double* dfdx) {
  using J = ceres::Jet<double, M::kParams + 1>;
  J pj[M::kParams];
  for (int i = 0; i < M::kParams; ++i) pj[i] = J(p[i], i);
  const J v = M::eval(pj, J(x, M::kParams));
  if (dfdp)
    for (int i = 0; i < M::kParams; ++i) dfdp[i] = v.v[i];
  if (dfdx) *dfdx = v.v[M::kParams];
  return v.a;
}

/// Starting points for the Levenberg-Marquardt refinement of a model, best first (at most
/// `max_starts`). Polynomials get their exact least-squares solution; the nonlinear models a grid
/// over the nonlinear parameters with the linear ones solved exactly. Data are valid (checked).
std::vector<Eigen::VectorXd> start_values(CurveModel m, const std::vector<double>& x,
                                          const std::vector<double>& y, int max_starts);

/// Minimum n for a fit: p + 1 (so that s^2 has at least one degree of freedom).
inline int min_points(CurveModel m) { return parameter_count(m) + 1; }

}  // namespace demcal::calib::fit_detail
