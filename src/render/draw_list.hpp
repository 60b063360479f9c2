#pragma once
// What the renderer draws, as plain data in canvas pixels (origin top-left, y down): grains
// (disks, triangles), line segments, filled triangles and glyphs, drawn in the order they
// were added. Scenes, legends, panels and galleries are built as draw lists (GL-free, so
// their layout can be tested without a context), and the Renderer turns one into pixels.

#include <string>
#include <vector>

#include "render/color.hpp"

namespace mg::render {

struct GrainInstance {
  float x_px = 0, y_px = 0;
  float size_px = 0;      // disk: radius; triangle: circumradius
  float angle_rad = 0;    // screen angle of vertex 0 (y down: world angle negated)
  Rgba fill, outline;
  float outline_px = 0;   // width of the outline ring, inside the shape
  float marker = 0;       // dipole-sign marker: +1 draws "+", -1 draws "-", 0 nothing
  float heading = 0;      // 1: mark the heading with a dot (triangle: toward vertex 0; disk: on
                          // the body +x axis), in the marker's ink; 0: no mark
};

struct SegmentInstance {
  float x0_px = 0, y0_px = 0, x1_px = 0, y1_px = 0;
  Rgba color;
  float half_width_px = 0.5f;  // round caps of this radius at both ends
};

struct SolidVertex {
  float x_px = 0, y_px = 0;
  Rgba color;
};

struct GlyphInstance {
  float x0_px = 0, y0_px = 0, x1_px = 0, y1_px = 0;  // quad on the canvas
  float u0 = 0, v0 = 0, u1 = 0, v1 = 0;              // its bitmap in the font atlas
  Rgba color;
};

enum class FontFace { Regular, Bold, Oblique };

// The text behind a run of glyph quads, for backends that write real text (PDF, SVG):
// the string, the font, and the pen position of each code point as the quads were laid out.
struct TextRun {
  std::string utf8;
  std::vector<unsigned> glyph_index;  // FreeType glyph index of each code point
  std::vector<int> utf8_bytes;        // UTF-8 length of each code point
  std::vector<float> x_px;            // pen position of each code point on the canvas
  float baseline_y_px = 0;
  int size_px = 14;                   // em size in whole pixels
  FontFace face = FontFace::Regular;
  Rgba color;
  int first_glyph = 0;                // its quads in glyphs(): [first_glyph, first_glyph + glyph_count)
  int glyph_count = 0;
};

struct Rect {
  float x = 0, y = 0, w = 0, h = 0;  // in canvas pixels
  float right() const { return x + w; }
  float bottom() const { return y + h; }
};

class DrawList {
 public:
  enum class Kind { Disk, Triangle, Segment, Solid, Glyph, Clip };
  struct Command {
    Kind kind;
    int first, count;  // a run of instances (vertices for Solid) of one kind
  };

  void add_disk(const GrainInstance& g) { push(Kind::Disk, disks_, g); }
  void add_triangle(const GrainInstance& g) { push(Kind::Triangle, triangles_, g); }
  void add_segment(const SegmentInstance& s) { push(Kind::Segment, segments_, s); }
  void add_glyph(const GlyphInstance& g) { push(Kind::Glyph, glyphs_, g); }
  // Records the text of the glyphs added since `run.first_glyph` (no drawing command: GL
  // draws the quads, vector backends the text runs of each Glyph command's quads).
  void add_text_run(TextRun run) { texts_.push_back(std::move(run)); }
  void add_solid_triangle(const SolidVertex& a, const SolidVertex& b, const SolidVertex& c);
  void add_rect(const Rect& r, const Rgba& color);
  // A rectangle shaded from `left` to `right` colour.
  void add_gradient_rect(const Rect& r, const Rgba& left, const Rgba& right);
  // Everything added after this is clipped to `r` (whole pixels), until reset_clip().
  void set_clip(const Rect& r);
  void reset_clip();
  // A convex polygon filled as a fan.
  void add_convex_polygon(const std::vector<SolidVertex>& vertices);

  const std::vector<GrainInstance>& disks() const { return disks_; }
  const std::vector<GrainInstance>& triangles() const { return triangles_; }
  const std::vector<SegmentInstance>& segments() const { return segments_; }
  const std::vector<SolidVertex>& solids() const { return solids_; }
  const std::vector<GlyphInstance>& glyphs() const { return glyphs_; }
  const std::vector<TextRun>& texts() const { return texts_; }
  const std::vector<Rect>& clips() const { return clips_; }  // w < 0: no clipping
  const std::vector<Command>& commands() const { return commands_; }
  void clear();

 private:
  template <class T>
  void push(Kind kind, std::vector<T>& v, const T& item) {
    if (commands_.empty() || commands_.back().kind != kind)
      commands_.push_back({kind, static_cast<int>(v.size()), 0});
    v.push_back(item);
    commands_.back().count += 1;
  }
  std::vector<GrainInstance> disks_, triangles_;
  std::vector<SegmentInstance> segments_;
  std::vector<SolidVertex> solids_;
  std::vector<GlyphInstance> glyphs_;
  std::vector<TextRun> texts_;
  std::vector<Rect> clips_;
  std::vector<Command> commands_;
};

}  // namespace mg::render
