# Baselines and peers the benchmarks compare against, and the suites `rhap bench` runs.
file(GLOB RHAP_BASELINE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/baselines/*.cc
     ${CMAKE_CURRENT_SOURCE_DIR}/suites/*.cc)
# Ceres is the peer of `rhap bench plan` (never used by src/), in a plugin the bench opens at
# run time (peers/ceres_peer.h), so the CLI does not load it for every command; without Ceres
# the CLI still builds and the bench prints no Ceres rows. peers/ceres_bridge.h is shared with
# the tests' oracles.
find_package(Ceres QUIET)
add_library(rhap_baselines STATIC ${RHAP_BASELINE_SOURCES} ${CMAKE_CURRENT_SOURCE_DIR}/peers/ceres_peer.cc)
target_include_directories(rhap_baselines PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rhap_baselines PUBLIC rhap opencv_core opencv_imgproc nlohmann_json::nlohmann_json
                                            ${CMAKE_DL_LIBS} PRIVATE rhap_options)
target_compile_definitions(
  rhap_baselines PRIVATE RHAP_CERES_PEER_LIBDIR="${CMAKE_INSTALL_LIBDIR}")  # relative to the prefix
if(Ceres_FOUND)
  add_library(rhap_ceres_peer MODULE ${CMAKE_CURRENT_SOURCE_DIR}/peers/ceres_peer_plugin.cc)
  target_include_directories(rhap_ceres_peer PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(rhap_ceres_peer PRIVATE rhap rhap_options Ceres::ceres)
  set_target_properties(rhap_ceres_peer PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
  install(TARGETS rhap_ceres_peer LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/rhap)
else()
  message(STATUS "rhap: Ceres not found; `rhap bench plan` runs without its Ceres rows")
endif()

# The Google Benchmark programs are not part of the default build (`all`): `make bench` builds
# them through `rhap_benchmarks` (`cmake --build build --target rhap_benchmarks`; empty when
# RHAP_BUILD_BENCH is off).
add_custom_target(rhap_benchmarks)
if(RHAP_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  file(GLOB RHAP_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cc)
  foreach(src ${RHAP_BENCH_SOURCES})
    get_filename_component(name ${src} NAME_WE)
    add_executable(${name} EXCLUDE_FROM_ALL ${src})
    add_dependencies(rhap_benchmarks ${name})
    target_link_libraries(${name} PRIVATE rhap rhap_baselines rhap_options benchmark::benchmark_main)
    if(Ceres_FOUND)
      target_link_libraries(${name} PRIVATE Ceres::ceres)
      target_compile_definitions(${name} PRIVATE RHAP_HAVE_CERES=1)
    endif()
  endforeach()
endif()
