#pragma once
// Text that goes into XML (SVG, HTML): every character that could end a text node or an
// attribute is escaped, and control characters XML does not allow are dropped.
#include <string>

namespace modsynth::results {

std::string xmlEscape(const std::string& text);

}  // namespace modsynth::results
