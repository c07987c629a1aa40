# Unit tests mirror src/rhap/<module>/; one binary, every *_test.cc picked up.
find_package(GTest REQUIRED)
find_package(Ceres REQUIRED)  # oracle/peer in tests only (bench/peers/ceres_bridge.h)
find_package(Python3 COMPONENTS Interpreter)
include(GoogleTest)
file(GLOB_RECURSE RHAP_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
file(GLOB RHAP_TEST_SUPPORT CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/support/*.cc)
add_executable(rhap_tests ${RHAP_TEST_SOURCES} ${RHAP_TEST_SUPPORT})
target_include_directories(rhap_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/bench)
# OpenCV's image codecs only here, for the photos the segmenter tests read (support/image_file.h).
target_link_libraries(rhap_tests PRIVATE rhap rhap_baselines rhap_options GTest::gtest_main Ceres::ceres
                                         opencv_core opencv_imgproc opencv_imgcodecs yaml-cpp)
# Test data (support/data_dir.h, data/README.md): the repository's data/, and where the data sets
# without a clear licence (ETH/UCY, THÖR) are looked for when $RHAP_DATA_DIR is not set.
target_compile_definitions(
  rhap_tests PRIVATE RHAP_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                     RHAP_DEFAULT_EXTERNAL_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data")
gtest_discover_tests(rhap_tests DISCOVERY_TIMEOUT 60)

# Integration tests that drive the CLI (need the app and Debian's python3-scipy).
if(RHAP_BUILD_APPS)
  file(GLOB RHAP_CLI_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/integration/*.sh)
  foreach(script ${RHAP_CLI_TESTS})
    get_filename_component(name ${script} NAME_WE)
    add_test(NAME integration.${name} COMMAND bash ${script} $<TARGET_FILE:rhap_cli>
                                               ${PROJECT_SOURCE_DIR})
    set_tests_properties(integration.${name} PROPERTIES SKIP_RETURN_CODE 77)
  endforeach()
  add_subdirectory(mcap)  # MCAP files read back by @mcap/core (node)
endif()
