#include "render/font_atlas.hpp"

#include <ft2build.h>
#include FT_FREETYPE_H

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <string>

#include "core/error.hpp"
#include "core/text_file.hpp"

namespace mg::render {

struct FontAtlas::Face {
  std::string bytes;  // the font file, which FreeType reads from while the face lives
  FT_Face ft = nullptr;
  int size_px = 0;
  ~Face() {
    if (ft) FT_Done_Face(ft);
  }
};

namespace {
const char* file_of(FontFace f) {
  switch (f) {
    case FontFace::Bold: return "DejaVuSans-Bold.ttf";
    case FontFace::Oblique: return "DejaVuSans-Oblique.ttf";
    default: return "DejaVuSans.ttf";
  }
}
int whole_px(float size_px) { return std::max(1, static_cast<int>(std::lround(size_px))); }
}  // namespace

std::string encode_utf8(char32_t cp) {
  std::string out;
  if (cp < 0x80) {
    out += static_cast<char>(cp);
  } else if (cp < 0x800) {
    out += static_cast<char>(0xC0 | (cp >> 6));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  } else if (cp < 0x10000) {
    out += static_cast<char>(0xE0 | (cp >> 12));
    out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  } else {
    out += static_cast<char>(0xF0 | (cp >> 18));
    out += static_cast<char>(0x80 | ((cp >> 12) & 0x3F));
    out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  }
  return out;
}

std::filesystem::path FontAtlas::font_file(FontFace f) const { return font_dir_ / file_of(f); }

std::vector<char32_t> decode_utf8(std::string_view s) {
  std::vector<char32_t> out;
  for (std::size_t i = 0; i < s.size();) {
    const auto c = static_cast<unsigned char>(s[i]);
    int extra = c < 0x80 ? 0 : (c >> 5) == 6 ? 1 : (c >> 4) == 14 ? 2 : (c >> 3) == 30 ? 3 : -1;
    const bool truncated = extra > 0 && i + static_cast<std::size_t>(extra) >= s.size();
    if (extra < 0 || truncated) {
      out.push_back(0xFFFD);
      ++i;
      continue;
    }
    char32_t cp = extra == 0 ? c : (c & (0x3F >> extra));
    bool ok = true;
    for (int k = 1; k <= extra; ++k) {
      const auto cc = static_cast<unsigned char>(s[i + k]);
      if ((cc >> 6) != 2) ok = false;
      cp = (cp << 6) | (cc & 0x3F);
    }
    out.push_back(ok ? cp : 0xFFFD);
    i += ok ? extra + 1 : 1;
  }
  return out;
}

std::string read_font_file(const std::filesystem::path& path) {
  try {
    return read_text_file(path, "font file", std::size_t{64} << 20);
  } catch (const InputError& e) {
    throw RuntimeFailure("cannot load font " + std::string(e.what()) + " (install fonts-dejavu-core or set MAGRAINS_FONT_DIR)");
  }
}

std::filesystem::path default_font_dir() {
  const char* env = std::getenv("MAGRAINS_FONT_DIR");
  return env && *env ? std::filesystem::path(env) : std::filesystem::path(MAGRAINS_DEFAULT_FONT_DIR);
}

FontAtlas::FontAtlas(std::filesystem::path font_dir, int atlas_px)
    : font_dir_(std::move(font_dir)), atlas_px_(atlas_px),
      pixels_(static_cast<std::size_t>(atlas_px) * atlas_px, 0) {
  FT_Library lib = nullptr;
  if (FT_Init_FreeType(&lib)) throw RuntimeFailure("FreeType: cannot initialise the library");
  library_ = lib;
  // Shelves start at (1, 1) and glyphs keep a 1-px gap: zero coverage surrounds each bitmap.
}

FontAtlas::~FontAtlas() {
  faces_.clear();
  if (library_) FT_Done_FreeType(static_cast<FT_Library>(library_));
}

FontAtlas::Face& FontAtlas::face(FontFace f, int size_px) {
  auto& slot = faces_[f];
  if (!slot) {
    slot = std::make_unique<Face>();
    const auto path = font_file(f);
    slot->bytes = read_font_file(path);
    if (FT_New_Memory_Face(static_cast<FT_Library>(library_), reinterpret_cast<const FT_Byte*>(slot->bytes.data()),
                           static_cast<FT_Long>(slot->bytes.size()), 0, &slot->ft)) {
      slot.reset();
      throw RuntimeFailure("cannot load font " + path.string() +
                           " (install fonts-dejavu-core or set MAGRAINS_FONT_DIR)");
    }
  }
  if (slot->size_px != size_px) {
    FT_Set_Pixel_Sizes(slot->ft, 0, static_cast<FT_UInt>(size_px));
    slot->size_px = size_px;
  }
  return *slot;
}

const FontAtlas::Glyph& FontAtlas::glyph(FontFace f, int size_px, char32_t cp) {
  const auto key = std::tuple{f, size_px, cp};
  if (auto it = glyphs_.find(key); it != glyphs_.end()) return it->second;
  FT_Face ft = face(f, size_px).ft;
  Glyph g;
  g.index = FT_Get_Char_Index(ft, cp);
  if (FT_Load_Glyph(ft, g.index, FT_LOAD_RENDER | FT_LOAD_TARGET_LIGHT))
    throw RuntimeFailure("FreeType: cannot render glyph U+" + std::to_string(static_cast<unsigned>(cp)));
  const FT_GlyphSlot slot = ft->glyph;
  const FT_Bitmap& bm = slot->bitmap;
  g.w = static_cast<int>(bm.width);
  g.h = static_cast<int>(bm.rows);
  g.left = slot->bitmap_left;
  g.top = slot->bitmap_top;
  g.advance_px = static_cast<float>(slot->advance.x) / 64.0f;
  if (g.w > 0 && g.h > 0) {
    if (shelf_x_ + g.w + 1 > atlas_px_) {
      shelf_x_ = 1;
      shelf_y_ += shelf_h_ + 1;
      shelf_h_ = 0;
    }
    if (shelf_y_ + g.h + 1 > atlas_px_ || g.w + 2 > atlas_px_)
      throw RuntimeFailure("font atlas full: too many glyph sizes in one picture");
    g.atlas_x = shelf_x_;
    g.atlas_y = shelf_y_;
    for (int row = 0; row < g.h; ++row)
      std::memcpy(&pixels_[static_cast<std::size_t>(g.atlas_y + row) * atlas_px_ + g.atlas_x],
                  bm.buffer + static_cast<std::ptrdiff_t>(row) * bm.pitch, static_cast<std::size_t>(g.w));
    shelf_x_ += g.w + 1;
    shelf_h_ = std::max(shelf_h_, g.h);
    ++version_;
  }
  return glyphs_.emplace(key, g).first->second;
}

template <class Fn>
float FontAtlas::layout(std::string_view utf8, const TextStyle& style, Fn&& emit) {
  const int size = whole_px(style.size_px);
  FT_Face ft = face(style.face, size).ft;
  const bool kerning = FT_HAS_KERNING(ft);
  float pen = 0;
  unsigned previous = 0;
  for (char32_t cp : decode_utf8(utf8)) {
    const Glyph& g = glyph(style.face, size, cp);
    if (kerning && previous && g.index) {
      FT_Vector k;
      FT_Get_Kerning(ft, previous, g.index, FT_KERNING_DEFAULT, &k);
      pen += static_cast<float>(k.x) / 64.0f;
    }
    emit(g, pen);
    pen += g.advance_px;
    previous = g.index;
  }
  return pen;
}

float FontAtlas::measure(std::string_view utf8, const TextStyle& style) {
  return layout(utf8, style, [](const Glyph&, float) {});
}

float FontAtlas::add_text(DrawList& out, std::string_view utf8, float x_px, float baseline_y_px,
                          const TextStyle& style) {
  const float width = measure(utf8, style);
  float origin = x_px;
  if (style.align == Align::Center) origin -= 0.5f * width;
  if (style.align == Align::Right) origin -= width;
  origin = std::round(origin);
  const float baseline = std::round(baseline_y_px);
  const float inv = 1.0f / static_cast<float>(atlas_px_);
  TextRun run;
  run.utf8 = std::string(utf8);
  run.baseline_y_px = baseline;
  run.size_px = whole_px(style.size_px);
  run.face = style.face;
  run.color = style.color;
  run.first_glyph = static_cast<int>(out.glyphs().size());
  for (char32_t cp : decode_utf8(utf8))
    run.utf8_bytes.push_back(cp < 0x80 ? 1 : cp < 0x800 ? 2 : cp < 0x10000 ? 3 : 4);
  layout(utf8, style, [&](const Glyph& g, float pen) {
    run.glyph_index.push_back(g.index);
    run.x_px.push_back(std::round(origin + pen));
    if (g.w == 0 || g.h == 0) return;
    GlyphInstance q;
    q.x0_px = std::round(origin + pen) + static_cast<float>(g.left);
    q.y0_px = baseline - static_cast<float>(g.top);
    q.x1_px = q.x0_px + static_cast<float>(g.w);
    q.y1_px = q.y0_px + static_cast<float>(g.h);
    q.u0 = static_cast<float>(g.atlas_x) * inv;
    q.v0 = static_cast<float>(g.atlas_y) * inv;
    q.u1 = static_cast<float>(g.atlas_x + g.w) * inv;
    q.v1 = static_cast<float>(g.atlas_y + g.h) * inv;
    q.color = style.color;
    out.add_glyph(q);
  });
  run.glyph_count = static_cast<int>(out.glyphs().size()) - run.first_glyph;
  // Invalid bytes decode to U+FFFD (3 bytes): the byte counts then describe the run's own
  // text, which is what a backend writes.
  if (run.utf8_bytes.size() == run.glyph_index.size()) {
    std::string text;
    for (char32_t cp : decode_utf8(utf8)) text += encode_utf8(cp);
    run.utf8 = std::move(text);
    out.add_text_run(std::move(run));
  }
  return width;
}

float FontAtlas::cap_height(const TextStyle& style) {
  const int size = whole_px(style.size_px);
  return static_cast<float>(glyph(style.face, size, U'H').top);
}

float FontAtlas::line_height(const TextStyle& style) {
  const int size = whole_px(style.size_px);
  FT_Face ft = face(style.face, size).ft;
  return static_cast<float>(ft->size->metrics.height) / 64.0f;
}

}  // namespace mg::render
