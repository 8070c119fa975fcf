#include "renderer/image/movie_file.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/log.h>
#include <libavutil/opt.h>
#include <libavutil/rational.h>
#include <libswscale/swscale.h>
}

#include "renderer/core/error.h"
#include "renderer/core/text_util.h"

namespace tfs {

bool isMp4Path(const std::string& path) {
  const std::string ext = detail::lowerExtension(path);
  return ext == ".mp4" || ext == ".m4v";
}

void checkMp4Size(const std::string& path, int width, int height) {
  if (width < 16 || height < 16) {
    throw InputError(path + ": " + std::to_string(width) + "x" + std::to_string(height) +
                     " is too small for H.264 (at least 16x16)");
  }
  if (width % 2 != 0 || height % 2 != 0) {
    const auto even = [](int v) { return std::to_string(v + (v % 2)); };
    throw InputError(path + ": H.264 in yuv420p needs an even width and height, and " +
                     std::to_string(width) + "x" + std::to_string(height) + " is not (try --size " +
                     even(width) + "x" + even(height) + ", or write an image sequence)");
  }
}

namespace {

/// The conversion's position in `pattern` and its width: "%04d" -> (pos, len 4, width 4, zero).
struct Conversion {
  std::size_t pos = 0;
  std::size_t length = 0;
  int width = 0;
  bool zero = false;
};

Conversion findConversion(const std::string& pattern) {
  Conversion found;
  int count = 0;
  for (std::size_t i = 0; i < pattern.size(); ++i) {
    if (pattern[i] != '%') {
      continue;
    }
    if (i + 1 < pattern.size() && pattern[i + 1] == '%') {
      ++i;
      continue;
    }
    std::size_t j = i + 1;
    Conversion c;
    c.pos = i;
    if (j < pattern.size() && pattern[j] == '0') {
      c.zero = true;
      ++j;
    }
    while (j < pattern.size() && std::isdigit(static_cast<unsigned char>(pattern[j])) != 0 &&
           c.width < 100) {
      c.width = c.width * 10 + (pattern[j] - '0');
      ++j;
    }
    if (j >= pattern.size() || pattern[j] != 'd' || c.width > 9) {
      throw InputError(pattern +
                       ": a frame pattern takes one %d, %4d or %04d (width at most 9) and no "
                       "other % conversion (write %% for a percent sign)");
    }
    c.length = j + 1 - i;
    found = c;
    ++count;
    i = j;
  }
  if (count != 1) {
    throw InputError(pattern +
                     ": an image sequence needs exactly one %04d (or %d) for the frame "
                     "number, and this has " +
                     std::to_string(count) + " (a movie is written as .mp4)");
  }
  return found;
}

std::string averror(int code) {
  char text[AV_ERROR_MAX_STRING_SIZE] = {};
  av_strerror(code, text, sizeof text);
  return text;
}

}  // namespace

void checkFramePattern(const std::string& pattern) { findConversion(pattern); }

std::string framePath(const std::string& pattern, int k) {
  const Conversion c = findConversion(pattern);
  std::string number = std::to_string(k);
  if (static_cast<int>(number.size()) < c.width) {
    number.insert(0, static_cast<std::size_t>(c.width) - number.size(), c.zero ? '0' : ' ');
  }
  std::string out;
  for (std::size_t i = 0; i < pattern.size(); ++i) {
    if (i == c.pos) {
      out += number;
      i += c.length - 1;
    } else if (pattern[i] == '%' && i + 1 < pattern.size() && pattern[i + 1] == '%') {
      out += '%';
      ++i;
    } else {
      out += pattern[i];
    }
  }
  return out;
}

std::string movieOutputFor(const std::string& chosen, const std::string& extension) {
  if (isMp4Path(chosen) || chosen.find('%') != std::string::npos) {
    return chosen;
  }
  const std::filesystem::path p(chosen);
  const std::string ext = p.has_extension() ? p.extension().string() : extension;
  return (p.parent_path() / (p.stem().string() + "-%04d" + ext)).string();
}

struct Mp4Writer::State {
  std::string path;
  int width = 0;
  int height = 0;
  AVFormatContext* format = nullptr;
  AVCodecContext* codec = nullptr;
  AVStream* stream = nullptr;
  AVFrame* frame = nullptr;
  AVPacket* packet = nullptr;
  SwsContext* sws = nullptr;
  std::vector<std::uint8_t> rgb;
  std::int64_t next = 0;
  bool finished = false;

  [[noreturn]] void fail(const std::string& what, int code) const {
    throw Error(path + ": cannot write the movie: " + what + " (" + averror(code) + ")");
  }

  /// Every packet the encoder has ready, into the file.
  void drain() {
    for (;;) {
      const int r = avcodec_receive_packet(codec, packet);
      if (r == AVERROR(EAGAIN) || r == AVERROR_EOF) {
        return;
      }
      if (r < 0) {
        fail("encoding", r);
      }
      av_packet_rescale_ts(packet, codec->time_base, stream->time_base);
      packet->stream_index = stream->index;
      if (const int w = av_interleaved_write_frame(format, packet); w < 0) {
        fail("writing a packet", w);
      }
    }
  }

  void open(double fps);
  ~State() {
    sws_freeContext(sws);
    av_packet_free(&packet);
    av_frame_free(&frame);
    avcodec_free_context(&codec);
    if (format != nullptr) {
      if (format->pb != nullptr) {
        avio_closep(&format->pb);
      }
      avformat_free_context(format);
    }
  }
};

void Mp4Writer::State::open(double fps) {
  // The encoder's own report (its options, its statistics) is not for our users; errors are.
  av_log_set_level(AV_LOG_ERROR);
  if (const int r = avformat_alloc_output_context2(&format, nullptr, "mp4", path.c_str()); r < 0) {
    fail("no MP4 muxer", r);
  }
  const AVCodec* encoder = avcodec_find_encoder_by_name("libx264");
  if (encoder == nullptr) {
    encoder = avcodec_find_encoder(AV_CODEC_ID_H264);
  }
  if (encoder == nullptr) {
    throw Error(path + ": cannot write the movie: this FFmpeg has no H.264 encoder");
  }
  stream = avformat_new_stream(format, nullptr);
  codec = avcodec_alloc_context3(encoder);
  packet = av_packet_alloc();
  frame = av_frame_alloc();
  if (stream == nullptr || codec == nullptr || packet == nullptr || frame == nullptr) {
    throw Error(path + ": cannot write the movie: out of memory");
  }
  // An exact frame rate where it is a whole number (30), else the nearest ratio (29.97).
  const AVRational rate =
      std::floor(fps) == fps ? AVRational{static_cast<int>(fps), 1} : av_d2q(fps, 1000000);
  codec->width = width;
  codec->height = height;
  codec->time_base = av_inv_q(rate);
  codec->framerate = rate;
  codec->pix_fmt = AV_PIX_FMT_YUV420P;
  codec->gop_size = std::max(1, static_cast<int>(std::lround(fps)));
  codec->colorspace = AVCOL_SPC_BT709;
  codec->color_primaries = AVCOL_PRI_BT709;
  codec->color_trc = AVCOL_TRC_BT709;
  codec->color_range = AVCOL_RANGE_MPEG;
  if ((format->oformat->flags & AVFMT_GLOBALHEADER) != 0) {
    codec->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
  }
  // Near-transparent quality; the default preset keeps encoding well below a frame's render.
  av_opt_set(codec->priv_data, "crf", "18", 0);
  av_opt_set(codec->priv_data, "preset", "medium", 0);
  if (const int r = avcodec_open2(codec, encoder, nullptr); r < 0) {
    fail("opening the H.264 encoder", r);
  }
  if (const int r = avcodec_parameters_from_context(stream->codecpar, codec); r < 0) {
    fail("stream parameters", r);
  }
  stream->time_base = codec->time_base;
  stream->avg_frame_rate = rate;
  if (const int r = avio_open(&format->pb, path.c_str(), AVIO_FLAG_WRITE); r < 0) {
    fail("opening the file", r);
  }
  if (const int r = avformat_write_header(format, nullptr); r < 0) {
    fail("writing the header", r);
  }
  frame->format = codec->pix_fmt;
  frame->width = width;
  frame->height = height;
  if (const int r = av_frame_get_buffer(frame, 0); r < 0) {
    fail("a frame buffer", r);
  }
  sws = sws_getContext(width, height, AV_PIX_FMT_RGB24, width, height, AV_PIX_FMT_YUV420P,
                       SWS_BICUBIC, nullptr, nullptr, nullptr);
  if (sws == nullptr) {
    throw Error(path + ": cannot write the movie: no RGB to yuv420p conversion");
  }
  const int* bt709 = sws_getCoefficients(SWS_CS_ITU709);
  sws_setColorspaceDetails(sws, bt709, 1, bt709, 0, 0, 1 << 16, 1 << 16);
  rgb.resize(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 3);
}

Mp4Writer::Mp4Writer(const std::string& path, int width, int height, double fps)
    : s_(std::make_unique<State>()) {
  checkMp4Size(path, width, height);
  s_->path = path;
  s_->width = width;
  s_->height = height;
  s_->open(fps);
}

Mp4Writer::~Mp4Writer() = default;

std::string Mp4Writer::encoderName() const { return s_->codec->codec->name; }

void Mp4Writer::write(const std::vector<float>& rgba) {
  const std::size_t w = static_cast<std::size_t>(s_->width);
  const std::size_t h = static_cast<std::size_t>(s_->height);
  if (rgba.size() != w * h * 4) {
    throw Error(s_->path + ": a frame of the wrong size");
  }
  // Top row first, 8 bits as the PNGs are written (clamped, times 255, rounded).
  for (std::size_t y = 0; y < h; ++y) {
    const float* src = rgba.data() + (h - 1 - y) * w * 4;
    std::uint8_t* dst = s_->rgb.data() + y * w * 3;
    for (std::size_t x = 0; x < w; ++x) {
      for (std::size_t c = 0; c < 3; ++c) {
        const float v = std::clamp(src[x * 4 + c], 0.0f, 1.0f);
        dst[x * 3 + c] = static_cast<std::uint8_t>(std::lround(v * 255.0f));
      }
    }
  }
  if (const int r = av_frame_make_writable(s_->frame); r < 0) {
    s_->fail("a frame buffer", r);
  }
  const std::uint8_t* planes[] = {s_->rgb.data()};
  const int strides[] = {static_cast<int>(w * 3)};
  sws_scale(s_->sws, planes, strides, 0, s_->height, s_->frame->data, s_->frame->linesize);
  s_->frame->pts = s_->next++;
  if (const int r = avcodec_send_frame(s_->codec, s_->frame); r < 0) {
    s_->fail("encoding", r);
  }
  s_->drain();
}

void Mp4Writer::finish() {
  if (s_->finished) {
    return;
  }
  if (const int r = avcodec_send_frame(s_->codec, nullptr); r < 0) {
    s_->fail("flushing the encoder", r);
  }
  s_->drain();
  if (const int r = av_write_trailer(s_->format); r < 0) {
    s_->fail("writing the index", r);
  }
  if (const int r = avio_closep(&s_->format->pb); r < 0) {
    s_->fail("closing the file", r);
  }
  s_->finished = true;
}

}  // namespace tfs
