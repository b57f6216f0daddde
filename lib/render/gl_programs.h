#pragma once
// The two GLSL programs of the offscreen renderer (lib/render only): lit triangles, and the floor's
// grid lines.

#include <string>

namespace zmpkit::render {

struct GlPrograms {
  struct Shaded {
    unsigned program{0};
    int clip_from_mesh{-1}, normal_to_camera{-1}, color{-1}, to_light{-1}, ambient{-1}, diffuse{-1};
  } shaded;
  struct Floor {
    unsigned program{0};
    int clip_from_world{-1}, center{-1}, color{-1}, fill{-1}, fade{-1};
  } floor;

  /// Compiles and links both (with the context current); false with the compiler's log in `error`.
  bool Build(std::string& error);
  void Delete();
};

}  // namespace zmpkit::render
