#pragma once
// Internal: urdfdom logs through console_bridge, whose default handler prints to stderr. While a
// ConsoleBridgeCapture is alive, every message of level warning or above is kept here instead,
// and the handler and log level the process had are restored on destruction. console_bridge's
// handler is process-global, so captures are serialized by a mutex (held for the capture's
// lifetime); other threads that log through console_bridge meanwhile are captured too.

#include <mutex>
#include <string>
#include <vector>

#include <console_bridge/console.h>

namespace zmpkit::model_internal {

class ConsoleBridgeCapture final : public console_bridge::OutputHandler {
 public:
  struct Message {
    bool error{false};  ///< error level; otherwise warning
    std::string text;
  };

  ConsoleBridgeCapture();
  ~ConsoleBridgeCapture() override;
  ConsoleBridgeCapture(const ConsoleBridgeCapture&) = delete;
  ConsoleBridgeCapture& operator=(const ConsoleBridgeCapture&) = delete;

  void log(const std::string& text, console_bridge::LogLevel level, const char* filename,
           int line) override;

  const std::vector<Message>& messages() const { return messages_; }

 private:
  std::unique_lock<std::mutex> lock_;
  console_bridge::OutputHandler* previous_handler_{nullptr};
  console_bridge::LogLevel previous_level_{console_bridge::CONSOLE_BRIDGE_LOG_WARN};
  std::vector<Message> messages_;
};

}  // namespace zmpkit::model_internal
