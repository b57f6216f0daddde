find_package(GTest REQUIRED)
include(GoogleTest)

# Tests read small committed data from tests/data and, where present, the real public files in
# ../shared/data beside the checkout (tests that need those skip with a message when absent).
set(ZMPKIT_TEST_DATA_DIR ${CMAKE_CURRENT_SOURCE_DIR}/data)
get_filename_component(ZMPKIT_SHARED_DATA_DIR ${PROJECT_SOURCE_DIR}/../shared/data ABSOLUTE)

add_library(zmpkit_test_support STATIC support/test_paths.cpp support/cli_runner.cpp support/trial_variants.cpp)
target_include_directories(zmpkit_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(zmpkit_test_support PUBLIC
  ZMPKIT_TEST_DATA_DIR="${ZMPKIT_TEST_DATA_DIR}"
  ZMPKIT_SHARED_DATA_DIR="${ZMPKIT_SHARED_DATA_DIR}"
  ZMPKIT_SAMPLES_DIR="${PROJECT_SOURCE_DIR}/samples"
  ZMPKIT_CLI_PATH="$<TARGET_FILE:zmpkit_cli>")
target_link_libraries(zmpkit_test_support PUBLIC zmpkit::core GTest::gtest GTest::gtest_main)

# zmpkit_add_test(NAME SOURCES file... [LIBS target...])
function(zmpkit_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE zmpkit_test_support ${ARG_LIBS})
  gtest_discover_tests(${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60)
endfunction()

zmpkit_add_test(core_test SOURCES
  core/diagnostics_test.cpp core/frames_test.cpp core/series_test.cpp core/trial_test.cpp
  core/units_test.cpp)
zmpkit_add_test(kinematics_test SOURCES model/kinematics_test.cpp model/sole_geometry_test.cpp)
zmpkit_add_test(cli_test SOURCES cli/cli_test.cpp)
add_dependencies(cli_test zmpkit_cli)

# VRML loader tests
zmpkit_add_test(vrml_loader_test SOURCES model/vrml_loader_test.cpp)

# Choreonoid .body loader tests
zmpkit_add_test(choreonoid_body_loader_test SOURCES model/choreonoid_body_loader_test.cpp)

# URDF / MJCF loader tests and the MuJoCo kinematics oracle
zmpkit_add_test(urdf_loader_test SOURCES model/urdf_loader_test.cpp model/urdf_in_the_wild_test.cpp LIBS console_bridge::console_bridge)
zmpkit_add_test(mjcf_loader_test SOURCES model/mjcf_loader_test.cpp LIBS mujoco::mujoco)
zmpkit_add_test(kinematics_oracle_test SOURCES model/kinematics_oracle_test.cpp LIBS mujoco::mujoco)
# MuJoCo 2.2.2 as the oracle of zmpkit's own MJCF reader
zmpkit_add_test(mjcf_oracle_test SOURCES model/mjcf_oracle_test.cpp LIBS mujoco::mujoco)

# RBDL Lua loader tests (a plain Lua state reads the real model independently)
zmpkit_add_test(rbdl_lua_loader_test SOURCES model/rbdl_lua_loader_test.cpp LIBS PkgConfig::lua)

# SDF loader tests (libsdformat), with the URDF loader against libsdformat's URDF conversion
zmpkit_add_test(sdf_loader_test SOURCES model/sdf_loader_test.cpp)
target_include_directories(sdf_loader_test PRIVATE ${PROJECT_SOURCE_DIR}/lib)  # lib/model/sdf's private header
add_dependencies(sdf_loader_test zmpkit_cli)

# Every model in ../shared/data (five formats, written by other tools) loads with its file's mass sum
zmpkit_add_test(model_corpus_test SOURCES model/model_corpus_test.cpp LIBS nlohmann_json::nlohmann_json)
add_dependencies(model_corpus_test zmpkit_cli)

# Sample robot: VRML, URDF and MJCF twins agree
zmpkit_add_test(sample_robot_twins_test SOURCES model/sample_robot_twins_test.cpp)

# io: importers
zmpkit_add_test(io_test SOURCES io/text_table_test.cpp io/hrpsys_test.cpp io/csv_manifest_test.cpp
  io/openhrp_log_test.cpp io/broken_corpus_test.cpp io/manifest_strict_test.cpp io/time_base_test.cpp)
target_include_directories(io_test PRIVATE ${PROJECT_SOURCE_DIR}/lib)  # lib/io's private headers
# C3D: the c3d.org samples, the plate formulas against closed forms, byte orders and corrupt files
zmpkit_add_test(c3d_test SOURCES io/c3d_real_test.cpp io/c3d_plate_test.cpp io/c3d_reader_test.cpp)
target_include_directories(c3d_test PRIVATE ${PROJECT_SOURCE_DIR}/lib)  # lib/io/c3d's private headers
# MATLAB v7.3: h5py-written fixtures (YARP logger layout, plain arrays, bad input) and the real iCub walk
zmpkit_add_test(mat_test SOURCES io/mat_importer_test.cpp io/mat_real_test.cpp)
target_include_directories(mat_test PRIVATE ${PROJECT_SOURCE_DIR}/lib)  # lib/io/hdf5's private headers
zmpkit_add_test(mat_cli_test SOURCES cli/mat_cli_test.cpp)
add_dependencies(mat_cli_test zmpkit_cli)
zmpkit_add_test(c3d_cli_test SOURCES cli/c3d_cli_test.cpp)
add_dependencies(c3d_cli_test zmpkit_cli)
zmpkit_add_test(io_cli_test SOURCES cli/io_cli_test.cpp)
add_dependencies(io_cli_test zmpkit_cli)
# Eurobench humanoid layout: the real REEM-C trials against tests/io/eurobench_reference.py's numbers
zmpkit_add_test(eurobench_io_test SOURCES io/eurobench_test.cpp LIBS nlohmann_json::nlohmann_json)
target_include_directories(eurobench_io_test PRIVATE ${PROJECT_SOURCE_DIR}/lib)  # lib/io's private headers
zmpkit_add_test(eurobench_cli_test SOURCES cli/eurobench_cli_test.cpp LIBS nlohmann_json::nlohmann_json)
add_dependencies(eurobench_cli_test zmpkit_cli)
zmpkit_add_test(model_bundle_test SOURCES io/model_bundle_test.cpp)  # export --with-model's copy of a model
zmpkit_add_test(trial_travel_cli_test SOURCES cli/trial_travel_cli_test.cpp)  # copied and exported trials
add_dependencies(trial_travel_cli_test zmpkit_cli)

# sim: the sample simulator
zmpkit_add_test(sim_test SOURCES sim/leg_ik_test.cpp sim/preview_control_test.cpp sim/footstep_plan_test.cpp
  sim/simulation_test.cpp LIBS zmpkit_sim)

# analysis: filters, contact, geometry, metrics (building blocks), the ZMPs, and Analyze on the
# sample trials' ground truth
zmpkit_add_test(analysis_blocks_test SOURCES analysis/filters_test.cpp analysis/contact_test.cpp
  analysis/phases_test.cpp analysis/polygon_test.cpp analysis/metrics_test.cpp analysis/sincos_test.cpp
  analysis/kinematics_lanes_test.cpp analysis/sweep_test.cpp analysis/sole_polygons_test.cpp
  analysis/polygon_lanes_test.cpp analysis/jumps_test.cpp analysis/analysis_switches_test.cpp)
target_include_directories(analysis_blocks_test PRIVATE ${PROJECT_SOURCE_DIR}/lib)  # lib/analysis' private headers
zmpkit_add_test(analysis_test SOURCES analysis/reference_zmp_test.cpp analysis/actual_zmp_test.cpp
  analysis/actual_zmp_lanes_test.cpp analysis/analysis_test.cpp analysis/ground_truth_test.cpp
  analysis/logged_links_test.cpp analysis/foot_frames_test.cpp analysis/balance_test.cpp
  analysis/balance_samples_test.cpp)
zmpkit_add_test(analyze_cli_test SOURCES cli/analyze_cli_test.cpp LIBS nlohmann_json::nlohmann_json)
add_dependencies(analyze_cli_test zmpkit_cli)

# render: ticks, decimation, the cairo renderer (layout, formats, determinism, fonts), the figure set
zmpkit_add_test(render_test SOURCES render/ticks_test.cpp render/decimate_test.cpp render/cairo_renderer_test.cpp
  render/figures_test.cpp render/legend_layout_test.cpp render/readable_range_test.cpp LIBS zmpkit::render PkgConfig::cairo ${CMAKE_DL_LIBS})
target_include_directories(render_test PRIVATE ${PROJECT_SOURCE_DIR}/lib)  # lib/render's private headers

# render: the video's frames (scenes at an instant), schedule, H.264 file (checked with ffprobe and
# ffmpeg from Debian's ffmpeg package) and `zmpkit video`
zmpkit_add_test(video_test SOURCES render/frame_scenes_test.cpp render/video_test.cpp render/yuv_convert_test.cpp
  LIBS zmpkit::render fmt::fmt)
target_include_directories(video_test PRIVATE ${PROJECT_SOURCE_DIR}/lib)  # lib/render's private headers
add_dependencies(video_test zmpkit_cli)

# render: golden images of the figure set (tests/data/golden, ZMPKIT_UPDATE_GOLDENS=1 to regenerate),
# compared by PSNR and SSIM through OpenCV (zmpkit::opencv, cmake/ZmpkitOpenCV.cmake).
zmpkit_add_test(golden_test SOURCES render/golden_test.cpp render/image_compare.cpp
  LIBS zmpkit::render PkgConfig::cairo fmt::fmt zmpkit::opencv ${CMAKE_DL_LIBS})
target_include_directories(golden_test PRIVATE ${PROJECT_SOURCE_DIR}/lib ${CMAKE_CURRENT_SOURCE_DIR})
# A failing comparison leaves the rendering and the difference picture here.
target_compile_definitions(golden_test PRIVATE ZMPKIT_GOLDEN_FAILURE_DIR="${CMAKE_CURRENT_BINARY_DIR}/golden_failures")

# cli: `zmpkit figures` end to end, bad input included
zmpkit_add_test(figures_cli_test SOURCES cli/figures_cli_test.cpp)
add_dependencies(figures_cli_test zmpkit_cli)

# render, 3-D: tessellation, camera, the scenes of a trial, the OSMesa renderer against closed
# forms, Fig.1 in every format
zmpkit_add_test(render3d_test SOURCES render/scene3d_test.cpp render/collada_mesh_test.cpp render/stand_in_shapes_test.cpp render/offscreen_renderer_test.cpp
  render/robot_figure_test.cpp LIBS zmpkit::render)
target_include_directories(render3d_test PRIVATE ${PROJECT_SOURCE_DIR}/lib)  # lib/render's private headers
# Pictures the 3-D tests draw for a person to look at go to the build tree, never the checkout.
target_compile_definitions(render3d_test PRIVATE ZMPKIT_TEST_PICTURE_DIR="${CMAKE_CURRENT_BINARY_DIR}")

# viewer (issue #7): navigation and keys on a hand-made analysis, the frame on the sample walk with
# masked intervals, `zmpkit view` headless and its errors, and the window under Xvfb driven by
# xdotool (skipped when xvfb, xdotool or x11-apps are missing)
zmpkit_add_test(viewer_test SOURCES viewer/navigation_test.cpp viewer/frame_composer_test.cpp viewer/masked_walk.cpp
  LIBS zmpkit_viewer)
zmpkit_add_test(view_cli_test SOURCES viewer/view_cli_test.cpp LIBS zmpkit::render)
add_dependencies(view_cli_test zmpkit_cli)
zmpkit_add_test(view_xvfb_test SOURCES viewer/xvfb_view_test.cpp viewer/masked_walk.cpp LIBS zmpkit_viewer fmt::fmt)
add_dependencies(view_xvfb_test zmpkit_cli)
# reports: batch reports (issue #8): escaping, hashes, shards, gates, batch files, result JSON and
# step curves (closed forms), the trial job (incremental, corrupt trials), shards merged = one run
zmpkit_add_test(reports_test SOURCES reports/reports_basics_test.cpp reports/reports_job_test.cpp
  LIBS zmpkit::reports)
# reports: `zmpkit report` over 50 generated trials, and the site in headless Chromium (Debian's
# chromium and chromium-driver, driven by browser_check.py; skipped when absent). Screenshots land
# in the build folder.
# One ctest test for the whole program: its tests share one 50-trial campaign made once in
# SetUpTestSuite, where a ctest test per gtest test (a process each) would make it nine times
# (about 45 s in release, 10 min of CPU under ASan).
add_executable(report_cli_test reports/report_cli_test.cpp)
target_link_libraries(report_cli_test PRIVATE zmpkit_test_support nlohmann_json::nlohmann_json)
add_test(NAME report_cli_test COMMAND report_cli_test WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
add_dependencies(report_cli_test zmpkit_cli)
target_compile_definitions(report_cli_test PRIVATE
  ZMPKIT_BROWSER_CHECK="${CMAKE_CURRENT_SOURCE_DIR}/reports/browser_check.py"
  ZMPKIT_REPORT_SCREENSHOT_DIR="${CMAKE_CURRENT_BINARY_DIR}/report_screenshots")

# io/bag: ROS bags — the MCAP reader on the conformance files, the rosbag2 sample bags and
# damaged files made by the tests
find_package(PkgConfig REQUIRED)
pkg_check_modules(bag_test_zstd REQUIRED IMPORTED_TARGET libzstd)
pkg_check_modules(bag_test_lz4 REQUIRED IMPORTED_TARGET liblz4)
find_package(yaml-cpp REQUIRED)  # the rosbag2 samples' metadata.yaml, read independently of zmpkit
zmpkit_add_test(bag_test SOURCES io/bag/mcap_conformance_test.cpp io/bag/mcap_rosbag2_test.cpp
  io/bag/mcap_damaged_test.cpp io/bag/ros2msg_test.cpp
  io/bag/cdr_decoder_test.cpp
  LIBS nlohmann_json::nlohmann_json yaml-cpp PkgConfig::bag_test_zstd PkgConfig::bag_test_lz4)
target_include_directories(bag_test PRIVATE ${PROJECT_SOURCE_DIR}/lib)  # lib/io/bag's private headers
zmpkit_add_test(bag_info_cli_test SOURCES cli/bag_info_cli_test.cpp LIBS nlohmann_json::nlohmann_json)  # zmpkit info BAG
add_dependencies(bag_info_cli_test zmpkit_cli)

# analysis: the cut-off chosen from the data (Winter's residual analysis, --lowpass-hz auto) and logged
# derivatives used in place of differentiated ones (--derivatives)
zmpkit_add_test(derivatives_test SOURCES analysis/residual_analysis_test.cpp analysis/logged_derivatives_test.cpp
  io/manifest_derivatives_test.cpp analysis/lowpass_auto_real_test.cpp)
