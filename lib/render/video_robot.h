#pragma once
// The robot's 3-D view of a video frame (lib/render only): the 3-D scene at t (scene3d.h) rendered
// offscreen (offscreen_renderer.h) into an RGBA image of the region's size.

#include <memory>
#include <string>

#include "zmpkit/render/image.h"
#include "zmpkit/render/video.h"

namespace zmpkit::render {

class RobotFrames {
 public:
  /// nullptr with `error` when the trial has no model or OpenGL cannot be set up.
  static std::unique_ptr<RobotFrames> Create(const Trial& trial, const ZmpAnalysis& analysis,
                                             const VideoOptions& options, int width, int height, std::string& error);
  virtual ~RobotFrames() = default;
  /// The robot at trial time t, `width` x `height` RGBA.
  virtual bool Render(double t, Image& rgba, std::string& error) = 0;
};

}  // namespace zmpkit::render
