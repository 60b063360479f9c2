#include "video/av_api.hpp"

#include "core/shared_library.hpp"

namespace mg::video {

#define MG_AV_DEFINE_POINTER(library, name) decltype(&::name) name = nullptr;
MG_AV_FUNCTIONS(MG_AV_DEFINE_POINTER)
#undef MG_AV_DEFINE_POINTER

namespace {

struct Library {
  const char* soname;
  const char* package;  // Debian's: the library's name and major version, libavcodec59
};
// From the headers' major versions, so that they follow an FFmpeg upgrade (Debian 12:
// libavcodec.so.59, libavformat.so.59, libavutil.so.57, libswscale.so.6).
#define MG_AV_LIBRARY(library, MAJOR) \
  constexpr Library library{"lib" #library ".so." AV_STRINGIFY(MAJOR), "lib" #library AV_STRINGIFY(MAJOR)};
MG_AV_LIBRARY(avutil, LIBAVUTIL_VERSION_MAJOR)
MG_AV_LIBRARY(swscale, LIBSWSCALE_VERSION_MAJOR)
MG_AV_LIBRARY(avcodec, LIBAVCODEC_VERSION_MAJOR)
MG_AV_LIBRARY(avformat, LIBAVFORMAT_VERSION_MAJOR)
#undef MG_AV_LIBRARY

}  // namespace

void load_av_functions() {
  static const bool loaded = [] {
    // Opened in dependency order, each library before those that need it.
    void* const avutil_handle = open_shared_library(avutil.soname, avutil.package);
    void* const swscale_handle = open_shared_library(swscale.soname, swscale.package);
    void* const avcodec_handle = open_shared_library(avcodec.soname, avcodec.package);
    void* const avformat_handle = open_shared_library(avformat.soname, avformat.package);
#define MG_AV_LOAD(library, name)                                                         \
  name = reinterpret_cast<decltype(&::name)>(                                             \
      shared_library_symbol(library##_handle, #name, library.soname, library.package));
    MG_AV_FUNCTIONS(MG_AV_LOAD)
#undef MG_AV_LOAD
    return true;
  }();
  (void)loaded;
}

}  // namespace mg::video
