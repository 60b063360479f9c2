#pragma once
// Reads a movie back through libavformat/libavcodec: what tests and `magrains` checks use
// to see what a player would see. Frames come back as RGBA (BT.601 limited range, the
// inverse of video/color_convert.hpp).

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace mg::video {

struct RgbaImage {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgba;  // width*height*4, rows top-down
};

struct VideoInfo {
  std::string container;    // libavformat's name, e.g. "mov,mp4,m4a,3gp,3g2,mj2"
  std::string codec;        // decoder's codec name, e.g. "h264"
  int width = 0, height = 0;
  int frame_count = 0;      // frames actually decoded
  double duration_s = 0;    // the video stream's duration (container duration when absent)
  double fps = 0;           // average frame rate declared by the stream
};

struct DecodedVideo {
  VideoInfo info;
  std::vector<RgbaImage> frames;  // those asked for, by increasing index; the -1 one last
};

// Decodes the whole file. `keep` selects which frames (by index) are converted and kept:
// all when empty, e.g. {0, -1} for the first and the last (-1 is the only negative index).
// Throws RuntimeFailure naming the path when it cannot be read or decoded.
DecodedVideo decode_mp4(const std::filesystem::path& path, std::vector<int> keep = {});

// Only the information (still decodes every frame to count them).
VideoInfo probe_mp4(const std::filesystem::path& path);

}  // namespace mg::video
