#pragma once
// Runs the built zmpkit executable as a user would, for the end-to-end CLI tests.

#include <string>

namespace zmpkit::testing {

struct CliRun {
  int exit_code{-1};  ///< the process's exit code, -1 when it did not exit normally
  std::string out;    ///< everything it wrote to stdout
  std::string err;    ///< everything it wrote to stderr
};

/// Runs `zmpkit ARGUMENTS` through the shell and collects its output. Each call writes stderr to a
/// file of its own (by process id and call count), so tests run in parallel by ctest never mix them.
CliRun RunCli(const std::string& arguments);

/// An empty folder of the test's own under gtest's temporary directory, `zmpkit_<name>` (made anew:
/// whatever an earlier run left there is removed).
std::string FreshTempDir(const std::string& name);

}  // namespace zmpkit::testing
