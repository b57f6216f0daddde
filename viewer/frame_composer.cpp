// The viewer's frame (frame_composer.h): the video's composite copied in, the f_z plot drawn by the
// figure renderer into its region, and the panel, slider and overlays drawn here with cairo.
#include "zmpkit/viewer/frame_composer.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>

#include <cairo.h>
#include <fmt/format.h>

#include "zmpkit/render/frame_scenes.h"
#include "zmpkit/render/raster_figure.h"
#include "zmpkit/render/video.h"
#include "zmpkit/viewer/numbers_panel.h"

namespace zmpkit::viewer {
namespace {

static_assert(std::endian::native == std::endian::little, "the ARGB32 <-> RGBA copies assume little-endian");

constexpr const char* kMono = "DejaVu Sans Mono";
constexpr const char* kSans = "DejaVu Sans";
// The f_z plot's text matches the video's plots (lib/render/video_canvas.cpp: 9 pt, a fifth of the
// height in dpi, at least 90).
constexpr double kPlotFontPt = 9.0;

int Even(double v) { return 2 * static_cast<int>(std::floor(v / 2.0)); }

void SetColor(cairo_t* cr, double r, double g, double b, double a = 1.0) { cairo_set_source_rgba(cr, r, g, b, a); }

void Text(cairo_t* cr, const char* face, double size, bool bold, double x, double y, const std::string& text) {
  cairo_select_font_face(cr, face, CAIRO_FONT_SLANT_NORMAL, bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, size);
  cairo_move_to(cr, x, y);
  cairo_show_text(cr, text.c_str());
}

double TextWidth(cairo_t* cr, const std::string& text) {
  cairo_text_extents_t extents;
  cairo_text_extents(cr, text.c_str(), &extents);
  return extents.x_advance;
}

class Composer final : public FrameComposer {
 public:
  Composer(const ZmpAnalysis& analysis, const Navigation& navigation, const ComposerOptions& options,
           std::unique_ptr<render::VideoFrameRenderer> video, const render::FrameSceneOptions& forces_scene)
      : a_(analysis),
        nav_(navigation),
        layout_(LayOutViewer(options.width, options.height)),
        video_(std::move(video)),
        forces_(analysis, forces_scene),
        surface_(cairo_image_surface_create(CAIRO_FORMAT_ARGB32, options.width, options.height)) {
    forces_render_.dpi = forces_scene.dpi;
    forces_render_.font_size_pt = kPlotFontPt;
  }
  ~Composer() override { cairo_surface_destroy(surface_); }
  Composer(const Composer&) = delete;
  Composer& operator=(const Composer&) = delete;

  bool ok() const { return cairo_surface_status(surface_) == CAIRO_STATUS_SUCCESS; }

  bool Compose(const ViewerState& state, std::string& error) override {
    const std::size_t k = std::min(state.sample, nav_.size() - 1);
    const double t = nav_.TimeOf(k);
    if (!video_->Draw(t, error)) return false;
    cairo_surface_flush(surface_);
    std::uint8_t* data = cairo_image_surface_get_data(surface_);
    const int stride = cairo_image_surface_get_stride(surface_);
    const PixelRect& c = layout_.composite;
    for (int row = 0; row < c.height; ++row) {
      std::memcpy(data + static_cast<std::size_t>(c.y + row) * stride + static_cast<std::size_t>(c.x) * 4,
                  video_->pixels() + static_cast<std::size_t>(row) * video_->stride(), static_cast<std::size_t>(c.width) * 4);
    }
    const PixelRect& f = layout_.forces;
    std::uint8_t* forces_origin = data + static_cast<std::size_t>(f.y) * stride + static_cast<std::size_t>(f.x) * 4;
    for (int row = 0; row < f.height; ++row) std::memset(forces_origin + static_cast<std::size_t>(row) * stride, 0xff, static_cast<std::size_t>(f.width) * 4);
    error = render::DrawFigureArgb32(forces_.Forces(t), forces_render_, {forces_origin, f.width, f.height, stride},
                                     &forces_areas_);
    if (!error.empty()) return false;
    for (render::PlotArea& area : forces_areas_) {
      area.left_px += f.x;
      area.top_px += f.y;
    }
    cairo_surface_mark_dirty(surface_);

    cairo_t* cr = cairo_create(surface_);
    DrawPanel(cr, state, k);
    DrawSlider(cr, k);
    if (state.prompt) DrawPrompt(cr, *state.prompt);
    if (state.help) DrawHelp(cr);
    const cairo_status_t status = cairo_status(cr);
    cairo_destroy(cr);
    cairo_surface_flush(surface_);
    if (status != CAIRO_STATUS_SUCCESS) {
      error = cairo_status_to_string(status);
      return false;
    }
    return true;
  }

  const std::uint8_t* pixels() const override { return cairo_image_surface_get_data(surface_); }
  int stride() const override { return cairo_image_surface_get_stride(surface_); }
  const ViewerLayout& layout() const override { return layout_; }

  render::Image ToImage() const override {
    render::Image image;
    image.width = cairo_image_surface_get_width(surface_);
    image.height = cairo_image_surface_get_height(surface_);
    image.rgba.resize(static_cast<std::size_t>(image.width) * image.height * 4);
    const std::uint8_t* data = pixels();
    for (int y = 0; y < image.height; ++y) {
      const auto* row = reinterpret_cast<const std::uint32_t*>(data + static_cast<std::size_t>(y) * stride());
      std::uint8_t* out = image.rgba.data() + static_cast<std::size_t>(y) * image.width * 4;
      for (int x = 0; x < image.width; ++x) {
        const std::uint32_t w = row[x];  // opaque: premultiplied is straight
        out[4 * x + 0] = static_cast<std::uint8_t>(w >> 16);
        out[4 * x + 1] = static_cast<std::uint8_t>(w >> 8);
        out[4 * x + 2] = static_cast<std::uint8_t>(w);
        out[4 * x + 3] = 255;
      }
    }
    return image;
  }

  std::optional<double> TimeAt(double x, double y) const override {
    const PixelRect& s = layout_.slider;
    if (s.Contains(x, y)) {
      const PixelRect& track = layout_.track;
      const double share = std::clamp((x - track.x) / track.width, 0.0, 1.0);
      return nav_.TimeOf(0) + share * (nav_.TimeOf(nav_.size() - 1) - nav_.TimeOf(0));
    }
    for (const render::PlotArea& area : forces_areas_) {
      if (area.Contains(x, y)) return area.XAt(x);
    }
    if (layout_.composite.Contains(x, y)) return video_->TimeAt(x - layout_.composite.x, y - layout_.composite.y);
    return std::nullopt;
  }

 private:
  void DrawPanel(cairo_t* cr, const ViewerState& state, std::size_t k) {
    const PixelRect& p = layout_.panel;
    cairo_save(cr);
    cairo_rectangle(cr, p.x, p.y, p.width, p.height);
    cairo_clip(cr);
    SetColor(cr, 0.97, 0.97, 0.96);
    cairo_paint(cr);
    SetColor(cr, 0.75, 0.75, 0.75);
    cairo_set_line_width(cr, 1.0);
    cairo_move_to(cr, p.x + 0.5, p.y);
    cairo_line_to(cr, p.x + 0.5, p.y + p.height);
    cairo_stroke(cr);

    // The text fits the panel's width: 46 monospace columns (DejaVu Sans Mono advances 0.6 em).
    const double size = std::clamp(p.width / (46 * 0.6), 8.0, 16.0);
    const double line = std::round(size * 1.2);
    const double x = p.x + 8.0;
    double y = p.y + line;
    const double bottom = p.y + p.height - 2.5 * line;  // room for the status lines
    const std::vector<PanelLine> lines = NumbersAt(a_, nav_, k);
    for (std::size_t i = 0; i < lines.size(); ++i) {
      if (y > bottom - line && i + 1 < lines.size()) {
        SetColor(cr, 0.5, 0.1, 0.1);
        Text(cr, kMono, size, false, x, y, fmt::format("... {} more lines", lines.size() - i));
        break;
      }
      const PanelLine& l = lines[i];
      if (l.kind == PanelLine::Kind::kHeading) {
        if (i > 0) y += 0.25 * line;
        SetColor(cr, 0.05, 0.2, 0.45);
      } else if (l.kind == PanelLine::Kind::kWarning) {
        SetColor(cr, 0.7, 0.1, 0.05);
      } else {
        SetColor(cr, 0.1, 0.1, 0.1);
      }
      Text(cr, kMono, size, l.kind == PanelLine::Kind::kHeading, x, y, l.text);
      y += line;
    }
    SetColor(cr, 0.1, 0.1, 0.1);
    Text(cr, kMono, size, true, x, p.y + p.height - 1.6 * line,
         fmt::format("{} x{:g}   h: help", state.playing ? "playing" : "paused", state.speed));
    if (!state.message.empty()) {
      SetColor(cr, 0.7, 0.1, 0.05);
      Text(cr, kMono, size, false, x, p.y + p.height - 0.5 * line, state.message);
    }
    cairo_restore(cr);
  }

  void DrawSlider(cairo_t* cr, std::size_t k) {
    const PixelRect& s = layout_.slider;
    const PixelRect& track = layout_.track;
    SetColor(cr, 0.9, 0.9, 0.88);
    cairo_rectangle(cr, s.x, s.y, s.width, s.height);
    cairo_fill(cr);
    const double t0 = nav_.TimeOf(0), span = std::max(nav_.TimeOf(nav_.size() - 1) - t0, 1e-9);
    const auto x_of = [&](std::size_t sample) { return track.x + (nav_.TimeOf(sample) - t0) / span * track.width; };
    // Flagged intervals above the track (red), contact events as ticks below it.
    SetColor(cr, 0.85, 0.15, 0.15, 0.55);
    for (const FlaggedInterval& flag : nav_.flagged()) {
      const double x0 = x_of(flag.samples.begin), x1 = x_of(std::min(flag.samples.end, nav_.size() - 1));
      cairo_rectangle(cr, x0, track.y, std::max(x1 - x0, 1.0), track.height * 0.35);
    }
    cairo_fill(cr);
    SetColor(cr, 0.6, 0.6, 0.6);
    cairo_rectangle(cr, track.x, track.y + track.height * 0.4, track.width, track.height * 0.2);
    cairo_fill(cr);
    SetColor(cr, 0.25, 0.25, 0.25);
    cairo_set_line_width(cr, 1.0);
    for (const EventMark& event : nav_.events()) {
      const double x = std::round(x_of(event.sample)) + 0.5;
      cairo_move_to(cr, x, track.y + track.height * 0.65);
      cairo_line_to(cr, x, track.y + track.height);
    }
    cairo_stroke(cr);
    const double knob = x_of(k);
    SetColor(cr, 0.8, 0.1, 0.1);
    cairo_rectangle(cr, knob - 3.0, s.y + 2.0, 6.0, s.height - 4.0);
    cairo_fill(cr);
    const double size = std::clamp(s.height * 0.32, 9.0, 16.0);
    SetColor(cr, 0.1, 0.1, 0.1);
    Text(cr, kSans, size, false, s.x + 6.0, s.y + s.height * 0.5 + size * 0.35, fmt::format("{:.2f} s", t0));
    const std::string end = fmt::format("{:.2f} s", t0 + span);
    cairo_set_font_size(cr, size);
    Text(cr, kSans, size, false, s.x + s.width - 6.0 - TextWidth(cr, end), s.y + s.height * 0.5 + size * 0.35, end);
  }

  void DrawPrompt(cairo_t* cr, const std::string& typed) {
    const double size = 18.0, w = 420.0, h = 48.0;
    const double x = layout_.composite.x + (layout_.composite.width - w) / 2, y = layout_.composite.y + 40.0;
    SetColor(cr, 0.1, 0.1, 0.15, 0.9);
    cairo_rectangle(cr, x, y, w, h);
    cairo_fill(cr);
    SetColor(cr, 1.0, 1.0, 1.0);
    Text(cr, kMono, size, false, x + 14.0, y + h / 2 + size * 0.35, fmt::format("go to t [s]: {}_", typed));
  }

  void DrawHelp(cairo_t* cr) {
    const std::vector<KeyBinding>& keys = KeyBindings();
    const double size = 15.0, line = 22.0;
    const PixelRect& c = layout_.composite;
    const double w = std::min(760.0, c.width - 40.0), h = line * (keys.size() + 2.5);
    const double x = c.x + (c.width - w) / 2, y = c.y + std::max(10.0, (c.height - h) / 2);
    SetColor(cr, 0.08, 0.08, 0.12, 0.88);
    cairo_rectangle(cr, x, y, w, h);
    cairo_fill(cr);
    SetColor(cr, 1.0, 1.0, 1.0);
    Text(cr, kSans, size + 2, true, x + 16, y + line, "zmpkit view: keys");
    for (std::size_t i = 0; i < keys.size(); ++i) {
      const double row = y + line * (i + 2.2);
      SetColor(cr, 1.0, 0.85, 0.4);
      Text(cr, kMono, size, true, x + 16, row, keys[i].keys);
      SetColor(cr, 1.0, 1.0, 1.0);
      Text(cr, kSans, size, false, x + 16 + 0.6 * size * 31, row, keys[i].what);
    }
  }

  const ZmpAnalysis& a_;
  const Navigation& nav_;
  ViewerLayout layout_;
  std::unique_ptr<render::VideoFrameRenderer> video_;
  render::FrameScenes forces_;
  render::RenderOptions forces_render_;
  std::vector<render::PlotArea> forces_areas_;  // in frame pixels
  cairo_surface_t* surface_;
};

}  // namespace

ViewerLayout LayOutViewer(int width, int height) {
  ViewerLayout l;
  const int panel_w = Even(width / 4.0);
  const int slider_h = std::max(24, height / 18);
  const int composite_w = width - panel_w;
  const int composite_h = Even((height - slider_h) * 0.7);
  l.composite = {0, 0, composite_w, composite_h};
  l.forces = {0, composite_h, composite_w, height - slider_h - composite_h};
  l.panel = {composite_w, 0, panel_w, height - slider_h};
  l.slider = {0, height - slider_h, width, slider_h};
  // The track leaves room for the time labels at both ends.
  const int label_w = std::max(70, width / 16);
  l.track = {label_w, l.slider.y + slider_h / 4, width - 2 * label_w, slider_h / 2};
  return l;
}

std::string CheckComposerOptions(const ComposerOptions& options) {
  if (options.width < 640 || options.height < 360 || options.width > 4096 || options.height > 2304 ||
      options.width % 2 != 0 || options.height % 2 != 0) {
    return fmt::format("the viewer's frame must have even sides from 640 x 360 to 4096 x 2304, not {} x {}",
                       options.width, options.height);
  }
  return {};
}

std::unique_ptr<FrameComposer> FrameComposer::Create(const Trial& trial, const ZmpAnalysis& analysis,
                                                     const Navigation& navigation, const ComposerOptions& options,
                                                     DiagnosticSink& sink, const std::string& path) {
  const auto fail = [&sink, &path](const std::string& message) -> std::unique_ptr<FrameComposer> {
    sink.Report(Diagnostic{Severity::kError, path, 0, 0, "", message});
    return nullptr;
  };
  if (const std::string problem = CheckComposerOptions(options); !problem.empty()) return fail(problem);
  const ViewerLayout layout = LayOutViewer(options.width, options.height);
  render::VideoOptions video;
  video.layout = render::VideoLayout::kComposite;
  video.width = layout.composite.width;
  video.height = layout.composite.height;
  video.camera = options.camera;
  video.follow = options.follow;
  video.history_s = options.history_s;
  video.plot_span_s = options.plot_span_s;
  std::unique_ptr<render::VideoFrameRenderer> renderer =
      render::VideoFrameRenderer::Create(trial, analysis, video, sink, path);
  if (!renderer) return nullptr;
  render::FrameSceneOptions forces;
  forces.width_px = layout.forces.width;
  forces.height_px = layout.forces.height;
  forces.dpi = std::clamp(layout.forces.height / 5.0, 90.0, 200.0);
  forces.history_s = options.history_s;
  forces.plot_span_s = options.plot_span_s;
  forces.time_in_title = false;
  if (const std::string problem = render::CheckFrameSceneOptions(analysis, forces); !problem.empty()) return fail(problem);
  auto composer = std::make_unique<Composer>(analysis, navigation, options, std::move(renderer), forces);
  if (!composer->ok()) return fail(fmt::format("cannot make a {} x {} frame", options.width, options.height));
  return composer;
}

}  // namespace zmpkit::viewer
