#include "video/av_error.hpp"

#include <cstdlib>
#include <cstring>

#include "video/av_api.hpp"

namespace mg::video {
std::string av_error_text(int errnum) {
  load_av_functions();
  char buf[AV_ERROR_MAX_STRING_SIZE] = {0};
  av_strerror(errnum, buf, sizeof buf);
  return buf;
}

void set_libav_log_level() {
  load_av_functions();
  static const bool done = [] {
    int level = AV_LOG_WARNING;
    if (const char* v = std::getenv("MAGRAINS_AV_LOG")) {
      if (!std::strcmp(v, "info")) level = AV_LOG_INFO;
      if (!std::strcmp(v, "verbose")) level = AV_LOG_VERBOSE;
      if (!std::strcmp(v, "debug")) level = AV_LOG_DEBUG;
    }
    av_log_set_level(level);
    return true;
  }();
  (void)done;
}
}  // namespace mg::video
