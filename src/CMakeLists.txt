# One library, one folder per module under rhap/ (docs/architecture.md); new .cc files join.
file(GLOB_RECURSE RHAP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/rhap/*.cc)
find_package(urdfdom REQUIRED)  # robot/urdf_robot.cc
find_package(PNG REQUIRED)      # io/image_codec.cc (instead of OpenCV's codecs: ~120 libraries)
find_package(PkgConfig REQUIRED)  # libzstd (io/mcap_writer.cc: compressed MCAP chunks)
pkg_check_modules(RHAP_ZSTD REQUIRED IMPORTED_TARGET libzstd)
add_library(rhap ${RHAP_SOURCES})
add_library(rhap::rhap ALIAS rhap)
target_include_directories(rhap PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
                                       $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(rhap PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX nlohmann_json::nlohmann_json
                           PRIVATE $<BUILD_INTERFACE:rhap_options> yaml-cpp opencv_core
                                   opencv_imgproc opencv_dnn opencv_objdetect PNG::PNG
                                   urdfdom::urdfdom_model PkgConfig::RHAP_ZSTD)
# Where `make models` writes the converted dnn segmentation models (perception/dnn_segmenter.h);
# $RHAP_MODEL_DIR overrides it at run time.
target_compile_definitions(rhap PRIVATE RHAP_DEFAULT_MODEL_DIR="${PROJECT_BINARY_DIR}/models")
# Where scenario names are looked up (sim/experiment.h): the installed data folder first, then
# the source tree's examples (when it exists, e.g. running from the build tree).
target_compile_definitions(
  rhap PRIVATE RHAP_INSTALL_SCENARIO_DIR="${CMAKE_INSTALL_FULL_DATADIR}/rhap/scenarios"
               RHAP_SOURCE_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/examples/scenarios")
set_target_properties(rhap PROPERTIES EXPORT_NAME rhap POSITION_INDEPENDENT_CODE ON)

install(TARGETS rhap EXPORT rhapTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
# Installed headers use only the exported dependencies (Eigen, OpenMP, nlohmann_json); the four
# that show OpenCV or yaml-cpp types are the library's and the CLI's own helpers, not installed.
install(DIRECTORY rhap/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/rhap FILES_MATCHING PATTERN "*.h"
        PATTERN "yaml_util.h" EXCLUDE PATTERN "scene_yaml.h" EXCLUDE PATTERN "heatmap.h" EXCLUDE
        PATTERN "image_codec.h" EXCLUDE)
# The five experiments and the scenes they stand in (scenarios refer to ../scenes/).
install(DIRECTORY ${PROJECT_SOURCE_DIR}/examples/scenarios ${PROJECT_SOURCE_DIR}/examples/scenes
        DESTINATION ${CMAKE_INSTALL_DATADIR}/rhap)
install(EXPORT rhapTargets NAMESPACE rhap:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/rhap)
include(CMakePackageConfigHelpers)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/rhapConfig.cmake.in
                              ${CMAKE_CURRENT_BINARY_DIR}/rhapConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/rhap)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/rhapConfigVersion.cmake
                                 COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/rhapConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/rhapConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/rhap)
