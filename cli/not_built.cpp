#include "not_built.h"

#include <fmt/format.h>

#include "exit_codes.h"

namespace zmpkit::cli {

std::string NotBuiltMessage(const std::string& verb, const NotBuiltPart& part) {
  return fmt::format(
      "zmpkit {}: not in this build: zmpkit was configured without its {} ({} were not installed).\n"
      "Install everything and rebuild, from the checkout:\n"
      "  bash scripts/setup.sh --tests && cmake --preset release && cmake --build --preset release\n",
      verb, part.name, part.packages);
}

void RegisterNotBuiltVerb(CLI::App& app, VerbRunner& runner, const std::string& verb, const std::string& description,
                          const NotBuiltPart& part) {
  // The mark leads: `zmpkit` alone shows a description only up to its first colon.
  CLI::App* cmd = app.add_subcommand(verb, std::string("[not in this build, needs the ") + part.name + "] " + description);
  // Any arguments: the options of the real verb are unknown here, and "not built" is the answer to all.
  cmd->allow_extras();
  cmd->prefix_command();
  cmd->callback([&runner, verb, part] {
    runner = [verb, part] {
      fmt::print(stderr, "{}", NotBuiltMessage(verb, part));
      return kNotBuilt;
    };
  });
}

}  // namespace zmpkit::cli
