#include "video/mp4_decoder.hpp"

#include <algorithm>
#include <memory>

#include "core/error.hpp"
#include "video/av_api.hpp"
#include "video/av_error.hpp"

namespace mg::video {

namespace {

struct Decoder {
  AVFormatContext* ic = nullptr;
  AVCodecContext* ctx = nullptr;
  AVFrame* frame = nullptr;
  AVFrame* last = nullptr;  // a reference to the latest decoded frame
  AVPacket* pkt = nullptr;
  SwsContext* sws = nullptr;
  ~Decoder() {
    sws_freeContext(sws);
    av_frame_free(&last);
    av_packet_free(&pkt);
    av_frame_free(&frame);
    avcodec_free_context(&ctx);
    avformat_close_input(&ic);
  }
};

// Chroma is upsampled bicubically at full horizontal resolution, as a good player does
// (bilinear loses ~3 dB on the colour edges of small grains).
RgbaImage to_rgba(Decoder& d, const AVFrame* f) {
  d.sws = sws_getCachedContext(d.sws, f->width, f->height, static_cast<AVPixelFormat>(f->format),
                               f->width, f->height, AV_PIX_FMT_RGBA,
                               SWS_BICUBIC | SWS_FULL_CHR_H_INT | SWS_ACCURATE_RND, nullptr,
                               nullptr, nullptr);
  if (!d.sws) throw RuntimeFailure("video: libswscale cannot convert the decoded frames to RGBA");
  RgbaImage img;
  img.width = f->width;
  img.height = f->height;
  img.rgba.resize(static_cast<std::size_t>(f->width) * f->height * 4);
  std::uint8_t* dst[1] = {img.rgba.data()};
  const int dst_stride[1] = {4 * f->width};
  sws_scale(d.sws, f->data, f->linesize, 0, f->height, dst, dst_stride);
  return img;
}

}  // namespace

DecodedVideo decode_mp4(const std::filesystem::path& path, std::vector<int> keep) {
  const std::string where = "cannot read movie " + path.string() + ": ";
  load_av_functions();
  set_libav_log_level();
  Decoder d;
  if (int r = avformat_open_input(&d.ic, path.c_str(), nullptr, nullptr); r < 0)
    throw RuntimeFailure(where + av_error_text(r));
  if (int r = avformat_find_stream_info(d.ic, nullptr); r < 0)
    throw RuntimeFailure(where + av_error_text(r));
  const AVCodec* codec = nullptr;
  const int si = av_find_best_stream(d.ic, AVMEDIA_TYPE_VIDEO, -1, -1, &codec, 0);
  if (si < 0 || !codec) throw RuntimeFailure(where + "no decodable video stream");
  AVStream* st = d.ic->streams[si];
  d.ctx = avcodec_alloc_context3(codec);
  d.frame = av_frame_alloc();
  d.last = av_frame_alloc();
  d.pkt = av_packet_alloc();
  if (!d.ctx || !d.frame || !d.last || !d.pkt) throw RuntimeFailure(where + "out of memory");
  avcodec_parameters_to_context(d.ctx, st->codecpar);
  if (int r = avcodec_open2(d.ctx, codec, nullptr); r < 0) throw RuntimeFailure(where + av_error_text(r));

  DecodedVideo out;
  VideoInfo& info = out.info;
  info.container = d.ic->iformat->name;
  info.codec = avcodec_get_name(st->codecpar->codec_id);
  info.width = st->codecpar->width;
  info.height = st->codecpar->height;
  if (st->avg_frame_rate.den) info.fps = av_q2d(st->avg_frame_rate);
  if (st->duration != AV_NOPTS_VALUE && st->duration > 0)
    info.duration_s = st->duration * av_q2d(st->time_base);
  else if (d.ic->duration != AV_NOPTS_VALUE)
    info.duration_s = static_cast<double>(d.ic->duration) / AV_TIME_BASE;

  // Frames are numbered in output (display) order; -1 is resolved at the end.
  const bool keep_all = keep.empty();
  const bool any_negative = std::any_of(keep.begin(), keep.end(), [](int k) { return k < 0; });
  std::vector<std::pair<int, RgbaImage>> kept;
  auto drain = [&]() {
    for (;;) {
      const int r = avcodec_receive_frame(d.ctx, d.frame);
      if (r == AVERROR(EAGAIN) || r == AVERROR_EOF) return;
      if (r < 0) throw RuntimeFailure(where + av_error_text(r));
      const int index = info.frame_count++;
      const bool wanted = keep_all || std::find(keep.begin(), keep.end(), index) != keep.end();
      if (wanted) kept.emplace_back(index, to_rgba(d, d.frame));
      if (any_negative) {
        av_frame_unref(d.last);
        av_frame_move_ref(d.last, d.frame);
      } else {
        av_frame_unref(d.frame);
      }
    }
  };
  for (;;) {
    int r = av_read_frame(d.ic, d.pkt);
    if (r == AVERROR_EOF) break;
    if (r < 0) throw RuntimeFailure(where + av_error_text(r));
    if (d.pkt->stream_index == si) {
      r = avcodec_send_packet(d.ctx, d.pkt);
      av_packet_unref(d.pkt);
      if (r < 0 && r != AVERROR(EAGAIN)) throw RuntimeFailure(where + av_error_text(r));
      drain();
    } else {
      av_packet_unref(d.pkt);
    }
  }
  avcodec_send_packet(d.ctx, nullptr);
  drain();

  for (int k : keep)
    if (k < 0 && k != -1) throw InputError("decode_mp4: only -1 is supported as a negative index");
  for (auto& [index, img] : kept) out.frames.push_back(std::move(img));
  if (any_negative && info.frame_count > 0) out.frames.push_back(to_rgba(d, d.last));
  return out;
}

VideoInfo probe_mp4(const std::filesystem::path& path) {
  return decode_mp4(path, {-1}).info;  // keeps one frame at most
}

}  // namespace mg::video
