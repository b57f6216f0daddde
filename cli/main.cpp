// zmpkit: the command line. Each verb is a thin layer over zmpkit::core (see verbs.h); this file
// only parses the command line and turns outcomes into the documented exit codes.

#include <exception>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "exit_codes.h"
#include "verbs.h"
#include "zmpkit/core/assert.h"

int main(int argc, char** argv) {
  using namespace zmpkit::cli;
  CLI::App app{
      "zmpkit: ZMP analysis of biped walking experiments.\n"
      "Reads robot models (OpenHRP VRML97, URDF, MJCF) and walking logs, computes the reference\n"
      "ZMP (from the motion) and the actual ZMP (from foot force/torque sensors), and compares them.",
      "zmpkit"};
  app.footer("Exit codes:\n" + ExitCodesText());
  app.set_version_flag("--version", std::string("zmpkit ") + ZMPKIT_VERSION);
  app.require_subcommand(1);
  app.fallthrough(false);

  VerbRunner runner;
  RegisterModelVerbs(app, runner);
  RegisterIoVerbs(app, runner);
  RegisterSimulateVerb(app, runner);
  RegisterAnalyzeVerb(app, runner);
  RegisterFiguresVerb(app, runner);
  RegisterVideoVerb(app, runner);
  RegisterViewVerb(app, runner);
  RegisterReportVerb(app, runner);

  // No arguments at all: what there is to run, rather than CLI11's "A subcommand is required".
  // Still exit code 2: no verb was given, and a script that forgot one must not pass.
  if (argc <= 1) {
    fmt::print("{}", VerbOverview(app));
    return kUsage;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return kUsage;
  }
  try {
    return runner ? runner() : kUsage;
  } catch (const zmpkit::InternalError& e) {
    fmt::print(stderr, "{}\nThis is a bug in zmpkit; please report it with the command line.\n", e.what());
    return kInternalError;
  } catch (const std::exception& e) {
    fmt::print(stderr, "zmpkit: internal error: {}\n", e.what());
    return kInternalError;
  }
}
