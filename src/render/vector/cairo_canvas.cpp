#include "render/vector/cairo_canvas.hpp"

#include <cairo-ft.h>
#include <cairo-pdf.h>
#include <cairo.h>
#include <ft2build.h>
#include FT_FREETYPE_H

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <mutex>
#include <string>

#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "render/vector/vector_ops.hpp"

namespace mg::render {
namespace {

// DejaVu faces for Cairo, loaded from the files the atlas uses (same glyph indices). Cairo
// caches font faces beyond any one drawing, so the faces live as long as the process.
cairo_font_face_t* cairo_face(const FontAtlas& fonts, FontFace f) {
  static std::mutex mutex;
  static FT_Library library = nullptr;
  static std::map<std::string, cairo_font_face_t*> faces;
  static std::map<std::string, std::string> bytes;  // the font files FreeType reads from
  std::lock_guard lock(mutex);
  const std::string path = fonts.font_file(f).string();
  if (auto it = faces.find(path); it != faces.end()) return it->second;
  if (!library && FT_Init_FreeType(&library)) throw RuntimeFailure("FreeType: cannot initialise the library");
  const std::string& data = bytes[path] = read_font_file(path);
  FT_Face ft = nullptr;
  if (FT_New_Memory_Face(library, reinterpret_cast<const FT_Byte*>(data.data()), static_cast<FT_Long>(data.size()), 0, &ft))
    throw RuntimeFailure("cannot load font " + path);
  return faces[path] = cairo_ft_font_face_create_for_ft_face(ft, 0);
}

void set_color(cairo_t* cr, const Rgba& c) { cairo_set_source_rgba(cr, c.r, c.g, c.b, c.a); }

void draw_text(cairo_t* cr, const FontAtlas& fonts, const TextRun& t) {
  cairo_set_font_face(cr, cairo_face(fonts, t.face));
  cairo_set_font_size(cr, t.size_px);
  std::vector<cairo_glyph_t> glyphs(t.glyph_index.size());
  std::vector<cairo_text_cluster_t> clusters(t.glyph_index.size());
  for (std::size_t i = 0; i < glyphs.size(); ++i) {
    glyphs[i] = {t.glyph_index[i], t.x_px[i], t.baseline_y_px};
    clusters[i] = {t.utf8_bytes[i], 1};
  }
  set_color(cr, t.color);
  cairo_show_text_glyphs(cr, t.utf8.data(), static_cast<int>(t.utf8.size()), glyphs.data(),
                         static_cast<int>(glyphs.size()), clusters.data(), static_cast<int>(clusters.size()),
                         cairo_text_cluster_flags_t(0));
}

void draw(cairo_t* cr, const DrawList& list, int width, int height, const Rgba& background, const FontAtlas& fonts) {
  cairo_font_options_t* fo = cairo_font_options_create();
  cairo_font_options_set_hint_metrics(fo, CAIRO_HINT_METRICS_OFF);
  cairo_font_options_set_hint_style(fo, CAIRO_HINT_STYLE_SLIGHT);
  cairo_set_font_options(cr, fo);
  cairo_font_options_destroy(fo);
  if (background.a > 0) {
    set_color(cr, background);
    cairo_rectangle(cr, 0, 0, width, height);
    cairo_fill(cr);
  }
  cairo_set_fill_rule(cr, CAIRO_FILL_RULE_WINDING);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  for (const VectorOp& op : vector_ops(list)) {
    switch (op.kind) {
      case VectorOp::Kind::Circle:
        cairo_new_path(cr);
        cairo_arc(cr, op.points[0].x, op.points[0].y, op.radius, 0, 2 * M_PI);
        set_color(cr, op.color);
        cairo_fill(cr);
        break;
      case VectorOp::Kind::Polygon: {
        cairo_new_path(cr);
        std::size_t p = 0;
        for (int n : op.ring_sizes) {
          cairo_move_to(cr, op.points[p].x, op.points[p].y);
          for (int k = 1; k < n; ++k) cairo_line_to(cr, op.points[p + k].x, op.points[p + k].y);
          cairo_close_path(cr);
          p += static_cast<std::size_t>(n);
        }
        if (op.gradient) {
          cairo_pattern_t* g = cairo_pattern_create_linear(op.gradient_x0, 0, op.gradient_x1, 0);
          cairo_pattern_add_color_stop_rgba(g, 0, op.color.r, op.color.g, op.color.b, op.color.a);
          const Rgba& r = op.color_right;
          cairo_pattern_add_color_stop_rgba(g, 1, r.r, r.g, r.b, r.a);
          cairo_set_source(cr, g);
          cairo_pattern_destroy(g);
        } else {
          set_color(cr, op.color);
        }
        cairo_fill(cr);
        break;
      }
      case VectorOp::Kind::Line:
        cairo_new_path(cr);
        cairo_move_to(cr, op.points[0].x, op.points[0].y);
        cairo_line_to(cr, op.points[1].x, op.points[1].y);
        cairo_set_line_width(cr, 2 * op.radius);
        set_color(cr, op.color);
        cairo_stroke(cr);
        break;
      case VectorOp::Kind::Text:
        draw_text(cr, fonts, *op.text);
        break;
      case VectorOp::Kind::Clip:
        cairo_reset_clip(cr);
        if (op.clip.w >= 0) {
          // Whole pixels, as the GL scissor.
          const double x0 = std::round(op.clip.x), y0 = std::round(op.clip.y);
          cairo_new_path(cr);
          cairo_rectangle(cr, x0, y0, std::round(op.clip.right()) - x0, std::round(op.clip.bottom()) - y0);
          cairo_clip(cr);
        }
        break;
    }
  }
  if (cairo_status(cr) != CAIRO_STATUS_SUCCESS)
    throw RuntimeFailure(std::string("Cairo: ") + cairo_status_to_string(cairo_status(cr)));
}

// draw(), with its error (and Cairo's) as text: "" when all went well.
std::string draw_reporting(cairo_t* cr, const DrawList& list, int width, int height, const Rgba& background,
                           const FontAtlas& fonts) {
  try {
    draw(cr, list, width, height, background, fonts);
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

}  // namespace

void write_pdf(const std::filesystem::path& path, const DrawList& list, int width, int height,
               const Rgba& background, const FontAtlas& fonts, double dpi) {
  const double pt_per_px = dpi > 0 ? 72.0 / dpi : 1.0;
  // Cairo writes through our descriptor of the temporary file (never opening a path itself).
  struct Sink {
    TemporaryFile file;
    std::string error;
  } sink{TemporaryFile(path), ""};
  auto write = [](void* closure, const unsigned char* data, unsigned int length) -> cairo_status_t {
    auto* s = static_cast<Sink*>(closure);
    try {
      s->file.write(std::string_view(reinterpret_cast<const char*>(data), length));
    } catch (const std::exception& e) {
      if (s->error.empty()) s->error = e.what();
      return CAIRO_STATUS_WRITE_ERROR;
    }
    return CAIRO_STATUS_SUCCESS;
  };
  cairo_surface_t* surface = cairo_pdf_surface_create_for_stream(write, &sink, width * pt_per_px, height * pt_per_px);
  cairo_pdf_surface_set_metadata(surface, CAIRO_PDF_METADATA_CREATOR, "magrains");
  cairo_t* cr = cairo_create(surface);
  cairo_scale(cr, pt_per_px, pt_per_px);
  std::string error = draw_reporting(cr, list, width, height, background, fonts);
  cairo_destroy(cr);
  cairo_surface_finish(surface);
  const cairo_status_t status = cairo_surface_status(surface);
  cairo_surface_destroy(surface);
  if (!sink.error.empty()) throw RuntimeFailure(sink.error);  // "cannot write PATH: No space left on device"
  if (error.empty() && status != CAIRO_STATUS_SUCCESS) error = cairo_status_to_string(status);
  if (!error.empty()) throw RuntimeFailure(path.string() + ": cannot write the PDF (" + error + ")");
  sink.file.commit();
}

Image rasterise_with_cairo(const DrawList& list, int width, int height, const Rgba& background,
                           const FontAtlas& fonts) {
  cairo_surface_t* surface = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, width, height);
  cairo_t* cr = cairo_create(surface);
  const std::string error = draw_reporting(cr, list, width, height, background, fonts);
  cairo_destroy(cr);
  cairo_surface_flush(surface);
  Image out(width, height);
  const unsigned char* data = cairo_image_surface_get_data(surface);
  const int stride = cairo_image_surface_get_stride(surface);
  for (int y = 0; y < height && error.empty(); ++y)
    for (int x = 0; x < width; ++x) {
      // ARGB32 is premultiplied, native-endian (B, G, R, A in memory on little-endian).
      std::uint32_t px;
      std::memcpy(&px, data + static_cast<std::ptrdiff_t>(y) * stride + 4 * x, 4);
      const unsigned a = px >> 24;
      std::uint8_t* o = out.pixel(x, y);
      for (int k = 0; k < 3; ++k) {
        const unsigned c = (px >> (16 - 8 * k)) & 0xFF;
        o[k] = static_cast<std::uint8_t>(a == 0 ? 0 : std::min(255u, (c * 255u + a / 2) / a));
      }
      o[3] = static_cast<std::uint8_t>(a);
    }
  cairo_surface_destroy(surface);
  if (!error.empty()) throw RuntimeFailure("Cairo: " + error);
  return out;
}

}  // namespace mg::render
