# Software-in-the-loop tests: loops across processes, over udpm inside a private network namespace.
add_executable(roundtrip_echo roundtrip_echo.c)
target_link_libraries(roundtrip_echo PRIVATE sepnav_lcmtypes_c)
sepnav_fsw_warnings(roundtrip_echo)
add_executable(roundtrip_ping roundtrip_ping.cpp)
target_link_libraries(roundtrip_ping PRIVATE sepnav_lcmtypes_cpp)
sepnav_cxx_warnings(roundtrip_ping)
set_target_properties(roundtrip_echo roundtrip_ping PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests/bin)

add_test(NAME sil_lcm_roundtrip_c_cpp_udpm
  COMMAND ${CMAKE_SOURCE_DIR}/tools/netns_run -- ${CMAKE_CURRENT_SOURCE_DIR}/run_roundtrip.sh
          ${CMAKE_BINARY_DIR}/tests/bin 25)
set_tests_properties(sil_lcm_roundtrip_c_cpp_udpm PROPERTIES TIMEOUT 120 LABELS sil)

sepnav_add_cmocka_test(NAME test_sil_assessor SOURCES test_assessor.cpp LIBS sepnav_sim_sil LABELS sil)
sepnav_cxx_warnings(test_sil_assessor)
# The accuracy scoring alone (issue 18): chi-square(3) coverage, before/after-first-full-fix bins.
sepnav_add_cmocka_test(NAME test_sil_accuracy_coverage SOURCES test_accuracy_coverage.cpp LIBS sepnav_sim_sil LABELS sil)
sepnav_cxx_warnings(test_sil_accuracy_coverage)
# The assessor's message store (issue 15.2: a sorted vector reused across trials) against std::map.
sepnav_add_cmocka_test(NAME test_sil_keyed_series SOURCES test_keyed_series.cpp LIBS sepnav_sim_sil LABELS sil)
sepnav_cxx_warnings(test_sil_keyed_series)
# The time to first fix (issue 14): the rule on the hand-made sequences the Python rule is tested on too.
sepnav_add_cmocka_test(NAME test_sil_first_fix SOURCES test_first_fix.cpp LIBS sepnav_sim_sil LABELS sil)
target_compile_definitions(test_sil_first_fix PRIVATE SEPNAV_FIRST_FIX_CASES="${CMAKE_CURRENT_SOURCE_DIR}/first_fix_cases.json")
sepnav_cxx_warnings(test_sil_first_fix)

# Three-process SIL over udpm against the in-process memq loop, fault injection, a dying node.
add_test(NAME sil_modes_udpm_vs_memq_and_faults
  COMMAND ${CMAKE_SOURCE_DIR}/tools/netns_run -- ${CMAKE_CURRENT_SOURCE_DIR}/sil_modes.sh ${CMAKE_BINARY_DIR}
          ${CMAKE_SOURCE_DIR})
# Kills a node one second into a run and times Ctrl-C: run alone so the machine's load cannot move those moments.
set_tests_properties(sil_modes_udpm_vs_memq_and_faults PROPERTIES TIMEOUT 600 LABELS sil RUN_SERIAL TRUE
  ENVIRONMENT "PATH=${CMAKE_SOURCE_DIR}/.venv/bin:$ENV{PATH}")

sepnav_add_cmocka_test(NAME test_sil_sim_vs_fsw SOURCES test_sim_vs_fsw.cpp LIBS sepnav_sim_sil LABELS sil TIMEOUT 600)
target_compile_definitions(test_sil_sim_vs_fsw PRIVATE SEPNAV_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data")
sepnav_cxx_warnings(test_sil_sim_vs_fsw)

sepnav_add_cmocka_test(NAME test_fsw_node_config SOURCES test_fsw_node_config.c LIBS sepnav_fsw_lcm LABELS sil)
target_compile_definitions(test_fsw_node_config PRIVATE _POSIX_C_SOURCE=200809L)
sepnav_fsw_warnings(test_fsw_node_config)

# The in-process bus against LCM's memq (issue 15.2): the same deliveries in the same order, patterns refused.
sepnav_add_cmocka_test(NAME test_sil_bus SOURCES test_bus.cpp LIBS sepnav_sim_sil LABELS sil TIMEOUT 60)
target_include_directories(test_sil_bus PRIVATE ${CMAKE_SOURCE_DIR}/tests/sim)
sepnav_cxx_warnings(test_sil_bus)

# The lockstep engine and fault injection (issue 13.1, 17): exact answer matching, every epoch accounted, no hang.
sepnav_add_cmocka_test(NAME test_sil_lockstep_and_faults SOURCES test_lockstep_and_faults.cpp LIBS sepnav_sim_sil
  LABELS sil TIMEOUT 300)
target_include_directories(test_sil_lockstep_and_faults PRIVATE ${CMAKE_SOURCE_DIR}/tests/sim)
sepnav_cxx_warnings(test_sil_lockstep_and_faults)

# Issue 17.6 across processes: an fsw_node started 3 s late makes the trial invalid (exit 3), not a scored failure.
add_test(NAME sil_late_fsw_node_marks_trial_invalid
  COMMAND ${CMAKE_SOURCE_DIR}/tools/netns_run -- ${CMAKE_CURRENT_SOURCE_DIR}/sil_lost_data.sh ${CMAKE_BINARY_DIR})
set_tests_properties(sil_late_fsw_node_marks_trial_invalid PROPERTIES TIMEOUT 120 LABELS sil RUN_SERIAL TRUE
  ENVIRONMENT "PATH=${CMAKE_SOURCE_DIR}/.venv/bin:$ENV{PATH}")

# What each fault costs (epochs lost, time to recover): the table of docs/sil.md, and the account of every case.
sepnav_add_cmocka_test(NAME test_sil_fault_costs SOURCES test_fault_costs.cpp LIBS sepnav_sim_sil LABELS sil TIMEOUT 600)
target_include_directories(test_sil_fault_costs PRIVATE ${CMAKE_SOURCE_DIR}/tests/sim)
sepnav_cxx_warnings(test_sil_fault_costs)

# The fix's stated accuracy against truth on the `make run` scenario's first SIL trials (issue 18). In-process:
# the sanitize-c tree would only run the host tree's simulator again, so it is left out there.
if(NOT SEPNAV_SIM_BIN_DIR)
  add_test(NAME sil_accuracy_coverage
    COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/sil_accuracy_coverage.py ${CMAKE_BINARY_DIR}/bin/sepnav
            ${CMAKE_SOURCE_DIR}/sim/scenarios/campaign/make_run_default.toml 6)
  set_tests_properties(sil_accuracy_coverage PROPERTIES TIMEOUT 300 LABELS sil)
endif()
