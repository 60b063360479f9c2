#pragma once
// The FFmpeg API as the video layer uses it, called through pointers filled at the first use
// (load_av_functions): the executable links no FFmpeg library, so the commands that do not
// film do not load libavcodec and its ~110 libraries of codecs (core/shared_library.hpp).
extern "C" {
#include <libavcodec/avcodec.h>
#include <libavcodec/version.h>
#include <libavformat/avformat.h>
#include <libavformat/version.h>
#include <libavutil/error.h>
#include <libavutil/log.h>
#include <libavutil/macros.h>
#include <libavutil/opt.h>
#include <libavutil/version.h>
#include <libswscale/swscale.h>
#include <libswscale/version.h>
}

// Every FFmpeg function the video layer calls, once, with the library that exports it. A call
// to one missing here names the global prototype and fails to link (undefined reference):
// add it here. The same goes for FFmpeg's inline helpers that call the library (av_err2str ->
// av_make_error_string -> av_strerror): use av_error_text() instead.
#define MG_AV_FUNCTIONS(X) \
  X(avcodec, av_packet_alloc) \
  X(avcodec, av_packet_free) \
  X(avcodec, av_packet_rescale_ts) \
  X(avcodec, av_packet_unref) \
  X(avcodec, avcodec_alloc_context3) \
  X(avcodec, avcodec_find_encoder_by_name) \
  X(avcodec, avcodec_free_context) \
  X(avcodec, avcodec_get_name) \
  X(avcodec, avcodec_open2) \
  X(avcodec, avcodec_parameters_from_context) \
  X(avcodec, avcodec_parameters_to_context) \
  X(avcodec, avcodec_receive_frame) \
  X(avcodec, avcodec_receive_packet) \
  X(avcodec, avcodec_send_frame) \
  X(avcodec, avcodec_send_packet) \
  X(avformat, av_find_best_stream) \
  X(avformat, av_interleaved_write_frame) \
  X(avformat, av_read_frame) \
  X(avformat, av_write_trailer) \
  X(avformat, avformat_alloc_output_context2) \
  X(avformat, avformat_close_input) \
  X(avformat, avformat_find_stream_info) \
  X(avformat, avformat_free_context) \
  X(avformat, avformat_new_stream) \
  X(avformat, avformat_open_input) \
  X(avformat, avformat_write_header) \
  X(avformat, avio_closep) \
  X(avformat, avio_open) \
  X(avutil, av_dict_free) \
  X(avutil, av_dict_set) \
  X(avutil, av_frame_alloc) \
  X(avutil, av_frame_free) \
  X(avutil, av_frame_move_ref) \
  X(avutil, av_frame_unref) \
  X(avutil, av_log_set_level) \
  X(avutil, av_opt_set) \
  X(avutil, av_opt_set_double) \
  X(avutil, av_strerror) \
  X(swscale, sws_freeContext) \
  X(swscale, sws_getCachedContext) \
  X(swscale, sws_getContext) \
  X(swscale, sws_scale)

namespace mg::video {

// One pointer per function, named as the function: an unqualified call in namespace
// mg::video finds the pointer, not the global prototype (render/gl/gl_api.hpp says why), so the
// call sites read as plain FFmpeg. Null until load_av_functions().
#define MG_AV_DECLARE_POINTER(library, name) extern decltype(&::name) name;
MG_AV_FUNCTIONS(MG_AV_DECLARE_POINTER)
#undef MG_AV_DECLARE_POINTER

// Opens libavutil, libswscale, libavcodec and libavformat (the sonames of the headers built
// against) and fills every pointer above, once per process; later calls return at once.
// Thread-safe; after a failure the next call tries again. Throws RuntimeFailure with one
// line naming the library or function and the Debian package. Every entry point of the video
// layer calls it before its first FFmpeg call.
void load_av_functions();

}  // namespace mg::video
