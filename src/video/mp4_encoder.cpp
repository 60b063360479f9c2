#include "video/mp4_encoder.hpp"

#include <algorithm>
#include <array>
#include <cstdio>
#include <system_error>

#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "video/av_api.hpp"
#include "video/av_error.hpp"

namespace mg::video {
namespace fs = std::filesystem;

namespace {

constexpr std::array<const char*, 10> kX264Presets = {
    "ultrafast", "superfast", "veryfast", "faster", "fast",
    "medium",    "slow",      "slower",   "veryslow", "placebo"};

// The preferred encoder, else the first available fallback (warning on stderr).
const AVCodec* choose_encoder(const std::string& preferred, bool& fallback) {
  fallback = false;
  if (const AVCodec* c = avcodec_find_encoder_by_name(preferred.c_str())) return c;
  for (const char* name : {"libx264", "libopenh264", "mpeg4"}) {
    if (preferred == name) continue;
    if (const AVCodec* c = avcodec_find_encoder_by_name(name)) {
      fallback = true;
      std::fprintf(stderr,
                   "magrains: warning: video encoder %s is not available in this libavcodec; "
                   "using %s instead (larger files or lower quality)\n",
                   preferred.c_str(), name);
      return c;
    }
  }
  throw RuntimeFailure("video: no usable encoder (tried " + preferred +
                       ", libx264, libopenh264, mpeg4) in this libavcodec");
}

}  // namespace

struct Mp4Encoder::Impl {
  AVFormatContext* oc = nullptr;
  AVCodecContext* ctx = nullptr;
  AVStream* st = nullptr;
  AVFrame* frame = nullptr;
  AVPacket* pkt = nullptr;
  bool header_written = false;
  ~Impl() {
    av_packet_free(&pkt);
    av_frame_free(&frame);
    avcodec_free_context(&ctx);
    if (oc) {
      if (oc->pb) avio_closep(&oc->pb);
      avformat_free_context(oc);
    }
  }
};

Mp4Encoder::Mp4Encoder(const fs::path& path, int width, int height, int fps, int crf,
                       const std::string& preset, int threads)
    : Mp4Encoder(path, width, height, EncoderSettings{fps, crf, preset, threads, "libx264"}) {}

Mp4Encoder::Mp4Encoder(const fs::path& path, int width, int height,
                       const EncoderSettings& settings)
    : path_(path),
      width_(width),
      height_(height),
      settings_(settings),
      converter_(width, height),
      impl_(std::make_unique<Impl>()) {
  const std::string where = "movie " + path.string();
  load_av_functions();
  set_libav_log_level();
  if (settings.fps < 1 || settings.fps > 1000)
    throw InputError(where + ": fps " + std::to_string(settings.fps) + " must be in 1..1000");
  if (settings.crf < 0 || settings.crf > 51)
    throw InputError(where + ": crf " + std::to_string(settings.crf) + " must be in 0..51");
  if (settings.threads < 0)
    throw InputError(where + ": threads must be >= 0 (0 = automatic)");
  if (std::error_code ec; fs::is_directory(path, ec))
    throw RuntimeFailure("cannot write " + path.string() + ": it is a directory");

  const AVCodec* codec = choose_encoder(settings.codec, used_fallback_);
  codec_name_ = codec->name;
  const bool x264 = codec_name_ == "libx264";
  if (x264 && std::find(kX264Presets.begin(), kX264Presets.end(), settings.preset) == kX264Presets.end())
    throw InputError(where + ": unknown x264 preset '" + settings.preset +
                     "' (ultrafast, superfast, veryfast, faster, fast, medium, slow, ...)");

  Impl& m = *impl_;
  tmp_ = std::make_unique<TemporaryFile>(path);
  tmp_->close();  // libavformat opens it by name (and again for the faststart pass)
  if (avformat_alloc_output_context2(&m.oc, nullptr, "mp4", tmp_->path().c_str()) < 0 || !m.oc)
    throw RuntimeFailure("video: libavformat has no MP4 muxer");
  m.ctx = avcodec_alloc_context3(codec);
  m.frame = av_frame_alloc();
  m.pkt = av_packet_alloc();
  if (!m.ctx || !m.frame || !m.pkt) throw RuntimeFailure("video: out of memory");

  AVCodecContext* c = m.ctx;
  c->width = encoded_width();
  c->height = encoded_height();
  c->pix_fmt = AV_PIX_FMT_YUV420P;
  c->time_base = AVRational{1, settings.fps};
  c->framerate = AVRational{settings.fps, 1};
  c->gop_size = 2 * settings.fps;  // a keyframe every 2 s: seeking stays quick
  c->thread_count = settings.threads;
  c->colorspace = AVCOL_SPC_SMPTE170M;  // BT.601 matrix, as converted by color_convert
  c->color_range = AVCOL_RANGE_MPEG;
  c->color_primaries = AVCOL_PRI_BT709;  // rendered colours are sRGB (BT.709 primaries)
  c->color_trc = AVCOL_TRC_IEC61966_2_1;
  if (m.oc->oformat->flags & AVFMT_GLOBALHEADER) c->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
  if (x264) {
    av_opt_set(c->priv_data, "preset", settings.preset.c_str(), 0);
    av_opt_set_double(c->priv_data, "crf", settings.crf, 0);
  } else if (codec_name_ == "mpeg4") {
    c->flags |= AV_CODEC_FLAG_QSCALE;  // constant quantiser, the nearest thing to a CRF
    c->global_quality = FF_QP2LAMBDA * std::clamp(settings.crf / 4, 2, 31);
  } else {
    c->bit_rate = static_cast<std::int64_t>(0.15 * c->width * c->height * settings.fps);
  }
  if (int r = avcodec_open2(c, codec, nullptr); r < 0)
    throw RuntimeFailure("video: cannot open encoder " + codec_name_ + ": " + av_error_text(r));

  m.st = avformat_new_stream(m.oc, nullptr);
  if (!m.st) throw RuntimeFailure("video: out of memory");
  m.st->time_base = c->time_base;  // a hint; the muxer may choose a finer one
  m.st->avg_frame_rate = c->framerate;
  if (int r = avcodec_parameters_from_context(m.st->codecpar, c); r < 0)
    throw RuntimeFailure("video: " + av_error_text(r));

  if (int r = avio_open(&m.oc->pb, tmp_->path().c_str(), AVIO_FLAG_WRITE); r < 0)
    throw RuntimeFailure("cannot write " + path.string() + ": " + av_error_text(r));
  AVDictionary* opts = nullptr;
  av_dict_set(&opts, "movflags", "+faststart", 0);
  const int r = avformat_write_header(m.oc, &opts);
  av_dict_free(&opts);
  if (r < 0) {
    abort();
    throw RuntimeFailure("cannot write " + path.string() + ": " + av_error_text(r));
  }
  m.header_written = true;

  m.frame->format = c->pix_fmt;
  m.frame->width = c->width;
  m.frame->height = c->height;
}

Mp4Encoder::~Mp4Encoder() { abort(); }

void Mp4Encoder::add_frame(const std::uint8_t* rgba) {
  converter_.convert(rgba, scratch_);
  add_frame(scratch_);
}

void Mp4Encoder::add_frame(const Yuv420Image& yuv) {
  if (finished_ || aborted_) throw RuntimeFailure("movie " + path_.string() + ": encoder already closed");
  if (yuv.width != encoded_width() || yuv.height != encoded_height())
    throw InputError("movie " + path_.string() + ": frame of " + std::to_string(yuv.width) + "x" +
                     std::to_string(yuv.height) + " given to a " + std::to_string(encoded_width()) +
                     "x" + std::to_string(encoded_height()) + " encoder");
  AVFrame* f = impl_->frame;
  // Not reference counted: avcodec_send_frame copies the planes, `yuv` may be reused.
  f->data[0] = const_cast<std::uint8_t*>(yuv.y.data());
  f->data[1] = const_cast<std::uint8_t*>(yuv.u.data());
  f->data[2] = const_cast<std::uint8_t*>(yuv.v.data());
  f->linesize[0] = yuv.width;
  f->linesize[1] = f->linesize[2] = yuv.width / 2;
  f->pts = frames_;
  const int r = avcodec_send_frame(impl_->ctx, f);
  if (r < 0) throw RuntimeFailure("movie " + path_.string() + ": encoding failed: " + av_error_text(r));
  ++frames_;
  encode(false);
}

// Moves every packet the encoder has ready into the file.
void Mp4Encoder::encode(bool flush) {
  Impl& m = *impl_;
  if (flush) {
    const int r = avcodec_send_frame(m.ctx, nullptr);
    if (r < 0 && r != AVERROR_EOF)
      throw RuntimeFailure("movie " + path_.string() + ": encoding failed: " + av_error_text(r));
  }
  for (;;) {
    int r = avcodec_receive_packet(m.ctx, m.pkt);
    if (r == AVERROR(EAGAIN) || r == AVERROR_EOF) return;
    if (r < 0) throw RuntimeFailure("movie " + path_.string() + ": encoding failed: " + av_error_text(r));
    if (m.pkt->duration <= 0) m.pkt->duration = 1;  // one frame, in the codec time base 1/fps
    av_packet_rescale_ts(m.pkt, m.ctx->time_base, m.st->time_base);
    m.pkt->stream_index = m.st->index;
    r = av_interleaved_write_frame(m.oc, m.pkt);  // takes the packet's reference
    if (r < 0) throw RuntimeFailure("cannot write " + path_.string() + ": " + av_error_text(r));
  }
}

void Mp4Encoder::finish() {
  if (finished_) return;
  if (aborted_) throw RuntimeFailure("movie " + path_.string() + ": encoder was aborted");
  if (frames_ == 0) {
    abort();
    throw InputError("movie " + path_.string() + ": no frames to encode (no file written)");
  }
  try {
    encode(true);
    if (int r = av_write_trailer(impl_->oc); r < 0)  // faststart: moves the index to the front
      throw RuntimeFailure("cannot write " + path_.string() + ": " + av_error_text(r));
    if (int r = avio_closep(&impl_->oc->pb); r < 0)
      throw RuntimeFailure("cannot write " + path_.string() + ": " + av_error_text(r));
    tmp_->commit();
  } catch (...) {
    abort();
    throw;
  }
  finished_ = true;
}

void Mp4Encoder::abort() noexcept {
  if (finished_ || aborted_) return;
  aborted_ = true;
  if (impl_ && impl_->oc && impl_->oc->pb) avio_closep(&impl_->oc->pb);
  if (tmp_) tmp_->discard();
}

}  // namespace mg::video
