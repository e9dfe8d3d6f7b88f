// Gravity: F_b = m_b g at the centre of mass (no torque), g from deck.simulation.gravity (m/s^2).
#include "body_forces/body_force.hpp"

namespace demcal::refsolver {

namespace {
class Gravity final : public BodyForce {
 public:
  explicit Gravity(const Vec3& g) : g_(g) {}
  const char* name() const override { return "gravity"; }
  void apply(double /*t*/, State& state) const override {
    const std::size_t n = state.body_count();
    const double* m = state.body_constants.mass.data();
    Vec3* f = state.bodies.force.data();
    for (std::size_t b = 0; b < n; ++b) f[b] += m[b] * g_;
  }

 private:
  Vec3 g_;
};
}  // namespace

std::unique_ptr<BodyForce> make_gravity(const io::Deck& deck) {
  const auto& g = deck.simulation.gravity;
  if (g[0] == 0.0 && g[1] == 0.0 && g[2] == 0.0) return nullptr;
  return std::make_unique<Gravity>(Vec3(g[0], g[1], g[2]));
}

}  // namespace demcal::refsolver
