// zmpkit.figures and zmpkit.Figure: the figure set of an analysis (render/figures.h) with Fig.1, the
// robot in 3-D (render/robot_figure.h), each figure drawn by the library's cairo renderer to PNG, PDF
// or SVG (files or bytes; a notebook shows `_repr_png_`), with the numbers behind it as CSV.

#include <functional>

#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "bindings.h"
#include "zmpkit/render/cairo_renderer.h"
#include "zmpkit/render/figures.h"
#include "zmpkit/render/robot_figure.h"

namespace zmpkit::python {
namespace {

struct FigureHandle {
  std::shared_ptr<const render::FigureWithData> figure;
  /// Fig.1 only: the figure with its 3-D image drawn at an image dpi (nullopt + reason when it cannot
  /// be). Its image is raster, so each format and dpi redraws it at the resolution zmpkit figures
  /// uses for them (RobotFigureImageDpi): the bytes are the CLI's. `figure` is the one for a PNG at the default dpi.
  std::function<std::optional<render::FigureWithData>(double image_dpi, std::string& reason)> redraw;
};

// The figure to draw in `format` at `options`: the handle's own, or Fig.1 redrawn into `holder`.
const render::Figure& FigureFor(const FigureHandle& h, render::ImageFormat format, const render::RenderOptions& options,
                                std::optional<render::FigureWithData>& holder) {
  if (!h.redraw) return h.figure->figure;
  const double image_dpi = render::RobotFigureImageDpi(format, options);
  if (image_dpi == render::RobotFigureImageDpi(render::ImageFormat::kPng, render::RenderOptions{})) return h.figure->figure;
  std::string reason;
  holder = h.redraw(image_dpi, reason);
  if (!holder) throw py::value_error("cannot draw " + h.figure->figure.name + ": " + reason);
  return holder->figure;
}

render::ImageFormat FormatNamed(const std::string& name) {
  const std::optional<render::ImageFormat> format = render::FormatFromExtension(name);
  if (!format) throw py::value_error("'" + name + "' is not a format; expected png, pdf or svg");
  return *format;
}

render::RenderOptions Options(double dpi) {
  // The CLI's --dpi range.
  if (!(dpi >= 30.0 && dpi <= 1200.0)) throw py::value_error("dpi: " + std::to_string(dpi) + " is not in [30, 1200]");
  render::RenderOptions options;
  options.dpi = dpi;
  return options;
}

py::bytes Render(const FigureHandle& h, render::ImageFormat format, double dpi) {
  const render::RenderOptions options = Options(dpi);
  std::string bytes;
  std::optional<render::FigureWithData> holder;
  const render::Figure* figure = nullptr;
  {
    py::gil_scoped_release unlocked;
    figure = &FigureFor(h, format, options, holder);
    bytes = render::RenderToBytes(*figure, format, options);
  }
  if (bytes.empty()) throw py::value_error(render::CheckRenderable(*figure, format, options));
  return py::bytes(bytes);
}

void Save(const FigureHandle& h, const std::filesystem::path& path, double dpi) {
  const render::ImageFormat format = FormatNamed(path.extension().string().substr(path.has_extension() ? 1 : 0));
  const render::RenderOptions options = Options(dpi);
  CollectingSink sink;
  bool ok = false;
  std::optional<render::FigureWithData> holder;
  {
    py::gil_scoped_release unlocked;
    ok = render::RenderFigure(FigureFor(h, format, options, holder), format, path, options, sink);
  }
  if (!ok) RaiseWithDiagnostics("cannot draw " + path.string(), sink.diagnostics());
}

void Warn(const std::string& trial_name, const std::string& text) {
  Diagnostic note{Severity::kNote, trial_name, 0, 0, "", text};
  if (PyErr_WarnEx(WarningType().ptr(), Format(note).c_str(), 3) != 0) throw py::error_already_set();
}

// Fig.1 as zmpkit figures makes it (cli/figures.cpp), or nullopt after a warning saying why it was
// skipped. The scene builder keeps the trial's model; the closure keeps the trial and the analysis.
std::optional<FigureHandle> Fig1(const AnalysisHandle& a, double t, const std::string& camera, const std::string& column) {
  if (!a.trial) return std::nullopt;
  const std::optional<render::CameraPreset> preset = render::CameraPresetFromString(camera);
  if (!preset) throw py::value_error("fig1_camera: '" + camera + "' is not a camera preset");
  render::RobotFigureOptions options;
  options.t = t;
  options.preset = *preset;
  options.column = column == "double" ? render::FigureSetOptions::Column::kDouble : render::FigureSetOptions::Column::kSingle;
  CollectingSink notes;
  std::optional<render::RobotSceneBuilder> builder;
  {
    py::gil_scoped_release unlocked;
    builder = render::RobotSceneBuilder::Create(a.trial->trial, *a.analysis, notes, a.trial_path);
  }
  for (const Diagnostic& d : notes.diagnostics()) {
    if (PyErr_WarnEx(WarningType().ptr(), Format(d).c_str(), 3) != 0) throw py::error_already_set();
  }
  const std::string name = a.analysis->trial_name;
  if (!builder) {
    Warn(name, std::string("skipped ") + render::kFig1Name + ": the 3-D scene cannot be made (see above)");
    return std::nullopt;
  }
  FigureHandle h;
  h.redraw = [builder = std::make_shared<const render::RobotSceneBuilder>(std::move(*builder)), analysis = a.analysis,
              trial = a.trial, options](double image_dpi, std::string& reason) {
    return render::BuildRobotModelFigure(*builder, *analysis, options, render::RenderOptions{}, image_dpi, reason);
  };
  std::string reason;
  std::optional<render::FigureWithData> figure;
  {
    py::gil_scoped_release unlocked;
    figure = h.redraw(render::RobotFigureImageDpi(render::ImageFormat::kPng, render::RenderOptions{}), reason);
  }
  if (!figure) {
    Warn(name, std::string("skipped ") + render::kFig1Name + ": " + reason);
    return std::nullopt;
  }
  h.figure = std::make_shared<const render::FigureWithData>(std::move(*figure));
  return h;
}

void WriteText(const std::filesystem::path& path, const std::string& text) {
  py::module_::import("pathlib").attr("Path")(path).attr("write_bytes")(py::bytes(text));
}

py::dict Figures(const AnalysisHandle& a, const std::optional<std::filesystem::path>& out,
                 const std::vector<std::string>& formats, double dpi, const std::string& column,
                 const std::optional<std::pair<double, double>>& window, bool fig1, std::optional<double> fig1_time,
                 const std::string& fig1_camera) {
  render::FigureSetOptions set_options;
  if (column != "single" && column != "double") throw py::value_error("column: expected \"single\" or \"double\"");
  set_options.column = column == "double" ? render::FigureSetOptions::Column::kDouble : render::FigureSetOptions::Column::kSingle;
  if (window) {
    if (!(window->first < window->second)) throw py::value_error("window: two times (t0, t1) with t0 < t1");
    set_options.t_begin = window->first;
    set_options.t_end = window->second;
  }
  std::vector<render::ImageFormat> chosen;
  for (const std::string& name : formats) chosen.push_back(FormatNamed(name));
  const render::RenderOptions options = Options(dpi);
  render::FigureSet set;
  {
    py::gil_scoped_release unlocked;
    set = render::BuildFigureSet(*a.analysis, set_options);
  }
  py::dict figures;
  if (fig1) {
    if (std::optional<FigureHandle> h = Fig1(a, fig1_time.value_or(std::numeric_limits<double>::quiet_NaN()), fig1_camera, column)) {
      figures[py::str(render::kFig1Name)] = std::move(*h);
    }
  }
  for (render::FigureWithData& figure : set.figures) {
    const std::string name = figure.figure.name;
    figures[py::str(name)] = FigureHandle{std::make_shared<const render::FigureWithData>(std::move(figure)), {}};
  }
  if (out) {
    std::filesystem::create_directories(*out);
    for (const auto& entry : figures) {
      const FigureHandle& h = entry.second.cast<const FigureHandle&>();
      const std::filesystem::path stem = *out / h.figure->figure.name;
      for (render::ImageFormat format : chosen) {
        std::filesystem::path file = stem;
        file += "." + std::string(render::Extension(format));
        CollectingSink sink;
        bool ok = false;
        std::optional<render::FigureWithData> holder;
        {
          py::gil_scoped_release unlocked;
          ok = render::RenderFigure(FigureFor(h, format, options, holder), format, file, options, sink);
        }
        if (!ok) RaiseWithDiagnostics("cannot draw " + file.string(), sink.diagnostics());
      }
      std::filesystem::path csv = stem;
      csv += ".csv";
      WriteText(csv, render::FigureCsv(*h.figure));
    }
  }
  // A figure without its data (no foot sensors: no Fig.6) is left out, as zmpkit figures notes.
  for (const std::string& reason : set.skipped) Warn(a.analysis->trial_name, "skipped " + reason);
  return figures;
}

}  // namespace

void RegisterFigures(py::module_& m) {
  py::class_<FigureHandle>(m, "Figure",
                           "One figure of the set, as data (panels, lines, notes); drawn by the library's renderer "
                           "on demand. A notebook shows it as a PNG (_repr_png_, 100 dpi).")
      .def_property_readonly("name", [](const FigureHandle& h) { return h.figure->figure.name; },
                             "The file stem: \"fig3_reference_zmp\", ...")
      .def_property_readonly("csv", [](const FigureHandle& h) { return render::FigureCsv(*h.figure); },
                             "The numbers behind it, as the CSV zmpkit figures writes")
      .def("png", [](const FigureHandle& h, double dpi) { return Render(h, render::ImageFormat::kPng, dpi); },
           py::arg("dpi") = 100.0, "The figure as PNG bytes at dpi")
      .def("svg", [](const FigureHandle& h) { return Render(h, render::ImageFormat::kSvg, 300.0); },
           "The figure as SVG bytes")
      .def("pdf", [](const FigureHandle& h) { return Render(h, render::ImageFormat::kPdf, 300.0); },
           "The figure as PDF bytes")
      .def("save", &Save, py::arg("path"), py::arg("dpi") = 300.0,
           "Draws it to path, the format by its extension (.png, .pdf, .svg); raises ZmpkitError when it cannot be written")
      .def("_repr_png_", [](const FigureHandle& h) { return Render(h, render::ImageFormat::kPng, 100.0); },
           "PNG bytes at 100 dpi, for Jupyter")
      .def("__repr__", [](const FigureHandle& h) { return "<zmpkit.Figure " + h.figure->figure.name + ">"; });

  m.def("figures", &Figures, py::arg("analysis"), py::arg("out") = py::none(), py::kw_only(),
        py::arg("formats") = std::vector<std::string>{"png", "pdf", "svg"}, py::arg("dpi") = 300.0,
        py::arg("column") = "single", py::arg("window") = py::none(), py::arg("fig1") = true,
        py::arg("fig1_time") = py::none(), py::arg("fig1_camera") = "three-quarter",
        "The figure set of an analysis, as zmpkit figures makes it, as a dict of name -> Figure: Fig.1 "
        "(fig1_robot_model, the robot in 3-D at fig1_time [s], None: the first valid sample, seen from the "
        "fig1_camera preset; fig1=False leaves it out) and the 2-D figures. With out, also writes each figure in "
        "each of formats (png, pdf, svg; PNG at dpi) and its CSV there, as zmpkit figures does. column \"single\" "
        "(84 mm) or \"double\" (174 mm); window (t0, t1) [s] limits the time plots. Figures without data are left "
        "out, each with a ZmpkitWarning naming why. Fig.1's 3-D image is raster: each format and dpi redraws it "
        "at the resolution the CLI uses for them.");
}

}  // namespace zmpkit::python
