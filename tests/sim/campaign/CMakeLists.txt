# Campaign tests (issue 6): Wilson interval, the cone estimator's P(A | delta_c), determinism over jobs, resume;
# (issue 17) the resume fingerprint, and a campaign under fault injection; the worker threads (no trial lost, no hang);
# (issue 14) time to first fix; (issue 15.2) the early stop against the whole window, the limb gate; (issue 15.3) the
# cone search on only the values it needs against the whole array; the cone memo shared between campaigns.
foreach(t test_campaign_wilson_and_cone test_campaign_runner_deterministic_and_resumable
    test_campaign_resume_fingerprint test_campaign_fault_injection test_campaign_trial_scheduler
    test_campaign_first_fix test_campaign_early_stop test_cone_needed_values test_cone_memo)
  sepnav_add_cmocka_test(NAME ${t} SOURCES ${t}.cpp LIBS sepnav_sim_campaign LABELS sim TIMEOUT 300)
  target_include_directories(${t} PRIVATE ${CMAKE_SOURCE_DIR}/tests/sim)
  # One scratch folder per test: ctest -j runs them side by side.
  file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/tmp_${t})
  target_compile_definitions(${t} PRIVATE SEPNAV_TEST_TMP_DIR="${CMAKE_CURRENT_BINARY_DIR}/tmp_${t}"
    SEPNAV_SCENARIO_DIR="${CMAKE_SOURCE_DIR}/sim/scenarios")
  sepnav_cxx_warnings(${t})
endforeach()
# 3 cases x 500 trials in both trial lengths: about 4.5 min on 2 free cores, longer beside other tests.
set_tests_properties(test_campaign_early_stop PROPERTIES TIMEOUT 1800)

# The command: table output, --json, exit status 2 naming file:line:key for a bad scenario.
sepnav_add_cmocka_test(NAME test_sepnav_campaign_cli SOURCES test_sepnav_campaign_cli.cpp
  LIBS nlohmann_json::nlohmann_json Eigen3::Eigen LABELS sim TIMEOUT 300)
target_include_directories(test_sepnav_campaign_cli PRIVATE ${CMAKE_SOURCE_DIR}/tests/sim)
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/tmp_test_sepnav_campaign_cli)
target_compile_definitions(test_sepnav_campaign_cli PRIVATE SEPNAV_EXE="$<TARGET_FILE:sepnav>"
  SEPNAV_SCENARIO_DIR="${CMAKE_SOURCE_DIR}/sim/scenarios"
  SEPNAV_TEST_TMP_DIR="${CMAKE_CURRENT_BINARY_DIR}/tmp_test_sepnav_campaign_cli")
add_dependencies(test_sepnav_campaign_cli sepnav)
sepnav_cxx_warnings(test_sepnav_campaign_cli)

# MPI sharding: only when the campaign library was built with MPI and a launcher is installed.
find_program(SEPNAV_MPIRUN mpirun)
if(SEPNAV_CAMPAIGN_HAVE_MPI AND SEPNAV_MPIRUN)
  add_test(NAME test_campaign_mpi_matches_single_process
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_campaign_mpi.sh $<TARGET_FILE:sepnav> ${CMAKE_SOURCE_DIR}/sim/scenarios
      ${CMAKE_CURRENT_BINARY_DIR}/tmp_test_campaign_mpi)
  file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/tmp_test_campaign_mpi)
  set_tests_properties(test_campaign_mpi_matches_single_process PROPERTIES LABELS sim TIMEOUT 300)
endif()
