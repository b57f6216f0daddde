#pragma once
/// @file
/// Soles for a VRML model, which has no sole node: the lowest box of each foot link.
/// Internal to the VRML loader.

#include <string>
#include <vector>

#include "zmpkit/core/diagnostics.h"
#include "zmpkit/model/loader.h"

namespace zmpkit::vrml {

/// Where a visual shape was written, to name the box a sole came from.
struct ShapeSource {
  std::string path;
  int line{0};
};

/// Adds a Sole to `model` for each foot link. The feet are `options.foot_links` when given
/// (a name that is no link is an error); else the links holding a force sensor whose name ends
/// in "fsensor" or contains "foot" or "ankle" (SampleRobot's lfsensor/rfsensor); else the links
/// without children whose names contain leg, ankle or foot (any case). Each sole is named
/// "left" or "right" by an L/R name prefix (LLEG_, L_, Left...), else by the sign of the link's
/// y at the zero configuration, else by its link name. `sources[link][i]` is where
/// `model.links[link].visuals[i]` was written. Returns false after an error.
bool DeriveSoles(RobotModel& model, const std::vector<std::vector<ShapeSource>>& sources,
                 const ModelLoadOptions& options, DiagnosticSink& sink);

}  // namespace zmpkit::vrml
