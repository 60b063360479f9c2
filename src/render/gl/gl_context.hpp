#pragma once
// The seam between the renderer and whatever makes an OpenGL context. Only
// gl_context_osmesa.cpp knows OSMesa; an EGL surfaceless backend can slot in beside it.
//
// The renderer draws into its own framebuffer objects, so a context's default framebuffer
// only has to exist (it is tiny). Create one context per thread and reuse it for many frames.

#include <memory>
#include <string>

namespace mg::render {

class GlContext {
 public:
  virtual ~GlContext() = default;
  // Makes this context current on the calling thread.
  virtual void make_current() = 0;
  // Size of the default framebuffer, in pixels.
  virtual int width() const = 0;
  virtual int height() const = 0;
  // "4.5 (Core Profile) Mesa 22.3.6 / llvmpipe (LLVM 15.0.6, 256 bits)": version and renderer.
  virtual std::string description() const = 0;
};

// An offscreen OpenGL core-profile context (4.5, else 3.3), made current on return.
// Throws RuntimeFailure with one line saying what was refused.
std::unique_ptr<GlContext> create_offscreen_context();

}  // namespace mg::render
