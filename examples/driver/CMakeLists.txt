# rhap_driver: the pipeline on a recorded RGB-D log, as a robot integration would run it.
find_package(CLI11 REQUIRED)
add_executable(rhap_driver driver.cc)
set_target_properties(rhap_driver PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
target_link_libraries(rhap_driver PRIVATE rhap rhap_options CLI11::CLI11 nlohmann_json::nlohmann_json)
install(TARGETS rhap_driver RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
