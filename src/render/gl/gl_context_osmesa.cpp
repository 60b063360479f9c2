// The OSMesa backend of GlContext: Mesa's llvmpipe on the CPU, core profile.
#include "render/gl/gl_api.hpp"  // first: GL/osmesa.h includes GL/gl.h and glext.h

#include <GL/osmesa.h>
#include <malloc.h>

#include <array>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "core/shared_library.hpp"
#include "render/gl/gl_context.hpp"

// The OSMesa functions this file calls, loaded with the GL ones by load_osmesa().
#define MG_OSMESA_FUNCTIONS(X) \
  X(OSMesaCreateContextAttribs) \
  X(OSMesaMakeCurrent) \
  X(OSMesaDestroyContext)

namespace mg::render {
namespace {

// Pointers named as the functions, as in gl_api.hpp: the calls below read as plain OSMesa.
#define MG_OSMESA_DEFINE_POINTER(name) decltype(&::name) name = nullptr;
MG_OSMESA_FUNCTIONS(MG_OSMESA_DEFINE_POINTER)
#undef MG_OSMESA_DEFINE_POINTER

// Debian 12's soname and package (libOSMesa's headers do not give the soname).
constexpr const char* kLibrary = "libOSMesa.so.8";
constexpr const char* kPackage = "libosmesa6";

// Opens libOSMesa (with libLLVM and some 20 more libraries, whose loading only the commands
// that draw pay: docs/rendering.md, "Speed") and fills the OSMesa and GL pointers, once per
// process: the first context, in whichever thread, waits for it (a static's initialisation is thread-safe; after
// a failure the next call tries again). The GL functions are taken by dlsym from libOSMesa,
// which exports them: the very functions the executable called when it linked libOSMesa.
void load_osmesa() {
  static const bool loaded = [] {
    void* library = open_shared_library(kLibrary, kPackage);
    auto resolve = [library](const char* name) {
      return shared_library_symbol(library, name, kLibrary, kPackage);
    };
#define MG_OSMESA_LOAD(name) name = reinterpret_cast<decltype(&::name)>(resolve(#name));
    MG_OSMESA_FUNCTIONS(MG_OSMESA_LOAD)
#undef MG_OSMESA_LOAD
    load_gl_functions(resolve);
    return true;
  }();
  (void)loaded;
}

class OsMesaContext final : public GlContext {
 public:
  OsMesaContext(OSMesaContext ctx, int major, int minor)
      : ctx_(ctx), buffer_(static_cast<std::size_t>(kSize) * kSize * 4), major_(major), minor_(minor) {
    make_current();
  }
  ~OsMesaContext() override { OSMesaDestroyContext(ctx_); }
  OsMesaContext(const OsMesaContext&) = delete;
  OsMesaContext& operator=(const OsMesaContext&) = delete;

  void make_current() override {
    if (!OSMesaMakeCurrent(ctx_, buffer_.data(), GL_UNSIGNED_BYTE, kSize, kSize))
      throw RuntimeFailure("OSMesa: cannot make the OpenGL " + std::to_string(major_) + "." +
                           std::to_string(minor_) + " context current");
  }
  int width() const override { return kSize; }
  int height() const override { return kSize; }
  std::string description() const override {
    auto str = [](GLenum e) {
      const auto* s = reinterpret_cast<const char*>(glGetString(e));
      return std::string(s ? s : "?");
    };
    return str(GL_VERSION) + " / " + str(GL_RENDERER);
  }

 private:
  static constexpr int kSize = 16;  // the default framebuffer is unused: we draw into FBOs
  OSMesaContext ctx_;
  std::vector<unsigned char> buffer_;
  int major_, minor_;
};

OSMesaContext try_create(int major, int minor) {
  const std::array<int, 15> attribs = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 0,
                                       OSMESA_STENCIL_BITS, 0, OSMESA_ACCUM_BITS, 0,
                                       OSMESA_PROFILE, OSMESA_CORE_PROFILE,
                                       OSMESA_CONTEXT_MAJOR_VERSION, major,
                                       OSMESA_CONTEXT_MINOR_VERSION, minor, 0};
  return OSMesaCreateContextAttribs(attribs.data(), nullptr);
}

// Mesa allocates and frees two image-sized buffers in every frame it reads back (8.3 MB
// each at 1920x1080, seen with gdb). glibc hands freed memory at the top of the heap back
// to the kernel and the next frame faults every page in again (what that costs a 1080p
// frame: docs/rendering.md, "Speed"). Keeping up to 512 MB of freed memory, and serving
// blocks up to 32 MB from the heap, makes the buffers free to reuse.
void keep_freed_image_buffers() {
  static const bool done = [] {
    mallopt(M_MMAP_THRESHOLD, 32 << 20);
    mallopt(M_TRIM_THRESHOLD, 512 << 20);
    return true;
  }();
  (void)done;
}

}  // namespace

std::unique_ptr<GlContext> create_offscreen_context() {
  load_osmesa();
  keep_freed_image_buffers();
  for (auto [major, minor] : {std::pair{4, 5}, std::pair{3, 3}}) {
    if (OSMesaContext ctx = try_create(major, minor))
      return std::make_unique<OsMesaContext>(ctx, major, minor);
  }
  throw RuntimeFailure(
      "OSMesa refused an OpenGL 4.5 and a 3.3 core-profile context (is libosmesa6 Mesa's "
      "llvmpipe build installed?)");
}

}  // namespace mg::render
