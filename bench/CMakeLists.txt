# Baselines and peers the benchmarks compare against, and the suites `rhap bench` runs.
file(GLOB RHAP_BASELINE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/baselines/*.cc
     ${CMAKE_CURRENT_SOURCE_DIR}/suites/*.cc)
# Ceres is the peer of `rhap bench plan` (never used by src/); without it the CLI still builds
# and the bench prints no Ceres rows. peers/ceres_bridge.h is shared with the tests' oracles.
find_package(Ceres QUIET)
add_library(rhap_baselines STATIC ${RHAP_BASELINE_SOURCES})
target_include_directories(rhap_baselines PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rhap_baselines PUBLIC rhap opencv_core opencv_imgproc nlohmann_json::nlohmann_json
                                     PRIVATE rhap_options)
if(Ceres_FOUND)
  target_link_libraries(rhap_baselines PRIVATE Ceres::ceres)
  target_compile_definitions(rhap_baselines PRIVATE RHAP_HAVE_CERES=1)
else()
  message(STATUS "rhap: Ceres not found; `rhap bench plan` runs without its Ceres rows")
endif()

if(RHAP_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  file(GLOB RHAP_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cc)
  foreach(src ${RHAP_BENCH_SOURCES})
    get_filename_component(name ${src} NAME_WE)
    add_executable(${name} ${src})
    target_link_libraries(${name} PRIVATE rhap rhap_baselines rhap_options benchmark::benchmark_main)
    if(Ceres_FOUND)
      target_link_libraries(${name} PRIVATE Ceres::ceres)
      target_compile_definitions(${name} PRIVATE RHAP_HAVE_CERES=1)
    endif()
  endforeach()
endif()
