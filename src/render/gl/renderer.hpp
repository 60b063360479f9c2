#pragma once
// The renderer: one offscreen GL context, four shader programs and a multisampled
// framebuffer, created once and reused for any number of frames (a movie renders thousands).
//
//   mg::render::Renderer r(1920, 1080);           // 4x MSAA
//   Image img = r.render(state, &analysis, opts); // draw, resolve, read back (rows top-down)
//   write_png("frame.png", img);
//
// Not thread-safe: one Renderer per thread.

#include <memory>
#include <string>

#include "analysis/analysis.hpp"
#include "render/draw_list.hpp"
#include "render/font_atlas.hpp"
#include "render/image/image.hpp"
#include "render/render_options.hpp"
#include "scene/state.hpp"

namespace mg::render {

class Renderer {
 public:
  // Frames of width x height pixels with `msaa` samples per pixel (clamped to what the
  // driver offers; 1 = no multisampling). Throws RuntimeFailure when GL is unavailable.
  Renderer(int width, int height, int msaa = 4);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // The whole frame: `s` filling the canvas (see add_scene), cleared to options.background.
  Image render(const State& s, const analysis::Analysis* a, const RenderOptions& options);
  // The same into `out`, reusing its storage (no allocation once sized).
  void render_into(Image& out, const State& s, const analysis::Analysis* a, const RenderOptions& options);

  // Any draw list on a canvas of any size (panels, galleries). A transparent background
  // (alpha < 1) gives straight-alpha pixels.
  Image draw(const DrawList& list, int width, int height, const Rgba& background);
  void draw_into(Image& out, const DrawList& list, int width, int height, const Rgba& background);

  // Makes the framebuffers of a width x height canvas now, so that one too large for GL fails
  // before any work is spent on what it would show (RuntimeFailure naming size and samples).
  void reserve_canvas(int width, int height);

  FontAtlas& fonts();
  int width() const;
  int height() const;
  int samples() const;            // effective samples per pixel
  std::string gl_description() const;  // GL version and renderer

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace mg::render
