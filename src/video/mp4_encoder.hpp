#pragma once
// H.264 in MP4 through libavcodec/libavformat (docs/video.md).
//
// - Encoder: libx264 (yuv420p, constant rate factor `crf`, x264 `preset`). When libx264 is
//   missing, one warning line goes to stderr and libopenh264, then MPEG-4 part 2 ("mpeg4",
//   always built into libavcodec) is used instead, still in MP4.
// - Sizes: odd widths/heights are padded to even by repeating the last column/row
//   (video/color_convert.hpp); encoded_width()/encoded_height() give the stored size.
// - Timestamps: frame i has pts i in the codec time base 1/fps, rescaled to the stream's
//   time base; every packet lasts one frame, so the duration is frames/fps.
// - The index (moov atom) is written before the media data (movflags=+faststart), so the
//   file starts playing before it is fully downloaded.
// - Atomic: the file is written under a mg::TemporaryFile beside `path` (an unpredictable
//   name, created exclusively: a planted symlink is never written through) and renamed to `path`
//   by a successful finish(). abort(), an exception or destruction without finish()
//   removes it: a failed run leaves no corrupt file.
// - Zero frames: finish() throws InputError "...: no frames to encode" and writes nothing.

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>

#include "core/atomic_file.hpp"
#include "video/color_convert.hpp"

namespace mg::video {

struct EncoderSettings {
  int fps = 30;                    // frames per second of the movie
  int crf = 18;                    // x264 constant rate factor: 0 lossless .. 51 worst; 18 ~ transparent
  std::string preset = "veryfast"; // x264 speed/size trade-off: ultrafast .. veryslow
  int threads = 1;                 // encoder threads; 0 lets libx264 choose (1.5 x cores)
  std::string codec = "libx264";   // preferred encoder; the fallbacks above when unavailable
};

class Mp4Encoder {
 public:
  // Opens the encoder and the (temporary) output file. Throws RuntimeFailure naming `path`
  // when it cannot be written, InputError for a bad size, fps or crf.
  Mp4Encoder(const std::filesystem::path& path, int width, int height, int fps, int crf,
             const std::string& preset, int threads = 1);
  Mp4Encoder(const std::filesystem::path& path, int width, int height,
             const EncoderSettings& settings);
  ~Mp4Encoder();  // abort() unless finish() succeeded; never throws
  Mp4Encoder(const Mp4Encoder&) = delete;
  Mp4Encoder& operator=(const Mp4Encoder&) = delete;

  // Converts and encodes one frame: width*height*4 bytes of RGBA, rows top-down.
  void add_frame(const std::uint8_t* rgba);
  // Encodes one already converted frame (of encoded_width() x encoded_height()).
  void add_frame(const Yuv420Image& yuv);
  // Flushes the encoder, writes the index and renames the file into place.
  void finish();
  // Stops and removes the temporary file. Safe to call twice, or after finish() (no-op).
  void abort() noexcept;

  int frames() const { return frames_; }          // frames sent so far
  int width() const { return width_; }             // source size
  int height() const { return height_; }
  int encoded_width() const { return even_up(width_); }
  int encoded_height() const { return even_up(height_); }
  const std::string& codec_name() const { return codec_name_; }  // e.g. "libx264"
  bool used_fallback() const { return used_fallback_; }
  const std::filesystem::path& path() const { return path_; }

 private:
  struct Impl;
  void encode(bool flush);
  std::filesystem::path path_;
  std::unique_ptr<TemporaryFile> tmp_;  // before impl_: removed after libavformat closed it
  int width_, height_;
  EncoderSettings settings_;
  int frames_ = 0;
  std::string codec_name_;
  bool used_fallback_ = false;
  bool finished_ = false, aborted_ = false;
  RgbaToYuv420 converter_;
  Yuv420Image scratch_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace mg::video
