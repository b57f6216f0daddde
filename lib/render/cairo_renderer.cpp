#include "zmpkit/render/cairo_renderer.h"

#include <cairo-pdf.h>
#include <cairo-svg.h>
#include <cairo.h>

#include <cctype>
#include <cmath>
#include <map>

#include <fmt/format.h>

#include "render/cairo_image.h"
#include "render/draw_figure.h"
#include "render/file_output.h"
#include "render/layout.h"
#include "render/painter.h"
#include "render/png_encoder.h"
#include "render/svg_compact.h"
#include "render/text.h"

namespace zmpkit::render {

namespace {

// cairo's image surfaces stop at 32767 pixels a side.
constexpr double kMaxPixels = 32767.0;
// Written as both dates of every PDF, so a PDF depends on its figure only.
constexpr const char* kFixedPdfDate = "2000-01-01T00:00:00Z";

double PixelsPerPoint(double dpi) { return dpi / 72.0; }

int Pixels(double mm, double dpi) { return static_cast<int>(std::lround(mm / 25.4 * dpi)); }

cairo_status_t AppendToString(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

// What a rendering produced: the bytes, or why there are none.
struct Rendered {
  std::string bytes;
  std::string error;
};

// Paints `figure` on a new ARGB32 surface at options.dpi (the caller destroys it), or returns
// nullptr with the reason in `error`. The options are checked already.
cairo_surface_t* PaintRaster(const Figure& figure, const RenderOptions& options, std::string& error) {
  cairo_surface_t* surface = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, Pixels(figure.width_mm, options.dpi),
                                                        Pixels(figure.height_mm, options.dpi));
  cairo_t* cr = cairo_create(surface);
  cairo_scale(cr, PixelsPerPoint(options.dpi), PixelsPerPoint(options.dpi));
  error = DrawFigure(cr, figure, options, PixelsPerPoint(options.dpi));
  cairo_destroy(cr);
  if (error.empty()) return surface;
  cairo_surface_destroy(surface);
  return nullptr;
}

// cairo numbers an SVG's top group by a counter shared by every surface the process makes
// ("surface42"); numbering those ids by first appearance makes the file depend on the figure only.
std::string RenumberSurfaceIds(const std::string& svg) {
  constexpr std::string_view kWord = "surface";
  std::string out;
  out.reserve(svg.size());
  std::map<std::string, int> numbers;
  std::size_t i = 0;
  for (std::size_t found = svg.find(kWord); found != std::string::npos; found = svg.find(kWord, i)) {
    const std::size_t digits = found + kWord.size();
    std::size_t end = digits;
    while (end < svg.size() && std::isdigit(static_cast<unsigned char>(svg[end]))) ++end;
    out.append(svg, i, digits - i);
    if (end > digits) {
      const auto entry = numbers.emplace(svg.substr(digits, end - digits), static_cast<int>(numbers.size()) + 1);
      out += std::to_string(entry.first->second);
    }
    i = end;
  }
  out.append(svg, i, std::string::npos);
  return out;
}

Rendered DrawVector(const Figure& figure, ImageFormat format, const RenderOptions& options) {
  Rendered out;
  const double width = figure.width_mm * kPointsPerMm;
  const double height = figure.height_mm * kPointsPerMm;
  cairo_surface_t* surface = nullptr;
  if (format == ImageFormat::kPdf) {
    surface = cairo_pdf_surface_create_for_stream(AppendToString, &out.bytes, width, height);
    cairo_pdf_surface_set_metadata(surface, CAIRO_PDF_METADATA_CREATE_DATE, kFixedPdfDate);
    cairo_pdf_surface_set_metadata(surface, CAIRO_PDF_METADATA_MOD_DATE, kFixedPdfDate);
    cairo_pdf_surface_set_metadata(surface, CAIRO_PDF_METADATA_CREATOR, "zmpkit");
    if (!figure.title.empty()) {
      cairo_pdf_surface_set_metadata(surface, CAIRO_PDF_METADATA_TITLE, SanitizeUtf8(figure.title).c_str());
    }
  } else {
    surface = cairo_svg_surface_create_for_stream(AppendToString, &out.bytes, width, height);
    cairo_svg_surface_restrict_to_version(surface, CAIRO_SVG_VERSION_1_1);
    cairo_svg_surface_set_document_unit(surface, CAIRO_SVG_UNIT_PT);
  }
  cairo_t* cr = cairo_create(surface);
  out.error = DrawFigure(cr, figure, options, PixelsPerPoint(kVectorDecimationDpi));
  cairo_destroy(cr);
  cairo_surface_finish(surface);
  const cairo_status_t status = cairo_surface_status(surface);
  cairo_surface_destroy(surface);
  if (out.error.empty() && status != CAIRO_STATUS_SUCCESS) out.error = cairo_status_to_string(status);
  if (!out.error.empty()) out.bytes.clear();
  if (format == ImageFormat::kSvg) out.bytes = RoundSvgPathNumbers(RenumberSurfaceIds(out.bytes), 2);
  return out;
}

Rendered DrawBytes(const Figure& figure, ImageFormat format, const RenderOptions& options) {
  Rendered out;
  out.error = CheckRenderable(figure, format, options);
  if (!out.error.empty()) return out;
  if (format != ImageFormat::kPng) return DrawVector(figure, format, options);
  cairo_surface_t* surface = PaintRaster(figure, options, out.error);
  if (surface == nullptr) return out;
  out.bytes = EncodePng(surface);
  cairo_surface_destroy(surface);
  if (out.bytes.empty()) out.error = "the PNG could not be encoded";
  return out;
}

}  // namespace

std::string_view Extension(ImageFormat format) {
  switch (format) {
    case ImageFormat::kPng:
      return "png";
    case ImageFormat::kPdf:
      return "pdf";
    case ImageFormat::kSvg:
      return "svg";
  }
  return "";
}

std::optional<ImageFormat> FormatFromExtension(std::string_view extension) {
  if (!extension.empty() && extension.front() == '.') extension.remove_prefix(1);
  std::string lower(extension);
  for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  for (const ImageFormat format : {ImageFormat::kPng, ImageFormat::kPdf, ImageFormat::kSvg}) {
    if (lower == Extension(format)) return format;
  }
  return std::nullopt;
}

std::string CheckRenderable(const Figure& figure, ImageFormat format, const RenderOptions& options) {
  const auto positive = [](double value) { return std::isfinite(value) && value > 0.0; };
  if (!positive(figure.width_mm) || !positive(figure.height_mm)) {
    return fmt::format("the figure's size must be positive, not {} x {} mm", figure.width_mm, figure.height_mm);
  }
  if (!positive(options.font_size_pt)) {
    return fmt::format("the font size must be positive, not {}", options.font_size_pt);
  }
  if (format == ImageFormat::kPng) {
    if (!positive(options.dpi)) return fmt::format("the resolution must be positive, not {} dpi", options.dpi);
    const double width = figure.width_mm / 25.4 * options.dpi;
    const double height = figure.height_mm / 25.4 * options.dpi;
    if (std::lround(width) < 1 || std::lround(height) < 1 || width > kMaxPixels || height > kMaxPixels) {
      return fmt::format("{:.0f} x {:.0f} pixels is outside 1..{:.0f} a side", width, height, kMaxPixels);
    }
  }
  return {};
}

bool RenderFigure(const Figure& figure, ImageFormat format, const std::filesystem::path& path,
                  const RenderOptions& options, DiagnosticSink& sink) {
  const Rendered rendered = DrawBytes(figure, format, options);
  if (!rendered.error.empty()) {
    sink.Error(path.string(), 0, 0, fmt::format("cannot render figure '{}': {}", figure.name, rendered.error));
    return false;
  }
  if (const std::string error = WriteFileBytes(path, rendered.bytes); !error.empty()) {
    sink.Error(path.string(), 0, 0, fmt::format("cannot write {} figure: {}", Extension(format), error));
    return false;
  }
  return true;
}

std::string RenderToBytes(const Figure& figure, ImageFormat format, const RenderOptions& options) {
  return DrawBytes(figure, format, options).bytes;
}

std::optional<PageArea> ImageArea(const Figure& figure, const RenderOptions& options) {
  if (!CheckRenderable(figure, ImageFormat::kPdf, options).empty()) return std::nullopt;
  // Text is measured in points, whatever the surface: a one-pixel one serves.
  cairo_surface_t* surface = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, 1, 1);
  cairo_t* cr = cairo_create(surface);
  SetUnhintedFonts(cr);
  const CairoTextMeasure measure(cr, options.font_family);
  const FigureLayout layout = LayOutFigure(figure, options.font_size_pt, PixelsPerPoint(kVectorDecimationDpi), measure);
  cairo_destroy(cr);
  cairo_surface_destroy(surface);
  const Rect& area = layout.image_area;
  return PageArea{area.left / kPointsPerMm, area.top / kPointsPerMm, area.width / kPointsPerMm,
                  area.height / kPointsPerMm};
}

Image RenderToImage(const Figure& figure, const RenderOptions& options) {
  if (!CheckRenderable(figure, ImageFormat::kPng, options).empty()) return {};
  std::string error;
  cairo_surface_t* surface = PaintRaster(figure, options, error);
  if (surface == nullptr) return {};
  Image image = ImageFromArgb32(surface);
  cairo_surface_destroy(surface);
  return image;
}

}  // namespace zmpkit::render
