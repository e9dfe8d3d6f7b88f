// The registration table of contact laws and their per-pair factories (mixing rules applied here,
// once per pair, so the kernel reads finished numbers). See registry.hpp and docs/contact-laws.md.
#include "contact/registry.hpp"

#include <cmath>
#include <fmt/format.h>
#include <stdexcept>

#include "contact/edem_damping.hpp"
#include "contact/hertz_normal.hpp"
#include "contact/mindlin_tangential.hpp"

namespace demcal::refsolver::contact {
namespace {

[[noreturn]] void fail(const std::string& msg) { throw std::invalid_argument(msg); }

void hertz_normal_factory(const io::Model&, const PairContext& p, PairLaw& law) {
  law.normal = NormalKind::hertz;
  law.E_star = equivalent_youngs_modulus(p.mat_i.youngs_modulus(), p.mat_i.poisson,
                                         p.mat_j.youngs_modulus(), p.mat_j.poisson);
  if (!(law.E_star > 0.0) || !std::isfinite(law.E_star))
    fail(fmt::format("pair {}: equivalent Young's modulus {} is not positive and finite", p.label,
                     law.E_star));
}

void edem_damping_factory(const io::Model&, const PairContext& p, PairLaw& law) {
  const double e = p.interaction.restitution;
  if (!(e > 0.0 && e <= 1.0))
    fail(fmt::format("pair {}: restitution {} outside (0, 1]", p.label, e));
  law.damping = DampingKind::edem;
  law.restitution = e;
  law.beta = damping_beta(e);
  law.damping_factor = damping_factor(e);
}

void mindlin_tangential_factory(const io::Model&, const PairContext& p, PairLaw& law) {
  const double mu = p.interaction.static_friction;
  if (!(mu >= 0.0) || !std::isfinite(mu))
    fail(fmt::format("pair {}: static friction {} is not >= 0 and finite", p.label, mu));
  law.tangential = TangentialKind::mindlin;
  law.mu_s = mu;
  law.G_star = equivalent_shear_modulus(p.mat_i.shear_modulus, p.mat_i.poisson,
                                        p.mat_j.shear_modulus, p.mat_j.poisson);
}

void jkr_factory(const io::Model& model, const PairContext& p, PairLaw& law) {
  if (law.normal != NormalKind::hertz)
    fail(fmt::format("model 'jkr' needs the Hertz normal force (hertz-mindlin) in the same chain"));
  law.cohesion = CohesionKind::jkr;
  law.jkr_gamma = 0.0;  // a pair without a row has no adhesion
  if (const io::ModelPair* row = model.pair(p.mat_i.name, p.mat_j.name)) {
    auto it = row->values.find("surface_energy");
    if (it == row->values.end())
      fail(fmt::format("model 'jkr': the row for pair {} has no surface_energy", p.label));
    if (!(it->second >= 0.0) || !std::isfinite(it->second))
      fail(fmt::format("model 'jkr': surface_energy {} J/m^2 of pair {} is not >= 0 and finite",
                       it->second, p.label));
    law.jkr_gamma = it->second;
  }
}

void rolling_common(const PairContext& p, PairLaw& law, RollingKind kind) {
  const double mu = p.interaction.rolling_friction;
  if (!(mu >= 0.0) || !std::isfinite(mu))
    fail(fmt::format("pair {}: rolling friction {} is not >= 0 and finite", p.label, mu));
  law.rolling = kind;
  law.mu_r = mu;
}

void rolling_standard_factory(const io::Model&, const PairContext& p, PairLaw& law) {
  rolling_common(p, law, RollingKind::standard);
}

void rolling_rvd_factory(const io::Model&, const PairContext& p, PairLaw& law) {
  rolling_common(p, law, RollingKind::rvd);
}

void rolling_type_c_factory(const io::Model& model, const PairContext& p, PairLaw& law) {
  rolling_common(p, law, RollingKind::type_c);
  auto it = model.params.find("damping");
  const double eta = it == model.params.end() ? 0.3 : it->second;  // Ai et al. 2011's choice
  if (!(eta >= 0.0) || !std::isfinite(eta))
    fail(fmt::format("model 'rolling-friction' type 'type-c': damping {} is not >= 0 and finite",
                     eta));
  law.type_c_eta = eta;
}

// name, type, default variant, slot, overridable, history, parameters, pair values, factory
constexpr LawRegistration kRegistry[] = {
    {"hertz-mindlin", "", true, Slot::normal, true, 0, "", "", hertz_normal_factory},
    {"hertz-mindlin", "", true, Slot::damping, true, 0, "", "", edem_damping_factory},
    {"hertz-mindlin", "", true, Slot::tangential, true, 3, "", "", mindlin_tangential_factory},
    {"jkr", "", true, Slot::cohesion, false, 1, "", "surface_energy", jkr_factory},
    {"rolling-friction", "standard", true, Slot::rolling, false, 0, "", "",
     rolling_standard_factory},
    {"rolling-friction", "rvd", false, Slot::rolling, false, 0, "", "", rolling_rvd_factory},
    {"rolling-friction", "type-c", false, Slot::rolling, false, 3, "damping", "",
     rolling_type_c_factory},
};

}  // namespace

std::span<const LawRegistration> law_registry() { return kRegistry; }

}  // namespace demcal::refsolver::contact
