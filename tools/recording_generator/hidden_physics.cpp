// The hidden effects as external forces (hidden_physics.hpp). Each law is a small struct whose
// operator() adds to body 0's force or torque; it reads the engine's contact force on the body as
// (total force - weight) before adding its own.
#include "hidden_physics.hpp"

#include <cmath>
#include <memory>
#include <numbers>
#include <stdexcept>

namespace demcal::recgen {

namespace {

using refsolver::State;
using refsolver::Vec3;

constexpr double kPi = std::numbers::pi;

double param(const HiddenEffect& e, const std::string& name) { return hidden_effect_parameter(e, name); }

/// What every law needs to know about body 0 and the board at time t.
struct Scene {
  Board board;
  Vec3 g;
  Vec3 normal(double t) const {
    const double th = board.angle + board.rate * t;
    return {-std::sin(th), 0.0, std::cos(th)};
  }
  /// Velocity of the board's material point at x (it turns about -y through the origin).
  Vec3 board_velocity(const Vec3& x) const { return Vec3(0.0, -board.rate, 0.0).cross(x); }
  /// Contact force of the engine on body 0 (N): total minus weight. Call before adding forces.
  Vec3 contact_force(const State& s) const { return s.bodies.force[0] - s.body_constants.mass[0] * g; }
  bool in_contact(const State& s) const {
    return contact_force(s).norm() > 1e-9 * s.body_constants.mass[0] * g.norm();
  }
};

/// The contact radius of body 0, which must be a single sphere at its centre of mass (laws that
/// need the gap to the board: bridge, neck, overlap).
double single_sphere_radius(const State& s, const std::string& effect) {
  const int first = s.body_constants.first_sphere[0];
  if (s.body_constants.sphere_count[0] != 1 || !s.sphere_constants.offset[first].isZero(1e-15))
    throw std::invalid_argument("hidden effect " + effect + " needs a single-sphere particle");
  return s.sphere_constants.contact_radius[first];
}

/// Air drag with Clift-Gauvin's Cd on the volume-equivalent sphere, and buoyancy, in still air.
struct AirDrag {
  Scene sc;
  double rho_air, mu_air, particle_density;
  void operator()(double, State& s) const {
    const double m = s.body_constants.mass[0];
    const double volume = m / particle_density;
    const double d = std::cbrt(6.0 * volume / kPi);
    const Vec3& v = s.bodies.velocity[0];
    const double speed = v.norm();
    s.bodies.force[0] -= rho_air * volume * sc.g;  // buoyancy: the weight of the displaced air
    if (speed <= 0.0) return;
    const double re = rho_air * speed * d / mu_air;
    const double area = 0.25 * kPi * d * d;
    s.bodies.force[0] -= (0.5 * rho_air * clift_gauvin_cd(re) * area * speed) * v;
  }
};

/// A sauce bridge: forms at contact, acts until the gap exceeds the rupture distance h_r.
/// Viscous force -6 pi mu R^2 v_n / max(h, h_0) (1 - h / h_r)^2 along the normal (h_0: the film
/// left between piece and board; inside contact h = h_0, factor 1) plus a capillary pull
/// 2 pi R gamma (1 - h / h_r) towards the board.
struct LiquidBridge {
  Scene sc;
  double mu, h_r, h_0, gamma;
  bool bridged = false;
  void operator()(double t, State& s) {
    const double R = single_sphere_radius(s, "liquid-bridge");
    const Vec3 n = sc.normal(t);
    const Vec3& x = s.bodies.position[0];
    const double h = x.dot(n) - R;
    if (h < 0.0) bridged = true;
    if (bridged && h > h_r) bridged = false;
    if (!bridged) return;
    const double vn = (s.bodies.velocity[0] - sc.board_velocity(x)).dot(n);
    const double open = std::max(h, 0.0) / h_r;
    const double viscous = -6.0 * kPi * mu * R * R * vn / std::max(h, h_0) * (1.0 - open) * (1.0 - open);
    const double capillary = -2.0 * kPi * R * gamma * (1.0 - open);
    s.bodies.force[0] += (viscous + capillary) * n;
  }
};

/// Extra normal damping -b delta delta_dot during contact (delta = overlap with the board), never
/// making the normal contact force attractive.
struct OverlapDamping {
  Scene sc;
  double b;
  void operator()(double t, State& s) const {
    const double R = single_sphere_radius(s, "velocity-dependent-restitution");
    const Vec3 n = sc.normal(t);
    const Vec3& x = s.bodies.position[0];
    const double delta = R - x.dot(n);
    if (delta <= 0.0) return;
    const double vn = (s.bodies.velocity[0] - sc.board_velocity(x)).dot(n);
    const double fn = sc.contact_force(s).dot(n);  // the engine's normal force, repulsive > 0
    const double extra = std::max(-b * delta * vn, -std::max(fn, 0.0));
    s.bodies.force[0] += extra * n;
  }
};

/// DMT-like adhesion: a constant pull 2 pi R w towards the board while in contact and, after a
/// contact, until the gap exceeds `range` (the neck breaks there; it does not act on approach).
struct Neck {
  Scene sc;
  double w, range;
  bool attached = false;
  void operator()(double t, State& s) {
    const double R = single_sphere_radius(s, "adhesion");
    const Vec3 n = sc.normal(t);
    const double h = s.bodies.position[0].dot(n) - R;
    if (h < 0.0) attached = true;
    if (attached && h > range) attached = false;
    if (attached) s.bodies.force[0] -= (2.0 * kPi * R * w) * n;
  }
};

/// A viscous rolling torque -c omega while the body touches anything.
struct ViscousRolling {
  Scene sc;
  double c;
  void operator()(double, State& s) const {
    if (sc.in_contact(s)) s.bodies.torque[0] -= c * s.bodies.angular_velocity[0];
  }
};

/// Stribeck friction: while the body slides on the board at speed v, friction mu(v) = mu_k +
/// (mu_s - mu_k) exp(-v / v_s) instead of the engine's mu_s: the difference (mu_s - mu(v)) N is
/// added along the sliding direction, N the engine's normal load on the board.
struct Stribeck {
  Scene sc;
  double mu_s, mu_k, v_s;
  void operator()(double t, State& s) const {
    const Vec3 n = sc.normal(t);
    const double N = sc.contact_force(s).dot(n);
    if (!(N > 0.0)) return;
    const Vec3& x = s.bodies.position[0];
    Vec3 v = s.bodies.velocity[0] - sc.board_velocity(x);
    v -= v.dot(n) * n;
    const double speed = v.norm();
    if (speed <= 0.0) return;
    const double mu = mu_k + (mu_s - mu_k) * std::exp(-speed / v_s);
    s.bodies.force[0] += ((mu_s - mu) * N / speed) * v;
  }
};

template <class Law>
std::function<void(double, State&)> hook(Law law) {
  auto p = std::make_shared<Law>(std::move(law));  // std::function copies; the state is shared
  return [p](double t, State& s) { (*p)(t, s); };
}

}  // namespace

double hidden_effect_parameter(const HiddenEffect& e, const std::string& name) {
  const auto it = e.params.find(name);
  if (it == e.params.end())
    throw std::invalid_argument("hidden effect " + e.name + ": parameter " + name + " missing");
  return it->second;
}

double clift_gauvin_cd(double re) {
  return 24.0 / re * (1.0 + 0.15 * std::pow(re, 0.687)) + 0.42 / (1.0 + 42500.0 * std::pow(re, -1.16));
}

std::vector<ParameterDoc> hidden_effect_parameters(const std::string& effect) {
  if (effect == "air-drag")
    return {{"fluid_density", "kg/m3", "density of the air"}, {"viscosity", "Pa s", "dynamic viscosity of the air"}};
  if (effect == "liquid-bridge")
    return {{"viscosity", "Pa s", "viscosity of the sauce"},
            {"rupture_distance", "m", "gap at which the bridge breaks"},
            {"film_gap", "m", "smallest gap in the viscous term (the film left in contact)"},
            {"surface_tension", "N/m", "surface tension of the sauce (capillary pull 2 pi R gamma)"}};
  if (effect == "velocity-dependent-restitution")
    return {{"damping", "N s/m2", "b in the extra normal damping -b delta delta_dot"}};
  if (effect == "adhesion")
    return {{"surface_energy", "J/m2", "w in the DMT pull-off force 2 pi R w"},
            {"range", "m", "gap at which the neck breaks"}};
  if (effect == "viscous-rolling-resistance")
    return {{"coefficient", "N m s", "c in the torque -c omega while in contact"}};
  if (effect == "kinetic-friction")
    return {{"kinetic_friction", "", "mu_k, the friction at high sliding speed"},
            {"stribeck_speed", "m/s", "v_s, the speed over which friction falls from mu_s to mu_k"}};
  if (effect == "none") return {};
  throw std::invalid_argument("unknown hidden effect " + effect);
}

std::string hidden_effect_formula(const std::string& effect) {
  if (effect == "none") return "none (base model only)";
  if (effect == "air-drag")
    return "F = -1/2 rho Cd(Re) (pi d^2/4) |v| v - rho V g; Cd of Clift-Gauvin (1970); d, V of the volume-equivalent sphere";
  if (effect == "liquid-bridge")
    return "bridge from contact until h > h_r: F_n = -6 pi mu R^2 v_n / max(h, h_0) (1 - h/h_r)^2 - 2 pi R gamma (1 - h/h_r)";
  if (effect == "velocity-dependent-restitution")
    return "F_n = -b delta delta_dot during contact (total normal force kept >= 0): 1 - e grows as v^(3/5)";
  if (effect == "adhesion")
    return "DMT-like: F_n = -2 pi R w while in contact and after it until the gap exceeds the range";
  if (effect == "viscous-rolling-resistance") return "M = -c omega while in contact (not scaled by F_n)";
  if (effect == "kinetic-friction")
    return "Stribeck: mu(v) = mu_k + (mu_s - mu_k) exp(-v/v_s); extra force (mu_s - mu(v)) N along the slip";
  throw std::invalid_argument("unknown hidden effect " + effect);
}

std::function<void(double, refsolver::State&)> make_hidden_force(const HiddenEffect& e, const Board& board,
                                                                const io::Deck& deck,
                                                                const std::string& surface,
                                                                const io::Vec3& gravity) {
  const Scene sc{board, Vec3(gravity[0], gravity[1], gravity[2])};
  if (e.name == "none") return {};
  if (e.name == "air-drag") {
    // The particle under test is the scene's first explicit particle (body 0): its material's
    // density gives the volume of the body from its mass.
    const std::string type = deck.particles.empty() ? std::string() : deck.particles.front().type;
    const io::ParticleType* pt = deck.particle_type(type);
    if (!pt) throw std::invalid_argument("air-drag: the scene has no particle");
    return hook(AirDrag{sc, param(e, "fluid_density"), param(e, "viscosity"),
                        deck.material(pt->material)->density});
  }
  if (e.name == "liquid-bridge")
    return hook(LiquidBridge{sc, param(e, "viscosity"), param(e, "rupture_distance"), param(e, "film_gap"),
                             param(e, "surface_tension")});
  if (e.name == "velocity-dependent-restitution") return hook(OverlapDamping{sc, param(e, "damping")});
  if (e.name == "adhesion") return hook(Neck{sc, param(e, "surface_energy"), param(e, "range")});
  if (e.name == "viscous-rolling-resistance") return hook(ViscousRolling{sc, param(e, "coefficient")});
  if (e.name == "kinetic-friction") {
    const std::string type = deck.particles.empty() ? std::string() : deck.particles.front().type;
    const io::ParticleType* pt = deck.particle_type(type);
    const io::Interaction* in = pt ? deck.interaction(pt->material, surface) : nullptr;
    if (!in) throw std::invalid_argument("kinetic-friction: no interaction of the particle with " + surface);
    return hook(Stribeck{sc, in->static_friction, param(e, "kinetic_friction"), param(e, "stribeck_speed")});
  }
  throw std::invalid_argument("unknown hidden effect " + e.name);
}

}  // namespace demcal::recgen
