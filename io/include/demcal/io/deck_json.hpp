// The deck as JSON, for scripting workflows (Python, MATLAB): every field, SI numbers, no units.
#pragma once

#include <string>

#include "demcal/io/deck.hpp"

namespace demcal::io {

/// The deck as pretty-printed JSON (2-space indent, keys in a fixed order). Mesh geometries carry
/// their file and unit and the triangle count, not the triangles.
std::string deck_to_json(const Deck& deck);

}  // namespace demcal::io
