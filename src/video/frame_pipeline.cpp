#include "video/frame_pipeline.hpp"

#include <string>

#include "core/clock.hpp"
#include "core/error.hpp"

namespace mg::video {

FramePipeline::FramePipeline(std::unique_ptr<Mp4Encoder> encoder, ConvertOn convert_on,
                             int capacity)
    : encoder_(std::move(encoder)),
      convert_on_(convert_on),
      capacity_(capacity < 1 ? 1 : static_cast<std::size_t>(capacity)),
      producer_converter_(encoder_->width(), encoder_->height()),
      consumer_converter_(encoder_->width(), encoder_->height()),
      queue_(capacity_) {
  consumer_ = std::thread([this] { consume(); });
}

FramePipeline::~FramePipeline() {
  if (!done_) abort();
}

void FramePipeline::rethrow_consumer_error() {
  std::lock_guard lock(mutex_);
  if (error_) std::rethrow_exception(error_);
}

void FramePipeline::push(std::vector<std::uint8_t> rgba) {
  const std::size_t expected = static_cast<std::size_t>(encoder_->width()) * encoder_->height() * 4;
  if (rgba.size() != expected)
    throw InputError("movie " + encoder_->path().string() + ": frame of " +
                     std::to_string(rgba.size()) + " bytes, expected " + std::to_string(expected));
  if (convert_on_ == ConvertOn::Producer) return push(rgba.data());
  rethrow_consumer_error();
  Item item;
  item.rgba = std::move(rgba);
  enqueue(std::move(item));
}

void FramePipeline::push(const std::uint8_t* rgba) {
  rethrow_consumer_error();
  Item item;
  if (convert_on_ == ConvertOn::Consumer) {
    item.rgba.assign(rgba, rgba + static_cast<std::size_t>(encoder_->width()) * encoder_->height() * 4);
    return enqueue(std::move(item));
  }
  {
    std::lock_guard lock(mutex_);
    if (!spare_yuv_.empty()) {
      item.yuv = std::move(spare_yuv_.back());
      spare_yuv_.pop_back();
    }
  }
  const auto t0 = WallClock::now();
  producer_converter_.convert(rgba, item.yuv);
  const double dt = seconds_since(t0);
  {
    std::lock_guard lock(mutex_);
    stats_.convert_s += dt;
  }
  enqueue(std::move(item));
}

void FramePipeline::enqueue(Item item) {
  if (!queue_.push(std::move(item))) {  // blocks while the queue is full
    rethrow_consumer_error();
    throw RuntimeFailure("movie " + encoder_->path().string() + ": pipeline closed");
  }
  ++pushed_;
}

void FramePipeline::consume() {
  struct CpuOnExit {  // records the thread's CPU time however the loop ends
    FramePipeline* p;
    ~CpuOnExit() {
      std::lock_guard lock(p->mutex_);
      p->stats_.consumer_cpu_s = thread_cpu_s();
    }
  } cpu_on_exit{this};
  // Ends when aborted, or when closed with nothing left.
  while (std::optional<Item> next = queue_.pop()) {
    Item& item = *next;
    try {
      double convert_s = 0;
      if (convert_on_ == ConvertOn::Consumer) {
        const auto t0 = WallClock::now();
        consumer_converter_.convert(item.rgba.data(), consumer_yuv_);
        convert_s = seconds_since(t0);
      }
      const auto t1 = WallClock::now();
      encoder_->add_frame(convert_on_ == ConvertOn::Consumer ? consumer_yuv_ : item.yuv);
      const double encode_s = seconds_since(t1);
      std::lock_guard lock(mutex_);
      stats_.convert_s += convert_s;
      stats_.encode_s += encode_s;
      ++stats_.frames;
      if (convert_on_ == ConvertOn::Producer && spare_yuv_.size() < capacity_ + 1)
        spare_yuv_.push_back(std::move(item.yuv));
    } catch (...) {
      {
        std::lock_guard lock(mutex_);
        error_ = std::current_exception();
      }
      queue_.abort();  // a producer blocked on a full queue wakes and rethrows the error
      return;
    }
  }
}

void FramePipeline::join_consumer() noexcept {
  if (consumer_.joinable()) consumer_.join();
}

void FramePipeline::finish() {
  if (done_) return;
  queue_.close();
  join_consumer();
  try {
    rethrow_consumer_error();
    const auto t0 = WallClock::now();
    encoder_->finish();  // flushes the encoder's delayed frames
    std::lock_guard lock(mutex_);
    stats_.encode_s += seconds_since(t0);
  } catch (...) {
    encoder_->abort();
    done_ = true;
    throw;
  }
  done_ = true;
}

void FramePipeline::abort() noexcept {
  queue_.abort();
  join_consumer();
  encoder_->abort();
  done_ = true;
}

PipelineStats FramePipeline::stats() const {
  PipelineStats s;
  {
    std::lock_guard lock(mutex_);
    s = stats_;
  }
  s.producer_wait_s = queue_.push_wait_s();
  s.consumer_wait_s = queue_.pop_wait_s();
  return s;
}

}  // namespace mg::video
