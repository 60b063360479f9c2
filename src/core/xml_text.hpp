#pragma once
// Text for XML and HTML documents (the SVG writer, the check report): & < > " escaped.

#include <string>
#include <string_view>

namespace mg {

std::string escape_xml(std::string_view text);

}  // namespace mg
