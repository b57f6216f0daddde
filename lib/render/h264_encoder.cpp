#include "render/h264_encoder.h"

#include "render/yuv_convert.h"

#include <array>
#include <cstdarg>
#include <cstring>

#include <fmt/format.h>

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/imgutils.h>
#include <libavutil/opt.h>
}

namespace zmpkit::render {
namespace {

std::string AvError(int code) {
  std::array<char, AV_ERROR_MAX_STRING_SIZE> text{};
  av_strerror(code, text.data(), text.size());
  return text.data();
}

// FFmpeg logs to stderr by default, and libx264 prints its statistics there when it closes; the
// library must not print. Its messages are dropped: every failure reaches the caller as a return
// code, which AvError turns into words. (The callback is process-wide, as FFmpeg's logging is.)
void SilenceFfmpegLog() {
  static const bool silenced = [] {
    av_log_set_callback([](void*, int, const char*, va_list) {});
    return true;
  }();
  (void)silenced;
}

constexpr std::array<const char*, 10> kPresets = {"ultrafast", "superfast", "veryfast", "faster", "fast",
                                                  "medium",    "slow",      "slower",   "veryslow", "placebo"};

}  // namespace

struct H264Encoder::Impl {
  AVFormatContext* format{nullptr};
  AVCodecContext* codec{nullptr};
  AVStream* stream{nullptr};
  AVFrame* frame{nullptr};
  AVPacket* packet{nullptr};
  bool header_written{false};
  bool finished{false};

  ~Impl() {
    // An unfinished file is closed as it is: the caller reported the error that stopped it.
    if (format != nullptr && format->pb != nullptr) avio_closep(&format->pb);
    avformat_free_context(format);
    avcodec_free_context(&codec);
    av_frame_free(&frame);
    av_packet_free(&packet);
  }

  // Sends `input` (nullptr: flush) and writes every packet the encoder gives back.
  bool Encode(const AVFrame* input, std::string& error) {
    int status = avcodec_send_frame(codec, input);
    if (status < 0) {
      error = fmt::format("the H.264 encoder refused a frame: {}", AvError(status));
      return false;
    }
    while (true) {
      status = avcodec_receive_packet(codec, packet);
      if (status == AVERROR(EAGAIN) || status == AVERROR_EOF) return true;
      if (status < 0) {
        error = fmt::format("the H.264 encoder failed: {}", AvError(status));
        return false;
      }
      av_packet_rescale_ts(packet, codec->time_base, stream->time_base);
      packet->stream_index = stream->index;
      status = av_interleaved_write_frame(format, packet);  // takes the packet's data
      if (status < 0) {
        error = fmt::format("cannot write the video: {}", AvError(status));
        return false;
      }
    }
  }
};

std::string CheckH264Settings(const H264Settings& s) {
  if (s.width < 16 || s.height < 16 || s.width % 2 != 0 || s.height % 2 != 0) {
    return fmt::format("an H.264 frame must be at least 16 x 16 pixels with even sides, not {} x {}", s.width,
                       s.height);
  }
  if (s.fps_num <= 0 || s.fps_den <= 0) return fmt::format("the frame rate {}/{} is not positive", s.fps_num, s.fps_den);
  if (s.crf < 0 || s.crf > 51) return fmt::format("the crf must be within 0..51, not {}", s.crf);
  if (s.threads < 0) return fmt::format("the encoder's threads must be 0 (automatic) or more, not {}", s.threads);
  for (const char* preset : kPresets) {
    if (s.preset == preset) return {};
  }
  return fmt::format("'{}' is not one of libx264's presets (ultrafast, superfast, veryfast, faster, fast, medium, "
                     "slow, slower, veryslow, placebo)",
                     s.preset);
}

H264Encoder::H264Encoder(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
H264Encoder::~H264Encoder() = default;

std::unique_ptr<H264Encoder> H264Encoder::Open(const std::filesystem::path& path, const H264Settings& settings,
                                               std::string& error) {
  if (error = CheckH264Settings(settings); !error.empty()) return nullptr;
  SilenceFfmpegLog();
  auto impl = std::make_unique<Impl>();
  const std::string file = path.string();
  int status = avformat_alloc_output_context2(&impl->format, nullptr, "mp4", file.c_str());
  if (status < 0 || impl->format == nullptr) {
    error = fmt::format("cannot make an MP4 muxer: {}", AvError(status));
    return nullptr;
  }
  const AVCodec* x264 = avcodec_find_encoder_by_name("libx264");
  if (x264 == nullptr) {
    error = "this FFmpeg has no libx264 encoder (Debian's libavcodec59 has it)";
    return nullptr;
  }
  impl->stream = avformat_new_stream(impl->format, nullptr);
  impl->codec = avcodec_alloc_context3(x264);
  impl->frame = av_frame_alloc();
  impl->packet = av_packet_alloc();
  if (impl->stream == nullptr || impl->codec == nullptr || impl->frame == nullptr || impl->packet == nullptr) {
    error = "out of memory setting up the video encoder";
    return nullptr;
  }
  AVCodecContext* codec = impl->codec;
  codec->width = settings.width;
  codec->height = settings.height;
  codec->time_base = AVRational{settings.fps_den, settings.fps_num};
  codec->framerate = AVRational{settings.fps_num, settings.fps_den};
  codec->pix_fmt = AV_PIX_FMT_YUV420P;
  codec->thread_count = settings.threads;
  codec->colorspace = AVCOL_SPC_BT709;
  codec->color_primaries = AVCOL_PRI_BT709;
  codec->color_trc = AVCOL_TRC_BT709;
  codec->color_range = AVCOL_RANGE_MPEG;
  if (impl->format->oformat->flags & AVFMT_GLOBALHEADER) codec->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
  AVDictionary* options = nullptr;
  av_dict_set(&options, "preset", settings.preset.c_str(), 0);
  av_dict_set(&options, "crf", std::to_string(settings.crf).c_str(), 0);
  status = avcodec_open2(codec, x264, &options);
  av_dict_free(&options);
  if (status < 0) {
    error = fmt::format("libx264 refused the settings: {}", AvError(status));
    return nullptr;
  }
  avcodec_parameters_from_context(impl->stream->codecpar, codec);
  impl->stream->time_base = codec->time_base;
  impl->stream->avg_frame_rate = codec->framerate;

  impl->frame->format = codec->pix_fmt;
  impl->frame->width = codec->width;
  impl->frame->height = codec->height;
  if (status = av_frame_get_buffer(impl->frame, 0); status < 0) {
    error = fmt::format("cannot allocate a video frame: {}", AvError(status));
    return nullptr;
  }
  if (status = avio_open(&impl->format->pb, file.c_str(), AVIO_FLAG_WRITE); status < 0) {
    error = fmt::format("cannot open for writing: {}", AvError(status));
    return nullptr;
  }
  AVDictionary* mux_options = nullptr;
  av_dict_set(&mux_options, "movflags", "+faststart", 0);  // index first: plays while it downloads
  status = avformat_write_header(impl->format, &mux_options);
  av_dict_free(&mux_options);
  if (status < 0) {
    error = fmt::format("cannot write the MP4 header: {}", AvError(status));
    return nullptr;
  }
  impl->header_written = true;
  return std::unique_ptr<H264Encoder>(new H264Encoder(std::move(impl)));
}

bool H264Encoder::AddFrame(const std::uint8_t* argb32, int stride_bytes, std::string& error) {
  if (impl_->finished) {
    error = "the video is finished already";
    return false;
  }
  if (const int status = av_frame_make_writable(impl_->frame); status < 0) {
    error = fmt::format("cannot reuse the video frame: {}", AvError(status));
    return false;
  }
  AVFrame* f = impl_->frame;
  Argb32ToYuv420(argb32, stride_bytes, impl_->codec->width, impl_->codec->height,
                 {f->data[0], f->data[1], f->data[2], f->linesize[0], f->linesize[1], f->linesize[2]});
  impl_->frame->pts = frames_;
  if (!impl_->Encode(impl_->frame, error)) return false;
  ++frames_;
  return true;
}

bool H264Encoder::Finish(std::string& error) {
  if (impl_->finished) return true;
  impl_->finished = true;
  if (!impl_->Encode(nullptr, error)) return false;
  if (const int status = av_write_trailer(impl_->format); status < 0) {
    error = fmt::format("cannot finish the MP4 file: {}", AvError(status));
    return false;
  }
  if (const int status = avio_closep(&impl_->format->pb); status < 0) {
    error = fmt::format("cannot close the video file: {}", AvError(status));
    return false;
  }
  return true;
}

}  // namespace zmpkit::render
