# Baselines and peers the benchmarks compare against, and the suites `rhap bench` runs.
file(GLOB RHAP_BASELINE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/baselines/*.cc
     ${CMAKE_CURRENT_SOURCE_DIR}/suites/*.cc)
find_package(Ceres REQUIRED)  # the peer of `rhap bench plan` (never used by src/)
add_library(rhap_baselines STATIC ${RHAP_BASELINE_SOURCES})
target_include_directories(rhap_baselines PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
                                          PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(rhap_baselines PUBLIC rhap opencv_core opencv_imgproc nlohmann_json::nlohmann_json
                                     PRIVATE rhap_options Ceres::ceres)

if(RHAP_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  file(GLOB RHAP_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cc)
  foreach(src ${RHAP_BENCH_SOURCES})
    get_filename_component(name ${src} NAME_WE)
    add_executable(${name} ${src})
    target_link_libraries(${name} PRIVATE rhap rhap_baselines rhap_options benchmark::benchmark_main)
    target_link_libraries(${name} PRIVATE Ceres::ceres)
    target_compile_definitions(${name} PRIVATE RHAP_HAVE_CERES=1)
  endforeach()
endif()
