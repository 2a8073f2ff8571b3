# Monte Carlo campaigns (issue 6, cut along its seams in issue 13.4): the runner, the store (folder, fingerprint,
# trials.csv), the scheduler (threads, MPI ranks), the estimators (the paper's visibility cone; the SIL through
# sim/sil's lockstep engine) with their summaries, and the Wilson interval.
add_library(sepnav_sim_campaign STATIC
  campaign_config.cpp
  campaign_mpi.cpp
  campaign_runner.cpp
  campaign_store.cpp
  cone_estimator.cpp
  cone_geometry.cpp
  cone_memo.cpp
  cone_needed_values.cpp
  cone_total_probability.cpp
  estimator_summary.cpp
  sil_estimator.cpp
  trial_scheduler.cpp
  trial_table.cpp
  quantile.cpp
  first_fix_summary.cpp
  wilson.cpp
)
target_include_directories(sepnav_sim_campaign PUBLIC ${CMAKE_SOURCE_DIR}/sim)
find_package(Threads REQUIRED)
target_link_libraries(sepnav_sim_campaign PUBLIC sepnav_sim_sil sepnav_sim_gnss sepnav_sim_io sepnav_sim_separation
  sepnav_sim_dynamics sepnav_sim_analytic sepnav_sim_environment nlohmann_json::nlohmann_json Eigen3::Eigen
  Threads::Threads)
# The code version written into summary.json (and into the cone memo's fingerprint): git describe, refreshed on
# every build (cmake/SepnavCodeVersion.cmake rewrites the header only when the text changes).
set(_sepnav_version_h ${CMAKE_CURRENT_BINARY_DIR}/generated/sepnav_code_version.h)
add_custom_target(sepnav_code_version
  COMMAND ${CMAKE_COMMAND} -DSRC=${CMAKE_SOURCE_DIR} -DOUT=${_sepnav_version_h} -DPROJECT_VERSION=${PROJECT_VERSION}
    -P ${CMAKE_SOURCE_DIR}/cmake/SepnavCodeVersion.cmake
  BYPRODUCTS ${_sepnav_version_h}
  COMMENT "sepnav code version (git describe)" VERBATIM)
add_dependencies(sepnav_sim_campaign sepnav_code_version)
target_include_directories(sepnav_sim_campaign PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
# MPI sharding (mpirun -n K sepnav campaign): with Open MPI when found; without it a launched run is refused.
option(SEPNAV_CAMPAIGN_MPI "shard campaigns over MPI ranks when MPI is found" ON)
if(SEPNAV_CAMPAIGN_MPI)
  find_package(MPI COMPONENTS C QUIET)
endif()
if(SEPNAV_CAMPAIGN_MPI AND MPI_C_FOUND)
  target_link_libraries(sepnav_sim_campaign PRIVATE MPI::MPI_C)
  set_source_files_properties(campaign_mpi.cpp PROPERTIES COMPILE_DEFINITIONS "SEPNAV_HAVE_MPI=1;OMPI_SKIP_MPICXX=1;MPICH_SKIP_MPICXX=1")
  set(SEPNAV_CAMPAIGN_HAVE_MPI ON CACHE INTERNAL "campaign built with MPI")
else()
  set(SEPNAV_CAMPAIGN_HAVE_MPI OFF CACHE INTERNAL "campaign built with MPI")
endif()
sepnav_cxx_warnings(sepnav_sim_campaign)
