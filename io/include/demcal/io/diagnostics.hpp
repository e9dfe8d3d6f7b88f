// Diagnostics: every problem found in an input file, with where and what.
//
// Readers collect all problems of a file (they do not stop at the first) and return them with the
// result. The text form is the one the deck format promises:
//     file:line: element[@attribute]: found X, expected Y
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace demcal::io {

enum class Severity { warning, error };

struct Diagnostic {
  Severity severity = Severity::error;
  std::string file;       ///< path as given by the user
  int line = 0;           ///< 1-based; 0 when the file has no line (e.g. empty file)
  std::string element;    ///< XML element name, or a CSV/STL item ("facet", "row")
  std::string attribute;  ///< may be empty
  std::string found;      ///< what was there ("" shown as "nothing")
  std::string expected;   ///< what should have been there

  /// "file:line: element[@attribute]: found X, expected Y" (prefixed "warning: " for warnings).
  std::string format() const;
  bool operator==(const Diagnostic&) const = default;
};

/// A list of diagnostics in the order found.
struct Diagnostics {
  std::vector<Diagnostic> items;

  void error(std::string file, int line, std::string element, std::string attribute,
             std::string found, std::string expected);
  void warning(std::string file, int line, std::string element, std::string attribute,
               std::string found, std::string expected);
  void append(const Diagnostics& other);
  bool has_errors() const;
  std::size_t error_count() const;
  std::size_t warning_count() const;
  /// All diagnostics, one per line.
  std::string format() const;
};

/// "'text'", shortened to 60 characters: how readers quote a found value in a diagnostic.
std::string quote_found(std::string_view text);
/// "a, b, c": how readers list the names that would have been accepted.
std::string join_names(const std::vector<std::string>& names);

/// Thrown where a caller asked for a value and the input was bad (e.g. read_deck_or_throw);
/// carries every diagnostic. The demcal command maps it to exit code 2.
struct InputError : std::exception {
  Diagnostics diagnostics;
  std::string text;
  explicit InputError(Diagnostics d) : diagnostics(std::move(d)), text(diagnostics.format()) {}
  const char* what() const noexcept override { return text.c_str(); }
};

}  // namespace demcal::io
