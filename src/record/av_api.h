// FFmpeg's libraries, opened only when a video is recorded. Linked, they put about 120 more
// shared libraries (codecs, network, fonts) into every start of the program: 44 ms of CPU for an
// empty program linked with them against 0.5 ms without (perf stat, this 2-core machine); a
// one-shot screenshot or a batch never uses them. The table is filled with dlopen/dlsym from the
// sonames of the headers the program was built with, so the types and struct layouts still come
// from those headers.
#pragma once

#include <string>

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
}

// X(library, function): every FFmpeg function av_sink.cpp calls.
#define GD_AV_FUNCTIONS(X)                    \
  X(avutil, av_log_format_line)               \
  X(avutil, av_log_set_callback)              \
  X(avutil, av_strerror)                      \
  X(avutil, av_dict_set)                      \
  X(avutil, av_dict_free)                     \
  X(avutil, av_frame_alloc)                   \
  X(avutil, av_frame_free)                    \
  X(avutil, av_frame_get_buffer)              \
  X(avutil, av_frame_make_writable)           \
  X(avcodec, av_packet_alloc)                 \
  X(avcodec, av_packet_free)                  \
  X(avcodec, av_packet_rescale_ts)            \
  X(avcodec, avcodec_alloc_context3)          \
  X(avcodec, avcodec_find_encoder_by_name)    \
  X(avcodec, avcodec_free_context)            \
  X(avcodec, avcodec_open2)                   \
  X(avcodec, avcodec_parameters_from_context) \
  X(avcodec, avcodec_receive_packet)          \
  X(avcodec, avcodec_send_frame)              \
  X(avformat, av_interleaved_write_frame)     \
  X(avformat, av_write_trailer)               \
  X(avformat, avformat_alloc_output_context2) \
  X(avformat, avformat_free_context)          \
  X(avformat, avformat_new_stream)            \
  X(avformat, avformat_write_header)          \
  X(avformat, avio_closep)                    \
  X(avformat, avio_flush)                     \
  X(avformat, avio_open)                      \
  X(swscale, sws_getContext)                  \
  X(swscale, sws_getCoefficients)             \
  X(swscale, sws_setColorspaceDetails)        \
  X(swscale, sws_scale)                       \
  X(swscale, sws_freeContext)

namespace gd {

struct AvApi {
#define GD_AV_MEMBER(lib, fn) decltype(&::fn) fn = nullptr;
  GD_AV_FUNCTIONS(GD_AV_MEMBER)
#undef GD_AV_MEMBER
};

// Opens the libraries once (thread-safe); nullptr if one is missing or lacks a function, with
// the reason (e.g. "libavcodec.so.59: cannot open shared object file ...") in *why.
const AvApi* av_api(std::string* why);

}  // namespace gd
