# analysis/: the ZMPs, filters, contact, support polygons, flags and metrics. Sources join
# zmpkit_core (one library). nlohmann-json writes the metrics.
target_sources(zmpkit_core PRIVATE
  # building blocks
  intervals.cpp
  butterworth.cpp
  savitzky_golay.cpp
  filters.cpp
  differentiation.cpp
  contact.cpp
  phases.cpp
  polygon.cpp
  metrics.cpp
  # the trial's motion and the two ZMPs
  motion.cpp
  reference_zmp.cpp
  actual_zmp.cpp
  # flags, support, comparisons: the steps of Analyze
  spikes.cpp
  support.cpp
  comparisons.cpp
  analysis.cpp
  analysis_output.cpp
)
target_link_libraries(zmpkit_core PRIVATE nlohmann_json::nlohmann_json)
