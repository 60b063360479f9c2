// The MP4 encoder, checked by decoding its files back with libavformat/libavcodec.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "core/error.hpp"
#include "video/mp4_decoder.hpp"
#include "video/mp4_encoder.hpp"
#include "video_test_support.hpp"

namespace fs = std::filesystem;
using namespace mg::video;
using namespace mg::video::testing;

namespace {
void encode_synthetic(const fs::path& out, int n, int w, int h, EncoderSettings s = {}) {
  Mp4Encoder enc(out, w, h, s);
  for (int i = 0; i < n; ++i) enc.add_frame(synthetic_frame(i, w, h).data());
  enc.finish();
}
}  // namespace

// 45 frames at 30 fps: H.264 in MP4, 45 frames, 160x120, duration 45/30 s within one
// frame (1/30 s), declared rate 30 fps.
TEST(VideoEncoder, H264InMp4WithExpectedFrameCountSizeAndDurationWithinOneFrame) {
  TempDir dir("video_enc_basic");
  const fs::path out = dir.path / "movie.mp4";
  EncoderSettings s;
  s.fps = 30;
  encode_synthetic(out, 45, 160, 120, s);
  const VideoInfo info = probe_mp4(out);
  EXPECT_NE(info.container.find("mp4"), std::string::npos) << info.container;
  EXPECT_EQ(info.codec, "h264");
  EXPECT_EQ(info.frame_count, 45);
  EXPECT_EQ(info.width, 160);
  EXPECT_EQ(info.height, 120);
  EXPECT_NEAR(info.duration_s, 45.0 / 30.0, 1.0 / 30.0);
  EXPECT_NEAR(info.fps, 30.0, 1e-6);
  // Only the finished file is left, no temporary.
  EXPECT_EQ(std::distance(fs::directory_iterator(dir.path), fs::directory_iterator()), 1);
}

// Faststart: the index box "moov" comes before the media box "mdat" in the file bytes.
TEST(VideoEncoder, MoovAtomPrecedesMdatForFaststart) {
  TempDir dir("video_enc_faststart");
  const fs::path out = dir.path / "fast.mp4";
  encode_synthetic(out, 10, 64, 48);
  const auto boxes = top_level_boxes(out);
  const auto moov = std::find(boxes.begin(), boxes.end(), "moov");
  const auto mdat = std::find(boxes.begin(), boxes.end(), "mdat");
  ASSERT_NE(moov, boxes.end());
  ASSERT_NE(mdat, boxes.end());
  EXPECT_LT(moov - boxes.begin(), mdat - boxes.begin());
  EXPECT_EQ(boxes.front(), "ftyp");
}

// Decoded first and last frames match the input at PSNR >= 35 dB (default crf 18, veryfast).
TEST(VideoEncoder, FirstAndLastDecodedFramesMatchInputAtLeast35dB) {
  TempDir dir("video_enc_psnr");
  const fs::path out = dir.path / "psnr.mp4";
  const int n = 30, w = 480, h = 270;
  encode_synthetic(out, n, w, h);
  const DecodedVideo v = decode_mp4(out, {0, -1});
  ASSERT_EQ(v.frames.size(), 2u);
  const double first = psnr_rgb(synthetic_frame(0, w, h), w, h, v.frames[0].rgba, v.frames[0].width);
  const double last = psnr_rgb(synthetic_frame(n - 1, w, h), w, h, v.frames[1].rgba, v.frames[1].width);
  EXPECT_GE(first, 35.0);
  EXPECT_GE(last, 35.0);
  // The last decoded frame is frame n-1, not an earlier one: it matches frame n-1 far
  // better than frame n-6 (the disks have moved several px in between).
  const double wrong = psnr_rgb(synthetic_frame(n - 6, w, h), w, h, v.frames[1].rgba, v.frames[1].width);
  EXPECT_GT(last, wrong + 3.0);
}

// Odd sizes are padded to even (321x241 -> 322x242) by repeating the last column and row:
// the 321x241 region matches the input at >= 35 dB, the added column repeats column 320.
// crf 14: at this small size 4:2:0 chroma on the disks' edges alone costs ~35 dB, so the
// compression must not add much for the check to be about the padding.
TEST(VideoEncoder, OddSizePaddedToEvenAndContentKeptAtLeast35dB) {
  TempDir dir("video_enc_odd");
  const fs::path out = dir.path / "odd.mp4";
  const int w = 321, h = 241;
  EncoderSettings s;
  s.crf = 14;
  Mp4Encoder enc(out, w, h, s);
  EXPECT_EQ(enc.encoded_width(), 322);
  EXPECT_EQ(enc.encoded_height(), 242);
  for (int i = 0; i < 5; ++i) enc.add_frame(synthetic_frame(i, w, h).data());
  enc.finish();
  const DecodedVideo v = decode_mp4(out, {0});
  EXPECT_EQ(v.info.width, 322);
  EXPECT_EQ(v.info.height, 242);
  EXPECT_EQ(v.info.frame_count, 5);
  ASSERT_EQ(v.frames.size(), 1u);
  EXPECT_GE(psnr_rgb(synthetic_frame(0, w, h), w, h, v.frames[0].rgba, 322), 35.0);
  // Column 321 (padding) vs column 320 (last real one) of the decoded frame, mean |diff| < 4.
  double diff = 0;
  for (int y = 0; y < h; ++y)
    for (int c = 0; c < 3; ++c)
      diff += std::abs(int(v.frames[0].rgba[(y * 322 + 321) * 4 + c]) - v.frames[0].rgba[(y * 322 + 320) * 4 + c]);
  EXPECT_LT(diff / (3.0 * h), 4.0);
}

// An unwritable path fails at once with one line naming it, and leaves no file.
TEST(VideoEncoder, UnwritablePathThrowsRuntimeFailureNamingItAndLeavesNoFile) {
  TempDir dir("video_enc_unwritable");
  const fs::path out = dir.path / "no_such_folder" / "movie.mp4";
  try {
    Mp4Encoder enc(out, 64, 48, EncoderSettings{});
    FAIL() << "expected RuntimeFailure";
  } catch (const mg::RuntimeFailure& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(out.string()), std::string::npos) << msg;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
  }
  EXPECT_TRUE(dir.empty());
  // A directory in the way of the target is refused the same way.
  EXPECT_THROW(Mp4Encoder(dir.path, 64, 48, EncoderSettings{}), mg::RuntimeFailure);
  EXPECT_TRUE(dir.empty());
}

// Zero frames: finish() refuses with InputError "no frames to encode" and writes nothing.
TEST(VideoEncoder, ZeroFramesIsAnInputErrorAndNoFile) {
  TempDir dir("video_enc_zero");
  const fs::path out = dir.path / "empty.mp4";
  Mp4Encoder enc(out, 64, 48, EncoderSettings{});
  try {
    enc.finish();
    FAIL() << "expected InputError";
  } catch (const mg::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no frames to encode"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(dir.empty());
}

// abort(), or destruction without finish(), removes everything: no file, no temporary.
TEST(VideoEncoder, AbortAndDestructionWithoutFinishLeaveNoFile) {
  TempDir dir("video_enc_abort");
  {
    Mp4Encoder enc(dir.path / "a.mp4", 64, 48, EncoderSettings{});
    for (int i = 0; i < 5; ++i) enc.add_frame(synthetic_frame(i, 64, 48).data());
    EXPECT_FALSE(dir.empty());  // the temporary exists while encoding
    enc.abort();
    EXPECT_TRUE(dir.empty());
  }
  {
    Mp4Encoder enc(dir.path / "b.mp4", 64, 48, EncoderSettings{});
    for (int i = 0; i < 5; ++i) enc.add_frame(synthetic_frame(i, 64, 48).data());
  }
  EXPECT_TRUE(dir.empty());
}

// Finishing after k of the planned frames (an interrupted run) gives a playable file with
// exactly k frames and duration k/fps within one frame.
TEST(VideoEncoder, FinishAfterKFramesIsPlayableWithKFrames) {
  TempDir dir("video_enc_partial");
  const fs::path out = dir.path / "partial.mp4";
  Mp4Encoder enc(out, 96, 64, EncoderSettings{});
  for (int i = 0; i < 7; ++i) enc.add_frame(synthetic_frame(i, 96, 64).data());
  enc.finish();
  const VideoInfo info = probe_mp4(out);
  EXPECT_EQ(info.frame_count, 7);
  EXPECT_NEAR(info.duration_s, 7.0 / 30.0, 1.0 / 30.0);
}

// A missing preferred encoder gives one warning line on stderr and a fallback that still
// writes a decodable MP4.
TEST(VideoEncoder, MissingEncoderWarnsAndFallsBack) {
  TempDir dir("video_enc_fallback");
  const fs::path out = dir.path / "fallback.mp4";
  EncoderSettings s;
  s.codec = "no_such_encoder";
  ::testing::internal::CaptureStderr();
  std::string codec;
  {
    Mp4Encoder enc(out, 64, 48, s);
    codec = enc.codec_name();
    EXPECT_TRUE(enc.used_fallback());
    for (int i = 0; i < 4; ++i) enc.add_frame(synthetic_frame(i, 64, 48).data());
    enc.finish();
  }
  const std::string err = ::testing::internal::GetCapturedStderr();
  EXPECT_NE(err.find("warning: video encoder no_such_encoder is not available"), std::string::npos) << err;
  EXPECT_NE(err.find(codec), std::string::npos) << err;
  EXPECT_EQ(probe_mp4(out).frame_count, 4);
}

// The last-resort fallback, MPEG-4 part 2 in MP4, writes a decodable file too (>= 30 dB:
// a constant quantiser of crf/4 = 5 is coarser than x264 at crf 20).
TEST(VideoEncoder, Mpeg4FallbackWritesDecodableMp4AtLeast30dB) {
  TempDir dir("video_enc_mpeg4");
  const fs::path out = dir.path / "mpeg4.mp4";
  EncoderSettings s;
  s.codec = "mpeg4";
  encode_synthetic(out, 6, 128, 96, s);
  const DecodedVideo v = decode_mp4(out, {0});
  EXPECT_EQ(v.info.codec, "mpeg4");
  EXPECT_EQ(v.info.frame_count, 6);
  ASSERT_EQ(v.frames.size(), 1u);
  EXPECT_GE(psnr_rgb(synthetic_frame(0, 128, 96), 128, 96, v.frames[0].rgba, 128), 30.0);
}

// Bad settings are input errors naming the value.
TEST(VideoEncoder, BadFpsCrfOrPresetAreInputErrors) {
  TempDir dir("video_enc_bad");
  EncoderSettings s;
  s.fps = 0;
  EXPECT_THROW(Mp4Encoder(dir.path / "x.mp4", 64, 48, s), mg::InputError);
  s = {};
  s.crf = 60;
  EXPECT_THROW(Mp4Encoder(dir.path / "x.mp4", 64, 48, s), mg::InputError);
  s = {};
  s.preset = "warpspeed";
  EXPECT_THROW(Mp4Encoder(dir.path / "x.mp4", 64, 48, s), mg::InputError);
  EXPECT_THROW(Mp4Encoder(dir.path / "x.mp4", 0, 48, EncoderSettings{}), mg::InputError);
  EXPECT_TRUE(dir.empty());
}
