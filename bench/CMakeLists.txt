# Benchmarks (Google Benchmark). Results and how to reproduce them: bench/RESULTS.md.
find_package(benchmark REQUIRED)

add_executable(kinematics_bench kinematics_bench.cpp)
target_link_libraries(kinematics_bench PRIVATE zmpkit::core benchmark::benchmark)
target_compile_definitions(kinematics_bench PRIVATE
  ZMPKIT_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data"
  ZMPKIT_SAMPLES_DIR="${PROJECT_SOURCE_DIR}/samples")

# Import: delimited text through a manifest (issue #4). `import_bench --rss` measures peak memory.
add_executable(import_bench import_bench.cpp)
target_link_libraries(import_bench PRIVATE zmpkit::core benchmark::benchmark fmt::fmt)

# Analysis: one 60 s, 1 kHz SampleRobot trial through Analyze (issue #5).
add_executable(analysis_bench analysis_bench.cpp)
target_link_libraries(analysis_bench PRIVATE zmpkit::core benchmark::benchmark)
target_compile_definitions(analysis_bench PRIVATE ZMPKIT_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data")

# Video: frames of a sample walk drawn and encoded to 1280x720 H.264, per layout (issue #6).
add_executable(video_bench video_bench.cpp)
target_link_libraries(video_bench PRIVATE zmpkit::core zmpkit::render benchmark::benchmark)
target_compile_definitions(video_bench PRIVATE ZMPKIT_SAMPLES_DIR="${PROJECT_SOURCE_DIR}/samples")

# Figures: the whole figure set built and rendered in memory to PNG, PDF and SVG (issue #6), for the
# walk4-stabilized sample and a 60 s, 1 kHz SampleRobot trial.
add_executable(figures_bench figures_bench.cpp walking_trial.cpp)
target_link_libraries(figures_bench PRIVATE zmpkit::core zmpkit::render benchmark::benchmark)
target_compile_definitions(figures_bench PRIVATE
  ZMPKIT_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data"
  ZMPKIT_SAMPLES_DIR="${PROJECT_SOURCE_DIR}/samples")

# 3-D: OffscreenRenderer3D::Render of the sample robot at 640x360, 640x720, 1280x720 (issue #6).
# `render3d_bench --png=DIR` writes the frames it draws instead of timing them.
add_executable(render3d_bench render3d_bench.cpp)
target_link_libraries(render3d_bench PRIVATE zmpkit::render benchmark::benchmark)
target_compile_definitions(render3d_bench PRIVATE ZMPKIT_SAMPLES_DIR="${PROJECT_SOURCE_DIR}/samples")

# Viewer: seeking to random samples and redrawing the whole 1280x720 viewer frame (issue #7).
add_executable(viewer_bench viewer_bench.cpp)
target_link_libraries(viewer_bench PRIVATE zmpkit_viewer benchmark::benchmark)
target_compile_definitions(viewer_bench PRIVATE ZMPKIT_SAMPLES_DIR="${PROJECT_SOURCE_DIR}/samples")

# ROS 2 bags: a 2-minute 1 kHz JointState stream in zstd MCAP chunks, read and decoded (issue 19).
find_package(PkgConfig REQUIRED)
pkg_check_modules(bench_zstd REQUIRED IMPORTED_TARGET libzstd)
pkg_check_modules(bench_lz4 REQUIRED IMPORTED_TARGET liblz4)
add_executable(bag_bench bag_bench.cpp)
target_include_directories(bag_bench PRIVATE ${PROJECT_SOURCE_DIR}/lib ${PROJECT_SOURCE_DIR}/tests)  # lib/io/bag; the tests' MCAP writer
target_link_libraries(bag_bench PRIVATE zmpkit::core benchmark::benchmark PkgConfig::bench_zstd PkgConfig::bench_lz4)

# Python against C++ (issue #22): the C++ half of bench/python_analyze_bench.py, which times
# zmpkit.analyze and zmpkit::Analyze on the same exported bench trial in one run.
add_executable(python_analyze_bench python_analyze_bench.cpp walking_trial.cpp)
target_link_libraries(python_analyze_bench PRIVATE zmpkit::core)
target_compile_definitions(python_analyze_bench PRIVATE ZMPKIT_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data")
