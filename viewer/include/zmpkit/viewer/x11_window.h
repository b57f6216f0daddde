#pragma once
/// @file
/// The viewer's X11 window (Xlib): shows the composer's frame with XPutImage, turns key presses,
/// clicks and drags into the state's commands, plays back on a timer. The only code that talks to
/// a display; everything it decides is in viewer_state.h and frame_composer.h.

#include <filesystem>
#include <string>

#include "zmpkit/viewer/frame_composer.h"
#include "zmpkit/viewer/navigation.h"
#include "zmpkit/viewer/viewer_state.h"

namespace zmpkit::viewer {

struct WindowOptions {
  std::string trial_name;          ///< in the title
  std::filesystem::path save_dir;  ///< where the save key writes <trial>-sample<k>.png
};

enum class WindowOutcome {
  kClosed,     ///< the user quit
  kNoDisplay,  ///< DISPLAY unset or the display cannot be opened (`error` says which)
  kFailed,     ///< the display cannot show the frame, or drawing failed (`error`)
};

/// Opens the window, runs until the user quits, closes it. The title always reads
/// "zmpkit view <trial>  sample <k>  t = <t> s" for the frame on screen, with "  [help]" while the
/// help overlay shows (set after the frame's pixels reached the server, so a script that sees the
/// title can take the picture).
WindowOutcome RunViewerWindow(FrameComposer& composer, const Navigation& navigation, ViewerState& state,
                              const WindowOptions& options, std::string& error);

/// The window's title for `state`.
std::string WindowTitle(const std::string& trial_name, const Navigation& navigation, const ViewerState& state);

}  // namespace zmpkit::viewer
