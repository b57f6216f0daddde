#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>

#include "render/gl_programs.h"

#include <algorithm>
#include <vector>

namespace zmpkit::render {
namespace {

// Lambert shading in the camera frame, per vertex (llvmpipe shades pixels on the CPU: a fragment
// shader that only picks a colour is the cheapest there is). Both sides are lit: the vertex makes
// the colour its front and its back face would have, the fragment picks the one it shows (a back
// face is seen through an open mesh, or inside a clipped one).
constexpr const char* kShadedVertex = R"(#version 330 core
layout(location = 0) in vec3 position_M;
layout(location = 1) in vec3 normal_M;
uniform mat4 clip_from_mesh;
uniform mat3 normal_to_camera;
uniform vec4 color;
uniform vec3 to_light;
uniform float ambient;
uniform float diffuse;
out vec4 front_color;
out vec4 back_color;
void main() {
  vec3 n = normalize(normal_to_camera * normal_M);
  float lambert = dot(n, to_light);
  front_color = vec4(color.rgb * (ambient + diffuse * max(lambert, 0.0)), color.a);
  back_color = vec4(color.rgb * (ambient + diffuse * max(-lambert, 0.0)), color.a);
  gl_Position = clip_from_mesh * vec4(position_M, 1.0);
}
)";

constexpr const char* kShadedFragment = R"(#version 330 core
in vec4 front_color;
in vec4 back_color;
out vec4 frag_color;
void main() {
  frag_color = gl_FrontFacing ? front_color : back_color;
}
)";

// The floor's grid lines (GL_LINES), one colour each, fading into the floor's fill with their
// distance from the floor's centre (the camera's target): far lines would crowd into moiré.
constexpr const char* kFloorVertex = R"(#version 330 core
layout(location = 0) in vec3 position_W;
uniform mat4 clip_from_world;
out vec2 xy_W;
void main() {
  xy_W = position_W.xy;
  gl_Position = clip_from_world * vec4(position_W, 1.0);
}
)";

constexpr const char* kFloorFragment = R"(#version 330 core
in vec2 xy_W;
uniform vec2 center_W;
uniform vec4 color;
uniform vec4 fill;
uniform vec2 fade;  // full colour before fade.x, the fill's after fade.y [m from center_W]
out vec4 frag_color;
void main() {
  frag_color = vec4(mix(color.rgb, fill.rgb, smoothstep(fade.x, fade.y, distance(xy_W, center_W))), 1.0);
}
)";

unsigned Compile(GLenum kind, const char* source, std::string& error) {
  const GLuint shader = glCreateShader(kind);
  glShaderSource(shader, 1, &source, nullptr);
  glCompileShader(shader);
  GLint ok = GL_FALSE;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (ok == GL_TRUE) return shader;
  GLint length = 0;
  glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
  std::vector<char> log(static_cast<std::size_t>(std::max(length, 1)));
  glGetShaderInfoLog(shader, length, nullptr, log.data());
  error = std::string("a shader does not compile: ") + log.data();
  glDeleteShader(shader);
  return 0;
}

unsigned Link(const char* vertex, const char* fragment, std::string& error) {
  const unsigned vs = Compile(GL_VERTEX_SHADER, vertex, error);
  if (vs == 0) return 0;
  const unsigned fs = Compile(GL_FRAGMENT_SHADER, fragment, error);
  if (fs == 0) {
    glDeleteShader(vs);
    return 0;
  }
  const GLuint program = glCreateProgram();
  glAttachShader(program, vs);
  glAttachShader(program, fs);
  glLinkProgram(program);
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint ok = GL_FALSE;
  glGetProgramiv(program, GL_LINK_STATUS, &ok);
  if (ok == GL_TRUE) return program;
  GLint length = 0;
  glGetProgramiv(program, GL_INFO_LOG_LENGTH, &length);
  std::vector<char> log(static_cast<std::size_t>(std::max(length, 1)));
  glGetProgramInfoLog(program, length, nullptr, log.data());
  error = std::string("a shader program does not link: ") + log.data();
  glDeleteProgram(program);
  return 0;
}

}  // namespace

bool GlPrograms::Build(std::string& error) {
  shaded.program = Link(kShadedVertex, kShadedFragment, error);
  if (shaded.program == 0) return false;
  const GLuint s = shaded.program;
  shaded.clip_from_mesh = glGetUniformLocation(s, "clip_from_mesh");
  shaded.normal_to_camera = glGetUniformLocation(s, "normal_to_camera");
  shaded.color = glGetUniformLocation(s, "color");
  shaded.to_light = glGetUniformLocation(s, "to_light");
  shaded.ambient = glGetUniformLocation(s, "ambient");
  shaded.diffuse = glGetUniformLocation(s, "diffuse");
  floor.program = Link(kFloorVertex, kFloorFragment, error);
  if (floor.program == 0) return false;
  const GLuint f = floor.program;
  floor.clip_from_world = glGetUniformLocation(f, "clip_from_world");
  floor.center = glGetUniformLocation(f, "center_W");
  floor.color = glGetUniformLocation(f, "color");
  floor.fill = glGetUniformLocation(f, "fill");
  floor.fade = glGetUniformLocation(f, "fade");
  return true;
}

void GlPrograms::Delete() {
  if (shaded.program != 0) glDeleteProgram(shaded.program);
  if (floor.program != 0) glDeleteProgram(floor.program);
  shaded.program = floor.program = 0;
}

}  // namespace zmpkit::render
