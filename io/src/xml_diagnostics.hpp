// Reporting the problems of an XML input where they stand: on the attribute's own line when there
// is one (a tag may span lines), else on the element's. The lab, recording and campaign readers
// share it; the deck reader keeps its own, which also remembers what it reported for validation.
// Internal (tinyxml2 is in its API, and io links tinyxml2 privately): not installed.
//
//   io::Diagnostics diag;
//   io::XmlDiagnostics xml(file, diag);
//   tinyxml2::XMLDocument doc;
//   const tinyxml2::XMLElement* root = xml.parse(doc, text, "<lab format=\"demcal-lab\">");
//   if (root) xml.check_attributes(root, {"format", "version", "name"});
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "demcal/io/diagnostics.hpp"

namespace tinyxml2 {
class XMLDocument;
class XMLElement;
}  // namespace tinyxml2

namespace demcal::io {

class XmlDiagnostics {
 public:
  /// Reports go to `out` under the name `file`; both must outlive this object.
  XmlDiagnostics(const std::string& file, Diagnostics& out) : file_(file), out_(out) {}
  // Not copyable: a copy inside a copied reader would still report to the original's members.
  XmlDiagnostics(const XmlDiagnostics&) = delete;
  XmlDiagnostics& operator=(const XmlDiagnostics&) = delete;

  /// Parses `text` into `doc` and returns its root element, or nullptr after reporting why:
  /// malformed XML (on the line tinyxml2 names) or no root element (`expected_root` says which).
  const tinyxml2::XMLElement* parse(tinyxml2::XMLDocument& doc, std::string_view text,
                                    const char* expected_root);

  /// A problem with element `e`, or with its `attribute` (nullptr: the element itself).
  void error(const tinyxml2::XMLElement* e, const char* attribute, std::string found,
             std::string expected);
  void warning(const tinyxml2::XMLElement* e, const char* attribute, std::string found,
               std::string expected);

  /// Warns about each attribute of `e` not in `known` (a file written by another tool may carry
  /// more; they are ignored, not refused).
  void check_attributes(const tinyxml2::XMLElement* e, const std::vector<std::string>& known);

  /// The attribute's text, or nullopt when it is absent (an error if `required`, expecting
  /// `expected`).
  std::optional<std::string> text(const tinyxml2::XMLElement* e, const char* name, bool required,
                                  const char* expected = "a value");

 private:
  const std::string& file_;
  Diagnostics& out_;
};

}  // namespace demcal::io
