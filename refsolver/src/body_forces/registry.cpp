// The body-force registration table: one row per force, applied in this order.
#include <array>

#include "body_forces/body_force.hpp"

namespace demcal::refsolver {

namespace {
constexpr std::array<BodyForceEntry, 1> kRegistry{{
    {"gravity", &make_gravity},
}};
}  // namespace

std::span<const BodyForceEntry> body_force_registry() { return kRegistry; }

std::vector<std::unique_ptr<BodyForce>> build_body_forces(const io::Deck& deck) {
  std::vector<std::unique_ptr<BodyForce>> out;
  for (const auto& e : kRegistry)
    if (auto f = e.create(deck)) out.push_back(std::move(f));
  return out;
}

}  // namespace demcal::refsolver
