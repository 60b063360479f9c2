#pragma once
// Text with FreeType and the DejaVu fonts: glyphs are rasterised at the pixel size they are
// drawn at (hinted, so small labels stay crisp), packed into one coverage atlas, and laid
// out as glyph quads on whole pixels. GL-free: the Renderer uploads the atlas when it grows.

#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <tuple>
#include <vector>

#include "render/draw_list.hpp"

namespace mg::render {

enum class Align { Left, Center, Right };

struct TextStyle {
  float size_px = 14;  // em size in pixels (rounded to whole pixels)
  FontFace face = FontFace::Regular;
  Rgba color = palette::ink();
  Align align = Align::Left;
};

// The folder the DejaVu fonts are read from, decided at run time: the environment variable
// MAGRAINS_FONT_DIR when set and not empty, else the CMake cache variable MAGRAINS_FONT_DIR
// of the build (default: Debian's /usr/share/fonts/truetype/dejavu).
std::filesystem::path default_font_dir();

// The bytes of a font file, for FT_New_Memory_Face (they must outlive the face). Read as a
// regular file of at most 64 MiB: a FIFO or a device is refused, not waited on. Throws
// RuntimeFailure "cannot load font PATH: WHY (install fonts-dejavu-core or set MAGRAINS_FONT_DIR)".
std::string read_font_file(const std::filesystem::path& path);

class FontAtlas {
 public:
  // Fonts from `font_dir` (DejaVuSans.ttf, -Bold, -Oblique). Throws RuntimeFailure naming a
  // missing or unreadable font file (when it is first needed).
  explicit FontAtlas(std::filesystem::path font_dir = default_font_dir(), int atlas_px = 2048);
  ~FontAtlas();
  FontAtlas(const FontAtlas&) = delete;
  FontAtlas& operator=(const FontAtlas&) = delete;

  // Appends the glyphs of a UTF-8 string whose baseline starts at (x, baseline_y), moved
  // left by the whole (Right) or half (Center) width. Returns the width in px.
  float add_text(DrawList& out, std::string_view utf8, float x_px, float baseline_y_px,
                 const TextStyle& style);
  float measure(std::string_view utf8, const TextStyle& style);
  // Distance from the baseline up to the top of capitals, and a line height, in px.
  float cap_height(const TextStyle& style);
  float line_height(const TextStyle& style);

  // The font file of a face (what a vector backend embeds).
  std::filesystem::path font_file(FontFace f) const;

  int atlas_size() const { return atlas_px_; }
  const std::vector<std::uint8_t>& pixels() const { return pixels_; }  // atlas_px^2 coverage
  std::uint64_t version() const { return version_; }  // grows whenever glyphs are added

 private:
  struct Glyph {
    int atlas_x = 0, atlas_y = 0, w = 0, h = 0;  // bitmap in the atlas
    int left = 0, top = 0;                        // bitmap offset from the pen, px (top up)
    float advance_px = 0;
    unsigned index = 0;                           // glyph index for kerning
  };
  struct Face;
  const Glyph& glyph(FontFace face, int size_px, char32_t cp);
  Face& face(FontFace f, int size_px);
  template <class Fn>
  float layout(std::string_view utf8, const TextStyle& style, Fn&& emit);

  std::filesystem::path font_dir_;
  int atlas_px_;
  std::vector<std::uint8_t> pixels_;
  std::uint64_t version_ = 0;
  int shelf_x_ = 1, shelf_y_ = 1, shelf_h_ = 0;
  void* library_ = nullptr;  // FT_Library
  std::map<FontFace, std::unique_ptr<Face>> faces_;
  std::map<std::tuple<FontFace, int, char32_t>, Glyph> glyphs_;
};

// Decodes UTF-8 (invalid bytes become U+FFFD).
std::vector<char32_t> decode_utf8(std::string_view s);
std::string encode_utf8(char32_t cp);

}  // namespace mg::render
