#pragma once
// Text for XML and HTML documents (the SVG writer, the check report): & < > " escaped.

#include <string>
#include <string_view>

namespace mg {

// & < > " escaped; a control character XML 1.0 cannot hold (all but tab, LF, CR; and DEL)
// written as U+FFFD, so the document stays well-formed whatever the text.
std::string escape_xml(std::string_view text);

// `text` with every byte but letters, digits, - . _ ~ and / percent-encoded: for a URL's
// path or fragment.
std::string percent_encode(std::string_view text);

// A file path as a relative (or absolute) URL in a document: percent_encode(path), with "./"
// put before a relative path that does not start with
// "../", so that no name ("javascript:alert(1).png", "a#b", "x?y") is read as a scheme, a
// fragment or a query.
std::string url_of_path(std::string_view generic_path);

}  // namespace mg
