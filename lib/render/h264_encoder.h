#pragma once
// H.264 in MP4 through FFmpeg's libraries (lib/render only). OpenCV's VideoWriter would be shorter
// but sets neither the encoder's preset nor its threads, and at 720p the preset decides whether a
// frame costs 3 ms or 20: the video's frame rate targets need that control (issue #6).

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>

namespace zmpkit::render {

struct H264Settings {
  int width{1280}, height{720};  ///< even, at least 16
  int fps_num{30}, fps_den{1};   ///< frames per second as a fraction (30000/1001 for NTSC)
  std::string preset{"veryfast"};  ///< libx264's: ultrafast ... placebo
  int crf{20};                   ///< constant rate factor: 0 lossless (in YUV), 23 libx264's default
  int threads{0};                ///< the encoder's threads; 0 = libx264 chooses (1.5 × cores)
};

/// Why `settings` cannot be encoded (odd or tiny sizes, a frame rate that is not positive, a crf
/// outside 0..51, an unknown preset), or empty.
std::string CheckH264Settings(const H264Settings& settings);

/// One MP4 file being written. Frames go in as cairo's ARGB32 pixels (native-endian 0xAARRGGBB
/// words, alpha ignored), are converted to YUV 4:2:0 (yuv_convert.h: BT.709, limited range, tagged so) and encoded
/// with frame k at presentation time k / fps.
class H264Encoder {
 public:
  /// Opens `path` for writing; nullptr with `error` set when it cannot be opened or the encoder
  /// refuses the settings.
  static std::unique_ptr<H264Encoder> Open(const std::filesystem::path& path, const H264Settings& settings,
                                           std::string& error);
  ~H264Encoder();
  H264Encoder(const H264Encoder&) = delete;
  H264Encoder& operator=(const H264Encoder&) = delete;

  /// Encodes the next frame: `height` rows of `width` pixels, `stride_bytes` apart.
  bool AddFrame(const std::uint8_t* argb32, int stride_bytes, std::string& error);
  /// Drains the encoder and writes the file's index; the file is complete only after this.
  bool Finish(std::string& error);
  std::int64_t frames() const { return frames_; }

 private:
  struct Impl;
  explicit H264Encoder(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
  std::int64_t frames_{0};
};

}  // namespace zmpkit::render
