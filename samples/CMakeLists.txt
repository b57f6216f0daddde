# samples/: the sample robot (robot/, data only) and the sample simulator that makes the
# committed sample trials (sim/, the zmpkit_sim library behind `zmpkit simulate`).
if(ZMPKIT_HAVE_SIMULATOR)
  add_subdirectory(sim)
endif()
