# libFuzzer harnesses, one per file reader (`make fuzz`; docs/reliability.md). Built with clang
# under ASan + UBSan, asserts on, from the library sources the readers need.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "RHAP_FUZZ needs clang (libFuzzer): configure with CXX=clang++")
endif()
find_package(urdfdom REQUIRED)
find_package(PNG REQUIRED)

set(RHAP_SRC ${PROJECT_SOURCE_DIR}/src/rhap)
file(GLOB RHAP_FUZZ_LIB_SOURCES CONFIGURE_DEPENDS ${RHAP_SRC}/core/*.cc ${RHAP_SRC}/grid/*.cc
     ${RHAP_SRC}/distance/*.cc)
list(APPEND RHAP_FUZZ_LIB_SOURCES
     ${RHAP_SRC}/graph/block_banded.cc
     ${RHAP_SRC}/graph/linear_solver.cc
     ${RHAP_SRC}/io/datasets.cc
     ${RHAP_SRC}/io/image_codec.cc
     ${RHAP_SRC}/io/npy.cc
     ${RHAP_SRC}/io/params_yaml.cc
     ${RHAP_SRC}/io/prediction_map.cc
     ${RHAP_SRC}/io/ros_map.cc
     ${RHAP_SRC}/io/scenario.cc
     ${RHAP_SRC}/io/scene.cc
     ${RHAP_SRC}/io/yaml_util.cc
     ${RHAP_SRC}/prediction/protocol.cc
     ${RHAP_SRC}/robot/kinematics.cc
     ${RHAP_SRC}/robot/urdf_robot.cc)

set(RHAP_FUZZ_FLAGS -O1 -gline-tables-only -fno-omit-frame-pointer -fsanitize=address,undefined
                    -fno-sanitize-recover=undefined)
add_library(rhap_fuzz_lib STATIC ${RHAP_FUZZ_LIB_SOURCES})
target_include_directories(rhap_fuzz_lib PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_compile_options(rhap_fuzz_lib PUBLIC ${RHAP_FUZZ_FLAGS} PRIVATE -fsanitize=fuzzer-no-link)
target_link_libraries(rhap_fuzz_lib PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX
                      nlohmann_json::nlohmann_json yaml-cpp opencv_core opencv_imgproc PNG::PNG
                      urdfdom::urdfdom_model rhap_options)

file(GLOB RHAP_FUZZ_HARNESSES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_*.cc)
foreach(src ${RHAP_FUZZ_HARNESSES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(${name} PRIVATE rhap_fuzz_lib)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
endforeach()
