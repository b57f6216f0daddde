// The viewer's X11 window (x11_window.h).
#include "zmpkit/viewer/x11_window.h"

#include <poll.h>

#include <X11/Xlib.h>
#include <X11/Xutil.h>
#include <X11/keysym.h>

#include <chrono>
#include <cstdlib>

#include <fmt/format.h>

namespace zmpkit::viewer {
namespace {

using Clock = std::chrono::steady_clock;

// Playback redraws at most this often; a frame takes about 15 ms to compose.
constexpr auto kPlaybackTick = std::chrono::milliseconds(33);

class Window {
 public:
  Window(Display* display, FrameComposer& composer) : display_(display), composer_(composer) {}
  ~Window() {
    if (image_) {
      image_->data = nullptr;  // the composer's pixels, not Xlib's to free
      XDestroyImage(image_);
    }
    if (gc_) XFreeGC(display_, gc_);
    if (window_) XDestroyWindow(display_, window_);
    XCloseDisplay(display_);
  }
  Window(const Window&) = delete;
  Window& operator=(const Window&) = delete;

  bool Open(int width, int height, std::string& error) {
    const int screen = DefaultScreen(display_);
    XVisualInfo visual{};
    // The frame's words are 0x00RRGGBB: a depth-24 TrueColor visual with those masks shows them as they are.
    if (!XMatchVisualInfo(display_, screen, 24, TrueColor, &visual) || visual.red_mask != 0xff0000 ||
        visual.green_mask != 0x00ff00 || visual.blue_mask != 0x0000ff) {
      error = "the display has no 24-bit TrueColor visual with 8-8-8 RGB masks to show the frame";
      return false;
    }
    XSetWindowAttributes attributes{};
    attributes.colormap = XCreateColormap(display_, RootWindow(display_, screen), visual.visual, AllocNone);
    attributes.background_pixel = 0;
    attributes.border_pixel = 0;
    attributes.event_mask = ExposureMask | KeyPressMask | ButtonPressMask | ButtonReleaseMask | Button1MotionMask |
                            StructureNotifyMask;
    window_ = XCreateWindow(display_, RootWindow(display_, screen), 0, 0, static_cast<unsigned>(width),
                            static_cast<unsigned>(height), 0, 24, InputOutput, visual.visual,
                            CWColormap | CWBackPixel | CWBorderPixel | CWEventMask, &attributes);
    // A fixed size: the frame is composed for it.
    XSizeHints* hints = XAllocSizeHints();
    hints->flags = PMinSize | PMaxSize;
    hints->min_width = hints->max_width = width;
    hints->min_height = hints->max_height = height;
    XSetWMNormalHints(display_, window_, hints);
    XFree(hints);
    wm_delete_ = XInternAtom(display_, "WM_DELETE_WINDOW", False);
    XSetWMProtocols(display_, window_, &wm_delete_, 1);
    gc_ = XCreateGC(display_, window_, 0, nullptr);
    image_ = XCreateImage(display_, visual.visual, 24, ZPixmap, 0,
                          reinterpret_cast<char*>(const_cast<std::uint8_t*>(composer_.pixels())),
                          static_cast<unsigned>(width), static_cast<unsigned>(height), 32, composer_.stride());
    if (!image_) {
      error = "Xlib cannot describe the frame as an image";
      return false;
    }
    image_->byte_order = LSBFirst;  // the frame's words as they lie in memory
    XMapWindow(display_, window_);
    // Wait until it is mapped, so the first frame is not lost.
    XEvent event;
    do XWindowEvent(display_, window_, StructureNotifyMask, &event);
    while (event.type != MapNotify);
    XSetInputFocus(display_, window_, RevertToParent, CurrentTime);
    width_ = width;
    height_ = height;
    return true;
  }

  void Show() {
    XPutImage(display_, window_, gc_, image_, 0, 0, 0, 0, static_cast<unsigned>(width_), static_cast<unsigned>(height_));
    XSync(display_, False);
  }
  void SetTitle(const std::string& title) {
    XStoreName(display_, window_, title.c_str());
    XSync(display_, False);
  }

  Display* display() const { return display_; }
  ::Window id() const { return window_; }
  Atom wm_delete() const { return wm_delete_; }

 private:
  Display* display_;
  FrameComposer& composer_;
  ::Window window_{0};
  GC gc_{nullptr};
  XImage* image_{nullptr};
  Atom wm_delete_{0};
  int width_{0}, height_{0};
};

}  // namespace

std::string WindowTitle(const std::string& trial_name, const Navigation& navigation, const ViewerState& state) {
  return fmt::format("zmpkit view {}  sample {}  t = {:.4f} s{}", trial_name, state.sample,
                     navigation.TimeOf(state.sample), state.help ? "  [help]" : "");
}

WindowOutcome RunViewerWindow(FrameComposer& composer, const Navigation& navigation, ViewerState& state,
                              const WindowOptions& options, std::string& error) {
  const char* name = std::getenv("DISPLAY");
  if (!name || !*name) {
    error = "DISPLAY is not set: no X display to open the viewer's window on";
    return WindowOutcome::kNoDisplay;
  }
  Display* display = XOpenDisplay(name);
  if (!display) {
    error = fmt::format("cannot open the X display '{}'", name);
    return WindowOutcome::kNoDisplay;
  }
  const ViewerLayout& layout = composer.layout();
  const int width = layout.slider.x + layout.slider.width, height = layout.slider.y + layout.slider.height;
  Window window(display, composer);
  if (!window.Open(width, height, error)) return WindowOutcome::kFailed;

  const auto redraw = [&]() {
    if (!composer.Compose(state, error)) return false;
    window.Show();
    window.SetTitle(WindowTitle(options.trial_name, navigation, state));
    return true;
  };
  if (!redraw()) return WindowOutcome::kFailed;

  const auto seek_to_time = [&](double t) {
    if (const std::optional<std::size_t> k = navigation.SampleAt(t)) {
      state.playing = false;
      Seek(state, navigation, *k);
      return true;
    }
    return false;
  };

  Clock::time_point last_tick = Clock::now();
  while (!state.quit) {
    bool dirty = false;
    if (XPending(display) == 0) {
      // Nothing queued: wait for the server, or for the next playback tick.
      pollfd fd{ConnectionNumber(display), POLLIN, 0};
      const int timeout_ms = state.playing ? static_cast<int>(kPlaybackTick.count()) : -1;
      poll(&fd, 1, timeout_ms);
    }
    while (XPending(display) > 0) {
      XEvent event;
      XNextEvent(display, &event);
      switch (event.type) {
        case Expose:
          if (event.xexpose.count == 0) window.Show();
          break;
        case KeyPress: {
          char text[8];
          KeySym keysym = NoSymbol;
          XLookupString(&event.xkey, text, sizeof text, &keysym, nullptr);
          const char* key = XKeysymToString(keysym);
          if (!key) break;
          const bool shift = (event.xkey.state & ShiftMask) != 0;
          const Effect effect = HandleKey(key, shift, state, navigation);
          if (effect == Effect::kSaveFrame) {
            const std::filesystem::path out =
                options.save_dir / fmt::format("{}-sample{}.png", options.trial_name, state.sample);
            state.message = render::WritePng(composer.ToImage(), out) ? fmt::format("saved {}", out.string())
                                                                      : fmt::format("cannot write {}", out.string());
          }
          if (state.playing) last_tick = Clock::now();
          dirty = dirty || effect != Effect::kNone;
          break;
        }
        case ButtonPress:
        case MotionNotify: {
          const bool press = event.type == ButtonPress;
          if (press && event.xbutton.button != Button1) break;
          const double x = press ? event.xbutton.x : event.xmotion.x, y = press ? event.xbutton.y : event.xmotion.y;
          // Dragging seeks only along the slider; a click anywhere on a time plot.
          if (!press && !layout.slider.Contains(x, y)) break;
          if (const std::optional<double> t = composer.TimeAt(x, y); t && seek_to_time(*t)) dirty = true;
          break;
        }
        case ClientMessage:
          if (static_cast<Atom>(event.xclient.data.l[0]) == window.wm_delete()) state.quit = true;
          break;
        default:
          break;
      }
    }
    if (state.playing) {
      const Clock::time_point now = Clock::now();
      if (now - last_tick >= kPlaybackTick) {
        const double elapsed = std::chrono::duration<double>(now - last_tick).count();
        last_tick = now;
        dirty = AdvancePlayback(state, navigation, elapsed) != Effect::kNone || dirty;
      }
    }
    if (dirty && !state.quit && !redraw()) return WindowOutcome::kFailed;
  }
  return WindowOutcome::kClosed;
}

}  // namespace zmpkit::viewer
