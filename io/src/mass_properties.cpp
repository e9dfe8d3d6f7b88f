// Mass properties of the union of a template's spheres (overlaps counted once).
//
// Everything is first computed as volume moments about a reference point p (the centre of the
// spheres' bounding box, so that shifting to the centre of mass does not cancel digits):
//     V = ∫ dV,   m = ∫ (r - p) dV,   S = ∫ (r - p)(r - p)^T dV,
// then mass = rho V, centre of mass = p + m / V, inertia about it = rho (tr(S') 1 - S') with
// S' = S - m m^T / V.
//
// One sphere, two spheres: exact closed forms (below). Three or more: the same moments as surface
// integrals over the exposed parts of the sphere surfaces (divergence theorem), integrated exactly in
// azimuth and adaptively in polar angle with an error estimate; see surface_moments().
//
// Why not an octree: counting boundary cells cannot reach 1e-3 cheaply. Even with cells that lie
// inside one sphere counted exactly, the finest boundary cells carry the whole error; a rigorous
// bound (every boundary cell possibly all in or all out) needs cells of ~1e-4 R, i.e. ~1e8 cells per
// sphere, and Gauss points in boundary cells only give an error that cancels statistically, with no
// estimate one can trust. The surface form has a smooth integrand between known break points, so
// its Gauss–Kronrod error estimate is reliable, and it reaches 1e-9 in milliseconds.
#include "demcal/io/mass_properties.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <queue>
#include <stdexcept>
#include <string>
#include <tuple>
#include <vector>

namespace demcal::io {
namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;
constexpr double pi = std::numbers::pi;

/// Volume moments about the reference point.
struct Moments {
  double v = 0.0;
  Vector3d m = Vector3d::Zero();
  Matrix3d s = Matrix3d::Zero();
};

/// Moments of a body of revolution about its own axis: with x the coordinate along the unit axis u
/// from the point p, and y a transverse coordinate, v = ∫dV, m1 = ∫x dV, sxx = ∫x² dV,
/// syy = ∫y² dV (= ∫z² dV); ∫xy = ∫xz = ∫yz = 0 and ∫y = ∫z = 0 by symmetry.
struct AxialMoments {
  double v = 0.0, m1 = 0.0, sxx = 0.0, syy = 0.0;
};

/// Adds sign * (body) to `acc`, placing the axial moments at p with axis u. With r = p + x u + y e1
/// + z e2:  ∫r dV = v p + m1 u,  ∫r r^T dV = v p p^T + m1 (p u^T + u p^T) + sxx u u^T
/// + syy (1 - u u^T).
void add_axial(Moments& acc, double sign, const Vector3d& p, const Vector3d& u, const AxialMoments& a) {
  acc.v += sign * a.v;
  acc.m += sign * (a.v * p + a.m1 * u);
  const Matrix3d uu = u * u.transpose();
  acc.s += sign * (a.v * p * p.transpose() + a.m1 * (p * u.transpose() + u * p.transpose()) +
                   a.sxx * uu + a.syy * (Matrix3d::Identity() - uu));
}

AxialMoments sphere_moments(double r) {
  const double r3 = r * r * r, r5 = r3 * r * r;
  return {4.0 / 3.0 * pi * r3, 0.0, 4.0 / 15.0 * pi * r5, 4.0 / 15.0 * pi * r5};
}

/// The part of a ball of radius R (centre at x = 0) with x in [h, R], -R <= h <= R: a spherical cap
/// (or a ball minus a cap when h < 0). Sliced into discs of radius² ρ² = R² - x², with area π ρ² and
/// ∫y² dA = π ρ⁴ / 4 over each disc:
///   v   = π ∫ (R² - x²) dx         = π [R² x - x³/3]
///   m1  = π ∫ x (R² - x²) dx       = π [R² x²/2 - x⁴/4]
///   sxx = π ∫ x² (R² - x²) dx      = π [R² x³/3 - x⁵/5]
///   syy = π/4 ∫ (R² - x²)² dx      = π/4 [R⁴ x - 2 R² x³/3 + x⁵/5]
/// each evaluated from h to R. Exact (polynomials); a tiny cap loses relative digits, but only
/// relative to the cap, which is then negligible against the spheres it is subtracted from.
AxialMoments cap_moments(double R, double h) {
  const double R2 = R * R;
  auto v = [&](double x) { return R2 * x - x * x * x / 3.0; };
  auto m1 = [&](double x) { return R2 * x * x / 2.0 - x * x * x * x / 4.0; };
  auto sxx = [&](double x) { return R2 * x * x * x / 3.0 - std::pow(x, 5) / 5.0; };
  auto syy = [&](double x) { return R2 * R2 * x - 2.0 * R2 * x * x * x / 3.0 + std::pow(x, 5) / 5.0; };
  return {pi * (v(R) - v(h)), pi * (m1(R) - m1(h)), pi * (sxx(R) - sxx(h)),
          pi / 4.0 * (syy(R) - syy(h))};
}

struct Ball {
  Vector3d c;  // relative to the reference point
  double r;
};

/// Two balls, exactly. Disjoint (or touching): the sum. One inside the other: the larger. Otherwise
/// union = ball 1 + ball 2 - lens, and the lens is cut by the radical plane into a cap of each ball:
/// at distance a = (d² + r1² - r2²) / (2 d) from c1 along u = (c2 - c1)/d, the cap of ball 1 beyond
/// it (x in [a, r1]) and the cap of ball 2 beyond d - a seen from c2 along -u. (a < 0 happens when
/// c1 lies inside ball 2; the formula for cap_moments holds for h in [-R, R].)
Moments two_balls(const Ball& b1, const Ball& b2) {
  Moments acc;
  const Vector3d delta = b2.c - b1.c;
  const double d = delta.norm();
  const Vector3d u = d > 0.0 ? Vector3d(delta / d) : Vector3d::UnitX();
  if (d + std::min(b1.r, b2.r) <= std::max(b1.r, b2.r)) {  // one contains the other
    const Ball& big = b1.r >= b2.r ? b1 : b2;
    add_axial(acc, 1.0, big.c, u, sphere_moments(big.r));
    return acc;
  }
  add_axial(acc, 1.0, b1.c, u, sphere_moments(b1.r));
  add_axial(acc, 1.0, b2.c, u, sphere_moments(b2.r));
  if (d >= b1.r + b2.r) return acc;
  const double a = (d * d + b1.r * b1.r - b2.r * b2.r) / (2.0 * d);
  add_axial(acc, -1.0, b1.c, u, cap_moments(b1.r, std::clamp(a, -b1.r, b1.r)));
  add_axial(acc, -1.0, b2.c, -u, cap_moments(b2.r, std::clamp(d - a, -b2.r, b2.r)));
  return acc;
}

// ---------------------------------------------------------------------------------------------
// Three or more balls: surface integrals.
//
// Divergence theorem on the union U (outward normal n on its boundary):
//   ∫_U dV = 1/3 ∮ r·n dA,   ∫_U x_k dV = 1/4 ∮ x_k (r·n) dA,   ∫_U x_k x_l dV = 1/5 ∮ x_k x_l (r·n) dA
// since div(r) = 3, div(x_k r) = 4 x_k, div(x_k x_l r) = 5 x_k x_l. The boundary is the union of the
// exposed parts of the sphere surfaces, where n is the sphere's own normal. On sphere i,
// r = c + R n(θ, φ), n = (sinθ cosφ, sinθ sinφ, cosθ), dA = R² sinθ dθ dφ, r·n = c·n + R.
//
// Ball j covers the cap n·u_j > cos α_j of sphere i, cos α_j = (R² + d² - R_j²) / (2 R d). On a
// latitude circle θ that cap is the arc |φ - φ_j| < acos(q), q = (cos α_j - cosθ cosθ_j) /
// (sinθ sinθ_j), so the exposed part of the circle is a finite set of arcs and the φ-integrals of
// the polynomial integrand (degree <= 3 in n) are exact via antiderivatives of cos^a φ sin^b φ.
//
// The θ-integrand is analytic except at (1) latitudes tangent to a cap boundary (θ_j ± α_j, α_j - θ_j,
// 2π - α_j - θ_j: square-root behaviour) and (2) latitudes through an intersection point of two cap
// boundaries (a kink). All of these are computed and used as break points (except at points hidden
// under a third cap, where the integrand does not see them); on each piece the
// substitution θ = a + (b - a)(3s² - 2s³) turns the square-root ends into smooth ones. Each piece is
// integrated by 7-point Gauss / 15-point Kronrod; |K15 - G7| (the error of the lower rule, so a
// pessimistic estimate of K15's) is the error estimate, and the piece with the largest scaled
// estimate is bisected until the sum of estimates is below the goal. Because the integrand is
// analytic on every piece the estimate is trustworthy (and checked in the tests against independent
// integrations).
// ---------------------------------------------------------------------------------------------

/// The 10 integrated quantities: V, m (3), S (xx, yy, zz, xy, xz, yz).
using Q = std::array<double, 10>;

struct Cap {
  double cos_alpha, alpha;     // half-angle
  double theta, phi;           // direction of the cap's centre (polar, azimuth)
  double sin_t, cos_t;         // of theta
  Vector3d u;                  // unit direction of the cap's centre
};

struct SphereSurface {
  Ball ball;
  std::vector<Cap> caps;
};

/// ∫ cos^a φ sin^b φ dφ, a + b <= 3, antiderivatives in the order of kIndex.
constexpr std::array<std::array<int, 2>, 10> kIndex{{
    {0, 0}, {1, 0}, {0, 1}, {2, 0}, {0, 2}, {1, 1}, {3, 0}, {0, 3}, {2, 1}, {1, 2}}};

std::array<double, 10> antiderivatives(double f) {
  const double c = std::cos(f), s = std::sin(f);
  return {f, s, -c, f / 2 + s * c / 2, f / 2 - s * c / 2, s * s / 2,
          s - s * s * s / 3, -c + c * c * c / 3, -c * c * c / 3, s * s * s / 3};
}

/// Integrand of the three volume integrals at polar angle theta on one sphere, times dA/dθ.
Q latitude_integrand(const SphereSurface& sph, double theta,
                     std::vector<std::array<double, 2>>& arcs) {
  const double st = std::sin(theta), ct = std::cos(theta);
  // Covered arcs on [0, 2π).
  arcs.clear();
  bool full = false;
  for (const Cap& cap : sph.caps) {
    const double den = st * cap.sin_t;
    const double num = cap.cos_alpha - ct * cap.cos_t;
    if (den <= 1e-300) {
      if (num < 0.0) full = true;  // the whole (degenerate) circle is inside the cap
      continue;
    }
    const double q = num / den;
    if (q >= 1.0) continue;
    if (q <= -1.0) { full = true; break; }
    const double half = std::acos(q);
    double lo = cap.phi - half, hi = cap.phi + half;
    lo -= 2 * pi * std::floor(lo / (2 * pi));
    hi = lo + 2 * half;
    if (hi > 2 * pi) {
      arcs.push_back({lo, 2 * pi});
      arcs.push_back({0.0, hi - 2 * pi});
    } else {
      arcs.push_back({lo, hi});
    }
  }
  Q out{};
  if (full) return out;
  std::sort(arcs.begin(), arcs.end());
  // Exposed arcs = complement of the union of covered arcs; accumulate antiderivative differences.
  std::array<double, 10> I{};
  double from = 0.0;
  auto add = [&](double a, double b) {
    if (b <= a) return;
    const auto fa = antiderivatives(a), fb = antiderivatives(b);
    for (int k = 0; k < 10; ++k) I[k] += fb[k] - fa[k];
  };
  for (const auto& arc : arcs) {
    if (arc[0] > from) add(from, arc[0]);
    from = std::max(from, arc[1]);
  }
  add(from, 2 * pi);
  // Monomials of n over the exposed arcs: n_x^a n_y^b n_z^e -> sin^(a+b) cos^e * I[a][b].
  double Iab[4][4] = {};
  for (int k = 0; k < 10; ++k) Iab[kIndex[k][0]][kIndex[k][1]] = I[k];
  const double sp[4] = {1.0, st, st * st, st * st * st}, cp[4] = {1.0, ct, ct * ct, ct * ct * ct};
  auto A = [&](std::initializer_list<int> axes) {
    int n[3] = {0, 0, 0};
    for (int a : axes) ++n[a];
    return sp[n[0] + n[1]] * cp[n[2]] * Iab[n[0]][n[1]];
  };
  const Vector3d& c = sph.ball.c;
  const double R = sph.ball.r;
  // ∫ P, with P = c·n + R
  auto intP = [&]() { return c[0] * A({0}) + c[1] * A({1}) + c[2] * A({2}) + R * A({}); };
  // ∫ n_k P
  auto intNkP = [&](int k) {
    return c[0] * A({k, 0}) + c[1] * A({k, 1}) + c[2] * A({k, 2}) + R * A({k});
  };
  // ∫ n_k n_l P
  auto intNklP = [&](int k, int l) {
    return c[0] * A({k, l, 0}) + c[1] * A({k, l, 1}) + c[2] * A({k, l, 2}) + R * A({k, l});
  };
  const double jac = R * R * st;
  const double P = intP();
  out[0] = jac / 3.0 * P;
  for (int k = 0; k < 3; ++k) out[1 + k] = jac / 4.0 * (c[k] * P + R * intNkP(k));
  const int kl[6][2] = {{0, 0}, {1, 1}, {2, 2}, {0, 1}, {0, 2}, {1, 2}};
  for (int q = 0; q < 6; ++q) {
    const int k = kl[q][0], l = kl[q][1];
    out[4 + q] = jac / 5.0 *
                 (c[k] * c[l] * P + R * c[k] * intNkP(l) + R * c[l] * intNkP(k) + R * R * intNklP(k, l));
  }
  return out;
}

// 7-point Gauss and 15-point Kronrod nodes/weights on [-1, 1] (QUADPACK's qk15 table).
constexpr double kXgk[8] = {0.991455371120812639206854697526329, 0.949107912342758524526189684047851,
                            0.864864423359769072789712788640926, 0.741531185599394439863864773280788,
                            0.586087235467691130294144845693013, 0.405845151377397166906606412076961,
                            0.207784955007898467600689403773245, 0.000000000000000000000000000000000};
constexpr double kWgk[8] = {0.022935322010529224963732008058970, 0.063092092629978553290700663189204,
                            0.104790010322250183839876322541518, 0.140653259715525918745189590510238,
                            0.169004726639267902826583426598550, 0.190350578064785409913256402421014,
                            0.204432940075298892414161999234649, 0.209482141084727828012999174891714};
constexpr double kWg[4] = {0.129484966168869693270611432679082, 0.279705391489276667901467771423780,
                           0.381830050505118944950369775488975, 0.417959183673469387755102040816327};

struct Piece {
  int sphere;
  double a, b;    // θ range of the break-point interval
  double s0, s1;  // sub-range of the substitution variable s in [0, 1]
  Q value;
  double err;     // scaled error estimate
};

struct Integrator {
  const std::vector<SphereSurface>& spheres;
  std::array<double, 10> scale;  // divides each component's error into a relative one
  std::vector<std::array<double, 2>> arcs;

  Piece eval(int sphere, double a, double b, double s0, double s1) {
    Piece p{sphere, a, b, s0, s1, {}, 0.0};
    Q gauss{};
    const double half = (s1 - s0) / 2, mid = (s0 + s1) / 2;
    for (int i = 0; i < 15; ++i) {
      const int k = i < 7 ? i : (i == 7 ? 7 : 14 - i);
      const double x = i < 7 ? -kXgk[k] : (i == 7 ? 0.0 : kXgk[k]);
      const double s = mid + half * x;
      const double theta = a + (b - a) * s * s * (3 - 2 * s);
      const double dtheta = (b - a) * 6 * s * (1 - s);
      const Q f = latitude_integrand(spheres[sphere], theta, arcs);
      const double wk = kWgk[k] * half * dtheta;
      // Gauss nodes are the odd entries of the Kronrod table (k = 1, 3, 5, 7).
      const double wg = (k % 2 == 1) ? kWg[k / 2] * half * dtheta : 0.0;
      for (int q = 0; q < 10; ++q) {
        p.value[q] += wk * f[q];
        gauss[q] += wg * f[q];
      }
    }
    for (int q = 0; q < 10; ++q) p.err = std::max(p.err, std::abs(p.value[q] - gauss[q]) / scale[q]);
    return p;
  }
};

/// A point of sphere i's surface hidden by a cap other than `a` and `b`: a break point there is not
/// a break point of the integrand (the margin keeps points on or near another boundary).
bool hidden(const std::vector<Cap>& caps, const Vector3d& n, std::size_t a, std::size_t b) {
  for (std::size_t k = 0; k < caps.size(); ++k)
    if (k != a && k != b && n.dot(caps[k].u) > caps[k].cos_alpha + 1e-9) return true;
  return false;
}

/// Break points of one sphere's θ-integrand (see the comment above): latitudes where a cap boundary
/// is tangent to the latitude circle, and latitudes through the meeting points of two boundaries,
/// each kept only when the point is exposed.
void break_points(const std::vector<Cap>& caps, std::vector<double>& bp) {
  bp.assign({0.0, pi});
  auto theta_of = [](const Vector3d& n) { return std::acos(std::clamp(n.z() / n.norm(), -1.0, 1.0)); };
  for (std::size_t j = 0; j < caps.size(); ++j) {
    const Cap& c = caps[j];
    // Extreme latitudes of the boundary circle: its points in the meridian plane of u.
    const Vector3d e = Vector3d::UnitZ() - c.cos_t * c.u;
    if (e.norm() < 1e-12) {  // centred on a pole: the boundary is itself a latitude
      bp.push_back(c.theta < pi / 2 ? c.alpha : pi - c.alpha);
    } else {
      const double sa = std::sin(c.alpha);
      for (double sgn : {-1.0, 1.0}) {
        const Vector3d n = c.cos_alpha * c.u + sgn * sa * e.normalized();
        if (!hidden(caps, n, j, j)) bp.push_back(theta_of(n));
      }
    }
    for (std::size_t k = j + 1; k < caps.size(); ++k) {
      const Cap& d = caps[k];
      const double g = c.u.dot(d.u);
      if (std::abs(g) > 1.0 - 1e-14) continue;
      // n = x u_c + y u_d + t w with n·u_c = cos α_c, n·u_d = cos α_d, |n| = 1.
      const double x = (c.cos_alpha - d.cos_alpha * g) / (1 - g * g);
      const double y = (d.cos_alpha - c.cos_alpha * g) / (1 - g * g);
      const Vector3d w = c.u.cross(d.u);
      const double t2 = (1.0 - (x * x + y * y + 2 * x * y * g)) / w.squaredNorm();
      if (t2 < 0.0) continue;
      for (double sgn : {-1.0, 1.0}) {
        const Vector3d n = x * c.u + y * d.u + sgn * std::sqrt(t2) * w;
        if (!hidden(caps, n, j, k)) bp.push_back(theta_of(n));
      }
    }
  }
  for (double& t : bp) t = std::clamp(t, 0.0, pi);
  std::sort(bp.begin(), bp.end());
}

Moments surface_moments(const std::vector<Ball>& balls, double tolerance) {
  // Caps of every sphere (contained balls were removed by the caller, so no sphere is fully covered
  // unless exactly tangent from inside, which contributes nothing either way).
  std::vector<SphereSurface> surf;
  for (std::size_t i = 0; i < balls.size(); ++i) {
    SphereSurface s{balls[i], {}};
    for (std::size_t j = 0; j < balls.size(); ++j) {
      if (j == i) continue;
      const Vector3d delta = balls[j].c - balls[i].c;
      const double d = delta.norm();
      if (d >= balls[i].r + balls[j].r) continue;
      const double ca = (balls[i].r * balls[i].r + d * d - balls[j].r * balls[j].r) / (2 * balls[i].r * d);
      if (ca >= 1.0) continue;
      const Vector3d u = delta / d;
      const double theta = std::acos(std::clamp(u.z(), -1.0, 1.0));
      const double ca_c = std::clamp(ca, -1.0, 1.0);
      s.caps.push_back({ca_c, std::acos(ca_c), theta, std::atan2(u.y(), u.x()), std::sin(theta), std::cos(theta), u});
    }
    surf.push_back(std::move(s));
  }

  // Error scales: the union contains its largest ball, so V >= V_max and every moment of inertia
  // about the centre of mass is >= I_ref = 2/5 V_max R_max². Errors of S' = S - m m^T / V come from
  // S directly, from m times 2L and from V times L², L = reach of the spheres from the reference.
  double r_max = 0.0, reach = 0.0;
  for (const Ball& b : balls) {
    r_max = std::max(r_max, b.r);
    reach = std::max(reach, b.c.norm() + b.r);
  }
  const double v_max = 4.0 / 3.0 * pi * r_max * r_max * r_max;
  const double i_ref = 0.4 * v_max * r_max * r_max;
  std::array<double, 10> scale{};
  scale[0] = std::min(v_max, i_ref / (reach * reach));
  for (int k = 1; k < 4; ++k) scale[k] = i_ref / (2 * reach);
  for (int k = 4; k < 10; ++k) scale[k] = i_ref;
  // With every piece's scaled estimate summed to e, each component of S' is off by <= 3 e I_ref,
  // each of the inertia tensor by <= 12 e I_ref, and a principal moment by <= 36 e I_ref (the
  // spectral norm of a 3x3 matrix is at most 3 times its largest entry). goal = tol / 100 keeps that
  // bound below 0.4 tol, and it is itself pessimistic: |K15 - G7| is the error of the 7-point rule,
  // while the 15-point result kept is far more accurate.
  const double goal = tolerance / 100.0;

  Integrator integ{surf, scale, {}};
  auto worse = [](const Piece& x, const Piece& y) {
    if (x.err != y.err) return x.err < y.err;
    return std::tie(x.sphere, x.a, x.s0) > std::tie(y.sphere, y.a, y.s0);  // deterministic ties
  };
  std::priority_queue<Piece, std::vector<Piece>, decltype(worse)> queue(worse);
  double total_err = 0.0;
  std::vector<double> bp;
  for (std::size_t i = 0; i < surf.size(); ++i) {
    break_points(surf[i].caps, bp);
    for (std::size_t k = 0; k + 1 < bp.size(); ++k) {
      if (bp[k + 1] - bp[k] < 1e-13) continue;
      Piece p = integ.eval(static_cast<int>(i), bp[k], bp[k + 1], 0.0, 1.0);
      total_err += p.err;
      queue.push(p);
    }
  }
  // Bisect the worst piece until the summed estimate meets the goal. The iteration cap and the
  // minimum piece width only bound the work for pathological input (e.g. radii spanning 1e12); no
  // template tested comes near them (the 20-sphere test starts from 141 pieces and bisects 19
  // times at 1e-3, 126 times at 1e-6).
  for (int iter = 0; iter < 200000 && total_err > goal && !queue.empty(); ++iter) {
    Piece p = queue.top();
    if (p.s1 - p.s0 < 1e-12) break;
    queue.pop();
    const double mid = (p.s0 + p.s1) / 2;
    Piece l = integ.eval(p.sphere, p.a, p.b, p.s0, mid);
    Piece r = integ.eval(p.sphere, p.a, p.b, mid, p.s1);
    total_err += l.err + r.err - p.err;
    queue.push(l);
    queue.push(r);
  }
  // Sum in a fixed order (by sphere, then θ) so the result does not depend on the queue's layout.
  std::vector<Piece> pieces;
  pieces.reserve(queue.size());
  while (!queue.empty()) { pieces.push_back(queue.top()); queue.pop(); }
  std::sort(pieces.begin(), pieces.end(), [](const Piece& x, const Piece& y) {
    return std::tie(x.sphere, x.a, x.s0) < std::tie(y.sphere, y.a, y.s0);
  });
  Q sum{};
  for (const Piece& p : pieces)
    for (int q = 0; q < 10; ++q) sum[q] += p.value[q];
  Moments m;
  m.v = sum[0];
  m.m = Vector3d(sum[1], sum[2], sum[3]);
  m.s << sum[4], sum[7], sum[8], sum[7], sum[5], sum[9], sum[8], sum[9], sum[6];
  return m;
}

/// Quaternion (w x y z, w >= 0) of a rotation matrix.
Quat to_quat(const Matrix3d& rot) {
  Eigen::Quaterniond q(rot);
  q.normalize();
  Quat out{q.w(), q.x(), q.y(), q.z()};
  // q and -q are the same rotation: make the first non-zero component positive.
  for (double c : out) {
    if (c == 0.0) continue;
    if (c < 0.0)
      for (double& x : out) x = -x;
    break;
  }
  return out;
}

}  // namespace

// Principal frame convention:
//  - If the inertia tensor is already diagonal in the template frame (|off-diagonal| <= 1e-9 of the
//    trace), the principal axes are the template axes (identity quaternion) and the moments are
//    given in x, y, z order, as a deck's own <mass-properties> are.
//  - Otherwise the moments are sorted ascending; the first two axes are the eigenvectors with their
//    largest-magnitude component made positive (the first such component on ties), and the third is
//    their cross product, so the frame is right-handed (its largest component may be negative).
//    Equal moments leave the axes within their plane as the eigen-solver returns them (deterministic
//    for a given input, but arbitrary; any choice is a valid principal frame).
MassProperties compute_mass_properties(const std::vector<Sphere>& spheres, double density,
                                       const MassPropertiesOptions& options) {
  if (spheres.empty()) throw std::invalid_argument("mass properties: a template needs at least one sphere");
  if (!(density > 0.0) || !std::isfinite(density))
    throw std::invalid_argument("mass properties: density must be positive and finite, got " + std::to_string(density));
  if (!(options.tolerance > 0.0) || !std::isfinite(options.tolerance))
    throw std::invalid_argument("mass properties: tolerance must be positive");
  Vector3d lo = Vector3d::Constant(INFINITY), hi = Vector3d::Constant(-INFINITY);
  for (const Sphere& s : spheres) {
    if (!(s.radius > 0.0) || !std::isfinite(s.radius))
      throw std::invalid_argument("mass properties: sphere radius must be positive and finite");
    for (int k = 0; k < 3; ++k) {
      if (!std::isfinite(s.position[k])) throw std::invalid_argument("mass properties: non-finite sphere position");
      lo[k] = std::min(lo[k], s.position[k] - s.radius);
      hi[k] = std::max(hi[k], s.position[k] + s.radius);
    }
  }
  const Vector3d ref = (lo + hi) / 2;
  // Drop balls inside another (the later of two identical ones), so every remaining ball is exposed.
  std::vector<Ball> balls;
  for (std::size_t i = 0; i < spheres.size(); ++i) {
    const Ball bi{Vector3d(spheres[i].position.data()) - ref, spheres[i].radius};
    bool inside = false;
    for (std::size_t j = 0; j < spheres.size() && !inside; ++j) {
      if (j == i) continue;
      const Ball bj{Vector3d(spheres[j].position.data()) - ref, spheres[j].radius};
      const double d = (bi.c - bj.c).norm();
      const bool same = d == 0.0 && bi.r == bj.r;
      inside = same ? j < i : d + bi.r <= bj.r;
    }
    if (!inside) balls.push_back(bi);
  }
  Moments mo;
  if (balls.size() == 1) add_axial(mo, 1.0, balls[0].c, Vector3d::UnitX(), sphere_moments(balls[0].r));
  else if (balls.size() == 2) mo = two_balls(balls[0], balls[1]);
  else mo = surface_moments(balls, std::min(options.tolerance, 0.1));

  MassProperties out;
  out.volume = mo.v;
  out.mass = density * mo.v;
  const Vector3d com_rel = mo.m / mo.v;
  const Vector3d com = ref + com_rel;
  for (int k = 0; k < 3; ++k) out.centre_of_mass[k] = com[k];
  const Matrix3d s_com = mo.s - mo.v * com_rel * com_rel.transpose();
  Matrix3d inertia = density * (s_com.trace() * Matrix3d::Identity() - s_com);
  inertia = (inertia + inertia.transpose()) / 2;
  const double off = std::max({std::abs(inertia(0, 1)), std::abs(inertia(0, 2)), std::abs(inertia(1, 2))});
  if (off <= 1e-9 * inertia.trace()) {
    for (int k = 0; k < 3; ++k) out.principal_inertia[k] = inertia(k, k);
    out.principal_axes = {1, 0, 0, 0};
    return out;
  }
  Eigen::SelfAdjointEigenSolver<Matrix3d> eig(inertia);
  Matrix3d axes = eig.eigenvectors();
  for (int c = 0; c < 2; ++c) {
    Eigen::Index big = 0;
    axes.col(c).cwiseAbs().maxCoeff(&big);
    if (axes(big, c) < 0.0) axes.col(c) = -axes.col(c);
  }
  axes.col(2) = axes.col(0).cross(axes.col(1)).normalized();
  for (int k = 0; k < 3; ++k) out.principal_inertia[k] = eig.eigenvalues()[k];
  out.principal_axes = to_quat(axes);
  return out;
}

MassProperties effective_mass_properties(const ParticleType& type, double density) {
  if (type.mass_properties) {
    MassProperties m = *type.mass_properties;
    if (m.volume == 0.0 && density > 0.0) m.volume = m.mass / density;
    return m;
  }
  return compute_mass_properties(type.spheres, density);
}

int symmetric_top_axis(const Vec3& I) {
  const auto close = [](double x, double y) { return std::abs(x - y) <= 1e-9 * std::max(x, y); };
  const bool e12 = close(I[1], I[2]), e02 = close(I[0], I[2]), e01 = close(I[0], I[1]);
  if (e12 + e02 + e01 != 1) return -1;  // no two alike, or nearly a sphere
  return e12 ? 0 : e02 ? 1 : 2;
}

MassProperties scaled(const MassProperties& m, double s) {
  MassProperties out = m;
  const double s3 = s * s * s, s5 = s3 * s * s;
  out.mass *= s3;
  out.volume *= s3;
  for (int k = 0; k < 3; ++k) {
    out.centre_of_mass[k] *= s;
    out.principal_inertia[k] *= s5;
  }
  return out;
}

}  // namespace demcal::io
