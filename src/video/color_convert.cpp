#include "video/color_convert.hpp"

#include <cstring>
#include <string>

#include "core/error.hpp"
#include "video/av_api.hpp"

namespace mg::video {

struct RgbaToYuv420::Impl {
  SwsContext* sws = nullptr;
};

RgbaToYuv420::RgbaToYuv420(int width, int height)
    : width_(width), height_(height), impl_(std::make_unique<Impl>()) {
  if (width < 1 || height < 1)
    throw InputError("video: image size " + std::to_string(width) + "x" + std::to_string(height) +
                     " must be at least 1x1");
  load_av_functions();
  // Same size in and out: only the chroma is resampled (2x2 -> 1). Full-resolution chroma
  // input with a bicubic filter and accurate rounding keeps the colour edges of grains
  // sharpest for the least time (docs/video.md "Colour conversion": +0.3 dB over bilinear
  // and about twice as fast at 1080p).
  impl_->sws = sws_getContext(width, height, AV_PIX_FMT_RGBA, width, height, AV_PIX_FMT_YUV420P,
                              SWS_BICUBIC | SWS_FULL_CHR_H_INP | SWS_ACCURATE_RND, nullptr,
                              nullptr, nullptr);
  if (!impl_->sws) throw RuntimeFailure("video: libswscale cannot convert RGBA to YUV420P");
}

RgbaToYuv420::~RgbaToYuv420() { sws_freeContext(impl_->sws); }

void RgbaToYuv420::convert(const std::uint8_t* rgba, Yuv420Image& out) {
  const int w = out_width(), h = out_height();
  if (out.width != w || out.height != h) {
    out.width = w;
    out.height = h;
    out.y.assign(static_cast<std::size_t>(w) * h, 0);
    out.u.assign(static_cast<std::size_t>(w / 2) * (h / 2), 128);
    out.v.assign(static_cast<std::size_t>(w / 2) * (h / 2), 128);
  }
  const std::uint8_t* src[1] = {rgba};
  const int src_stride[1] = {4 * width_};
  std::uint8_t* dst[3] = {out.y.data(), out.u.data(), out.v.data()};
  const int dst_stride[3] = {w, w / 2, w / 2};
  // For odd sizes swscale writes ceil(w/2) x ceil(h/2) chroma samples: the padded planes
  // are complete; only the luma's extra column/row is filled below.
  sws_scale(impl_->sws, src, src_stride, 0, height_, dst, dst_stride);
  if (w != width_)
    for (int r = 0; r < height_; ++r) out.y[r * w + width_] = out.y[r * w + width_ - 1];
  if (h != height_)
    std::memcpy(&out.y[static_cast<std::size_t>(height_) * w],
                &out.y[static_cast<std::size_t>(height_ - 1) * w], w);
}

}  // namespace mg::video
