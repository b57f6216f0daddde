# libFuzzer targets, one per text importer and per model format, and the ROS bag readers (clang only: CC=clang CXX=clang++
# -DZMPKIT_BUILD_FUZZERS=ON; libFuzzer comes with Debian's libclang-rt-14-dev). zmpkit_core is
# built with clang's coverage instrumentation (-fsanitize=fuzzer-no-link) so that libFuzzer sees
# the importers' branches, not only the harness's. scripts/run-fuzzers.sh configures a build
# (with ASan + UBSan), builds every target and runs each for a bounded time.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "ZMPKIT_BUILD_FUZZERS needs clang (libFuzzer): configure with CC=clang CXX=clang++")
endif()
target_compile_options(zmpkit_core PRIVATE -fsanitize=fuzzer-no-link)
# format -> the file name a single-file input is written to (formats detect by name too)
set(zmpkit_fuzzers
  "hrpsys_seqplay|walk.pos"
  "hrpsys_datalogger|log.RobotHardware0_q"
  "delimited|walk.csv"
  "zmpkit_csv|trial.yaml"
  "openhrp_log|walk.log"
  "grxui_csv|robot.csv"
  "c3d|trial.c3d"
  "eurobench|pos.csv"  # a trial folder: the seeds hold its files as "=== name" sections
  "matlab_v73|trial.mat")
set(zmpkit_fuzz_targets "")
foreach(entry IN LISTS zmpkit_fuzzers)
  string(REPLACE "|" ";" parts "${entry}")
  list(GET parts 0 format)
  list(GET parts 1 file)
  add_executable(fuzz_${format} fuzz_importer.cpp)
  target_compile_definitions(fuzz_${format} PRIVATE ZMPKIT_FUZZ_FORMAT="${format}" ZMPKIT_FUZZ_FILE="${file}")
  target_compile_options(fuzz_${format} PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_${format} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(fuzz_${format} PRIVATE zmpkit::core zmpkit_build_flags)
  list(APPEND zmpkit_fuzz_targets fuzz_${format})
endforeach()
# Model files: format -> the file name the input is written to (fuzz_model.cpp, LoadRobotModel)
# A fuzz build caps the Lua sandbox at 10 million instructions (instead of 100 million) so that an
# endless loop costs a fraction of a second under ASan.
target_compile_definitions(zmpkit_core PRIVATE ZMPKIT_LUA_INSTRUCTION_LIMIT=10000000)
# ... and refuses HDF5 datasets of more than 2^20 values (instead of 2^26) in the MATLAB v7.3 reader.
set_source_files_properties(${PROJECT_SOURCE_DIR}/lib/io/hdf5/hdf5_file.cpp TARGET_DIRECTORY zmpkit_core
                            PROPERTIES COMPILE_DEFINITIONS ZMPKIT_HDF5_MAX_ELEMENTS=1048576)
set(zmpkit_model_fuzzers
  "body|robot.body"
  "lua|model.lua"
  "mjcf|model.xml"
  "vrml|robot.wrl"
  "urdf|robot.urdf")
foreach(entry IN LISTS zmpkit_model_fuzzers)
  string(REPLACE "|" ";" parts "${entry}")
  list(GET parts 0 format)
  list(GET parts 1 file)
  add_executable(fuzz_model_${format} fuzz_model.cpp)
  target_compile_definitions(fuzz_model_${format} PRIVATE ZMPKIT_FUZZ_FILE="${file}")
  target_compile_options(fuzz_model_${format} PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_model_${format} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(fuzz_model_${format} PRIVATE zmpkit::core zmpkit_build_flags)
  list(APPEND zmpkit_fuzz_targets fuzz_model_${format})
endforeach()
# ROS bags (fuzz_bag.cpp): the MCAP reader with CDR decoding (fuzz_bag_mcap), and the ros2msg parser
# with the CDR decoder alone (fuzz_bag_cdr). They reach lib/io/bag's private headers.
foreach(bag IN ITEMS mcap cdr)
  add_executable(fuzz_bag_${bag} fuzz_bag.cpp)
  target_compile_definitions(fuzz_bag_${bag} PRIVATE ZMPKIT_FUZZ_BAG="${bag}")
  target_include_directories(fuzz_bag_${bag} PRIVATE ${PROJECT_SOURCE_DIR}/lib)
  target_compile_options(fuzz_bag_${bag} PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_bag_${bag} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(fuzz_bag_${bag} PRIVATE zmpkit::core zmpkit_build_flags)
  list(APPEND zmpkit_fuzz_targets fuzz_bag_${bag})
endforeach()
add_custom_target(fuzzers DEPENDS ${zmpkit_fuzz_targets})
