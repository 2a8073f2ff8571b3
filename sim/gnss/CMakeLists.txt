# GNSS simulation: constellations and almanac readers, broadcast ephemerides and their truth propagation,
# visibility, antenna, link budget, receiver clock and measurement generation (docs/gnss-sim.md).
add_library(sepnav_sim_gnss STATIC
  gps_time.cpp
  system_time.cpp
  normal_rng.cpp
  sidereal_time.cpp
  text_fields.cpp
  kepler_orbit.cpp
  constellation.cpp
  constellation_gps_nominal.cpp
  constellation_glonass_nominal.cpp
  constellation_galileo_nominal.cpp
  constellation_beidou_nominal.cpp
  constellation_from_ephemeris.cpp
  almanac_galileo_xml.cpp
  almanac_gps.cpp
  almanac_yuma.cpp
  almanac_sem.cpp
  almanac_glonass.cpp
  almanac_glonass_agl.cpp
  almanac_glonass_keyed.cpp
  luni_solar.cpp
  ephemeris_gps.cpp
  ephemeris_kepler.cpp
  ephemeris_glonass.cpp
  system_time_offset.cpp
  ephemeris_store.cpp
  sat_state_interpolator.cpp
  visibility.cpp
  antenna.cpp
  link_budget.cpp
  tracking_noise.cpp
  receiver_clock.cpp
  ionosphere.cpp
  measurement_generator.cpp
)
target_include_directories(sepnav_sim_gnss PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(sepnav_sim_gnss PUBLIC sepnav_sim_environment Eigen3::Eigen)
sepnav_cxx_warnings(sepnav_sim_gnss)
# Shipped data (nominal GPS table, example almanacs, antenna table), for tests and the CLI.
target_compile_definitions(sepnav_sim_gnss PUBLIC SEPNAV_GNSS_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../data/gnss")

# Benchmark (not a test): tools/bench/gnss_bench.sh runs it.
add_executable(sepnav_gnss_bench bench/gnss_bench.cpp)
target_link_libraries(sepnav_gnss_bench PRIVATE sepnav_sim_gnss)
sepnav_cxx_warnings(sepnav_gnss_bench)
