// What went wrong when tinyxml2 could not parse a reader's input, in the readers' words (not
// installed): the deck reader and XmlDiagnostics::parse (lab, recording, campaign) share it.
#pragma once

#include <string>
#include <string_view>

namespace tinyxml2 {
class XMLDocument;
}

namespace demcal::io::detail {

/// "an empty file" or "a file with only white space" when `text` holds no markup, else "".
std::string empty_text(std::string_view text);

/// True when a failed parse looks like a file cut short: the text does not end with the root's
/// end tag (`</root_name>`, a self-closed tag or a comment), and the parser failed on the last
/// line or on an element left open at the end of the input (XML_ERROR_PARSING).
bool looks_truncated(const tinyxml2::XMLDocument& doc, std::string_view text, std::string_view root_name);

/// "malformed XML (XML_ERROR_NAME, detail)" from tinyxml2's error, without its ErrorID and line
/// number (the diagnostic carries the line).
std::string malformed_xml(const tinyxml2::XMLDocument& doc);

}  // namespace demcal::io::detail
