// The robot's region of a video frame: the 3-D scene at t (RobotSceneBuilder) drawn by one
// offscreen OpenGL renderer made once for the region's size.
#include "render/video_robot.h"

#include <fmt/format.h>

#include "zmpkit/render/offscreen_renderer.h"
#include "zmpkit/render/scene3d.h"

namespace zmpkit::render {
namespace {

class OffscreenRobotFrames final : public RobotFrames {
 public:
  OffscreenRobotFrames(RobotSceneBuilder builder, std::unique_ptr<OffscreenRenderer3D> renderer, Scene3DOptions options)
      : builder_(std::move(builder)), renderer_(std::move(renderer)), options_(std::move(options)) {}

  bool Render(double t, Image& rgba, std::string& error) override {
    if (renderer_->Render(builder_.At(t, options_), &rgba)) return true;
    error = renderer_->last_error();
    return false;
  }

 private:
  RobotSceneBuilder builder_;
  std::unique_ptr<OffscreenRenderer3D> renderer_;
  Scene3DOptions options_;
};

}  // namespace

std::unique_ptr<RobotFrames> RobotFrames::Create(const Trial& trial, const ZmpAnalysis& analysis,
                                                 const VideoOptions& options, int width, int height,
                                                 std::string& error) {
  const std::optional<CameraPreset> preset = CameraPresetFromString(options.camera);
  if (!preset) {
    error = fmt::format("'{}' is not a camera preset (front, side, three-quarter, top)", options.camera);
    return nullptr;
  }
  CollectingSink sink;
  std::optional<RobotSceneBuilder> builder = RobotSceneBuilder::Create(trial, analysis, sink, trial.name());
  if (!builder) {
    error = sink.diagnostics().empty() ? "the trial's robot cannot be drawn" : sink.diagnostics().front().message;
    return nullptr;
  }
  std::unique_ptr<OffscreenRenderer3D> renderer = OffscreenRenderer3D::Create(width, height, &error);
  if (!renderer) return nullptr;
  Scene3DOptions scene;
  scene.preset = *preset;
  scene.follow = options.follow;
  scene.aspect = static_cast<double>(width) / static_cast<double>(height);
  return std::make_unique<OffscreenRobotFrames>(std::move(*builder), std::move(renderer), scene);
}

}  // namespace zmpkit::render
