#include "render/page/text_fit.hpp"

#include "render/scene_layout.hpp"

namespace mg::render {
namespace {

std::vector<std::string> split(const std::string& text, const std::string& sep) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  for (std::size_t at; (at = text.find(sep, start)) != std::string::npos; start = at + sep.size())
    parts.push_back(text.substr(start, at - start));
  parts.push_back(text.substr(start));
  return parts;
}

// Greedy: as many parts on a line as fit, joined by `sep`; a part too wide alone is broken
// further by `finer` (or kept whole).
template <class Finer>
void fill_lines(FontAtlas& fonts, const std::vector<std::string>& parts, const std::string& sep,
                const TextStyle& style, float max_w, std::vector<std::string>& out, Finer finer) {
  std::string line;
  for (const std::string& part : parts) {
    const std::string longer = line.empty() ? part : line + sep + part;
    if (fonts.measure(longer, style) <= max_w) {
      line = longer;
      continue;
    }
    if (!line.empty()) out.push_back(line);
    line.clear();
    if (fonts.measure(part, style) <= max_w) line = part;
    else finer(part, out);
  }
  if (!line.empty()) out.push_back(line);
}

}  // namespace

std::vector<std::string> wrap_text(FontAtlas& fonts, const std::string& text, const TextStyle& style, float max_w_px) {
  std::vector<std::string> out;
  for (const std::string& line : text_lines(text)) {
    if (fonts.measure(line, style) <= max_w_px) {
      out.push_back(line);
      continue;
    }
    const auto by_words = [&](const std::string& part, std::vector<std::string>& into) {
      fill_lines(fonts, split(part, " "), " ", style, max_w_px, into,
                 [](const std::string& word, std::vector<std::string>& words) { words.push_back(word); });
    };
    fill_lines(fonts, split(line, " · "), " · ", style, max_w_px, out, by_words);
  }
  return out;
}

std::string joined_lines(const std::vector<std::string>& lines) {
  std::string s;
  for (const std::string& l : lines) s += (s.empty() ? "" : "\n") + l;
  return s;
}

}  // namespace mg::render
