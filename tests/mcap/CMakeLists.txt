# MCAP files that Foxglove opens, read back by the MCAP project's TypeScript reader (node:
# check_mcap.js with @mcap/core, @foxglove/schemas, @foxglove/wasm-zstd, pinned in
# package-lock.json). The target rhap_mcap_npm installs them into tests/mcap/node_modules once per
# lock file (npm ci, offline from npm's cache first); without npm or the network it warns and the
# test skips, saying so.
add_executable(rhap_mcap_sample write_sample.cc)
target_link_libraries(rhap_mcap_sample PRIVATE rhap rhap_options nlohmann_json::nlohmann_json)

set(RHAP_MCAP_NPM_STAMP ${CMAKE_CURRENT_BINARY_DIR}/npm-ci.stamp)
add_custom_command(
  OUTPUT ${RHAP_MCAP_NPM_STAMP}
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/npm_ci.sh ${CMAKE_CURRENT_SOURCE_DIR} ${RHAP_MCAP_NPM_STAMP}
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/package.json ${CMAKE_CURRENT_SOURCE_DIR}/package-lock.json
  COMMENT "npm ci in tests/mcap (the MCAP reader and Foxglove schemas for the MCAP test)")
add_custom_target(rhap_mcap_npm ALL DEPENDS ${RHAP_MCAP_NPM_STAMP})

add_test(NAME integration.mcap_foxglove
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/foxglove_mcap.sh $<TARGET_FILE:rhap_cli>
                 $<TARGET_FILE:rhap_mcap_sample> ${PROJECT_SOURCE_DIR})
set_tests_properties(integration.mcap_foxglove PROPERTIES SKIP_RETURN_CODE 77)
