// `zmpkit` with no arguments: the verbs, one line each, and the exit codes, so a newcomer sees
// what there is to run before any option. Built from the registered subcommands, so a new verb
// shows up here by itself.

#include <algorithm>
#include <string>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "verbs.h"

namespace zmpkit::cli {
namespace {

// A description's head: up to its first line break, colon or sentence end, so a verb's line stays
// one line (the whole description is in `zmpkit VERB --help`).
std::string Head(const std::string& text) {
  std::size_t end = std::min({text.find('\n'), text.find(':'), text.find(". ")});
  std::string head = text.substr(0, end);
  if (!head.empty() && head.back() == '.') head.pop_back();
  return head;
}

}  // namespace

std::string ExitCodesText() {
  return "  0   success\n"
         "  1   it ran, but a quality gate failed (analyze --strict, report, a simulated robot that fell)\n"
         "  2   usage error: no or unknown verb, bad option or argument\n"
         "  3   an input is missing, unreadable or invalid (the diagnostics say which and where)\n"
         "  4   an output could not be written\n"
         "  5   zmpkit view: no display for the window\n"
         "  6   zmpkit report: some trials failed (3) and a quality gate failed on others (1)\n"
         "  7   the verb is not in this build (its packages were not installed: scripts/setup.sh --tests)\n"
         "  70  internal error: a bug in zmpkit\n";
}

std::string VerbOverview(CLI::App& app) {
  // A verb group (`model`) lists its verbs (`model info`) instead of itself.
  std::vector<std::pair<std::string, std::string>> verbs;
  for (CLI::App* verb : app.get_subcommands([](CLI::App*) { return true; })) {
    const std::vector<CLI::App*> inner = verb->get_subcommands([](CLI::App*) { return true; });
    if (inner.empty()) verbs.emplace_back(verb->get_name(), Head(verb->get_description()));
    for (CLI::App* sub : inner) {
      verbs.emplace_back(verb->get_name() + " " + sub->get_name(), Head(sub->get_description()));
    }
  }
  std::size_t width = 0;
  for (const auto& [name, description] : verbs) width = std::max(width, name.size());
  std::string text = fmt::format(
      "zmpkit {}: ZMP analysis of biped walking experiments.\n"
      "Usage: zmpkit VERB [ARGUMENTS] [OPTIONS]; zmpkit VERB --help lists a verb's options.\n\nVerbs:\n",
      ZMPKIT_VERSION);
  for (const auto& [name, description] : verbs) text += fmt::format("  {:<{}}  {}\n", name, width, description);
  text += "\nExit codes:\n" + ExitCodesText();
  return text;
}

}  // namespace zmpkit::cli
