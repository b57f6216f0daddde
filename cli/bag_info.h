#pragma once
// `zmpkit info` on a ROS bag (bag_info.cpp).

#include <string>

namespace zmpkit::cli {

/// Prints the bag's topics (text or JSON); returns the exit code.
int RunBagInfo(const std::string& path, bool json);

}  // namespace zmpkit::cli
