find_package(CLI11 REQUIRED)
file(GLOB RHAP_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_executable(rhap_cli ${RHAP_APP_SOURCES})
set_target_properties(rhap_cli PROPERTIES OUTPUT_NAME rhap RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
target_link_libraries(rhap_cli PRIVATE rhap rhap_baselines rhap_options CLI11::CLI11
                                       nlohmann_json::nlohmann_json opencv_core opencv_imgproc)
target_compile_definitions(rhap_cli PRIVATE RHAP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
install(TARGETS rhap_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# The replay viewer is compiled in, so `rhap sim --html` works from any directory.
file(READ ${PROJECT_SOURCE_DIR}/viewer/replay.html RHAP_REPLAY_HTML)
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/replay_template.h.in
               ${CMAKE_CURRENT_BINARY_DIR}/replay_template.h @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/viewer/replay.html)
target_include_directories(rhap_cli PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
# `rhap bench plan` opens the Ceres peer plugin at run time (bench/peers/ceres_peer.h).
if(TARGET rhap_ceres_peer)
  add_dependencies(rhap_cli rhap_ceres_peer)
endif()
