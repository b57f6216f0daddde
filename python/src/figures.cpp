// zmpkit.figures and zmpkit.Figure: the 2-D figure set of an analysis (render/figures.h), each figure
// drawn by the library's cairo renderer to PNG, PDF or SVG (files or bytes; a notebook shows
// `_repr_png_`), with the numbers behind it as CSV. Fig.1 (the robot in 3-D) needs the trial and is
// `zmpkit figures`' only.

#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "bindings.h"
#include "zmpkit/render/cairo_renderer.h"
#include "zmpkit/render/figures.h"

namespace zmpkit::python {
namespace {

struct FigureHandle {
  std::shared_ptr<const render::FigureWithData> figure;
};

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
  {
    py::gil_scoped_release unlocked;
    bytes = render::RenderToBytes(h.figure->figure, format, options);
  }
  if (bytes.empty()) throw py::value_error(render::CheckRenderable(h.figure->figure, format, options));
  return py::bytes(bytes);
}

void Save(const FigureHandle& h, const std::filesystem::path& path, double dpi) {
  const render::ImageFormat format = FormatNamed(path.extension().string().substr(path.has_extension() ? 1 : 0));
  const render::RenderOptions options = Options(dpi);
  CollectingSink sink;
  bool ok = false;
  {
    py::gil_scoped_release unlocked;
    ok = render::RenderFigure(h.figure->figure, format, path, options, sink);
  }
  if (!ok) RaiseWithDiagnostics("cannot draw " + path.string(), sink.diagnostics());
}

void WriteText(const std::filesystem::path& path, const std::string& text) {
  py::module_::import("pathlib").attr("Path")(path).attr("write_bytes")(py::bytes(text));
}

py::dict Figures(const AnalysisHandle& a, const std::optional<std::filesystem::path>& out,
                 const std::vector<std::string>& formats, double dpi, const std::string& column,
                 const std::optional<std::pair<double, double>>& window) {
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
  for (render::FigureWithData& figure : set.figures) {
    const std::string name = figure.figure.name;
    figures[py::str(name)] = FigureHandle{std::make_shared<const render::FigureWithData>(std::move(figure))};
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
        {
          py::gil_scoped_release unlocked;
          ok = render::RenderFigure(h.figure->figure, format, file, options, sink);
        }
        if (!ok) RaiseWithDiagnostics("cannot draw " + file.string(), sink.diagnostics());
      }
      std::filesystem::path csv = stem;
      csv += ".csv";
      WriteText(csv, render::FigureCsv(*h.figure));
    }
  }
  // A figure without its data (no foot sensors: no Fig.6) is left out, as zmpkit figures notes.
  for (const std::string& reason : set.skipped) {
    Diagnostic note{Severity::kNote, a.analysis->trial_name, 0, 0, "", "skipped " + reason};
    if (PyErr_WarnEx(WarningType().ptr(), Format(note).c_str(), 2) != 0) throw py::error_already_set();
  }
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
        py::arg("column") = "single", py::arg("window") = py::none(),
        "The 2-D figure set of an analysis (zmpkit figures without Fig.1, which needs the trial's 3-D scene) as "
        "a dict of name -> Figure. With out, also writes each figure in each of formats (png, pdf, svg; PNG at "
        "dpi) and its CSV there, as zmpkit figures does. column \"single\" (84 mm) or \"double\" (174 mm); window "
        "(t0, t1) [s] limits the time plots. Figures without data are left out, each with a ZmpkitWarning naming why.");
}

}  // namespace zmpkit::python
