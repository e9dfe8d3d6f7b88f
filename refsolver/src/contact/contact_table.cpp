// Composition of the contact laws: build (once, from the deck) and compute (per contact per step).
//
// The order, stated once: normal (elastic) -> cohesion -> damping (+ viscoelastic) -> tangential
// (+ kinetic friction) -> rolling (+ viscous rolling) -> extra.
// Cohesion comes before damping because a cohesion law may reshape the contact patch (JKR gives the
// contact radius a, and with it S_n, beyond contact); the damping then works on the patch's S_n.
// Laws communicate only through the Patch (contact/patch.hpp) and never call each other.
#include <algorithm>
#include <array>
#include <fmt/format.h>
#include <set>
#include <sstream>
#include <stdexcept>

#include "contact/edem_damping.hpp"
#include "contact/hertz_normal.hpp"
#include "contact/jkr_cohesion.hpp"
#include "contact/kinetic_friction.hpp"
#include "contact/mindlin_tangential.hpp"
#include "contact/patch.hpp"
#include "contact/registry.hpp"
#include "contact/rolling_rvd.hpp"
#include "contact/rolling_standard.hpp"
#include "contact/rolling_type_c.hpp"
#include "contact/squeeze_film.hpp"
#include "contact/viscoelastic_damping.hpp"
#include "contact/viscous_rolling.hpp"
#include "contact/contact_law.hpp"

namespace demcal::refsolver {
namespace {

using contact::LawRegistration;

constexpr int kSlots = 9;
constexpr const char* kSlotNames[kSlots] = {
    "normal",  "cohesion", "damping",         "viscoelastic damping", "tangential",
    "kinetic friction", "rolling", "viscous rolling", "extra"};

struct Chosen {
  const LawRegistration* row = nullptr;
  const io::Model* model = nullptr;
};

[[noreturn]] void fail(const std::string& msg) { throw std::invalid_argument(msg); }

bool listed(const char* words, const std::string& name) {
  std::istringstream in(words);
  for (std::string w; in >> w;)
    if (w == name) return true;
  return false;
}

int material_index(const io::Deck& deck, const std::string& name) {
  for (std::size_t i = 0; i < deck.materials.size(); ++i)
    if (deck.materials[i].name == name) return static_cast<int>(i);
  return -1;
}

const io::Interaction* find_interaction(const io::Deck& deck, const std::string& a,
                                        const std::string& b) {
  for (const auto& it : deck.interactions)
    if (it.same_pair(a, b)) return &it;
  return nullptr;
}

// The registry rows one deck model selects; checks its name, type, parameters and pair rows.
std::vector<const LawRegistration*> rows_for(const io::Model& m, const io::Deck& deck,
                                             const std::string& chain_label) {
  const auto reg = contact::law_registry();
  std::vector<const LawRegistration*> rows;
  std::set<std::string> names, types;
  for (const auto& r : reg) {
    names.insert(r.name);
    if (m.name != r.name) continue;
    if (*r.type) types.insert(r.type);
    if (m.type.empty() ? r.default_variant : m.type == r.type) rows.push_back(&r);
  }
  if (rows.empty()) {
    if (types.empty() && m.type.empty())
      fail(fmt::format("{} chain: unknown contact model '{}'; known models: {}", chain_label,
                       m.name, fmt::join(names, ", ")));
    fail(fmt::format("{} chain: model '{}' has no type '{}'; known types: {}", chain_label, m.name,
                     m.type, types.empty() ? "(none)" : fmt::format("{}", fmt::join(types, ", "))));
  }
  for (const auto& [key, value] : m.params) {
    bool ok = false;
    for (const auto* r : rows) ok = ok || listed(r->parameters, key);
    if (!ok) fail(fmt::format("{} chain: model '{}' has no parameter '{}'", chain_label, m.name, key));
  }
  for (const auto& row : m.pairs) {
    for (const auto* name : {&row.a, &row.b})
      if (material_index(deck, *name) < 0)
        fail(fmt::format("{} chain: model '{}' has a pair row for unknown material '{}'",
                         chain_label, m.name, *name));
    for (const auto& [key, value] : row.values) {
      bool ok = false;
      for (const auto* r : rows) ok = ok || listed(r->pair_values, key);
      if (!ok)
        fail(fmt::format("{} chain: model '{}' has no per-pair value '{}' (pair '{}'-'{}')",
                         chain_label, m.name, key, row.a, row.b));
    }
  }
  return rows;
}

// Materials that can meet in this chain: particle types' with each other (particle-particle), or
// particle types' with geometries' (particle-geometry).
std::vector<std::pair<int, int>> used_pairs(const io::Deck& deck, ContactTable::ChainKind kind) {
  std::set<int> particles, walls;
  for (const auto& t : deck.particle_types) {
    const int i = material_index(deck, t.material);
    if (i < 0) fail(fmt::format("particle type '{}' uses unknown material '{}'", t.name, t.material));
    particles.insert(i);
  }
  for (const auto& g : deck.geometries) {
    const int i = material_index(deck, g.material);
    if (i < 0) fail(fmt::format("geometry '{}' uses unknown material '{}'", g.name, g.material));
    walls.insert(i);
  }
  const auto& others = kind == ContactTable::ChainKind::particle_particle ? particles : walls;
  std::vector<std::pair<int, int>> out;
  for (int i : particles)
    for (int j : others) out.emplace_back(i, j);
  return out;
}

}  // namespace

ContactTable ContactTable::build(const io::Deck& deck, const io::PhysicsChain& chain) {
  const bool geometry = &chain == &deck.physics.particle_geometry;
  return build(deck, chain, geometry ? ChainKind::particle_geometry : ChainKind::particle_particle);
}

ContactTable ContactTable::build(const io::Deck& deck, const io::PhysicsChain& chain,
                                 ChainKind kind) {
  const std::string label =
      kind == ChainKind::particle_particle ? "particle-particle" : "particle-geometry";

  // 1. Which law fills each slot.
  std::array<Chosen, kSlots> slots{};
  std::set<std::string> seen;
  for (const auto& m : chain.models) {
    if (!seen.insert(m.name).second)
      fail(fmt::format("{} chain: model '{}' appears twice", label, m.name));
    for (const auto* row : rows_for(m, deck, label)) {
      Chosen& s = slots[static_cast<int>(row->slot)];
      if (!s.row || (s.row->overridable && !row->overridable)) {
        s = {row, &m};
      } else if (!(row->overridable && !s.row->overridable)) {
        fail(fmt::format("{} chain: models '{}' and '{}' both fill the {} slot", label,
                         s.model->name, m.name, kSlotNames[static_cast<int>(row->slot)]));
      }
    }
  }
  if (!slots[static_cast<int>(Slot::normal)].row)
    fail(fmt::format("{} chain: no normal-force model (add 'hertz-mindlin')", label));

  // 2. History offsets, in slot order.
  ContactTable table;
  for (int s = 0; s < kSlots; ++s) {
    if (!slots[s].row || slots[s].row->history == 0) continue;
    const int offset = table.layout_.size;
    table.layout_.size += slots[s].row->history;
    switch (static_cast<Slot>(s)) {
      case Slot::cohesion: table.layout_.jkr = offset; break;
      case Slot::tangential: table.layout_.tangential = offset; break;
      case Slot::rolling: table.layout_.rolling = offset; break;
      case Slot::kinetic_friction: table.layout_.kinetic = offset; break;
      case Slot::normal:
      case Slot::damping:
      case Slot::viscoelastic:
      case Slot::viscous_rolling:
      case Slot::extra:
        fail(fmt::format("registry: the {} slot has no history field", kSlotNames[s]));
    }
  }

  // 3. Every ordered material pair with an interaction; a used pair without one is an error.
  const int n = static_cast<int>(deck.materials.size());
  table.n_ = n;
  table.laws_.assign(static_cast<std::size_t>(n) * n, PairLaw{});
  for (const auto& [i, j] : used_pairs(deck, kind))
    if (!find_interaction(deck, deck.materials[i].name, deck.materials[j].name))
      fail(fmt::format("{} chain: no interaction for material pair '{}'-'{}'", label,
                       deck.materials[i].name, deck.materials[j].name));
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      const auto& mi = deck.materials[i];
      const auto& mj = deck.materials[j];
      const io::Interaction* inter = find_interaction(deck, mi.name, mj.name);
      if (!inter) continue;
      const contact::PairContext ctx{mi, mj, *inter, fmt::format("'{}'-'{}'", mi.name, mj.name)};
      PairLaw& law = table.laws_[i * n + j];
      for (int s = 0; s < kSlots; ++s)
        if (slots[s].row) slots[s].row->factory(*slots[s].model, ctx, law);
      law.defined = true;
    }
  }
  return table;
}

double ContactTable::interaction_range(int mat_i, int mat_j, double r_i, double r_j) const {
  const PairLaw& p = pair(mat_i, mat_j);
  const double range_film = p.extra == ExtraKind::squeeze_film ? p.film_thickness : 0.0;
  if (p.cohesion == CohesionKind::jkr && p.jkr_gamma > 0.0)
    return std::max(range_film,
                    -contact::jkr_critical_overlap(p.E_star, contact::equivalent_radius(r_i, r_j),
                                                   p.jkr_gamma));
  return range_film;
}

ContactResult ContactTable::compute(int mat_i, int mat_j, const ContactKinematics& k,
                                    double* history) const {
  return compute(mat_i, mat_j, k, history, nullptr);
}

ContactResult ContactTable::compute(int mat_i, int mat_j, const ContactKinematics& k,
                                    double* history, const contact::JkrConstants* jkr) const {
  const PairLaw& p = laws_[mat_i * n_ + mat_j];
  ContactResult out;
  const double R = contact::equivalent_radius(k.r_i, k.r_j);
  const double m = contact::equivalent_mass(k.m_i, k.m_j);

  // 1. Normal elastic force.
  contact::Patch patch;
  switch (p.normal) {
    case NormalKind::none: return out;
    case NormalKind::hertz:
      // JKR below replaces the patch whatever it is: no Hertz patch to compute first.
      if (p.cohesion != CohesionKind::jkr) patch = contact::hertz_patch(p.E_star, R, k.overlap);
      break;
  }
  // 2. Cohesion (may keep the contact alive at a gap and reshape the patch).
  switch (p.cohesion) {
    case CohesionKind::none: break;
    case CohesionKind::jkr:
      patch = jkr && p.jkr_gamma > 0.0
                  ? contact::jkr_patch(*jkr, p.E_star, R, p.jkr_gamma, k.overlap, history + layout_.jkr)
                  : contact::jkr_patch(p.E_star, R, p.jkr_gamma, k.overlap, history + layout_.jkr);
      break;
  }
  if (!patch.touching) {
    // Ended or never began: clear the history so a later touch starts fresh even if the engine
    // keeps the block.
    std::fill(history, history + layout_.size, 0.0);
    // A squeeze film still acts across a gap below its thickness (no other law does): the
    // contact stays active with the film force alone.
    if (p.extra == ExtraKind::squeeze_film && -k.overlap < p.film_thickness) {
      out.active = true;
      out.normal_force = contact::squeeze_film_force(p.film_viscosity, R, -k.overlap,
                                                     p.film_min_gap, k.normal.dot(k.v_rel)) +
                         contact::capillary_force(p.film_surface_tension, R);
      out.force = out.normal_force * k.normal;
    }
    return out;
  }
  out.active = true;

  // 3. Normal damping. Not clipped: the total may turn slightly attractive before separation.
  double f_n = patch.f_elastic;
  switch (p.damping) {
    case DampingKind::none: break;
    case DampingKind::edem:
      f_n += contact::damping_force(p.damping_factor, patch.S_n, m, k.normal.dot(k.v_rel));
      break;
  }
  switch (p.viscoelastic) {  // added to the damping above, never instead of it
    case ViscoelasticKind::none: break;
    case ViscoelasticKind::kuwabara_kono:
      f_n += contact::kuwabara_kono_force(p.viscoelastic_time, p.E_star, patch.a,
                                          k.normal.dot(k.v_rel));
      break;
  }
  out.normal_force = f_n;
  out.force = f_n * k.normal;

  // 4. Tangential force.
  switch (p.tangential) {
    case TangentialKind::none: break;
    case TangentialKind::mindlin: {
      const double factor = p.damping == DampingKind::edem ? p.damping_factor : 0.0;
      // Kinetic friction: mu_k instead of mu_s while the contact slides (its history flag).
      double* slid = p.kinetic_friction == KineticFrictionKind::reduced ? history + layout_.kinetic
                                                                         : nullptr;
      const double mu = slid ? contact::kinetic_friction_coefficient(p.mu_s, p.mu_k, slid) : p.mu_s;
      const auto t = contact::mindlin_tangential(k.normal, k.v_rel, k.dt, p.G_star, patch.a, m,
                                                 factor, mu * patch.load,
                                                 history + layout_.tangential);
      if (slid)
        contact::kinetic_friction_update(t.sliding, (k.v_rel - k.normal.dot(k.v_rel) * k.normal).norm(), slid);
      out.force += t.force;
      out.sliding = t.sliding;
      break;
    }
  }

  // 5. Rolling resistance (pure torques).
  switch (p.rolling) {
    case RollingKind::none: break;
    case RollingKind::standard:
      if (k.defer_rolling) {
        out.rolling_limit_i = p.mu_r * patch.load * k.r_i;
        out.rolling_limit_j = p.mu_r * patch.load * k.r_j;  // 0 against a wall
        break;
      }
      out.torque_i =
          contact::rolling_standard_torque(k.omega_i, p.mu_r, patch.load, k.r_i, k.I_i, k.dt);
      if (k.r_j > 0.0)  // against a wall only the particle
        out.torque_j =
            contact::rolling_standard_torque(k.omega_j, p.mu_r, patch.load, k.r_j, k.I_j, k.dt);
      break;
    case RollingKind::rvd:
      if (k.defer_rolling) {
        out.rolling_limit_i = out.rolling_limit_j = p.mu_r * patch.load * R;
        break;
      }
      out.torque_i = contact::rolling_rvd_torque(k.omega_i - k.omega_j, p.mu_r, patch.load, R,
                                                 contact::reduced_inertia(k.I_i, k.I_j), k.dt);
      out.torque_j = -out.torque_i;
      break;
    case RollingKind::type_c: {
      const double I_r =
          contact::type_c_rolling_inertia(k.I_i, k.m_i, k.r_i, k.I_j, k.m_j, k.r_j);
      out.torque_i = contact::rolling_type_c_torque(k.normal, k.omega_i - k.omega_j, k.dt,
                                                    patch.S_n, p.mu_r, R, patch.load, I_r,
                                                    p.type_c_eta, history + layout_.rolling);
      out.torque_j = -out.torque_i;
      break;
    }
  }
  switch (p.viscous_rolling) {  // added to the rolling torque above (or alone)
    case ViscousRollingKind::none: break;
    case ViscousRollingKind::linear: {
      const Eigen::Vector3d tau = contact::viscous_rolling_torque(
          k.normal, k.omega_i - k.omega_j, patch.load, p.viscous_rolling_time, R,
          contact::reduced_inertia(k.I_i, k.I_j), k.dt);
      out.torque_i += tau;
      out.torque_j -= tau;
      break;
    }
  }

  // 6. Extra contact forces.
  switch (p.extra) {
    case ExtraKind::none: break;
    case ExtraKind::squeeze_film: {
      // Touching: the gap is min_gap (or JKR's neck gap if larger), always below the thickness.
      const double f = contact::squeeze_film_force(p.film_viscosity, R, -k.overlap, p.film_min_gap,
                                                   k.normal.dot(k.v_rel)) +
                       contact::capillary_force(p.film_surface_tension, R);
      out.normal_force += f;
      out.force += f * k.normal;
      break;
    }
  }
  return out;
}

}  // namespace demcal::refsolver
