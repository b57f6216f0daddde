# zmpkit::core: the whole toolkit as a library (core data model, robot models, and later the
# importers and analyses). It never prints, exits or opens a window.

# tinyxml2 (libtinyxml2-dev) gives the URDF/MJCF loaders line numbers and the rsdf sole reader.
find_package(tinyxml2 CONFIG REQUIRED)
# Lua 5.4 (liblua5.4-dev) runs RBDL Lua models in a sandbox. GLOBAL: the loader's tests run the
# same files in a Lua state of their own for an independent reading.
find_package(PkgConfig REQUIRED)
pkg_check_modules(lua REQUIRED IMPORTED_TARGET GLOBAL lua5.4)
# libsdformat 12 (libsdformat-dev) reads SDF models and resolves their poses.
find_package(sdformat12 REQUIRED)

add_library(zmpkit_core)
add_library(zmpkit::core ALIAS zmpkit_core)
set_target_properties(zmpkit_core PROPERTIES OUTPUT_NAME zmpkit_core EXPORT_NAME core
                                             VERSION ${PROJECT_VERSION} SOVERSION 0)

target_sources(zmpkit_core PRIVATE
  # core/: series, masks, diagnostics, units, frames, the trial
  core/assert.cpp
  core/diagnostics.cpp
  core/frames.cpp
  core/series.cpp
  core/trial.cpp
  core/units.cpp
  # model/: the robot model, kinematics, and the loaders
  model/robot_model.cpp
  model/kinematics.cpp
  model/sole_geometry.cpp
  model/loader.cpp
  # model/: OpenHRP VRML97
  model/vrml_loader.cpp
  model/vrml/ast.cpp
  model/vrml/builder.cpp
  model/vrml/document_loader.cpp
  model/vrml/feet.cpp
  model/vrml/fields.cpp
  model/vrml/lexer.cpp
  model/vrml/node_types.cpp
  model/vrml/parser.cpp
  model/vrml/shapes.cpp
  model/vrml/text.cpp
  # model/: URDF (urdfdom) and MJCF (zmpkit's own reader, tinyxml2)
  model/urdf_loader.cpp
  model/mjcf_loader.cpp
  model/mjcf/defaults.cpp
  model/mjcf/documents.cpp
  model/mjcf/geometry.cpp
  model/urdf/console_capture.cpp
  model/urdf/sensor_elements.cpp
  model/urdf/sole_support.cpp
  model/urdf/xml_support.cpp
  # model/: Choreonoid .body (yaml-cpp, linked by io/)
  model/choreonoid_body_loader.cpp
  model/choreonoid/elements.cpp
  model/choreonoid/yaml_values.cpp
  # model/: RBDL Lua models (Lua 5.4 in a sandbox)
  model/rbdl_lua_loader.cpp
  model/lua/sandbox.cpp
  # model/: SDFormat (libsdformat)
  model/sdf_loader.cpp
  model/sdf/console_capture.cpp
  # model/: mesh files (STL, COLLADA) and soles from frames and shapes, for every loader
  model/mesh_file_stl.cpp
  model/mesh_file_collada.cpp
  model/sole_sources.cpp
)

target_include_directories(zmpkit_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(zmpkit_core
  PUBLIC Eigen3::Eigen fmt::fmt zmpkit_build_flags
  PRIVATE urdfdom::urdfdom_model tinyxml2::tinyxml2 PkgConfig::lua sdformat12::sdformat12)
add_subdirectory(io)  # importers, manifests, export (lib/io/CMakeLists.txt)
add_subdirectory(analysis)  # ZMPs, filters, contact, support polygons, metrics (lib/analysis/CMakeLists.txt)
if(ZMPKIT_HAVE_GRAPHICS)
  add_subdirectory(render)  # zmpkit::render: the figure set and the cairo renderer (lib/render/CMakeLists.txt)
endif()
