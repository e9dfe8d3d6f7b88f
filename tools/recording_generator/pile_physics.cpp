#include "pile_physics.hpp"

#include <cmath>
#include <memory>
#include <numbers>
#include <stdexcept>
#include <unordered_set>

namespace demcal::recgen {

namespace {

using refsolver::State;
using refsolver::Vec3;

struct PileNecks {
  double w, range;
  /// Necks that have formed: sphere pairs i * n + j (i < j), and sphere - plate as i * n + i.
  std::unordered_set<long> necks;

  void pull(State& s, int k, const Vec3& f) const {
    const int b = s.sphere_constants.body[k];
    s.bodies.force[b] += f;
    s.bodies.torque[b] += (s.spheres.position[k] - s.bodies.position[b]).cross(f);
  }

  void operator()(double, State& s) {
    const int n = static_cast<int>(s.spheres.position.size());
    const double two_pi_w = 2.0 * std::numbers::pi * w;
    for (int i = 0; i < n; ++i) {
      const Vec3& xi = s.spheres.position[i];
      const double ri = s.sphere_constants.contact_radius[i];
      // The plate.
      const long pk = static_cast<long>(i) * n + i;
      const double hp = xi.z() - ri;
      if (hp < 0.0) necks.insert(pk);
      if (hp > range) necks.erase(pk);
      if (necks.count(pk)) pull(s, i, Vec3(0.0, 0.0, -two_pi_w * ri));
      // The other pieces' spheres.
      for (int j = i + 1; j < n; ++j) {
        if (s.sphere_constants.body[j] == s.sphere_constants.body[i]) continue;
        const double rj = s.sphere_constants.contact_radius[j];
        const Vec3 d = s.spheres.position[j] - xi;
        const double reach = ri + rj + range;
        if (std::abs(d.x()) > reach || std::abs(d.y()) > reach || std::abs(d.z()) > reach) {
          necks.erase(static_cast<long>(i) * n + j);
          continue;
        }
        const double dist = d.norm();
        const double h = dist - ri - rj;
        const long key = static_cast<long>(i) * n + j;
        if (h < 0.0) necks.insert(key);
        if (h > range) necks.erase(key);
        if (!necks.count(key) || !(dist > 0.0)) continue;
        const Vec3 f = (two_pi_w * ri * rj / (ri + rj) / dist) * d;  // on i, towards j
        pull(s, i, f);
        pull(s, j, -f);
      }
    }
  }
};

}  // namespace

std::function<void(double, refsolver::State&)> make_pile_force(const HiddenEffect& e) {
  if (e.name == "none") return {};
  if (e.name != "adhesion") throw std::invalid_argument("a pile recording takes no hidden " + e.name);
  auto law = std::make_shared<PileNecks>(PileNecks{hidden_effect_parameter(e, "surface_energy"), hidden_effect_parameter(e, "range"), {}});
  return [law](double t, State& s) { (*law)(t, s); };
}

}  // namespace demcal::recgen
