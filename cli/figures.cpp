// `zmpkit figures TRIAL --out DIR`: the figure set of one trial (lib/render): the paper's Fig.1 (the
// robot in 3-D), Fig.3, 4, 6 and 7 and the top view, stability margin, foot forces and ZMP error, each as PNG, PDF and SVG with
// the numbers behind it as CSV. The analysis settings are the same options as `zmpkit analyze`.

#include <cerrno>
#include <filesystem>
#include <limits>
#include <fstream>
#include <memory>
#include <string>
#include <system_error>
#include <vector>

#include <fmt/format.h>

#include "analysis_options.h"
#include "exit_codes.h"
#include "verbs.h"
#include "zmpkit/render/cairo_renderer.h"
#include "zmpkit/render/figures.h"
#include "zmpkit/render/robot_figure.h"

namespace zmpkit::cli {
namespace {

struct FiguresCommand {
  AnalysisCommandLine analysis;
  std::string out;
  std::vector<std::string> formats{"png", "pdf", "svg"};
  double dpi{300.0};
  std::string column{"single"};
  std::vector<double> window;
  double fig1_time{std::numeric_limits<double>::quiet_NaN()};
  std::string fig1_camera{"three-quarter"};
};

bool WriteText(const std::filesystem::path& path, const std::string& text, CollectingSink& sink) {
  errno = 0;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
  out.flush();
  if (!out) {
    const std::string why = errno != 0 ? std::error_code(errno, std::generic_category()).message() : "write failed";
    sink.Error(path.string(), 0, 0, "cannot write csv: " + why);
  }
  return static_cast<bool>(out);
}

// Fig.1 (robot_figure.h), its 3-D image drawn for each format at that format's resolution, and its
// CSV; a trial it cannot be drawn for is skipped with a note, as the set's figures are.
bool WriteFig1(const FiguresCommand& c, const Trial& trial, const ZmpAnalysis& analysis,
               const std::vector<render::ImageFormat>& formats, const render::RenderOptions& render_options,
               CollectingSink& sink) {
  CollectingSink notes;
  const std::optional<render::RobotSceneBuilder> builder =
      render::RobotSceneBuilder::Create(trial, analysis, notes, c.analysis.path);
  PrintDiagnostics(notes);
  render::RobotFigureOptions options;
  options.t = c.fig1_time;
  options.preset = render::CameraPresetFromString(c.fig1_camera).value_or(render::CameraPreset::kThreeQuarter);
  options.column = c.column == "double" ? render::FigureSetOptions::Column::kDouble
                                        : render::FigureSetOptions::Column::kSingle;
  const std::filesystem::path stem = std::filesystem::path(c.out) / render::kFig1Name;
  std::optional<render::FigureWithData> figure;
  double figure_dpi = 0.0;  // the resolution `figure`'s image was drawn at
  bool ok = true;
  for (render::ImageFormat format : formats) {
    const double dpi = render::RobotFigureImageDpi(format, render_options);
    if (!figure || dpi != figure_dpi) {
      std::string reason = "the 3-D scene cannot be made (see above)";
      if (builder) figure = render::BuildRobotModelFigure(*builder, analysis, options, render_options, dpi, reason);
      if (!figure) {
        fmt::print(stderr, "{}: note: skipped {}: {}\n", c.analysis.path, render::kFig1Name, reason);
        return true;
      }
      figure_dpi = dpi;
    }
    std::filesystem::path file = stem;
    file += "." + std::string(render::Extension(format));
    ok = render::RenderFigure(figure->figure, format, file, render_options, sink) && ok;
  }
  std::filesystem::path csv = stem;
  csv += ".csv";
  if (figure) ok = WriteText(csv, render::FigureCsv(*figure), sink) && ok;
  fmt::print("{}\n", stem.string());
  return ok;
}

int RunFigures(const FiguresCommand& c) {
  std::vector<render::ImageFormat> formats;
  for (const std::string& name : c.formats) {
    if (name == "png") formats.push_back(render::ImageFormat::kPng);
    else if (name == "pdf") formats.push_back(render::ImageFormat::kPdf);
    else if (name == "svg") formats.push_back(render::ImageFormat::kSvg);
    else {
      fmt::print(stderr, "zmpkit figures: error: --formats: '{}' is not a format; expected png, pdf or svg\n", name);
      return kUsage;
    }
  }
  render::FigureSetOptions set_options;
  set_options.column = c.column == "double" ? render::FigureSetOptions::Column::kDouble
                                            : render::FigureSetOptions::Column::kSingle;
  if (!c.window.empty()) {
    if (c.window.size() != 2 || !(c.window[0] < c.window[1])) {
      fmt::print(stderr, "zmpkit figures: error: --window takes two times T0 T1 with T0 < T1\n");
      return kUsage;
    }
    set_options.t_begin = c.window[0];
    set_options.t_end = c.window[1];
  }
  int exit_code = kSuccess;
  std::optional<AnalyzedTrial> analyzed = ImportAndAnalyzeTrial(c.analysis, "figures", exit_code);
  if (!analyzed) return exit_code;
  const Trial& trial = analyzed->imported.trial;
  const ZmpAnalysis& analysis = analyzed->analysis;

  const render::FigureSet set = render::BuildFigureSet(analysis, set_options);
  for (const std::string& reason : set.skipped) fmt::print(stderr, "{}: note: skipped {}\n", c.analysis.path, reason);
  if (set.figures.empty()) {
    // Nothing at all to draw is not a success: a window outside the trial is the command line's
    // fault, anything else (every figure without data) the trial's.
    fmt::print(stderr, "zmpkit figures: error: nothing to draw (every figure was skipped, see the notes above)\n");
    return c.window.empty() ? kBadInput : kUsage;
  }
  std::error_code error;
  std::filesystem::create_directories(c.out, error);
  if (error) {
    fmt::print(stderr, "{}: error: cannot make the output folder: {}\n", c.out, error.message());
    return kOutputFailed;
  }
  render::RenderOptions render_options;
  render_options.dpi = c.dpi;
  // Stop at the first file that cannot be written: the rest would go to the same place and fail
  // the same way, and one clear error reads better than forty.
  CollectingSink sink;
  const auto stop = [&](const std::filesystem::path& file) {
    PrintDiagnostics(sink);
    fmt::print(stderr, "zmpkit figures: error: stopped at {}; the files written before it are kept\n", file.string());
    return kOutputFailed;
  };
  if (!WriteFig1(c, trial, analysis, formats, render_options, sink)) {
    return stop(std::filesystem::path(c.out) / render::kFig1Name);
  }
  for (const render::FigureWithData& figure : set.figures) {
    const std::filesystem::path stem = std::filesystem::path(c.out) / figure.figure.name;
    for (render::ImageFormat format : formats) {
      std::filesystem::path file = stem;
      file += "." + std::string(render::Extension(format));
      if (!render::RenderFigure(figure.figure, format, file, render_options, sink)) return stop(file);
    }
    std::filesystem::path csv = stem;
    csv += ".csv";
    if (!WriteText(csv, render::FigureCsv(figure), sink)) return stop(csv);
    fmt::print("{}\n", stem.string());
  }
  PrintDiagnostics(sink);
  return kSuccess;
}

}  // namespace

void RegisterFiguresVerb(CLI::App& app, VerbRunner& runner) {
  auto c = std::make_shared<FiguresCommand>();
  CLI::App* cmd = app.add_subcommand("figures", "Draw the figure set (Fig.3, 4, 6, 7, top view, margins, forces, error)");
  AddAnalysisOptions(cmd, c->analysis);
  cmd->add_option("--out", c->out, "The folder for the figures (PNG, PDF, SVG) and their CSVs")->required();
  cmd->add_option("--formats", c->formats, "Which formats: png, pdf, svg")->delimiter(',')->capture_default_str();
  cmd->add_option("--dpi", c->dpi, "PNG resolution")->capture_default_str()->check(CLI::Range(30.0, 1200.0));
  cmd->add_option("--column", c->column, "Figure width: a journal's single (84 mm) or double (174 mm) column")
      ->check(CLI::IsMember({"single", "double"}))
      ->capture_default_str();
  cmd->add_option("--window", c->window, "Only the time span T0 T1 [s]")->expected(2);
  cmd->add_option("--fig1-time", c->fig1_time, "Fig.1: the instant shown [s] (default: the first valid sample)");
  cmd->add_option("--fig1-camera", c->fig1_camera, "Fig.1: the camera preset")
      ->check(CLI::IsMember({"front", "side", "three-quarter", "top"}))
      ->capture_default_str();
  cmd->callback([c, &runner] { runner = [c] { return RunFigures(*c); }; });
}

}  // namespace zmpkit::cli
