# zmpkit::render: what to draw (scene.h, the figure set) and the cairo renderer that draws it to
# PNG, PDF and SVG with real fonts, and the 3-D scene with its OSMesa renderer. Depends on zmpkit::core;
# never prints, exits or opens a window.
# cairo (libcairo2-dev, with fontconfig) is the 2-D vector graphics library (DESIGN.md).
find_package(PkgConfig REQUIRED)
pkg_check_modules(cairo REQUIRED IMPORTED_TARGET GLOBAL cairo)  # GLOBAL: the render tests call cairo too
# FFmpeg's libraries (libavcodec-dev, libavformat-dev, libavutil-dev): H.264 MP4 video.
pkg_check_modules(ffmpeg REQUIRED IMPORTED_TARGET libavcodec libavformat libavutil)
# OpenCV's core and imgproc (libopencv-core-dev, libopencv-imgproc-dev) composite video frames and
# compare images in the tests. Debian ships OpenCV's CMake package only with the whole of
# libopencv-dev, so the two libraries are found by hand (cmake/ZmpkitOpenCV.cmake).
include(${PROJECT_SOURCE_DIR}/cmake/ZmpkitOpenCV.cmake)
# libpng (libpng-dev): PNGs written with settings made for speed (png_encoder.h).
pkg_check_modules(libpng REQUIRED IMPORTED_TARGET libpng)
# OSMesa (libosmesa6-dev): Mesa's offscreen OpenGL (llvmpipe), the 3-D renderer's only GL.
pkg_check_modules(osmesa REQUIRED IMPORTED_TARGET osmesa)

add_library(zmpkit_render)
add_library(zmpkit::render ALIAS zmpkit_render)
set_target_properties(zmpkit_render PROPERTIES OUTPUT_NAME zmpkit_render EXPORT_NAME render
                                               VERSION ${PROJECT_VERSION} SOVERSION 0)
target_sources(zmpkit_render PRIVATE
  # the figure set: Figures (scene.h) and their CSVs from a ZmpAnalysis
  figures.cpp
  figure_assembly.cpp
  figure_csv.cpp
  figure_notes.cpp
  figure_styles.cpp
  reference_figures.cpp
  readable_range.cpp
  sensor_figures.cpp
  top_view.cpp
  # the cairo renderer: layout, ticks, legend, decimation, drawing, files
  cairo_renderer.cpp
  axes.cpp
  decimate.cpp
  file_output.cpp
  geometry.cpp
  image.cpp
  layout.cpp
  legend.cpp
  painter.cpp
  text.cpp
  ticks.cpp
  draw_figure.cpp
  png_encoder.cpp
  svg_compact.cpp
  # the video: frames at instants (frame_scenes), drawn into one surface, encoded to H.264
  frame_scenes.cpp
  video.cpp
  video_canvas.cpp
  video_robot.cpp
  h264_encoder.cpp
  encode_pipeline.cpp
  yuv_convert.cpp
  # 3-D: the scene of a trial at time t (scene3d.h) and the OSMesa renderer that draws it
  camera.cpp
  robot_scene.cpp
  tessellate.cpp
  stl_mesh.cpp
  collada_mesh.cpp
  stand_in_shapes.cpp
  trial_configuration.cpp
  offscreen_renderer.cpp
  gl_programs.cpp
  robot_figure.cpp  # Fig.1: the scene rendered onto a Figure's image
)
# The colour conversion runs on every pixel of every frame: GCC's -O2 cost model leaves its loops
# scalar, its dynamic one vectorises them (2.5x faster, bench/RESULTS.md). This file only.
set_source_files_properties(yuv_convert.cpp PROPERTIES COMPILE_OPTIONS "$<$<CXX_COMPILER_ID:GNU>:-fvect-cost-model=dynamic>")
target_include_directories(zmpkit_render PRIVATE ${PROJECT_SOURCE_DIR}/lib)  # render/... private headers
find_package(Threads REQUIRED)
target_link_libraries(zmpkit_render PUBLIC zmpkit::core PRIVATE Threads::Threads PkgConfig::cairo PkgConfig::ffmpeg
  PkgConfig::osmesa PkgConfig::libpng zmpkit::opencv)
