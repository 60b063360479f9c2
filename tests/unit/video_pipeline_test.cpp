// The two-thread frame pipeline: every pushed frame reaches the file, in order.
#include <gtest/gtest.h>

#include <atomic>

#include "core/error.hpp"
#include "video/frame_pipeline.hpp"
#include "video/mp4_decoder.hpp"
#include "video_test_support.hpp"

namespace fs = std::filesystem;
using namespace mg::video;
using namespace mg::video::testing;

// With conversion on either thread, 24 pushed frames give 24 decoded frames whose first
// and last match the inputs at >= 35 dB (order kept through the queue).
TEST(VideoPipeline, AllFramesArriveInOrderAtLeast35dBForBothConversionSides) {
  for (ConvertOn side : {ConvertOn::Producer, ConvertOn::Consumer}) {
    TempDir dir("video_pipe");
    const fs::path out = dir.path / "pipe.mp4";
    const int n = 24, w = 320, h = 240;
    FramePipeline pipe(std::make_unique<Mp4Encoder>(out, w, h, EncoderSettings{}), side, 2);
    for (int i = 0; i < n; ++i) pipe.push(synthetic_frame(i, w, h));
    pipe.finish();
    EXPECT_EQ(pipe.stats().frames, n);
    const DecodedVideo v = decode_mp4(out, {0, -1});
    EXPECT_EQ(v.info.frame_count, n);
    ASSERT_EQ(v.frames.size(), 2u);
    EXPECT_GE(psnr_rgb(synthetic_frame(0, w, h), w, h, v.frames[0].rgba, w), 35.0);
    EXPECT_GE(psnr_rgb(synthetic_frame(n - 1, w, h), w, h, v.frames[1].rgba, w), 35.0);
  }
}

// Ctrl-C: the movie loop polls an atomic flag (core/interrupt.hpp sets it from SIGINT;
// a local one here, so the process-wide flag stays clear), stops after frame k = 7 and
// finishes: the file is playable with exactly 7 frames.
TEST(VideoPipeline, InterruptFlagStopsLoopAndFileHasFramesSoFar) {
  TempDir dir("video_pipe_int");
  const fs::path out = dir.path / "interrupted.mp4";
  std::atomic<bool> interrupted{false};
  FramePipeline pipe(std::make_unique<Mp4Encoder>(out, 64, 48, EncoderSettings{}));
  for (int i = 0; i < 100 && !interrupted.load(); ++i) {
    pipe.push(synthetic_frame(i, 64, 48));
    if (i == 6) interrupted = true;  // as the signal handler would
  }
  pipe.finish();
  EXPECT_EQ(pipe.frames_pushed(), 7);
  EXPECT_EQ(probe_mp4(out).frame_count, 7);
}

// Abort, or destruction without finish, leaves no file; a wrong-sized frame is refused.
TEST(VideoPipeline, AbortLeavesNoFileAndWrongFrameSizeIsRefused) {
  TempDir dir("video_pipe_abort");
  {
    FramePipeline pipe(std::make_unique<Mp4Encoder>(dir.path / "a.mp4", 64, 48, EncoderSettings{}));
    for (int i = 0; i < 5; ++i) pipe.push(synthetic_frame(i, 64, 48));
    EXPECT_THROW(pipe.push(std::vector<std::uint8_t>(10)), mg::InputError);
    pipe.abort();
  }
  EXPECT_TRUE(dir.empty());
  {
    FramePipeline pipe(std::make_unique<Mp4Encoder>(dir.path / "b.mp4", 64, 48, EncoderSettings{}));
    for (int i = 0; i < 5; ++i) pipe.push(synthetic_frame(i, 64, 48));
  }
  EXPECT_TRUE(dir.empty());
}

// Zero frames through the pipeline: the same InputError as the encoder, and no file.
TEST(VideoPipeline, ZeroFramesIsAnInputErrorAndNoFile) {
  TempDir dir("video_pipe_zero");
  FramePipeline pipe(std::make_unique<Mp4Encoder>(dir.path / "z.mp4", 64, 48, EncoderSettings{}));
  EXPECT_THROW(pipe.finish(), mg::InputError);
  EXPECT_TRUE(dir.empty());
}
