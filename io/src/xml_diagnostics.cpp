#include "xml_diagnostics.hpp"

#include <tinyxml2.h>

#include <algorithm>

#include "xml_parse_internal.hpp"

namespace demcal::io {

namespace detail {

std::string empty_text(std::string_view text) {
  if (text.find_first_not_of(" \t\r\n") != std::string_view::npos) return "";
  return text.empty() ? "an empty file" : "a file with only white space";
}

bool looks_truncated(const tinyxml2::XMLDocument& doc, std::string_view text, std::string_view root_name) {
  std::string_view tail(text);
  while (!tail.empty() && std::string_view(" \t\r\n").find(tail.back()) != std::string_view::npos)
    tail.remove_suffix(1);
  const std::string end_tag = "</" + std::string(root_name) + ">";
  const bool closed = !tail.empty() && tail.back() == '>' &&
                      (tail.ends_with(end_tag) || tail.ends_with("/>") || tail.ends_with("-->"));
  // The line the text ends on, trailing blank lines left out: the parser names that one.
  const int last_line = 1 + static_cast<int>(std::count(tail.begin(), tail.end(), '\n'));
  return !closed && (doc.ErrorLineNum() >= last_line || doc.ErrorID() == tinyxml2::XML_ERROR_PARSING);
}

std::string malformed_xml(const tinyxml2::XMLDocument& doc) {
  // ErrorStr(): "Error=NAME ErrorID=n (0xn) Line number=L[: detail]"; keep NAME and detail.
  const std::string s = doc.ErrorStr() ? doc.ErrorStr() : "";
  std::string detail;
  if (const auto k = s.find("Line number="); k != std::string::npos)
    if (const auto c = s.find(": ", k); c != std::string::npos) detail = s.substr(c + 2);
  return std::string("malformed XML (") + doc.ErrorName() + (detail.empty() ? "" : ", " + detail) + ")";
}

}  // namespace detail

namespace {

int line_of(const tinyxml2::XMLElement* e, const char* attribute) {
  const tinyxml2::XMLAttribute* a = attribute ? e->FindAttribute(attribute) : nullptr;
  return a ? a->GetLineNum() : e->GetLineNum();
}

}  // namespace

const tinyxml2::XMLElement* XmlDiagnostics::parse(tinyxml2::XMLDocument& doc, std::string_view text,
                                                  const char* expected_root) {
  if (const std::string empty = detail::empty_text(text); !empty.empty()) {
    out_.error(file_, 1, "document", "", empty, std::string("an XML document with a ") + expected_root + " root element");
    return nullptr;
  }
  if (doc.Parse(text.data(), text.size()) != tinyxml2::XML_SUCCESS) {
    // The root's name from "<name attributes...>", for the end tag a complete file ends with.
    std::string_view root(expected_root);
    if (root.starts_with("<")) root.remove_prefix(1);
    root = root.substr(0, root.find_first_of(" >"));
    if (detail::looks_truncated(doc, text, root))
      out_.error(file_, 1 + static_cast<int>(std::count(text.begin(), text.end(), '\n')), "document", "",
                 "the end of the file before </" + std::string(root) + ">",
                 "a complete document (the file looks truncated)");
    else
      out_.error(file_, doc.ErrorLineNum(), "document", "", detail::malformed_xml(doc), "well-formed XML");
    return nullptr;
  }
  const tinyxml2::XMLElement* root = doc.RootElement();
  if (!root) out_.error(file_, 0, "document", "", "no root element", expected_root);
  return root;
}

void XmlDiagnostics::error(const tinyxml2::XMLElement* e, const char* attribute, std::string found,
                           std::string expected) {
  out_.error(file_, line_of(e, attribute), e->Name(), attribute ? attribute : "", std::move(found),
             std::move(expected));
}

void XmlDiagnostics::warning(const tinyxml2::XMLElement* e, const char* attribute,
                             std::string found, std::string expected) {
  out_.warning(file_, line_of(e, attribute), e->Name(), attribute ? attribute : "",
               std::move(found), std::move(expected));
}

void XmlDiagnostics::check_attributes(const tinyxml2::XMLElement* e,
                                      const std::vector<std::string>& known) {
  for (const tinyxml2::XMLAttribute* a = e->FirstAttribute(); a; a = a->Next())
    if (std::find(known.begin(), known.end(), a->Name()) == known.end())
      out_.warning(file_, a->GetLineNum(), e->Name(), a->Name(), "an unknown attribute (ignored)",
                   "one of " + join_names(known));
}

std::optional<std::string> XmlDiagnostics::text(const tinyxml2::XMLElement* e, const char* name,
                                                bool required, const char* expected) {
  const char* v = e->Attribute(name);
  if (!v) {
    if (required) error(e, name, "", expected);
    return std::nullopt;
  }
  return std::string(v);
}

}  // namespace demcal::io
