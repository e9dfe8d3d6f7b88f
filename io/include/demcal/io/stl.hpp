// STL meshes, ASCII and binary, read into a welded TriangleMesh (SI).
#pragma once

#include <optional>
#include <string>

#include "demcal/io/deck.hpp"
#include "demcal/io/diagnostics.hpp"

namespace demcal::io {

struct StlReadResult {
  std::optional<TriangleMesh> mesh;  ///< set when diagnostics has no error
  Diagnostics diagnostics;
};

/// Read an STL file; coordinates are multiplied by `to_si` (e.g. 1e-3 for mm). Detects ASCII or
/// binary by content (a binary file whose size matches 84 + 50 n is binary even if it starts with
/// "solid"). Vertices closer than 1e-9 of the mesh size are welded. Errors: unreadable file, empty,
/// truncated, a count that does not match the size, non-finite coordinates, degenerate-only meshes.
StlReadResult read_stl(const std::string& path, double to_si = 1.0);

/// Write a binary STL atomically (used by rigs that build meshes, e.g. the funnel).
/// Coordinates are multiplied by `from_si` (e.g. 1e3 to write mm); facet normals come from the
/// winding. Throws std::invalid_argument (bad index, factor, or a value beyond float range) or
/// std::runtime_error (from write_file_atomic) naming the path.
void write_stl_binary(const TriangleMesh& mesh, const std::string& path, double from_si = 1.0);

}  // namespace demcal::io
