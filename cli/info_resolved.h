#pragma once
// What `zmpkit info` resolved of a trial's model: each foot's sensor (link, pose in the link, side
// and where the side came from), each sole (link, pose, polygon), and the ZMP plane against the
// soles' height at q = 0 in the model's default base pose.

#include <string>

#include <nlohmann/json.hpp>

#include "zmpkit/core/trial.h"

namespace zmpkit::cli {

std::string DescribeResolved(const Trial& trial);
nlohmann::json ResolvedJson(const Trial& trial);

}  // namespace zmpkit::cli
