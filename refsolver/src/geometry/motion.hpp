// Prescribed rigid motion of a wall from its stacked kinematics, integrated in closed form (internal).
#pragma once

#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "demcal/io/deck.hpp"

namespace demcal::refsolver::geometry {

/// Rigid motion x_world = R x_own + T of one wall. All kinematics active at a time act together:
///   dx/dt = sum_j v_j + sum_k w_k n_k x (x - a_k(t)),
/// a_k(t) = the axis point moved by the translations listed before rotation k. Between window
/// boundaries the coefficients are constant (the axis points move linearly), so the ODE is solved
/// exactly per piece; set_time composes the pieces from t = 0.
class Motion {
 public:
  /// Throws std::invalid_argument for a zero rotation axis or a window with end < start.
  explicit Motion(const std::vector<io::Kinematic>& kinematics);

  /// Pose and velocity field at time t (s; t < 0 is 0).
  void set_time(double t);

  bool moves() const { return !kin_.empty(); }
  const Eigen::Matrix3d& rotation() const { return R_; }
  const Eigen::Vector3d& translation() const { return T_; }
  /// Angular velocity at the current time, rad/s, world.
  const Eigen::Vector3d& omega() const { return omega_; }
  /// Velocity of the material point at world point p, m/s: v0 + omega x p.
  Eigen::Vector3d velocity_at(const Eigen::Vector3d& p) const { return v0_ + omega_.cross(p); }

 private:
  struct Kin {
    bool rotation;
    Eigen::Vector3d velocity;    // translation, m/s
    Eigen::Vector3d axis_point;  // rotation, at t = 0
    Eigen::Vector3d w;           // rotation: angular_velocity * unit axis, rad/s
    double start, end;
  };
  // Axis point of rotation k at time tau (moved by the earlier translations up to tau).
  Eigen::Vector3d axis_point(std::size_t k, double tau) const;
  bool active(const Kin& k, double tau) const { return k.start <= tau && tau < k.end; }

  std::vector<Kin> kin_;
  std::vector<double> breaks_;  // scratch for set_time, sized once
  Eigen::Matrix3d R_ = Eigen::Matrix3d::Identity();
  Eigen::Vector3d T_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d omega_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d v0_ = Eigen::Vector3d::Zero();
};

/// Coefficients of one constant-coefficient piece of duration s with angular velocity w
/// (Omega = [w]x, x = |w| s): the rotation exp(s Omega) and the integrals
///   A = int_0^s exp(u Omega) du,   B = int_0^s u exp(u Omega) du,
/// each as alpha I + beta Omega + gamma Omega^2, accurate to rounding for every x (a Taylor series
/// below x = 0.5, where the closed forms lose digits to cancellation).
struct ScrewPiece {
  Eigen::Matrix3d R, A, B;
};
ScrewPiece screw_piece(const Eigen::Vector3d& w, double s);

}  // namespace demcal::refsolver::geometry
