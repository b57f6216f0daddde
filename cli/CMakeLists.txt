# The zmpkit command line: thin verbs over zmpkit::core.
add_executable(zmpkit_cli
  main.cpp
  overview.cpp  # zmpkit alone: the verbs and the exit codes
  exit_codes.cpp
  model_info.cpp
  info.cpp info_resolved.cpp export.cpp time_base_options.h  # zmpkit info / export (importers); the time-base options of every verb
  bag_info.cpp  # zmpkit info on a ROS bag (topics, types, counts, rates)
  simulate.cpp  # zmpkit simulate (samples/sim)
  analyze.cpp analysis_summary.cpp analysis_options.cpp  # zmpkit analyze (lib/analysis)
  figures.cpp  # zmpkit figures (lib/render)
  video.cpp  # zmpkit video (lib/render)
  view.cpp  # zmpkit view (viewer/)
  report.cpp  # zmpkit report (reports/)
)
set_target_properties(zmpkit_cli PROPERTIES OUTPUT_NAME zmpkit)
target_include_directories(zmpkit_cli PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(zmpkit_cli PRIVATE ZMPKIT_VERSION="${PROJECT_VERSION}")
target_link_libraries(zmpkit_cli PRIVATE zmpkit::core zmpkit::render CLI11::CLI11 nlohmann_json::nlohmann_json)
target_link_libraries(zmpkit_cli PRIVATE zmpkit_sim)  # zmpkit simulate
target_link_libraries(zmpkit_cli PRIVATE zmpkit_viewer)  # zmpkit view
target_link_libraries(zmpkit_cli PRIVATE zmpkit::reports)  # zmpkit report
