#include "render/gl/renderer.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <cstring>
#include <string>

#include "core/error.hpp"
#include "render/gl/gl_api.hpp"
#include "render/gl/gl_context.hpp"
#include "render/scene_layout.hpp"
#include "render/gl/shader_program.hpp"

namespace mg::render {
namespace {

// A multisampled colour texture (drawn into, then resolved by a shader pass) and the
// single-sample renderbuffer that is read back.
class Framebuffers {
 public:
  ~Framebuffers() { release(); }
  void ensure(int width, int height, int samples) {
    if (width == width_ && height == height_ && samples == samples_) return;
    release();
    GLint max_size = 0;
    glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &max_size);
    if (width > max_size || height > max_size)
      throw RuntimeFailure("canvas " + std::to_string(width) + "x" + std::to_string(height) +
                           " exceeds the GL limit of " + std::to_string(max_size) + " px per side");
    width_ = width, height_ = height, samples_ = samples;
    try {
      allocate();
    } catch (...) {
      release();  // nothing half-made is kept for the next frame of this size
      throw;
    }
  }
  void allocate() {
    const int width = width_, height = height_, samples = samples_;
    glGenFramebuffers(2, fb_);
    glGenRenderbuffers(1, &resolved_rb_);
    glBindRenderbuffer(GL_RENDERBUFFER, resolved_rb_);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
    glBindFramebuffer(GL_FRAMEBUFFER, fb_[1]);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, resolved_rb_);
    check();
    if (samples > 1) {
      glGenTextures(1, &samples_tex_);
      glBindTexture(GL_TEXTURE_2D_MULTISAMPLE, samples_tex_);
      glTexImage2DMultisample(GL_TEXTURE_2D_MULTISAMPLE, samples, GL_RGBA8, width, height, GL_TRUE);
      glBindFramebuffer(GL_FRAMEBUFFER, fb_[0]);
      glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D_MULTISAMPLE, samples_tex_, 0);
      check();
    }
  }
  GLuint draw_target() const { return samples_ > 1 ? fb_[0] : fb_[1]; }
  GLuint resolved() const { return fb_[1]; }
  GLuint samples_texture() const { return samples_tex_; }
  bool multisampled() const { return samples_ > 1; }

 private:
  void check() const {
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
      throw RuntimeFailure("canvas " + std::to_string(width_) + "x" + std::to_string(height_) + " with " +
                           std::to_string(samples_) + " samples per pixel: OpenGL cannot make its offscreen "
                           "framebuffer (too large; draw it smaller or with fewer samples)");
  }
  void release() {
    if (width_ == 0) return;
    glDeleteFramebuffers(2, fb_);
    glDeleteRenderbuffers(1, &resolved_rb_);
    if (samples_tex_) glDeleteTextures(1, &samples_tex_);
    samples_tex_ = resolved_rb_ = 0;
    width_ = height_ = samples_ = 0;
  }
  GLuint fb_[2] = {0, 0}, resolved_rb_ = 0, samples_tex_ = 0;
  int width_ = 0, height_ = 0, samples_ = 0;
};

// One vertex array and buffer per kind of draw-list item; instanced attributes are
// re-pointed at each command's first instance (GL 3.3 has no base instance).
struct Stream {
  GLuint vao = 0, vbo = 0;
  std::size_t capacity = 0;
  void create() {
    glGenVertexArrays(1, &vao);
    glGenBuffers(1, &vbo);
  }
  void destroy() {
    glDeleteBuffers(1, &vbo);
    glDeleteVertexArrays(1, &vao);
  }
  void upload(const void* data, std::size_t bytes) {
    glBindBuffer(GL_ARRAY_BUFFER, vbo);
    if (bytes > capacity) {
      capacity = std::max(bytes, 2 * capacity);
      glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(capacity), nullptr, GL_STREAM_DRAW);
    }
    if (bytes) glBufferSubData(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(bytes), data);
  }
};

struct Attribute {
  GLuint location;
  GLint components;
  std::size_t offset;
};

void point_attributes(const Stream& s, std::size_t stride, std::size_t first,
                      std::initializer_list<Attribute> attrs, GLuint divisor) {
  glBindVertexArray(s.vao);
  glBindBuffer(GL_ARRAY_BUFFER, s.vbo);
  for (const Attribute& a : attrs) {
    glEnableVertexAttribArray(a.location);
    glVertexAttribPointer(a.location, a.components, GL_FLOAT, GL_FALSE, static_cast<GLsizei>(stride),
                          reinterpret_cast<const void*>(first * stride + a.offset));
    glVertexAttribDivisor(a.location, divisor);
  }
}

}  // namespace

struct Renderer::Impl {
  std::unique_ptr<GlContext> context;
  int width, height, samples;
  std::unique_ptr<ShaderProgram> disk, triangle, segment, solid, text, resolve;
  Framebuffers fbo;
  Stream disks, triangles, segments, solids, glyphs;
  GLuint atlas_texture = 0;
  GLuint empty_vao = 0;  // attribute-less draws (the resolve pass)
  std::uint64_t atlas_version = 0;
  FontAtlas fonts;
  DrawList scratch;

  Impl(int w, int h, int msaa) : context(create_offscreen_context()), width(w), height(h) {
    if (w <= 0 || h <= 0) throw InputError("image size must be positive, got " + std::to_string(w) + "x" + std::to_string(h));
    GLint max_samples = 1;
    glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
    samples = std::clamp(msaa, 1, std::max(1, static_cast<int>(max_samples)));
    disk = std::make_unique<ShaderProgram>("grain.vert", "grain.frag", std::vector<std::string>{"DISK"});
    triangle = std::make_unique<ShaderProgram>("grain.vert", "grain.frag", std::vector<std::string>{"TRIANGLE"});
    segment = std::make_unique<ShaderProgram>("segment.vert", "segment.frag");
    solid = std::make_unique<ShaderProgram>("solid.vert", "solid.frag");
    text = std::make_unique<ShaderProgram>("text.vert", "text.frag");
    resolve = std::make_unique<ShaderProgram>("resolve.vert", "resolve.frag",
                                              std::vector<std::string>{"SAMPLES " + std::to_string(samples)});
    for (Stream* s : {&disks, &triangles, &segments, &solids, &glyphs}) s->create();
    glGenVertexArrays(1, &empty_vao);
    glGenTextures(1, &atlas_texture);
    glBindTexture(GL_TEXTURE_2D, atlas_texture);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_R8, fonts.atlas_size(), fonts.atlas_size(), 0, GL_RED,
                 GL_UNSIGNED_BYTE, nullptr);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);
    glEnable(GL_BLEND);
    // Colour "over" for opaque backgrounds; on a transparent one this accumulates
    // premultiplied colour and coverage, undone after read-back.
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  }

  ~Impl() {
    context->make_current();
    for (Stream* s : {&disks, &triangles, &segments, &solids, &glyphs}) s->destroy();
    glDeleteTextures(1, &atlas_texture);
    glDeleteVertexArrays(1, &empty_vao);
    disk.reset(), triangle.reset(), segment.reset(), solid.reset(), text.reset(), resolve.reset();
  }

  void sync_atlas() {
    if (fonts.version() == atlas_version) return;
    glBindTexture(GL_TEXTURE_2D, atlas_texture);
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, fonts.atlas_size(), fonts.atlas_size(), GL_RED,
                    GL_UNSIGNED_BYTE, fonts.pixels().data());
    atlas_version = fonts.version();
  }

  void draw(Image& out, const DrawList& list, int w, int h, const Rgba& bg) {
    if (w <= 0 || h <= 0) throw InputError("image size must be positive, got " + std::to_string(w) + "x" + std::to_string(h));
    context->make_current();
    fbo.ensure(w, h, samples);
    sync_atlas();
    glBindFramebuffer(GL_FRAMEBUFFER, fbo.draw_target());
    glViewport(0, 0, w, h);
    const bool transparent = bg.a < 1.0f;
    // Premultiplied clear colour (a transparent background is cleared to its colour x alpha).
    glClearColor(bg.r * bg.a, bg.g * bg.a, bg.b * bg.a, bg.a);
    glDisable(GL_SCISSOR_TEST);
    glClear(GL_COLOR_BUFFER_BIT);

    disks.upload(list.disks().data(), list.disks().size() * sizeof(GrainInstance));
    triangles.upload(list.triangles().data(), list.triangles().size() * sizeof(GrainInstance));
    segments.upload(list.segments().data(), list.segments().size() * sizeof(SegmentInstance));
    solids.upload(list.solids().data(), list.solids().size() * sizeof(SolidVertex));
    glyphs.upload(list.glyphs().data(), list.glyphs().size() * sizeof(GlyphInstance));

    const float canvas[2] = {static_cast<float>(w), static_cast<float>(h)};
    for (const ShaderProgram* p : {disk.get(), triangle.get(), segment.get(), solid.get(), text.get()}) {
      p->use();
      glUniform2fv(p->uniform("u_canvas_px"), 1, canvas);
    }
    text->use();
    glUniform1i(text->uniform("u_atlas"), 0);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, atlas_texture);

    for (const DrawList::Command& c : list.commands()) {
      const auto first = static_cast<std::size_t>(c.first);
      switch (c.kind) {
        case DrawList::Kind::Disk:
        case DrawList::Kind::Triangle: {
          const bool is_disk = c.kind == DrawList::Kind::Disk;
          (is_disk ? disk : triangle)->use();
          point_attributes(is_disk ? disks : triangles, sizeof(GrainInstance), first,
                           {{0, 4, offsetof(GrainInstance, x_px)},
                            {1, 4, offsetof(GrainInstance, fill)},
                            {2, 4, offsetof(GrainInstance, outline)},
                            {3, 3, offsetof(GrainInstance, outline_px)}},
                           1);
          if (is_disk)
            glDrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, c.count);
          else
            glDrawArraysInstanced(GL_TRIANGLES, 0, 3, c.count);
          break;
        }
        case DrawList::Kind::Segment:
          segment->use();
          point_attributes(segments, sizeof(SegmentInstance), first,
                           {{0, 4, offsetof(SegmentInstance, x0_px)},
                            {1, 4, offsetof(SegmentInstance, color)},
                            {2, 1, offsetof(SegmentInstance, half_width_px)}},
                           1);
          glDrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, c.count);
          break;
        case DrawList::Kind::Solid: {
          solid->use();
          point_attributes(solids, sizeof(SolidVertex), 0,
                           {{0, 2, offsetof(SolidVertex, x_px)}, {1, 4, offsetof(SolidVertex, color)}}, 0);
          // An opaque fill (the arena's floor, a third of a frame's pixels) is drawn without
          // blending: the same pixels, and llvmpipe skips reading the framebuffer back
          // (docs/rendering.md, "Speed", measures the saving).
          const auto v0 = list.solids().begin() + c.first;
          const bool opaque = std::all_of(v0, v0 + c.count, [](const SolidVertex& v) { return v.color.a >= 1.0f; });
          if (opaque) glDisable(GL_BLEND);
          glDrawArrays(GL_TRIANGLES, c.first, c.count);
          if (opaque) glEnable(GL_BLEND);
          break;
        }
        case DrawList::Kind::Clip: {
          const Rect& r = list.clips()[first];
          if (r.w < 0) {
            glDisable(GL_SCISSOR_TEST);
          } else {
            // Canvas rows are GL rows (see to_clip in the shaders): no flip.
            const auto x0 = static_cast<GLint>(std::lround(r.x)), y0 = static_cast<GLint>(std::lround(r.y));
            glEnable(GL_SCISSOR_TEST);
            glScissor(x0, y0, static_cast<GLsizei>(std::lround(r.right())) - x0,
                      static_cast<GLsizei>(std::lround(r.bottom())) - y0);
          }
          break;
        }
        case DrawList::Kind::Glyph:
          text->use();
          point_attributes(glyphs, sizeof(GlyphInstance), first,
                           {{0, 4, offsetof(GlyphInstance, x0_px)},
                            {1, 4, offsetof(GlyphInstance, u0)},
                            {2, 4, offsetof(GlyphInstance, color)}},
                           1);
          glDrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, c.count);
          break;
      }
    }

    glDisable(GL_SCISSOR_TEST);
    if (fbo.multisampled()) {
      glBindFramebuffer(GL_FRAMEBUFFER, fbo.resolved());
      glDisable(GL_BLEND);
      resolve->use();
      glUniform1i(resolve->uniform("u_samples_tex"), 1);
      glActiveTexture(GL_TEXTURE1);
      glBindTexture(GL_TEXTURE_2D_MULTISAMPLE, fbo.samples_texture());
      glBindVertexArray(empty_vao);
      glDrawArrays(GL_TRIANGLES, 0, 3);
      glActiveTexture(GL_TEXTURE0);
      glEnable(GL_BLEND);
    }
    glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo.resolved());
    out.width = w;
    out.height = h;
    out.rgba.resize(static_cast<std::size_t>(w) * h * 4);
    // The shaders map pixel row 0 (top) to GL row 0, so the rows arrive top-down.
    glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, out.rgba.data());
    if (const GLenum e = glGetError(); e != GL_NO_ERROR)
      throw RuntimeFailure("OpenGL error 0x" + [e] {
        char buf[16];
        std::snprintf(buf, sizeof buf, "%04X", e);
        return std::string(buf);
      }() + " while drawing a " + std::to_string(w) + "x" + std::to_string(h) + " frame");
    if (transparent) unpremultiply(out);
  }

  static void unpremultiply(Image& img) {
    for (std::size_t i = 0; i < img.rgba.size(); i += 4) {
      const unsigned a = img.rgba[i + 3];
      if (a == 0 || a == 255) continue;
      for (int k = 0; k < 3; ++k)
        img.rgba[i + k] = static_cast<std::uint8_t>(std::min(255u, (img.rgba[i + k] * 255u + a / 2) / a));
    }
  }
};

Renderer::Renderer(int width, int height, int msaa) : impl_(std::make_unique<Impl>(width, height, msaa)) {}
Renderer::~Renderer() = default;

Image Renderer::render(const State& s, const analysis::Analysis* a, const RenderOptions& options) {
  Image out;
  render_into(out, s, a, options);
  return out;
}

void Renderer::render_into(Image& out, const State& s, const analysis::Analysis* a,
                           const RenderOptions& options) {
  DrawList& list = impl_->scratch;
  list.clear();
  add_scene(list, impl_->fonts, s, a, options,
            Rect{0, 0, static_cast<float>(impl_->width), static_cast<float>(impl_->height)});
  impl_->draw(out, list, impl_->width, impl_->height, options.background);
}

void Renderer::reserve_canvas(int width, int height) {
  impl_->context->make_current();
  impl_->fbo.ensure(width, height, impl_->samples);
}

Image Renderer::draw(const DrawList& list, int width, int height, const Rgba& background) {
  Image out;
  impl_->draw(out, list, width, height, background);
  return out;
}

void Renderer::draw_into(Image& out, const DrawList& list, int width, int height, const Rgba& background) {
  impl_->draw(out, list, width, height, background);
}

FontAtlas& Renderer::fonts() { return impl_->fonts; }
int Renderer::width() const { return impl_->width; }
int Renderer::height() const { return impl_->height; }
int Renderer::samples() const { return impl_->samples; }
std::string Renderer::gl_description() const { return impl_->context->description(); }

}  // namespace mg::render
