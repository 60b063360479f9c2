#pragma once
// libav* helpers shared by the video layer: error codes as text, and log verbosity.
#include <string>

namespace mg::video {
std::string av_error_text(int errnum);
// Lowers libav*'s log level to warnings (x264's banner and statistics are info lines),
// unless MAGRAINS_AV_LOG=info|verbose|debug asks for more. Idempotent.
void set_libav_log_level();
}  // namespace mg::video
