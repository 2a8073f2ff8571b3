# Software-in-the-loop: the trial world, the lockstep engine (and its fault injection), assessor, in-process loop.
add_library(sepnav_sim_sil STATIC
  accuracy_coverage.cpp
  assessor.cpp
  assessor_node.cpp
  bus.cpp
  fault_injection.cpp
  first_fix.cpp
  fsw_config_file.cpp
  reference_fix.cpp
  in_process.cpp
  lcm_messages.cpp
  lockstep.cpp
  log_tap.cpp
  result_format.cpp
  sil_config.cpp
  sky_message.cpp
  trial_runner.cpp
  trial_world.cpp
)
target_include_directories(sepnav_sim_sil PUBLIC ${CMAKE_SOURCE_DIR}/sim)
target_link_libraries(sepnav_sim_sil PUBLIC sepnav_lcmtypes_cpp sepnav_fsw_lcm sepnav_sim_gnss sepnav_sim_rinex sepnav_sim_io
  sepnav_sim_separation sepnav_sim_dynamics sepnav_sim_analytic sepnav_sim_environment
  nlohmann_json::nlohmann_json Eigen3::Eigen Ceres::ceres)
sepnav_cxx_warnings(sepnav_sim_sil)
