# Tests of sim/rinex: readers on hand-made files, every malformed-input class, writer round trips, and the replay
# of a synthetic ground station through the fsw.
find_package(ZLIB REQUIRED)
foreach(t test_rinex_readers test_rinex_errors test_rinex_roundtrip)
  sepnav_add_cmocka_test(NAME ${t} SOURCES ${t}.cpp LIBS sepnav_sim_rinex ZLIB::ZLIB LABELS sim rinex)
  # One scratch folder per test: ctest -j runs them side by side.
  file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/tmp_${t})
  target_compile_definitions(${t} PRIVATE SEPNAV_TEST_TMP_DIR="${CMAKE_CURRENT_BINARY_DIR}/tmp_${t}")
  sepnav_cxx_warnings(${t})
endforeach()
sepnav_add_cmocka_test(NAME test_rinex_replay SOURCES test_rinex_replay.cpp LIBS sepnav_sim_replay LABELS sim rinex
  TIMEOUT 120)
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/tmp_test_rinex_replay)
target_compile_definitions(test_rinex_replay PRIVATE SEPNAV_TEST_TMP_DIR="${CMAKE_CURRENT_BINARY_DIR}/tmp_test_rinex_replay")
sepnav_cxx_warnings(test_rinex_replay)
sepnav_add_cmocka_test(NAME test_rinex_cli SOURCES test_rinex_cli.cpp LIBS nlohmann_json::nlohmann_json
  Eigen3::Eigen sepnav_lcmtypes_cpp LABELS sim rinex TIMEOUT 120)
target_compile_definitions(test_rinex_cli PRIVATE SEPNAV_EXE="$<TARGET_FILE:sepnav>"
  SEPNAV_TEST_TMP_DIR="${CMAKE_CURRENT_BINARY_DIR}/tmp_test_rinex_cli")
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/tmp_test_rinex_cli)
add_dependencies(test_rinex_cli sepnav)
sepnav_cxx_warnings(test_rinex_cli)
# Compact RINEX and .Z input against the `hatanaka` package (tools/requirements.txt: a test oracle only, in the
# .venv `make setup` builds) and `sepnav station-rinex` output.
sepnav_add_cmocka_test(NAME test_rinex_hatanaka SOURCES test_rinex_hatanaka.cpp LIBS sepnav_sim_rinex LABELS sim rinex
  TIMEOUT 300)
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/tmp_test_rinex_hatanaka)
target_compile_definitions(test_rinex_hatanaka PRIVATE SEPNAV_EXE="$<TARGET_FILE:sepnav>"
  SEPNAV_VENV_PYTHON="${CMAKE_SOURCE_DIR}/.venv/bin/python"
  SEPNAV_TEST_TMP_DIR="${CMAKE_CURRENT_BINARY_DIR}/tmp_test_rinex_hatanaka")
add_dependencies(test_rinex_hatanaka sepnav)
sepnav_cxx_warnings(test_rinex_hatanaka)
# A real station hour (tests/data/rinex-0759: GSI GEONET via RTKLIB 2.4.2's test data) against RTKLIB's .pos
# solutions: the solution readers, the comparison, and the replay's fixes no worse than RTKLIB's (about 1 s).
sepnav_add_cmocka_test(NAME test_rinex_ground_0759 SOURCES test_rinex_ground_0759.cpp LIBS sepnav_sim_replay
  LABELS sim rinex TIMEOUT 120)
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/tmp_test_rinex_ground_0759)
target_compile_definitions(test_rinex_ground_0759 PRIVATE
  SEPNAV_TEST_TMP_DIR="${CMAKE_CURRENT_BINARY_DIR}/tmp_test_rinex_ground_0759"
  SEPNAV_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data/rinex-0759")
sepnav_cxx_warnings(test_rinex_ground_0759)
# Galileo and BeiDou (issue 16): their navigation records, TIME SYSTEM CORR lines and observation codes read from
# hand-made files, the writers read back, and a simulated four-system station replayed through the fsw.
sepnav_add_cmocka_test(NAME test_rinex_multignss SOURCES test_rinex_multignss.cpp LIBS sepnav_sim_replay
  LABELS sim rinex TIMEOUT 120)
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/tmp_test_rinex_multignss)
target_compile_definitions(test_rinex_multignss PRIVATE
  SEPNAV_TEST_TMP_DIR="${CMAKE_CURRENT_BINARY_DIR}/tmp_test_rinex_multignss"
  SEPNAV_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data")
sepnav_cxx_warnings(test_rinex_multignss)
