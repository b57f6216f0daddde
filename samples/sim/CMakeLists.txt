# zmpkit_sim: walking pattern (footstep plan, cart-table preview control, swing feet, leg IK),
# the MuJoCo simulation of zmpbot with sensor models and a ZMP stabilizer, and the writers of
# the sample trials (hrpsys DataLogger files, zmpkit CSV + manifest). Like lib/, it never prints.
add_library(zmpkit_sim
  footstep_plan.cpp
  preview_control.cpp
  leg_ik.cpp
  walking_pattern.cpp
  sensor_model.cpp
  stabilizer.cpp
  contact_truth.cpp
  simulator.cpp
  metrics.cpp
  hrpsys_log.cpp
  trial_output.cpp
)
target_include_directories(zmpkit_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
# The robot the simulator loads unless told otherwise: the MJCF twin of zmpbot.
target_compile_definitions(zmpkit_sim PRIVATE
  ZMPKIT_SIM_DEFAULT_ROBOT="${CMAKE_CURRENT_SOURCE_DIR}/../robot/zmpbot.xml")
target_link_libraries(zmpkit_sim PUBLIC zmpkit::core PRIVATE mujoco::mujoco)
