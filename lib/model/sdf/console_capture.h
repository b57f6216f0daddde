#pragma once
// Internal: libsdformat prints its warnings and errors to std::cerr through a process-wide
// sdf::Console. While an SdfConsoleCapture is alive, that output goes into a string instead,
// cut into one message per sdfwarn/sdferr call; the previous stream is put back on destruction.
// The console is process-global, so captures are serialized by a mutex held for the capture's
// lifetime. (sdf::Console also writes a debug log to $HOME/.sdformat/sdformat.log, which its API
// cannot turn off; docs/formats.md says so.)

#include <mutex>
#include <sstream>
#include <string>
#include <vector>

namespace zmpkit::model_internal {

class SdfConsoleCapture {
 public:
  struct Message {
    bool error{false};  ///< printed by sdferr; otherwise sdfwarn or sdfmsg
    std::string text;   ///< without libsdformat's colour codes and source location
  };

  SdfConsoleCapture();
  ~SdfConsoleCapture();
  SdfConsoleCapture(const SdfConsoleCapture&) = delete;
  SdfConsoleCapture& operator=(const SdfConsoleCapture&) = delete;

  /// The messages printed so far.
  std::vector<Message> messages() const;

 private:
  std::unique_lock<std::mutex> lock_;
  std::ostringstream text_;
  std::ostream* previous_{nullptr};
};

/// Cuts libsdformat's console text ("\033[1;33mWarning [parser.cc:12]\033[0m text...") into
/// messages; exposed for the tests.
std::vector<SdfConsoleCapture::Message> SplitSdfConsoleText(const std::string& text);

}  // namespace zmpkit::model_internal
