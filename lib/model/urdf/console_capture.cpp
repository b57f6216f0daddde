#include "model/urdf/console_capture.h"

namespace zmpkit::model_internal {
namespace {
std::mutex& CaptureMutex() {
  static std::mutex mutex;
  return mutex;
}
}  // namespace

ConsoleBridgeCapture::ConsoleBridgeCapture() : lock_(CaptureMutex()) {
  previous_handler_ = console_bridge::getOutputHandler();
  previous_level_ = console_bridge::getLogLevel();
  console_bridge::useOutputHandler(this);
  // Debug and info messages (urdfdom's "successfully added a new link") are not kept.
  console_bridge::setLogLevel(console_bridge::CONSOLE_BRIDGE_LOG_WARN);
}

ConsoleBridgeCapture::~ConsoleBridgeCapture() {
  console_bridge::setLogLevel(previous_level_);
  // useOutputHandler(nullptr) is how console_bridge says "no output", so this restores that too.
  // It also records the replaced handler (this one) as console_bridge's "previous" handler; the
  // second call overwrites that record, so restorePreviousOutputHandler() can never reach a
  // destroyed capture.
  console_bridge::useOutputHandler(previous_handler_);
  console_bridge::useOutputHandler(previous_handler_);
}

void ConsoleBridgeCapture::log(const std::string& text, console_bridge::LogLevel level,
                               const char* /*filename*/, int /*line*/) {
  if (level < console_bridge::CONSOLE_BRIDGE_LOG_WARN) return;
  messages_.push_back({level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR, text});
}

}  // namespace zmpkit::model_internal
