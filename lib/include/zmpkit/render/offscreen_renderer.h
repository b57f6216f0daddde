#pragma once
/// @file
/// Draws a Scene3D (scene3d.h) offscreen with OSMesa (Mesa's software OpenGL, llvmpipe) into an
/// RGBA Image. It only draws: what a scene shows was decided when it was built.
///
/// One renderer owns one OSMesa context and its framebuffers, made once for one image size and
/// reused for every frame (a video draws thousands). Meshes are uploaded to vertex buffers the
/// first time a scene shows them and kept while any scene still holds them, so a frame costs its
/// poses, the rasterisation and the read-back only.
///
/// Drawing: depth-tested triangles lit per vertex by the scene's one directional light and
/// ambient light (scene3d.h, Light3D), both sides of open meshes lit (a back face seen through an
/// open mesh is lit with its normal flipped), back faces of closed meshes skipped; the floor as a
/// plane to the horizon (cleared, not drawn: see Render) with grid lines fading out around its
/// centre; show-through objects drawn faintly where hidden; optionally multisampled and resolved
/// before the read-back. Colours with alpha < 1 are blended after the opaque objects, unsorted.
/// The image's alpha is 1 everywhere. The floor is not in the depth buffer: what lies below it is
/// not hidden by it.
///
/// A renderer is used from one thread at a time; several renderers may live in one process (each
/// Render makes its own context current).

#include <memory>
#include <string>

#include "zmpkit/render/image.h"
#include "zmpkit/render/scene3d.h"

namespace zmpkit::render {

struct OffscreenOptions {
  /// Samples per pixel (1 = none); lowered to what the implementation offers, and so that the
  /// multisampled buffers stay within kMaxSampleBufferPixels. Not by default: llvmpipe's 4x costs
  /// about 11 ms a 1280x720 frame in clearing and resolving alone (bench/RESULTS.md), more than
  /// the whole frame without it. Fig.1, drawn once, asks for 4.
  int samples{1};
};

class OffscreenRenderer3D {
 public:
  /// The largest width or height [pixels].
  static constexpr int kMaxSide = 8192;
  /// width · height · samples at most (256 MB of colour and depth at 4 bytes each).
  static constexpr long long kMaxSampleBufferPixels = 32LL * 1024 * 1024;

  /// A renderer for images of width x height pixels, or nullptr with the reason in `error` (when
  /// given): a size outside 1..kMaxSide, no OSMesa context, a framebuffer the implementation
  /// refuses, shaders that do not compile.
  static std::unique_ptr<OffscreenRenderer3D> Create(int width, int height, std::string* error);
  static std::unique_ptr<OffscreenRenderer3D> Create(int width, int height, const OffscreenOptions& options,
                                                     std::string* error);
  ~OffscreenRenderer3D();
  OffscreenRenderer3D(const OffscreenRenderer3D&) = delete;
  OffscreenRenderer3D& operator=(const OffscreenRenderer3D&) = delete;

  /// Draws `scene` into `out`, resized to width x height: RGBA, row-major from the top row, not
  /// premultiplied (image.h). False, with last_error() saying why, when GL reports an error or the
  /// context cannot be made current; `out` is then left as it was.
  bool Render(const Scene3D& scene, Image* out);

  int width() const { return width_; }
  int height() const { return height_; }
  int samples() const { return samples_; }          ///< what the framebuffer really has
  const std::string& last_error() const { return last_error_; }
  /// GL_RENDERER of the context ("llvmpipe (LLVM 15.0.6, 256 bits)").
  const std::string& gl_renderer() const { return gl_renderer_; }
  /// Meshes now held in vertex buffers.
  std::size_t cached_meshes() const;

  struct Gl;  // the GL objects (offscreen_renderer.cpp)

 private:
  OffscreenRenderer3D() = default;
  int width_{0}, height_{0}, samples_{1};
  std::string last_error_;
  std::string gl_renderer_;
  std::unique_ptr<Gl> gl_;
};

}  // namespace zmpkit::render
