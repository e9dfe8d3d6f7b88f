// Atomic writes: a file is written to a temporary name beside it, flushed, then renamed over the
// target, so a reader never sees half a file and a crash never leaves one.
#pragma once

#include <string>
#include <string_view>

namespace demcal::io {

/// Write `content` to `path` atomically (temp file in the same folder + fsync + rename).
/// Throws std::runtime_error naming the path and the system's reason on failure.
void write_file_atomic(const std::string& path, std::string_view content);

/// Read a whole file; throws std::runtime_error naming the path when it cannot be read.
std::string read_file(const std::string& path);

}  // namespace demcal::io
