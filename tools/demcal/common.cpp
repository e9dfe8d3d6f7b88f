#include "common.hpp"

#include <cstdio>
#include <filesystem>

#include <fmt/format.h>

#include "command.hpp"
#include "demcal/io/deck_xml.hpp"

namespace demcal::cli {

io::Deck load_deck(const std::string& path, io::Diagnostics* warnings) {
  auto result = io::read_deck(path);
  if (!result.deck) throw io::InputError(result.diagnostics);
  for (const auto& d : result.diagnostics.items) std::fprintf(stderr, "%s\n", d.format().c_str());
  if (warnings) *warnings = result.diagnostics;
  return std::move(*result.deck);
}

namespace {

namespace fs = std::filesystem;

/// The nearest of `p`'s folders that exists: "." for a relative path with none.
fs::path nearest_existing(fs::path p) {
  std::error_code ec;
  while (!p.empty() && !fs::exists(fs::symlink_status(p, ec))) p = p.parent_path();
  return p.empty() ? fs::path(".") : p;
}

/// A file on the way to `p` (where a folder must be), or "" when every existing step is a folder.
std::string file_in_the_way(const fs::path& p, const std::string& option, const std::string& path) {
  const fs::path found = nearest_existing(p);
  std::error_code ec;
  if (fs::is_directory(found, ec)) return "";
  return fmt::format("{} {}: {} is a file, not a folder", option, path, found.string());
}

}  // namespace

void check_output_file(const std::string& path, const std::string& option) {
  if (path.empty()) return;
  std::error_code ec;
  const fs::path p(path);
  if (fs::is_directory(p, ec)) throw UsageError(fmt::format("{} {}: is a folder, expected a file to write", option, path));
  const fs::path folder = p.has_parent_path() ? p.parent_path() : fs::path(".");
  if (const std::string why = file_in_the_way(folder, option, path); !why.empty()) throw UsageError(why);
  if (!fs::is_directory(folder, ec))
    throw UsageError(fmt::format("{} {}: the folder {} does not exist", option, path, folder.string()));
}

void check_output_folder(const std::string& path, const std::string& option) {
  if (path.empty()) return;
  std::error_code ec;
  const fs::path p(path);
  if (fs::exists(p, ec) && !fs::is_directory(p, ec))
    throw UsageError(fmt::format("{} {}: is a file, expected a folder (created if missing)", option, path));
  if (const std::string why = file_in_the_way(p, option, path); !why.empty()) throw UsageError(why);
}

void print_result(const std::string& text) {
  std::fwrite(text.data(), 1, text.size(), stdout);
  std::fflush(stdout);
}

}  // namespace demcal::cli
