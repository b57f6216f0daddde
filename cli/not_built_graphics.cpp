// The graphics' verbs in a build without the graphics (cmake/ZmpkitFeatures.cmake): figures.cpp,
// video.cpp, view.cpp and report.cpp in a full build. Their descriptions are the real verbs'.
#include "not_built.h"

namespace zmpkit::cli {

void RegisterFiguresVerb(CLI::App& app, VerbRunner& runner) {
  RegisterNotBuiltVerb(app, runner, "figures", "Draw the figure set (Fig.3, 4, 6, 7, top view, margins, forces, error)",
                       kGraphicsPart);
}
void RegisterVideoVerb(CLI::App& app, VerbRunner& runner) {
  RegisterNotBuiltVerb(app, runner, "video", "Write the trial as an H.264 MP4: robot, top view, plots or composite",
                       kGraphicsPart);
}
void RegisterViewVerb(CLI::App& app, VerbRunner& runner) {
  RegisterNotBuiltVerb(app, runner, "view",
                       "Walk through the trial sample by sample in a window, or write one frame as PNG (--out)",
                       kGraphicsPart);
}
void RegisterReportVerb(CLI::App& app, VerbRunner& runner) {
  RegisterNotBuiltVerb(app, runner, "report", "Many trials to an HTML report with metrics, in parallel (and shards)",
                       kGraphicsPart);
}

}  // namespace zmpkit::cli
