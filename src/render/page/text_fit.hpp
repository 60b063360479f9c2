#pragma once
// Labels broken into lines that fit a width: what a page at print size does with a caption
// that is wider than its cell at the smallest text (render/page/print_fit.hpp). GL-free.

#include <string>
#include <vector>

#include "render/font_atlas.hpp"

namespace mg::render {

// The lines of `text` (its own '\n' kept) each broken to at most `max_w_px` in `style`: at
// the " · " between its parts first, then at spaces; a single word wider than that stays
// whole (on a line of its own).
std::vector<std::string> wrap_text(FontAtlas& fonts, const std::string& text, const TextStyle& style, float max_w_px);

// The lines joined with '\n'.
std::string joined_lines(const std::vector<std::string>& lines);

}  // namespace mg::render
