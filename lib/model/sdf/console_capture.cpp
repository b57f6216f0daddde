#include "model/sdf/console_capture.h"

#include <sdf/Console.hh>

namespace zmpkit::model_internal {
namespace {

std::mutex& CaptureMutex() {
  static std::mutex mutex;
  return mutex;
}

std::string Trim(const std::string& text) {
  const std::size_t begin = text.find_first_not_of(" \t\r\n");
  if (begin == std::string::npos) return {};
  const std::size_t end = text.find_last_not_of(" \t\r\n");
  return text.substr(begin, end - begin + 1);
}

}  // namespace

SdfConsoleCapture::SdfConsoleCapture() : lock_(CaptureMutex()) {
  sdf::Console::ConsoleStream& stream = sdf::Console::Instance()->GetMsgStream();
  previous_ = stream.GetStream();
  stream.SetStream(&text_);
}

SdfConsoleCapture::~SdfConsoleCapture() { sdf::Console::Instance()->GetMsgStream().SetStream(previous_); }

std::vector<SdfConsoleCapture::Message> SdfConsoleCapture::messages() const {
  return SplitSdfConsoleText(text_.str());
}

std::vector<SdfConsoleCapture::Message> SplitSdfConsoleText(const std::string& text) {
  // Every message starts with the prefix "\033[1;<colour>m<label> [<file>:<line>]\033[0m ".
  constexpr std::string_view kStart = "\033[1;";
  constexpr std::string_view kReset = "\033[0m";
  std::vector<SdfConsoleCapture::Message> messages;
  std::size_t at = text.find(kStart);
  if (at == std::string::npos) {
    if (const std::string body = Trim(text); !body.empty()) messages.push_back({false, body});
    return messages;
  }
  while (at != std::string::npos) {
    const std::size_t next = text.find(kStart, at + kStart.size());
    const std::string chunk = text.substr(at, next == std::string::npos ? std::string::npos : next - at);
    at = next;
    const std::size_t reset = chunk.find(kReset);
    const std::size_t label_start = chunk.find('m');
    std::string label;
    std::string body = chunk;
    if (reset != std::string::npos && label_start != std::string::npos && label_start < reset) {
      label = chunk.substr(label_start + 1, reset - label_start - 1);
      body = chunk.substr(reset + kReset.size());
    }
    body = Trim(body);
    if (body.empty()) continue;
    messages.push_back({label.rfind("Error", 0) == 0, body});
  }
  return messages;
}

}  // namespace zmpkit::model_internal
