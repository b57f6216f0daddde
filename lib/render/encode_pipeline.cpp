#include "render/encode_pipeline.h"

#include <chrono>
#include <cstring>

namespace zmpkit::render {

EncodePipeline::EncodePipeline(H264Encoder& encoder, int stride, std::size_t frame_bytes, std::size_t depth)
    : encoder_(encoder), stride_(stride), frame_bytes_(frame_bytes), depth_(depth) {
  thread_ = std::thread([this] { Run(); });
}

EncodePipeline::~EncodePipeline() { Stop(); }

bool EncodePipeline::Push(const std::uint8_t* pixels) {
  std::vector<std::uint8_t> buffer;
  {
    std::unique_lock lock(mutex_);
    changed_.wait(lock, [this] { return failed_ || queued_.size() < depth_; });
    if (failed_) return false;
    if (!free_.empty()) {
      buffer = std::move(free_.back());
      free_.pop_back();
    }
  }
  buffer.resize(frame_bytes_);
  std::memcpy(buffer.data(), pixels, frame_bytes_);
  {
    std::lock_guard lock(mutex_);
    queued_.push_back(std::move(buffer));
  }
  changed_.notify_all();
  return true;
}

bool EncodePipeline::Finish(std::string& error) {
  {
    std::lock_guard lock(mutex_);
    closing_ = true;
  }
  changed_.notify_all();
  if (thread_.joinable()) thread_.join();
  if (failed_) error = error_;
  return !failed_;
}

void EncodePipeline::Stop() {
  {
    std::lock_guard lock(mutex_);
    closing_ = true;
    queued_.clear();
  }
  changed_.notify_all();
  if (thread_.joinable()) thread_.join();
}

void EncodePipeline::Run() {
  using Clock = std::chrono::steady_clock;
  while (true) {
    std::vector<std::uint8_t> frame;
    {
      std::unique_lock lock(mutex_);
      changed_.wait(lock, [this] { return closing_ || !queued_.empty(); });
      if (queued_.empty()) return;  // closing, and everything is encoded
      frame = std::move(queued_.front());
      queued_.pop_front();
    }
    const Clock::time_point start = Clock::now();
    std::string error;
    const bool ok = encoder_.AddFrame(frame.data(), stride_, error);
    encode_s_ += std::chrono::duration<double>(Clock::now() - start).count();
    {
      std::lock_guard lock(mutex_);
      free_.push_back(std::move(frame));
      if (!ok) {
        failed_ = true;
        error_ = std::move(error);
        queued_.clear();
      }
    }
    changed_.notify_all();
    if (!ok) return;
  }
}

}  // namespace zmpkit::render
