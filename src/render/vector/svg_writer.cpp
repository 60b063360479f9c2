#include "render/vector/svg_writer.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "core/atomic_file.hpp"
#include "core/xml_text.hpp"
#include "render/vector/vector_ops.hpp"

namespace mg::render {
namespace {

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  std::string s = buf;
  while (s.back() == '0') s.pop_back();
  if (s.back() == '.') s.pop_back();
  return s == "-0" ? "0" : s;
}

std::string hex(const Rgba& c) {
  const auto b = to_rgba8(c);
  char buf[8];
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", b[0], b[1], b[2]);
  return buf;
}

// fill="#rrggbb" and its opacity when not opaque.
std::string paint(const char* what, const Rgba& c) {
  std::string s = std::string(what) + "=\"" + hex(c) + "\"";
  if (c.a < 1) s += std::string(" ") + what + "-opacity=\"" + num(c.a) + "\"";
  return s;
}

void write_text(std::ostringstream& s, const TextRun& t) {
  s << "<text xml:space=\"preserve\" y=\"" << num(t.baseline_y_px) << "\" x=\"";
  for (std::size_t i = 0; i < t.x_px.size(); ++i) s << (i ? " " : "") << num(t.x_px[i]);
  s << "\" font-family=\"DejaVu Sans\" font-size=\"" << t.size_px << "\"";
  if (t.face == FontFace::Bold) s << " font-weight=\"bold\"";
  if (t.face == FontFace::Oblique) s << " font-style=\"oblique\"";
  s << " " << paint("fill", t.color) << ">" << escape_xml(t.utf8) << "</text>\n";
}

}  // namespace

std::string svg_document(const DrawList& list, int width, int height, const Rgba& background, double dpi) {
  std::ostringstream s;
  const auto size = [&](int px) { return dpi > 0 ? num(px * 72.0 / dpi) + "pt" : std::to_string(px); };
  s << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
    << "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"" << size(width) << "\" height=\""
    << size(height) << "\" viewBox=\"0 0 " << width << " " << height << "\">\n";
  if (background.a > 0)
    s << "<rect width=\"" << width << "\" height=\"" << height << "\" " << paint("fill", background) << "/>\n";
  int clips = 0, gradients = 0;
  bool group_open = false;
  for (const VectorOp& op : vector_ops(list)) {
    switch (op.kind) {
      case VectorOp::Kind::Circle:
        s << "<circle cx=\"" << num(op.points[0].x) << "\" cy=\"" << num(op.points[0].y) << "\" r=\""
          << num(op.radius) << "\" " << paint("fill", op.color) << "/>\n";
        break;
      case VectorOp::Kind::Polygon: {
        std::string fill;
        if (op.gradient) {
          const std::string id = "g" + std::to_string(++gradients);
          s << "<linearGradient id=\"" << id << "\" gradientUnits=\"userSpaceOnUse\" x1=\"" << num(op.gradient_x0)
            << "\" y1=\"0\" x2=\"" << num(op.gradient_x1) << "\" y2=\"0\"><stop offset=\"0\" stop-color=\""
            << hex(op.color) << "\" stop-opacity=\"" << num(op.color.a) << "\"/><stop offset=\"1\" stop-color=\""
            << hex(op.color_right) << "\" stop-opacity=\"" << num(op.color_right.a) << "\"/></linearGradient>\n";
          fill = "fill=\"url(#" + id + ")\"";
        } else {
          fill = paint("fill", op.color);
        }
        s << "<path d=\"";
        std::size_t p = 0;
        for (int n : op.ring_sizes) {
          for (int k = 0; k < n; ++k)
            s << (k ? "L" : "M") << num(op.points[p + k].x) << " " << num(op.points[p + k].y);
          s << "Z";
          p += static_cast<std::size_t>(n);
        }
        s << "\" " << fill << "/>\n";
        break;
      }
      case VectorOp::Kind::Line:
        s << "<line x1=\"" << num(op.points[0].x) << "\" y1=\"" << num(op.points[0].y) << "\" x2=\""
          << num(op.points[1].x) << "\" y2=\"" << num(op.points[1].y) << "\" stroke-width=\"" << num(2 * op.radius)
          << "\" stroke-linecap=\"round\" " << paint("stroke", op.color) << "/>\n";
        break;
      case VectorOp::Kind::Text:
        write_text(s, *op.text);
        break;
      case VectorOp::Kind::Clip:
        if (group_open) s << "</g>\n";
        group_open = op.clip.w >= 0;
        if (group_open) {
          // Whole pixels, as the GL scissor.
          const double x0 = std::round(op.clip.x), y0 = std::round(op.clip.y);
          const std::string id = "c" + std::to_string(++clips);
          s << "<clipPath id=\"" << id << "\"><rect x=\"" << num(x0) << "\" y=\"" << num(y0) << "\" width=\""
            << num(std::round(op.clip.right()) - x0) << "\" height=\"" << num(std::round(op.clip.bottom()) - y0)
            << "\"/></clipPath>\n<g clip-path=\"url(#" << id << ")\">\n";
        }
        break;
    }
  }
  if (group_open) s << "</g>\n";
  s << "</svg>\n";
  return s.str();
}

void write_svg(const std::filesystem::path& path, const DrawList& list, int width, int height,
               const Rgba& background, double dpi) {
  write_file_atomically(path, svg_document(list, width, height, background, dpi));
}

}  // namespace mg::render
