# analysis/: the ZMPs, filters, contact, support polygons, flags and metrics. Sources join
# zmpkit_core (one library). nlohmann-json writes the metrics.
target_sources(zmpkit_core PRIVATE
  # building blocks
  intervals.cpp
  butterworth.cpp
  savitzky_golay.cpp
  filters.cpp
  differentiation.cpp
  auto_cutoffs.cpp  # the groups --lowpass-hz auto chooses a cut-off for
  logged_rates.cpp  # logged velocities in place of differentiated ones (--derivatives)
  residual_analysis.cpp  # Winter's residual analysis: --lowpass-hz auto
  contact.cpp
  phases.cpp
  polygon.cpp
  metrics.cpp
  # the trial's motion and the two ZMPs
  sincos.cpp
  kinematics_lanes.cpp
  motion.cpp
  reference_zmp.cpp
  logged_links.cpp
  actual_zmp.cpp
  wrench_frame.cpp
  # flags, support, comparisons: the steps of Analyze
  spikes.cpp
  support.cpp
  comparisons.cpp
  balance.cpp
  analysis.cpp
  analysis_switches.cpp  # the front ends' on/off switches onto AnalysisOptions (CLI, Python)
  analysis_output.cpp
)
target_link_libraries(zmpkit_core PRIVATE nlohmann_json::nlohmann_json)
# GCC 12 at -O2 vectorises only loops whose trip count needs no remainder ("very cheap" cost
# model), which leaves the filters' loops over samples scalar. The usual cost model vectorises
# them across independent outputs; it never reorders a sum (no -ffast-math), so results are the
# same to the bit. -ffp-contract=off: the AVX-512 clones (vector_clones.h) have fused multiply-add,
# and contracting a * b + c there would give other bits than the baseline and AVX2 copies.
set_source_files_properties(butterworth.cpp savitzky_golay.cpp filters.cpp metrics.cpp sincos.cpp kinematics_lanes.cpp motion.cpp reference_zmp.cpp
  actual_zmp.cpp polygon.cpp support.cpp spikes.cpp comparisons.cpp
  TARGET_DIRECTORY zmpkit_core PROPERTIES COMPILE_OPTIONS "$<$<CXX_COMPILER_ID:GNU>:-fvect-cost-model=dynamic;-ffp-contract=off>")
# The four-sample kinematics (kinematics_lanes.cpp) is loops of 3 and 9 over lane vectors: -O2 keeps
# them as loops, with the vectors on the stack; -O3 unrolls them whole and keeps them in registers.
# The same operations in the same order, so the same results.
set_property(SOURCE kinematics_lanes.cpp TARGET_DIRECTORY zmpkit_core APPEND PROPERTY COMPILE_OPTIONS "$<$<CXX_COMPILER_ID:GNU>:-O3>")
