# Tests of sim/gnss (CMocka, C++17). Each file pins down one model's behaviour.
foreach(t
    test_gnss_almanac_parsers
    test_gnss_constellations
    test_gnss_constellations_multi
    test_gnss_constellations_from_files
    test_gnss_beidou_b1c
    test_gnss_ephemeris_gps
    test_gnss_ephemeris_glonass
    test_gnss_ephemeris_store_lazy
    test_gnss_ephemeris_kepler
    test_gnss_visibility_link
    test_gnss_measurements
    test_gnss_sat_state_interpolation)
  sepnav_add_cmocka_test(NAME ${t} SOURCES ${t}.cpp LIBS sepnav_sim_gnss LABELS sim gnss)
  sepnav_cxx_warnings(${t})
endforeach()
# The Earth-blockage reading of the paper in the cone estimator (its geometry comes from sim/gnss visibility).
sepnav_add_cmocka_test(NAME test_gnss_cone_earth_blockage SOURCES test_gnss_cone_earth_blockage.cpp
  LIBS sepnav_sim_campaign LABELS sim gnss)
target_include_directories(test_gnss_cone_earth_blockage PRIVATE ${CMAKE_SOURCE_DIR}/tests/sim)
target_compile_definitions(test_gnss_cone_earth_blockage PRIVATE SEPNAV_SCENARIO_DIR="${CMAKE_SOURCE_DIR}/sim/scenarios")
sepnav_cxx_warnings(test_gnss_cone_earth_blockage)
