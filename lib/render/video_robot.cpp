// TEMPORARY until the 3-D renderer lands (branch render3d): the robot view is not available.
#include "render/video_robot.h"

namespace zmpkit::render {

std::unique_ptr<RobotFrames> RobotFrames::Create(const Trial&, const ZmpAnalysis&, const VideoOptions&, int, int,
                                                 std::string& error) {
  error = "the 3-D view is not built yet";
  return nullptr;
}

}  // namespace zmpkit::render
