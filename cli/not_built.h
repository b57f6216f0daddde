#pragma once
// A verb whose part of zmpkit this build lacks (cmake/ZmpkitFeatures.cmake: the graphics or the
// simulator, built only when their packages are installed). It is still registered, with its
// description, so `zmpkit` alone and `zmpkit --help` list it; running it says what is missing and
// how to get it, with exit code 7 (kNotBuilt), whatever its arguments.

#include <string>

#include "verbs.h"

namespace zmpkit::cli {

struct NotBuiltPart {
  const char* name;      ///< "graphics"
  const char* packages;  ///< the Debian packages it needs, as scripts/setup.sh --tests installs them
};

inline constexpr NotBuiltPart kGraphicsPart{
    "graphics", "libcairo2-dev libpng-dev libosmesa6-dev libavcodec-dev libavformat-dev libopencv-imgproc-dev libx11-dev"};
inline constexpr NotBuiltPart kSimulatorPart{"simulator", "libmujoco-dev"};

void RegisterNotBuiltVerb(CLI::App& app, VerbRunner& runner, const std::string& verb, const std::string& description,
                          const NotBuiltPart& part);

/// What running such a verb prints (to stderr): the verb, the part, the packages, the commands.
std::string NotBuiltMessage(const std::string& verb, const NotBuiltPart& part);

}  // namespace zmpkit::cli
