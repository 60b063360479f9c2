#pragma once
// Rendering and encoding on two cores: the producer (the simulation + rendering thread)
// pushes RGBA frames into a bounded queue; one consumer thread encodes them
// (docs/video.md "Pipeline").
//
// Where the RGBA -> YUV conversion runs is a choice (ConvertOn): on the consumer it keeps
// the producer free; on the producer it takes ~2-4 ms per 1080p frame off the encoder
// thread, which is the bottleneck with one x264 thread. The benchmark measures both.
//
// Interrupts: the caller polls mg::interrupt_requested() (core/interrupt.hpp) between frames and calls
// finish(); the file then holds every frame pushed so far and is playable.
// Errors on the consumer thread are rethrown by the next push() or by finish().

#include <cstdint>
#include <exception>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include "core/bounded_queue.hpp"
#include "video/color_convert.hpp"
#include "video/mp4_encoder.hpp"

namespace mg::video {

enum class ConvertOn { Producer, Consumer };

struct PipelineStats {
  int frames = 0;              // frames encoded
  double convert_s = 0;        // thread time spent in RGBA -> YUV conversion (either side)
  double encode_s = 0;         // consumer time in the encoder (x264 + muxing)
  double producer_wait_s = 0;  // producer blocked on a full queue (encoder is the bottleneck)
  double consumer_wait_s = 0;  // consumer idle on an empty queue (producer is the bottleneck)
  double consumer_cpu_s = 0;   // CPU time of the consumer thread (set when it ends)
};

class FramePipeline {
 public:
  // `capacity` frames may wait in the queue (>= 1); each 1080p frame is 8 MB of RGBA or
  // 3 MB of YUV.
  FramePipeline(std::unique_ptr<Mp4Encoder> encoder, ConvertOn convert_on = ConvertOn::Producer,
                int capacity = 3);
  ~FramePipeline();  // abort() unless finish() succeeded
  FramePipeline(const FramePipeline&) = delete;
  FramePipeline& operator=(const FramePipeline&) = delete;

  // Queues one frame (width*height*4 bytes, top-down), blocking while the queue is full.
  void push(std::vector<std::uint8_t> rgba);
  // The same from a buffer the caller keeps (e.g. a reused render target): converted at
  // once with ConvertOn::Producer, copied with ConvertOn::Consumer.
  void push(const std::uint8_t* rgba);
  // Encodes what is queued, then finishes the file (Mp4Encoder::finish()).
  void finish();
  // Drops the queue, stops the consumer and removes the temporary file. Never throws.
  void abort() noexcept;

  int frames_pushed() const { return pushed_; }
  PipelineStats stats() const;
  const Mp4Encoder& encoder() const { return *encoder_; }

 private:
  struct Item {
    std::vector<std::uint8_t> rgba;  // ConvertOn::Consumer
    Yuv420Image yuv;                 // ConvertOn::Producer
  };
  void enqueue(Item item);
  void consume();
  void join_consumer() noexcept;
  void rethrow_consumer_error();

  std::unique_ptr<Mp4Encoder> encoder_;
  ConvertOn convert_on_;
  std::size_t capacity_;
  RgbaToYuv420 producer_converter_, consumer_converter_;
  Yuv420Image consumer_yuv_;

  BoundedQueue<Item> queue_;  // closed by finish(), aborted by abort() or a consumer error
  bool done_ = false;
  mutable std::mutex mutex_;  // guards the three that follow
  std::vector<Yuv420Image> spare_yuv_;  // recycled planes, no allocation per frame
  std::exception_ptr error_;
  PipelineStats stats_;  // but for the wait times, which queue_ sums
  int pushed_ = 0;
  std::thread consumer_;
};

}  // namespace mg::video
