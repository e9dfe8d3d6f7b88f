#include "demcal/io/xml_diagnostics.hpp"

#include <tinyxml2.h>

#include <algorithm>

namespace demcal::io {

namespace {

int line_of(const tinyxml2::XMLElement* e, const char* attribute) {
  const tinyxml2::XMLAttribute* a = attribute ? e->FindAttribute(attribute) : nullptr;
  return a ? a->GetLineNum() : e->GetLineNum();
}

}  // namespace

const tinyxml2::XMLElement* XmlDiagnostics::parse(tinyxml2::XMLDocument& doc, std::string_view text,
                                                  const char* expected_root) {
  if (doc.Parse(text.data(), text.size()) != tinyxml2::XML_SUCCESS) {
    const char* what = doc.ErrorStr();
    out_.error(file_, doc.ErrorLineNum(), "document", "", what ? what : "malformed XML",
               "well-formed XML");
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
