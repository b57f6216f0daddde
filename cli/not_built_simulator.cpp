// `zmpkit simulate` in a build without the simulator (cmake/ZmpkitFeatures.cmake): simulate.cpp in
// a full build. The description is the real verb's head.
#include "not_built.h"

namespace zmpkit::cli {

void RegisterSimulateVerb(CLI::App& app, VerbRunner& runner) {
  RegisterNotBuiltVerb(app, runner, "simulate", "Walk the sample robot zmpbot in MuJoCo (samples/sim) and write the trial",
                       kSimulatorPart);
}

}  // namespace zmpkit::cli
