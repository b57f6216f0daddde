#pragma once
// Each verb registers its subcommand on the app and returns the function that runs it.

#include <functional>
#include <string>

#include <CLI/CLI.hpp>

namespace zmpkit::cli {

using VerbRunner = std::function<int()>;

/// `zmpkit model ...`: inspect robot models.
void RegisterModelVerbs(CLI::App& app, VerbRunner& runner);
void RegisterIoVerbs(CLI::App& app, VerbRunner& runner);  ///< `zmpkit info`, `zmpkit export` (info.cpp)
void RegisterSimulateVerb(CLI::App& app, VerbRunner& runner);  ///< `zmpkit simulate` (simulate.cpp, samples/sim)
void RegisterAnalyzeVerb(CLI::App& app, VerbRunner& runner);  ///< `zmpkit analyze` (analyze.cpp, lib/analysis)
void RegisterFiguresVerb(CLI::App& app, VerbRunner& runner);  ///< `zmpkit figures` (figures.cpp, lib/render)
void RegisterVideoVerb(CLI::App& app, VerbRunner& runner);  ///< `zmpkit video` (video.cpp, lib/render)
void RegisterViewVerb(CLI::App& app, VerbRunner& runner);  ///< `zmpkit view` (view.cpp, viewer/)
void RegisterReportVerb(CLI::App& app, VerbRunner& runner);  ///< `zmpkit report` (report.cpp, reports/)

/// `zmpkit` alone: every registered verb on one line with its description, then the exit codes (overview.cpp).
std::string VerbOverview(CLI::App& app);
/// The exit codes, one per line (docs/user-guide.md, "Exit codes"); also `zmpkit --help`'s footer.
std::string ExitCodesText();

}  // namespace zmpkit::cli
