// The checked-in registration table of contact laws: {deck name, variant, slot, factory}.
//
// A row says: "a model of this name (and type) in a physics chain fills this slot; to set up a
// material pair, call this factory". A deck model may fill several slots (hertz-mindlin fills
// normal, damping and tangential). Rows marked overridable are defaults that a different model of
// the chain may replace in the same slot (e.g. a damping law meant to replace EDEM's; laws that add
// to EDEM's, like viscoelastic damping, have slots of their own).
// ContactTable::build reads this table; nothing else knows law names.
#pragma once

#include <span>
#include <string>

#include "demcal/io/deck.hpp"
#include "contact/contact_law.hpp"

namespace demcal::refsolver::contact {

/// What a factory may read to set up one ordered material pair.
struct PairContext {
  const io::Material& mat_i;
  const io::Material& mat_j;
  const io::Interaction& interaction;
  std::string label;  ///< "'A'-'B'", for error messages
};

/// Fills this law's fields of law (and its kind for its slot) from the model and the pair.
/// Throws std::invalid_argument on bad parameters or on an incompatible law already in place.
using PairFactory = void (*)(const io::Model& model, const PairContext& pair, PairLaw& law);

struct LawRegistration {
  const char* name;        ///< model name in the deck, e.g. "rolling-friction"
  const char* type;        ///< model type (variant), "" when the model has none
  bool default_variant;    ///< this row is used when the deck gives no type
  Slot slot;
  bool overridable;        ///< a default another model of the chain may replace in this slot
  int history;             ///< doubles of history this law needs per contact
  const char* parameters;  ///< model-wide parameter names accepted, space separated ("" = none)
  const char* pair_values; ///< per-pair row value names accepted, space separated ("" = none)
  PairFactory factory;
};

/// All registered laws, in a fixed order.
std::span<const LawRegistration> law_registry();

}  // namespace demcal::refsolver::contact
