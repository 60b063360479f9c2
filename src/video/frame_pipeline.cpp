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
      consumer_converter_(encoder_->width(), encoder_->height()) {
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
  {
    std::unique_lock lock(mutex_);
    const auto t0 = WallClock::now();
    not_full_.wait(lock, [&] { return queue_.size() < capacity_ || error_ || stop_now_; });
    stats_.producer_wait_s += seconds_since(t0);
    if (error_) std::rethrow_exception(error_);
    if (stop_now_ || closing_) throw RuntimeFailure("movie " + encoder_->path().string() + ": pipeline closed");
    queue_.push_back(std::move(item));
    ++pushed_;
  }
  not_empty_.notify_one();
}

void FramePipeline::consume() {
  struct CpuOnExit {  // records the thread's CPU time however the loop ends
    FramePipeline* p;
    ~CpuOnExit() {
      std::lock_guard lock(p->mutex_);
      p->stats_.consumer_cpu_s = thread_cpu_s();
    }
  } cpu_on_exit{this};
  for (;;) {
    Item item;
    {
      std::unique_lock lock(mutex_);
      const auto t0 = WallClock::now();
      not_empty_.wait(lock, [&] { return !queue_.empty() || closing_ || stop_now_; });
      stats_.consumer_wait_s += seconds_since(t0);
      if (stop_now_ || queue_.empty()) return;  // aborted, or closing with nothing left
      item = std::move(queue_.front());
      queue_.pop_front();
    }
    not_full_.notify_one();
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
      not_full_.notify_all();
      return;
    }
  }
}

void FramePipeline::stop_consumer() noexcept {
  not_empty_.notify_all();
  not_full_.notify_all();
  if (consumer_.joinable()) consumer_.join();
}

void FramePipeline::finish() {
  if (done_) return;
  {
    std::lock_guard lock(mutex_);
    closing_ = true;
  }
  stop_consumer();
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
  {
    std::lock_guard lock(mutex_);
    stop_now_ = true;
    queue_.clear();
  }
  stop_consumer();
  encoder_->abort();
  done_ = true;
}

PipelineStats FramePipeline::stats() const {
  std::lock_guard lock(mutex_);
  return stats_;
}

}  // namespace mg::video
