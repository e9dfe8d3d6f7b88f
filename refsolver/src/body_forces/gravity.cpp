// Gravity: F_b = m_b g at the centre of mass (no torque), g from deck.simulation.gravity (m/s^2),
// turned about an axis over time when deck.simulation.gravity_turn says so (a tilting board seen
// from the board: io::GravityTurn).
#include <algorithm>
#include <cmath>

#include "body_forces/body_force.hpp"

namespace demcal::refsolver {

namespace {
class Gravity final : public BodyForce {
 public:
  explicit Gravity(const Vec3& g) : g_(g) {}
  const char* name() const override { return "gravity"; }
  void apply(double /*t*/, State& state) const override { add(g_, state); }

  static void add(const Vec3& g, State& state) {
    const std::size_t n = state.body_count();
    const double* m = state.body_constants.mass.data();
    Vec3* f = state.bodies.force.data();
    for (std::size_t b = 0; b < n; ++b) f[b] += m[b] * g;
  }

 private:
  Vec3 g_;
};

class TurningGravity final : public BodyForce {
 public:
  explicit TurningGravity(const io::Simulation& s) : s_(s) {}
  const char* name() const override { return "gravity"; }
  void apply(double t, State& state) const override { Gravity::add(gravity_at(s_, t), state); }

 private:
  io::Simulation s_;
};
}  // namespace

Vec3 gravity_at(const io::Simulation& s, double t) {
  const Vec3 g(s.gravity[0], s.gravity[1], s.gravity[2]);
  const io::GravityTurn& turn = s.gravity_turn;
  if (!turn.active()) return g;
  const double phi = turn.rate * (std::clamp(t, turn.start, turn.end) - turn.start);
  const Vec3 k = Vec3(turn.axis[0], turn.axis[1], turn.axis[2]).normalized();
  // Rodrigues: the component along k stays, the rest turns by phi about k.
  return g * std::cos(phi) + k.cross(g) * std::sin(phi) + k * (k.dot(g) * (1.0 - std::cos(phi)));
}

std::unique_ptr<BodyForce> make_gravity(const io::Deck& deck) {
  const auto& g = deck.simulation.gravity;
  if (g[0] == 0.0 && g[1] == 0.0 && g[2] == 0.0) return nullptr;
  if (deck.simulation.gravity_turn.active()) return std::make_unique<TurningGravity>(deck.simulation);
  return std::make_unique<Gravity>(Vec3(g[0], g[1], g[2]));
}

}  // namespace demcal::refsolver
