// What the viewer's keys do (viewer_state.h).
#include "zmpkit/viewer/viewer_state.h"

#include <algorithm>
#include <charconv>
#include <cmath>

#include <fmt/format.h>

namespace zmpkit::viewer {

const std::vector<KeyBinding>& KeyBindings() {
  static const std::vector<KeyBinding> bindings{
      {"Right / Left", {"Right", "Left"}, "one sample forward / back"},
      {"Up / Down, Shift+Right / Left", {"Up", "Down", "Shift+Right", "Shift+Left"}, "ten samples forward / back"},
      {"Home / End", {"Home", "End"}, "first / last sample"},
      {"e / E", {"e", "Shift+E"}, "next / previous contact event"},
      {"f / F", {"f", "Shift+F"}, "next / previous flagged interval (masked or spike)"},
      {"space", {"space"}, "play / pause"},
      {"+ / -", {"plus", "minus"}, "play faster / slower (x2, /2)"},
      {"g", {"g"}, "go to a time: type seconds, Enter (Esc cancels)"},
      {"s", {"s"}, "save the current frame as PNG"},
      {"h / ?", {"h", "question"}, "show / hide this help"},
      {"q / Esc", {"q", "Escape"}, "quit"},
      {"click", {}, "on a time plot or the slider: go to that time"},
  };
  return bindings;
}

std::string KeyHelpText() {
  std::string text = "Keys in the window:\n";
  for (const KeyBinding& b : KeyBindings()) text += fmt::format("  {:<32} {}\n", b.keys, b.what);
  return text;
}

Command CommandForKey(std::string_view name, bool shift) {
  if (name == "Right") return shift ? Command::kForward10 : Command::kForward1;
  if (name == "Left") return shift ? Command::kBack10 : Command::kBack1;
  if (name == "Up" || name == "Page_Up") return Command::kForward10;
  if (name == "Down" || name == "Page_Down") return Command::kBack10;
  if (name == "Home") return Command::kFirst;
  if (name == "End") return Command::kLast;
  if (name == "e") return shift ? Command::kPreviousEvent : Command::kNextEvent;
  if (name == "E") return Command::kPreviousEvent;
  if (name == "f") return shift ? Command::kPreviousFlag : Command::kNextFlag;
  if (name == "F") return Command::kPreviousFlag;
  if (name == "space") return Command::kPlayPause;
  if (name == "plus" || name == "KP_Add" || name == "equal") return Command::kFaster;
  if (name == "minus" || name == "KP_Subtract") return Command::kSlower;
  if (name == "g" || name == "G") return Command::kGoToTime;
  if (name == "s" || name == "S") return Command::kSaveFrame;
  if (name == "h" || name == "H" || name == "question") return Command::kToggleHelp;
  if (name == "q" || name == "Q" || name == "Escape") return Command::kQuit;
  return Command::kNone;
}

void Seek(ViewerState& state, const Navigation& navigation, std::size_t k) {
  state.sample = std::min(k, navigation.size() - 1);
  state.play_time = navigation.TimeOf(state.sample);
  state.message.clear();
}

namespace {

// Seeks to `target`, or says there is nothing that way.
Effect SeekOrSay(std::optional<std::size_t> target, ViewerState& state, const Navigation& navigation,
                 const char* what) {
  if (!target) {
    state.message = fmt::format("no {} t = {:.3f} s", what, navigation.TimeOf(state.sample));
    return Effect::kRedraw;
  }
  Seek(state, navigation, *target);
  return Effect::kRedraw;
}

Effect Step(ViewerState& state, const Navigation& navigation, long delta) {
  state.playing = false;
  Seek(state, navigation, navigation.Step(state.sample, delta));
  return Effect::kRedraw;
}

Effect EditPrompt(std::string_view name, ViewerState& state, const Navigation& navigation) {
  std::string& text = *state.prompt;
  if (name == "Escape") {
    state.prompt.reset();
    return Effect::kRedraw;
  }
  if (name == "BackSpace") {
    if (!text.empty()) text.pop_back();
    return Effect::kRedraw;
  }
  if (name == "Return" || name == "KP_Enter") {
    const std::string typed = text;  // `text` goes with the prompt
    state.prompt.reset();
    double time = 0.0;
    const char* end = typed.data() + typed.size();
    const auto [ptr, ec] = std::from_chars(typed.data(), end, time);
    if (typed.empty() || ec != std::errc() || ptr != end) {
      state.message = fmt::format("'{}' is not a time in seconds", typed);
      return Effect::kRedraw;
    }
    const std::optional<std::size_t> k = navigation.SampleAt(time);
    if (!k) {
      state.message = fmt::format("t = {} s is outside the trial ({:.3f} to {:.3f} s)", typed, navigation.TimeOf(0),
                                  navigation.TimeOf(navigation.size() - 1));
      return Effect::kRedraw;
    }
    state.playing = false;
    Seek(state, navigation, *k);
    return Effect::kRedraw;
  }
  static constexpr std::string_view kDigits[] = {"0", "1", "2", "3", "4", "5", "6", "7", "8", "9"};
  for (std::size_t d = 0; d < 10; ++d) {
    if (name == kDigits[d] || name == fmt::format("KP_{}", d)) {
      if (text.size() < 16) text += static_cast<char>('0' + d);
      return Effect::kRedraw;
    }
  }
  if (name == "period" || name == "KP_Decimal") {
    if (text.size() < 16) text += '.';
    return Effect::kRedraw;
  }
  if (name == "minus" || name == "KP_Subtract") {
    if (text.empty()) text += '-';
    return Effect::kRedraw;
  }
  return Effect::kNone;  // other keys do nothing while typing
}

}  // namespace

Effect Apply(Command command, ViewerState& state, const Navigation& navigation) {
  switch (command) {
    case Command::kNone: return Effect::kNone;
    case Command::kBack1: return Step(state, navigation, -1);
    case Command::kForward1: return Step(state, navigation, 1);
    case Command::kBack10: return Step(state, navigation, -10);
    case Command::kForward10: return Step(state, navigation, 10);
    case Command::kFirst: return Step(state, navigation, -static_cast<long>(navigation.size()));
    case Command::kLast: return Step(state, navigation, static_cast<long>(navigation.size()));
    case Command::kNextEvent:
      state.playing = false;
      return SeekOrSay(navigation.NextEvent(state.sample), state, navigation, "contact event after");
    case Command::kPreviousEvent:
      state.playing = false;
      return SeekOrSay(navigation.PreviousEvent(state.sample), state, navigation, "contact event before");
    case Command::kNextFlag:
      state.playing = false;
      return SeekOrSay(navigation.NextFlag(state.sample), state, navigation, "flagged interval after");
    case Command::kPreviousFlag:
      state.playing = false;
      return SeekOrSay(navigation.PreviousFlag(state.sample), state, navigation, "flagged interval before");
    case Command::kPlayPause:
      state.playing = !state.playing;
      if (state.playing && state.sample + 1 >= navigation.size()) Seek(state, navigation, 0);  // replay
      state.play_time = navigation.TimeOf(state.sample);
      state.message.clear();
      return Effect::kRedraw;
    case Command::kFaster:
      state.speed = std::min(state.speed * 2.0, kMaxSpeed);
      return Effect::kRedraw;
    case Command::kSlower:
      state.speed = std::max(state.speed / 2.0, kMinSpeed);
      return Effect::kRedraw;
    case Command::kGoToTime:
      state.playing = false;
      state.prompt = std::string();
      return Effect::kRedraw;
    case Command::kSaveFrame: return Effect::kSaveFrame;
    case Command::kToggleHelp:
      state.help = !state.help;
      return Effect::kRedraw;
    case Command::kQuit:
      state.quit = true;
      return Effect::kQuit;
  }
  return Effect::kNone;
}

Effect HandleKey(std::string_view name, bool shift, ViewerState& state, const Navigation& navigation) {
  if (state.prompt) return EditPrompt(name, state, navigation);
  return Apply(CommandForKey(name, shift), state, navigation);
}

Effect AdvancePlayback(ViewerState& state, const Navigation& navigation, double elapsed_s) {
  if (!state.playing) return Effect::kNone;
  state.play_time += elapsed_s * state.speed;
  const double last = navigation.TimeOf(navigation.size() - 1);
  if (state.play_time >= last) {
    state.play_time = last;
    state.playing = false;
  }
  // The sample at or before play_time: playback shows samples, as every other move does.
  std::size_t k = state.sample;
  while (k + 1 < navigation.size() && navigation.TimeOf(k + 1) <= state.play_time) ++k;
  if (k == state.sample && state.playing) return Effect::kNone;
  state.sample = k;
  return Effect::kRedraw;
}

}  // namespace zmpkit::viewer
