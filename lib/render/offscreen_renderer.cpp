#include "zmpkit/render/offscreen_renderer.h"

// GL 3.3 core through OSMesa: libOSMesa exports the GL entry points itself, so the prototypes of
// glext.h are enough (no loader).
#define GL_GLEXT_PROTOTYPES 1
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glext.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <unordered_map>
#include <vector>

#include <fmt/format.h>

#include "render/gl_programs.h"

namespace zmpkit::render {

namespace {

using Matrix4f = Eigen::Matrix4f;

// The grid lines fade into the floor's fill between these distances from the floor's centre, in
// camera distances: the minor lines close to the robot, the major ones further out.
constexpr double kMinorFadeStart = 0.35, kMinorFadeEnd = 0.7;
constexpr double kMajorFadeStart = 1.2, kMajorFadeEnd = 2.4;

// The GL projection of a camera, with clip-space y negated: GL's first row in memory is the bottom
// one, so drawing upside down makes glReadPixels hand back the image's top row first (no copy to
// flip it). Negating y mirrors the winding too, which is why front faces are clockwise below.
Eigen::Matrix4d FlippedProjection(const Camera& camera, double aspect) {
  const double n = CameraNear(camera), f = CameraFar(camera);
  const double cot = 1.0 / std::tan(0.5 * camera.vertical_fov_rad);
  Eigen::Matrix4d P = Eigen::Matrix4d::Zero();
  P(0, 0) = cot / aspect;
  P(1, 1) = -cot;
  P(2, 2) = (f + n) / (n - f);
  P(2, 3) = 2.0 * f * n / (n - f);
  P(3, 2) = -1.0;
  return P;
}

Eigen::Matrix4d ToMatrix(const RigidTransform& X) {
  Eigen::Matrix4d M = Eigen::Matrix4d::Identity();
  M.topLeftCorner<3, 3>() = X.R;
  M.topRightCorner<3, 1>() = X.p;
  return M;
}

std::string GlErrorText(GLenum error) {
  switch (error) {
    case GL_INVALID_ENUM:
      return "GL_INVALID_ENUM";
    case GL_INVALID_VALUE:
      return "GL_INVALID_VALUE";
    case GL_INVALID_OPERATION:
      return "GL_INVALID_OPERATION";
    case GL_INVALID_FRAMEBUFFER_OPERATION:
      return "GL_INVALID_FRAMEBUFFER_OPERATION";
    case GL_OUT_OF_MEMORY:
      return "GL_OUT_OF_MEMORY";
    default:
      return fmt::format("GL error 0x{:x}", error);
  }
}

// Every pending GL error, or empty.
std::string TakeGlErrors() {
  std::string text;
  for (GLenum error = glGetError(); error != GL_NO_ERROR; error = glGetError()) {
    text += (text.empty() ? "" : ", ") + GlErrorText(error);
  }
  return text;
}

}  // namespace

struct OffscreenRenderer3D::Gl {
  OSMesaContext context{nullptr};
  std::array<std::uint8_t, 4> default_buffer{};  // OSMesa needs a buffer; drawing goes to the FBOs
  GLuint draw_fbo{0}, resolve_fbo{0};
  GLuint draw_color{0}, draw_depth{0}, resolve_color{0};
  GLuint floor_vao{0}, floor_vbo{0};
  GlPrograms programs;
  std::vector<std::uint8_t> pixels;  // the read-back (see Render)
  std::vector<float> floor_vertices;  // rebuilt each frame, kept for its capacity

  struct GpuMesh {
    std::shared_ptr<const Mesh3D> mesh;  // held so the key cannot be reused by another mesh
    GLuint vao{0}, vbo{0}, ebo{0};
    GLsizei count{0};
  };
  std::unordered_map<const Mesh3D*, GpuMesh> meshes;

  bool MakeCurrent() {
    if (OSMesaGetCurrentContext() == context) return true;
    return OSMesaMakeCurrent(context, default_buffer.data(), GL_UNSIGNED_BYTE, 1, 1) == GL_TRUE;
  }

  const GpuMesh& Upload(const std::shared_ptr<const Mesh3D>& mesh) {
    const auto found = meshes.find(mesh.get());
    if (found != meshes.end()) return found->second;
    GpuMesh gpu;
    gpu.mesh = mesh;
    gpu.count = static_cast<GLsizei>(mesh->indices.size());
    glGenVertexArrays(1, &gpu.vao);
    glBindVertexArray(gpu.vao);
    glGenBuffers(1, &gpu.vbo);
    glBindBuffer(GL_ARRAY_BUFFER, gpu.vbo);
    // Positions, then normals, in one buffer.
    const auto bytes = static_cast<GLsizeiptr>(mesh->positions.size() * sizeof(Eigen::Vector3f));
    glBufferData(GL_ARRAY_BUFFER, 2 * bytes, nullptr, GL_STATIC_DRAW);
    glBufferSubData(GL_ARRAY_BUFFER, 0, bytes, mesh->positions.data());
    glBufferSubData(GL_ARRAY_BUFFER, bytes, bytes, mesh->normals.data());
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 0, reinterpret_cast<const void*>(bytes));
    glGenBuffers(1, &gpu.ebo);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, gpu.ebo);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(mesh->indices.size() * sizeof(std::uint32_t)),
                 mesh->indices.data(), GL_STATIC_DRAW);
    glBindVertexArray(0);
    return meshes.emplace(mesh.get(), std::move(gpu)).first->second;
  }

  // Drops the buffers of meshes no scene holds any more (only this cache does).
  void Forget() {
    for (auto it = meshes.begin(); it != meshes.end();) {
      if (it->second.mesh.use_count() == 1) {
        glDeleteVertexArrays(1, &it->second.vao);
        glDeleteBuffers(1, &it->second.vbo);
        glDeleteBuffers(1, &it->second.ebo);
        it = meshes.erase(it);
      } else {
        ++it;
      }
    }
  }

  ~Gl() {
    if (context == nullptr) return;
    if (MakeCurrent()) {
      for (auto& [key, gpu] : meshes) {
        glDeleteVertexArrays(1, &gpu.vao);
        glDeleteBuffers(1, &gpu.vbo);
        glDeleteBuffers(1, &gpu.ebo);
      }
      glDeleteVertexArrays(1, &floor_vao);
      glDeleteBuffers(1, &floor_vbo);
      const GLuint fbos[] = {draw_fbo, resolve_fbo};
      glDeleteFramebuffers(2, fbos);
      const GLuint renderbuffers[] = {draw_color, draw_depth, resolve_color};
      glDeleteRenderbuffers(3, renderbuffers);
      programs.Delete();
    }
    OSMesaDestroyContext(context);
  }
};

std::unique_ptr<OffscreenRenderer3D> OffscreenRenderer3D::Create(int width, int height, std::string* error) {
  return Create(width, height, OffscreenOptions{}, error);
}

std::unique_ptr<OffscreenRenderer3D> OffscreenRenderer3D::Create(int width, int height,
                                                                 const OffscreenOptions& options, std::string* error) {
  const auto fail = [&](std::string why) -> std::unique_ptr<OffscreenRenderer3D> {
    if (error != nullptr) *error = std::move(why);
    return nullptr;
  };
  if (width < 1 || height < 1 || width > kMaxSide || height > kMaxSide) {
    return fail(fmt::format("a 3-D image of {} x {} pixels: each side must be 1 to {}", width, height, kMaxSide));
  }
  std::unique_ptr<OffscreenRenderer3D> renderer(new OffscreenRenderer3D());
  renderer->width_ = width;
  renderer->height_ = height;
  renderer->gl_ = std::make_unique<Gl>();
  Gl& gl = *renderer->gl_;
  const int attributes[] = {OSMESA_FORMAT,        OSMESA_RGBA,         OSMESA_DEPTH_BITS,
                            0,                    OSMESA_STENCIL_BITS, 0,
                            OSMESA_ACCUM_BITS,    0,                   OSMESA_PROFILE,
                            OSMESA_CORE_PROFILE,  OSMESA_CONTEXT_MAJOR_VERSION, 3,
                            OSMESA_CONTEXT_MINOR_VERSION, 3,           0};
  gl.context = OSMesaCreateContextAttribs(attributes, nullptr);
  if (gl.context == nullptr) return fail("OSMesa could not make an OpenGL 3.3 core context");
  if (!gl.MakeCurrent()) return fail("OSMesa could not make its context current");
  if (const GLubyte* name = glGetString(GL_RENDERER)) renderer->gl_renderer_ = reinterpret_cast<const char*>(name);

  GLint max_renderbuffer = 0, max_samples = 0;
  GLint max_viewport[2] = {0, 0};
  glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &max_renderbuffer);
  glGetIntegerv(GL_MAX_VIEWPORT_DIMS, max_viewport);
  glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
  const int max_side = std::min({max_renderbuffer, max_viewport[0], max_viewport[1]});
  if (width > max_side || height > max_side) {
    return fail(fmt::format("a 3-D image of {} x {} pixels: {} offers at most {} a side", width, height,
                            renderer->gl_renderer_, max_side));
  }
  int samples = std::clamp(options.samples, 1, std::max(1, static_cast<int>(max_samples)));
  while (samples > 1 && static_cast<long long>(width) * height * samples > kMaxSampleBufferPixels) samples /= 2;

  // The framebuffer drawn into (multisampled when samples > 1) and the one read back.
  glGenRenderbuffers(1, &gl.resolve_color);
  glBindRenderbuffer(GL_RENDERBUFFER, gl.resolve_color);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
  glGenFramebuffers(1, &gl.resolve_fbo);
  glBindFramebuffer(GL_FRAMEBUFFER, gl.resolve_fbo);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, gl.resolve_color);
  glGenRenderbuffers(1, &gl.draw_depth);
  glBindRenderbuffer(GL_RENDERBUFFER, gl.draw_depth);
  if (samples > 1) {
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_DEPTH_COMPONENT24, width, height);
    glGenRenderbuffers(1, &gl.draw_color);
    glBindRenderbuffer(GL_RENDERBUFFER, gl.draw_color);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_RGBA8, width, height);
    glGenFramebuffers(1, &gl.draw_fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, gl.draw_fbo);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, gl.draw_color);
    glGetRenderbufferParameteriv(GL_RENDERBUFFER, GL_RENDERBUFFER_SAMPLES, &samples);
  } else {
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, width, height);
    gl.draw_fbo = gl.resolve_fbo;
  }
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, gl.draw_depth);
  renderer->samples_ = std::max(1, samples);
  for (const GLuint fbo : {gl.draw_fbo, gl.resolve_fbo}) {
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE) {
      return fail(fmt::format("the {} x {} framebuffer ({} samples) is incomplete (0x{:x}){}", width, height, samples,
                              status, [] {
                                const std::string errors = TakeGlErrors();
                                return errors.empty() ? std::string() : ": " + errors;
                              }()));
    }
  }

  std::string program_error;
  if (!gl.programs.Build(program_error)) return fail(program_error);

  // The floor: its quad and grid lines, rewritten each frame (it moves with the camera's target).
  glGenVertexArrays(1, &gl.floor_vao);
  glBindVertexArray(gl.floor_vao);
  glGenBuffers(1, &gl.floor_vbo);
  glBindBuffer(GL_ARRAY_BUFFER, gl.floor_vbo);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
  glBindVertexArray(0);

  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glFrontFace(GL_CW);  // see FlippedProjection
  glDisable(GL_CULL_FACE);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  if (const std::string errors = TakeGlErrors(); !errors.empty()) return fail("setting up OpenGL: " + errors);
  return renderer;
}

OffscreenRenderer3D::~OffscreenRenderer3D() = default;

std::size_t OffscreenRenderer3D::cached_meshes() const { return gl_ ? gl_->meshes.size() : 0; }

bool OffscreenRenderer3D::Render(const Scene3D& scene, Image* out) {
  if (out == nullptr) {
    last_error_ = "no image to draw into";
    return false;
  }
  Gl& gl = *gl_;
  if (!gl.MakeCurrent()) {
    last_error_ = "OSMesa could not make the renderer's context current";
    return false;
  }
  TakeGlErrors();  // what an earlier failed frame left behind is not this frame's

  const double aspect = static_cast<double>(width_) / height_;
  const RigidTransform X_CW = CameraPose(scene.camera).inverse();
  const Eigen::Matrix4d clip_from_world = FlippedProjection(scene.camera, aspect) * ToMatrix(X_CW);
  const Eigen::Vector3f to_light = scene.light.to_light_C.normalized().cast<float>();

  // The floor's lighting is the same everywhere (one normal, a directional light).
  const Floor3D& floor = scene.floor;
  const RigidTransform X_WC = X_CW.inverse();
  const double shade = scene.light.ambient + scene.light.diffuse *
                                                 std::max(0.0, X_CW.R.col(2).dot(scene.light.to_light_C.normalized()));
  const auto lit = [&](const Color& c) {
    return std::array<float, 4>{static_cast<float>(c.r * shade), static_cast<float>(c.g * shade),
                                static_cast<float>(c.b * shade), 1.0f};
  };
  const bool floor_seen = floor.visible && X_WC.p.z() > floor.z;  // from above

  // The floor is a plane to the horizon, and the camera never rolls, so the horizon is an image
  // row: above it the background, below it the floor. Both are cleared, not drawn: llvmpipe
  // shades every pixel of a drawn polygon on the CPU (10 ns a pixel here, a whole frame's worth
  // for the floor), while a clear is a fill of whole tiles. The floor is then not in the depth
  // buffer: what lies below it is not hidden (nothing of a robot standing on it does).
  glBindFramebuffer(GL_FRAMEBUFFER, gl.draw_fbo);
  glViewport(0, 0, width_, height_);
  glDepthMask(GL_TRUE);
  glClearDepth(1.0);
  const std::array<float, 4> floor_fill = lit(floor.fill);
  const auto clear_color = [](const float* c) { glClearColor(c[0], c[1], c[2], 1.0f); };
  const std::array<float, 4> background = {static_cast<float>(scene.background.r),
                                           static_cast<float>(scene.background.g),
                                           static_cast<float>(scene.background.b), 1.0f};
  clear_color(floor_seen ? floor_fill.data() : background.data());
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  if (floor_seen) {
    // A ray through image height y_ndc (up positive) is level where tan(elevation of the ray) = 0:
    // y_ndc · tan(fov / 2) = tan(el) for a camera looking down by el, without roll.
    const double y_ndc = std::tan(scene.camera.elevation_rad) / std::tan(0.5 * scene.camera.vertical_fov_rad);
    // GL's row 0 is the image's top row (FlippedProjection); the sky is rows [0, horizon).
    const auto horizon = static_cast<GLsizei>(std::clamp(std::lround(0.5 * (1.0 - y_ndc) * height_), 0L,
                                                         static_cast<long>(height_)));
    if (horizon > 0) {
      glEnable(GL_SCISSOR_TEST);
      glScissor(0, 0, width_, horizon);
      clear_color(background.data());
      glClear(GL_COLOR_BUFFER_BIT);
      glDisable(GL_SCISSOR_TEST);
    }
  }

  // Opaque objects, the floor, then the translucent objects blended over them (the image stays
  // opaque: the blend keeps the destination's alpha).
  const GlPrograms::Shaded& shaded = gl.programs.shaded;
  enum class Pass { kOpaque, kTranslucent, kShowThrough };
  const auto draw_objects = [&](Pass pass) {
    glUseProgram(shaded.program);
    glUniform3fv(shaded.to_light, 1, to_light.data());
    glUniform1f(shaded.ambient, static_cast<float>(scene.light.ambient));
    glUniform1f(shaded.diffuse, static_cast<float>(scene.light.diffuse));
    for (const Object3D& object : scene.objects) {
      if (!object.mesh || object.mesh->indices.empty() || !(object.color.a > 0.0)) continue;
      if (pass == Pass::kShowThrough ? !object.show_through : (object.color.a < 1.0) != (pass == Pass::kTranslucent)) {
        continue;
      }
      if (!object.X_WM.R.allFinite() || !object.X_WM.p.allFinite() || !object.scale.allFinite()) continue;
      const Gl::GpuMesh& gpu = gl.Upload(object.mesh);
      const Eigen::Matrix4d world_from_mesh = ToMatrix(object.X_WM) * object.scale.homogeneous().asDiagonal();
      const Matrix4f clip_from_mesh = (clip_from_world * world_from_mesh).cast<float>();
      // Normals go by the inverse transpose of R · S, which is R · S⁻¹, into the camera frame.
      const Eigen::Matrix3f normal_to_camera =
          (X_CW.R * object.X_WM.R * object.scale.cwiseInverse().asDiagonal()).cast<float>();
      const double alpha = pass == Pass::kShowThrough ? kShowThroughAlpha * object.color.a : object.color.a;
      const std::array<float, 4> color = {static_cast<float>(object.color.r), static_cast<float>(object.color.g),
                                          static_cast<float>(object.color.b), static_cast<float>(alpha)};
      glUniformMatrix4fv(shaded.clip_from_mesh, 1, GL_FALSE, clip_from_mesh.data());
      glUniformMatrix3fv(shaded.normal_to_camera, 1, GL_FALSE, normal_to_camera.data());
      glUniform4fv(shaded.color, 1, color.data());
      // A closed mesh's back faces are all hidden behind its front ones: not shading them halves
      // the pixels drawn. (The show-through pass culls every mesh: see there.)
      if (pass == Pass::kShowThrough || object.mesh->closed) glEnable(GL_CULL_FACE);
      else glDisable(GL_CULL_FACE);
      glBindVertexArray(gpu.vao);
      glDrawElements(GL_TRIANGLES, gpu.count, GL_UNSIGNED_INT, nullptr);
    }
    glDisable(GL_CULL_FACE);
  };
  glDisable(GL_BLEND);
  draw_objects(Pass::kOpaque);

  // The grid lines after the opaque objects, so the pixels those cover fail the depth test unshaded.
  if (floor_seen) {
    std::vector<float>& v = gl.floor_vertices;
    v.clear();
    const auto vertex = [&v](double x, double y, double z) {
      v.insert(v.end(), {static_cast<float>(x), static_cast<float>(y), static_cast<float>(z)});
    };
    const double cx = floor.center.x(), cy = floor.center.y(), z = floor.z;
    // Lines at whole multiples of the spacing in world (so they stay put as the floor moves with
    // the camera), minor ones first, then the major ones; each kind only as far out as it shows
    // before it fades (llvmpipe draws a line for some microseconds, whatever its length).
    const double d = scene.camera.distance_m;
    const double minor_reach = std::min(floor.half_size_m, kMinorFadeEnd * d);
    const double major_reach = std::min(floor.half_size_m, kMajorFadeEnd * d);
    const int every = std::max(1, floor.major_every);
    std::size_t minor_vertices = 0;
    const double spacing = floor.spacing_m;
    if (spacing > 0.0 && std::isfinite(spacing) && std::isfinite(major_reach) && major_reach / spacing < 2000.0) {
      for (const bool major : {false, true}) {
        const double h = major ? major_reach : minor_reach;
        for (int axis = 0; axis < 2; ++axis) {
          const double c = axis == 0 ? cx : cy;
          for (auto k = static_cast<long>(std::ceil((c - h) / spacing)); k <= static_cast<long>(std::floor((c + h) / spacing));
               ++k) {
            if ((k % every == 0) != major) continue;
            const double at = static_cast<double>(k) * spacing;
            if (axis == 0) {
              vertex(at, cy - h, z);
              vertex(at, cy + h, z);
            } else {
              vertex(cx - h, at, z);
              vertex(cx + h, at, z);
            }
          }
        }
        if (!major) minor_vertices = v.size() / 3;
      }
    }
    const std::size_t major_vertices = v.size() / 3 - minor_vertices;

    const GlPrograms::Floor& program = gl.programs.floor;
    glUseProgram(program.program);
    const Matrix4f clip = clip_from_world.cast<float>();
    glUniformMatrix4fv(program.clip_from_world, 1, GL_FALSE, clip.data());
    glUniform2f(program.center, static_cast<float>(cx), static_cast<float>(cy));
    glUniform4fv(program.fill, 1, floor_fill.data());
    glBindVertexArray(gl.floor_vao);
    glBindBuffer(GL_ARRAY_BUFFER, gl.floor_vbo);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(v.size() * sizeof(float)), v.data(), GL_STREAM_DRAW);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
    glUniform4fv(program.color, 1, lit(floor.minor_line).data());
    glUniform2f(program.fade, static_cast<float>(kMinorFadeStart * d), static_cast<float>(minor_reach));
    glDrawArrays(GL_LINES, 0, static_cast<GLsizei>(minor_vertices));
    glUniform4fv(program.color, 1, lit(floor.major_line).data());
    glUniform2f(program.fade, static_cast<float>(kMajorFadeStart * d), static_cast<float>(major_reach));
    glDrawArrays(GL_LINES, static_cast<GLint>(minor_vertices), static_cast<GLsizei>(major_vertices));
  }

  glEnable(GL_BLEND);
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);
  glDepthMask(GL_FALSE);
  draw_objects(Pass::kTranslucent);
  // The hidden parts of show-through objects: where the depth test fails, faintly. Back faces are
  // culled so an object's far side does not show through its own near side.
  glDepthFunc(GL_GREATER);
  glEnable(GL_CULL_FACE);
  glCullFace(GL_BACK);
  draw_objects(Pass::kShowThrough);
  glDisable(GL_CULL_FACE);
  glDepthFunc(GL_LESS);
  glDisable(GL_BLEND);
  glDepthMask(GL_TRUE);
  glBindVertexArray(0);

  if (gl.draw_fbo != gl.resolve_fbo) {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, gl.draw_fbo);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, gl.resolve_fbo);
    glBlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  }
  glBindFramebuffer(GL_READ_FRAMEBUFFER, gl.resolve_fbo);
  // Into the renderer's own buffer, swapped with the caller's after success: a caller drawing
  // frame after frame into one Image ping-pongs between two buffers and allocates nothing.
  std::vector<std::uint8_t>& pixels = gl.pixels;
  pixels.resize(static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_) * 4);
  glReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, pixels.data());
  gl.Forget();
  if (const std::string errors = TakeGlErrors(); !errors.empty()) {
    last_error_ = "drawing the 3-D scene: " + errors;
    return false;
  }
  out->width = width_;
  out->height = height_;
  out->rgba.swap(pixels);
  last_error_.clear();
  return true;
}

}  // namespace zmpkit::render
