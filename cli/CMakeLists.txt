# The zmpkit command line: thin verbs over zmpkit::core.
add_executable(zmpkit_cli
  main.cpp
  overview.cpp  # zmpkit alone: the verbs and the exit codes
  exit_codes.cpp
  model_info.cpp
  info.cpp export.cpp time_base_options.h  # zmpkit info / export (importers); the time-base options of every verb
  bag_info.cpp  # zmpkit info on a ROS bag (topics, types, counts, rates)
  analyze.cpp analysis_summary.cpp analysis_options.cpp  # zmpkit analyze (lib/analysis)
  not_built.cpp  # a verb whose part is not in this build says so (exit code 7)
)
set_target_properties(zmpkit_cli PROPERTIES OUTPUT_NAME zmpkit)
target_include_directories(zmpkit_cli PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(zmpkit_cli PRIVATE ZMPKIT_VERSION="${PROJECT_VERSION}")
target_link_libraries(zmpkit_cli PRIVATE zmpkit::core CLI11::CLI11 nlohmann_json::nlohmann_json)
# The parts built only with their packages (cmake/ZmpkitFeatures.cmake); without one, its verbs are
# the not-built ones, which say how to get them.
if(ZMPKIT_HAVE_SIMULATOR)
  target_sources(zmpkit_cli PRIVATE simulate.cpp)  # zmpkit simulate (samples/sim)
  target_link_libraries(zmpkit_cli PRIVATE zmpkit_sim)
else()
  target_sources(zmpkit_cli PRIVATE not_built_simulator.cpp)
endif()
if(ZMPKIT_HAVE_GRAPHICS)
  target_sources(zmpkit_cli PRIVATE
    figures.cpp  # zmpkit figures (lib/render)
    video.cpp  # zmpkit video (lib/render)
    view.cpp  # zmpkit view (viewer/)
    report.cpp  # zmpkit report (reports/)
  )
  target_link_libraries(zmpkit_cli PRIVATE zmpkit::render zmpkit_viewer zmpkit::reports)
else()
  target_sources(zmpkit_cli PRIVATE not_built_graphics.cpp)
endif()
