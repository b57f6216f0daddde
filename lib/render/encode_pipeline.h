#pragma once
// Encodes frames on a thread of its own while the caller draws the next ones (lib/render only).
// Frames are copied into a small ring of buffers; Push waits only when the ring is full.

#include <condition_variable>
#include <cstdint>
#include <deque>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "render/h264_encoder.h"

namespace zmpkit::render {

class EncodePipeline {
 public:
  /// Frames of `frame_bytes` bytes, rows `stride` bytes apart, go to `encoder` in order.
  EncodePipeline(H264Encoder& encoder, int stride, std::size_t frame_bytes, std::size_t depth = 3);
  ~EncodePipeline();
  EncodePipeline(const EncodePipeline&) = delete;
  EncodePipeline& operator=(const EncodePipeline&) = delete;

  /// Queues a copy of the frame at `pixels`; false once the encoder has failed (Finish says why).
  bool Push(const std::uint8_t* pixels);
  /// Waits until every queued frame is encoded; false with the encoder's error if one failed.
  bool Finish(std::string& error);
  /// Stops without encoding what is still queued (after a drawing error).
  void Stop();
  /// Time the encoding thread spent converting and encoding [s].
  double encode_s() const { return encode_s_; }

 private:
  void Run();

  H264Encoder& encoder_;
  int stride_;
  std::size_t frame_bytes_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<std::vector<std::uint8_t>> queued_;  // frames waiting, oldest first
  std::vector<std::vector<std::uint8_t>> free_;   // buffers to reuse
  std::size_t depth_;
  bool closing_{false};
  bool failed_{false};
  std::string error_;
  double encode_s_{0.0};
  std::thread thread_;
};

}  // namespace zmpkit::render
