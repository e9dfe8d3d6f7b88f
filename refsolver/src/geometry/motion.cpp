#include "geometry/motion.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace demcal::refsolver::geometry {
namespace {

Eigen::Matrix3d skew(const Eigen::Vector3d& w) {
  Eigen::Matrix3d m;
  m << 0, -w.z(), w.y(), w.z(), 0, -w.x(), -w.y(), w.x(), 0;
  return m;
}

// The five even functions of x the piece needs, by series (x < 0.5) or closed form:
//   f0 = sin x / x,  f1 = (1 - cos x) / x^2,  f2 = (x - sin x) / x^3,
//   g1 = (sin x - x cos x) / x^3,  g2 = (x^2/2 + 1 - cos x - x sin x) / x^4.
// Series terms (n >= 0, y = x^2): f0: (-y)^n/(2n+1)!, f1: (-y)^n/(2n+2)!, f2: (-y)^n/(2n+3)!,
// g1: (-y)^n (2n+2)/(2n+3)!, g2: (-y)^n (2n+3)/(2n+4)!. At x = 0.5, 9 terms reach 1e-30.
struct Coeffs {
  double f0, f1, f2, g1, g2;
};
Coeffs coeffs(double x) {
  Coeffs c{};
  if (x < 0.5) {
    const double y = x * x;
    double p = 1.0;  // (-y)^n
    double fact = 1.0;  // (2n+1)!
    for (int n = 0; n < 10; ++n) {
      const double f1n = fact * (2 * n + 2);          // (2n+2)!
      const double f2n = f1n * (2 * n + 3);           // (2n+3)!
      const double f3n = f2n * (2 * n + 4);           // (2n+4)!
      c.f0 += p / fact;
      c.f1 += p / f1n;
      c.f2 += p / f2n;
      c.g1 += p * (2 * n + 2) / f2n;
      c.g2 += p * (2 * n + 3) / f3n;
      p *= -y;
      fact = f2n;  // (2(n+1)+1)! = (2n+3)!
    }
    return c;
  }
  const double s = std::sin(x), co = std::cos(x);
  const double x2 = x * x, x3 = x2 * x;
  c.f0 = s / x;
  c.f1 = (1.0 - co) / x2;
  c.f2 = (x - s) / x3;
  c.g1 = (s - x * co) / x3;
  c.g2 = (0.5 * x2 + 1.0 - co - x * s) / (x2 * x2);
  return c;
}

// Length of [start, end) ∩ [0, tau).
double overlap(double start, double end, double tau) {
  return std::max(0.0, std::min(end, tau) - std::max(start, 0.0));
}

}  // namespace

ScrewPiece screw_piece(const Eigen::Vector3d& w, double s) {
  const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
  const Eigen::Matrix3d W = skew(w), W2 = W * W;
  const Coeffs k = coeffs(w.norm() * s);
  const double s2 = s * s, s3 = s2 * s, s4 = s3 * s;
  return {I + s * k.f0 * W + s2 * k.f1 * W2,
          s * I + s2 * k.f1 * W + s3 * k.f2 * W2,
          0.5 * s2 * I + s3 * k.g1 * W + s4 * k.g2 * W2};
}

Motion::Motion(const std::vector<io::Kinematic>& kinematics) {
  for (const auto& k : kinematics) {
    if (!(k.end >= k.start)) throw std::invalid_argument("kinematic window has end < start");
    Kin m{};
    m.rotation = k.kind == io::Kinematic::Kind::rotation;
    m.velocity = Eigen::Vector3d(k.velocity[0], k.velocity[1], k.velocity[2]);
    m.axis_point = Eigen::Vector3d(k.axis_point[0], k.axis_point[1], k.axis_point[2]);
    m.w.setZero();
    if (m.rotation) {
      const Eigen::Vector3d n(k.axis[0], k.axis[1], k.axis[2]);
      if (!(n.norm() > 0.0)) throw std::invalid_argument("rotation axis is zero");
      m.w = k.angular_velocity * n.normalized();
    }
    m.start = k.start;
    m.end = k.end;
    kin_.push_back(m);
  }
  breaks_.reserve(2 * kin_.size() + 2);
  set_time(0.0);
}

Eigen::Vector3d Motion::axis_point(std::size_t k, double tau) const {
  Eigen::Vector3d a = kin_[k].axis_point;
  for (std::size_t j = 0; j < k; ++j)
    if (!kin_[j].rotation) a += kin_[j].velocity * overlap(kin_[j].start, kin_[j].end, tau);
  return a;
}

void Motion::set_time(double t) {
  t = std::max(t, 0.0);
  R_.setIdentity();
  T_.setZero();
  breaks_.clear();
  breaks_.push_back(0.0);
  for (const auto& k : kin_) {
    if (k.start > 0.0 && k.start < t) breaks_.push_back(k.start);
    if (k.end > 0.0 && k.end < t) breaks_.push_back(k.end);
  }
  breaks_.push_back(t);
  std::sort(breaks_.begin(), breaks_.end());

  // One piece per pair of consecutive breaks: the active set is constant on [t0, t1).
  for (std::size_t i = 0; i + 1 < breaks_.size(); ++i) {
    const double t0 = breaks_[i], s = breaks_[i + 1] - t0;
    if (!(s > 0.0)) continue;
    Eigen::Vector3d w = Eigen::Vector3d::Zero(), c0 = Eigen::Vector3d::Zero(),
                    c1 = Eigen::Vector3d::Zero();
    Eigen::Vector3d drift = Eigen::Vector3d::Zero();  // velocity of axis points: earlier translations
    for (std::size_t k = 0; k < kin_.size(); ++k) {
      const Kin& m = kin_[k];
      const bool on = active(m, t0);
      if (!m.rotation) {
        if (on) {
          c0 += m.velocity;
          drift += m.velocity;
        }
        continue;
      }
      if (!on) continue;
      // w n x (x - a(t0) - u s') = w n x x - w n x a(t0) - (w n x u) s'
      w += m.w;
      c0 -= m.w.cross(axis_point(k, t0));
      c1 -= m.w.cross(drift);
    }
    // x(s) = exp(s W) x0 + A c0 + (s A - B) c1, applied to the pose (R, T).
    const ScrewPiece p = screw_piece(w, s);
    T_ = p.R * T_ + p.A * c0 + (s * p.A - p.B) * c1;
    R_ = p.R * R_;
  }

  omega_.setZero();
  v0_.setZero();
  for (std::size_t k = 0; k < kin_.size(); ++k) {
    const Kin& m = kin_[k];
    if (!active(m, t)) continue;
    if (m.rotation) {
      omega_ += m.w;
      v0_ -= m.w.cross(axis_point(k, t));
    } else {
      v0_ += m.velocity;
    }
  }
}

}  // namespace demcal::refsolver::geometry
