// Diagnostics: the one text form every reader's problems are shown in (see diagnostics.hpp).
#include "demcal/io/diagnostics.hpp"

#include <algorithm>

namespace demcal::io {

std::string Diagnostic::format() const {
  std::string s;
  if (severity == Severity::warning) s += "warning: ";
  s += file;
  // A line of 0 means "no line" (e.g. a problem of the whole file); editors still find the file.
  if (line > 0) {
    s += ':';
    s += std::to_string(line);
  }
  s += ": ";
  s += element.empty() ? std::string("document") : element;
  if (!attribute.empty()) {
    s += '@';
    s += attribute;
  }
  s += ": found ";
  s += found.empty() ? std::string("nothing") : found;
  s += ", expected ";
  s += expected;
  return s;
}

void Diagnostics::error(std::string file, int line, std::string element, std::string attribute,
                        std::string found, std::string expected) {
  items.push_back({Severity::error, std::move(file), line, std::move(element), std::move(attribute),
                   std::move(found), std::move(expected)});
}

void Diagnostics::warning(std::string file, int line, std::string element, std::string attribute,
                          std::string found, std::string expected) {
  items.push_back({Severity::warning, std::move(file), line, std::move(element),
                   std::move(attribute), std::move(found), std::move(expected)});
}

void Diagnostics::append(const Diagnostics& other) {
  items.insert(items.end(), other.items.begin(), other.items.end());
}

bool Diagnostics::has_errors() const { return error_count() > 0; }

std::size_t Diagnostics::error_count() const {
  return static_cast<std::size_t>(std::count_if(
      items.begin(), items.end(), [](const Diagnostic& d) { return d.severity == Severity::error; }));
}

std::size_t Diagnostics::warning_count() const { return items.size() - error_count(); }

std::string Diagnostics::format() const {
  std::string s;
  for (const auto& d : items) s += d.format() + "\n";
  return s;
}

std::string quote_found(std::string_view s) {
  constexpr std::size_t kMax = 60;
  std::string out = "'";
  out += s.size() > kMax ? std::string(s.substr(0, kMax)) + "..." : std::string(s);
  return out + "'";
}

std::string join_names(const std::vector<std::string>& names) {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : ", ") + n;
  return s;
}

}  // namespace demcal::io
