#include "video/av_error.hpp"

extern "C" {
#include <libavutil/error.h>
#include <libavutil/log.h>
}

#include <cstdlib>
#include <cstring>

namespace mg::video {
std::string av_error_text(int errnum) {
  char buf[AV_ERROR_MAX_STRING_SIZE] = {0};
  av_strerror(errnum, buf, sizeof buf);
  return buf;
}

void set_libav_log_level() {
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
