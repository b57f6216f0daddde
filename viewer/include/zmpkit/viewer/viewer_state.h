#pragma once
/// @file
/// The viewer's state (the cursor, playback, the help overlay, the go-to-time prompt) and what each
/// key does to it. Keys are named as X11 names their keysyms ("Right", "space", "f", "F"), so this
/// is tested without a display; the window only translates its events into these names.

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "zmpkit/viewer/navigation.h"

namespace zmpkit::viewer {

enum class Command {
  kNone,
  kBack1, kForward1, kBack10, kForward10, kFirst, kLast,
  kPreviousEvent, kNextEvent, kPreviousFlag, kNextFlag,
  kPlayPause, kFaster, kSlower,
  kGoToTime,    ///< opens the typed-time prompt
  kSaveFrame,   ///< the current frame as PNG
  kToggleHelp,
  kQuit,
};

/// One line of the key table: the keys as a person reads them, their keysym names (CommandForKey
/// maps each to a command; "Shift+" where Shift matters), what they do.
struct KeyBinding {
  std::string keys;                 ///< "Right / Left"
  std::vector<std::string> keysyms; ///< "Right", "Left", "Shift+E"
  std::string what;
};

/// The key table: `zmpkit view --help` and the in-window help overlay both print this one.
const std::vector<KeyBinding>& KeyBindings();
/// The key table as text, one key a line (for --help).
std::string KeyHelpText();

/// The command of keysym `name` with Shift held or not (names as XKeysymToString gives them).
Command CommandForKey(std::string_view name, bool shift);

/// Playback speeds: trial seconds per wall-clock second.
inline constexpr double kMinSpeed = 1.0 / 16.0;
inline constexpr double kMaxSpeed = 16.0;

struct ViewerState {
  std::size_t sample{0};          ///< the cursor
  bool playing{false};
  double speed{1.0};              ///< playback: trial seconds per second
  double play_time{0.0};          ///< the trial time playback has reached (between samples) [s]
  bool help{false};               ///< the help overlay is shown
  std::optional<std::string> prompt;  ///< the go-to-time prompt's typed text, when it is open
  std::string message;            ///< one line of feedback ("no flagged interval after t = 1.2 s")
  bool quit{false};
};

/// What the window has to do after a key, beyond redrawing.
enum class Effect { kNone, kRedraw, kSaveFrame, kQuit };

/// Moves the cursor to sample k (within the trial), stops nothing, clears the message.
void Seek(ViewerState& state, const Navigation& navigation, std::size_t k);

/// Applies `command` (a key outside the prompt).
Effect Apply(Command command, ViewerState& state, const Navigation& navigation);

/// A key press: while the prompt is open it edits the prompt (digits, '.', '-', BackSpace; Return
/// seeks to the typed time, or says why it cannot; Escape closes it); else CommandForKey, Apply.
Effect HandleKey(std::string_view name, bool shift, ViewerState& state, const Navigation& navigation);

/// Playback: the cursor follows play_time, advanced by `elapsed_s` wall seconds at `speed`; it
/// stops at the last sample.
Effect AdvancePlayback(ViewerState& state, const Navigation& navigation, double elapsed_s);

}  // namespace zmpkit::viewer
