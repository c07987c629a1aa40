#pragma once
// Where the tests find their data (data/README.md). The permissively licensed sets (ATLAS
// synthetic scenes and configs, the Oxford-IHM map) are in the repository's data/ and always
// there. ETH/UCY and THÖR have no clear licence and are never committed: they are looked up in
// $RHAP_DATA_DIR, else in ../shared/data beside the source tree, and the tests that need them
// skip with where to get them.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

namespace rhap::test {

// data/ in the source tree.
inline std::string repo_data_dir() { return std::string(RHAP_SOURCE_DIR) + "/data"; }

// The folder that holds eth_ucy/ and thor_ex3_run2/: $RHAP_DATA_DIR, else the build's default.
inline std::string external_data_dir() {
  if (const char* env = std::getenv("RHAP_DATA_DIR"); env && *env) return env;
  return RHAP_DEFAULT_EXTERNAL_DATA_DIR;
}

// The skip message of a test whose external data set `what` is not at `path`.
inline std::string external_data_absent(const std::string& what, const std::string& path) {
  const std::string root = external_data_dir();
  const std::string rel = path.rfind(root + "/", 0) == 0 ? path.substr(root.size() + 1) : path;
  return what + " not found at " + path + ": it has no clear licence, so it is not in this " +
         "repository. Get it as data/README.md (\"Data that is not in this repository\") says " +
         "and set RHAP_DATA_DIR to the folder that holds " + rel + " (looked in " + root + ")";
}

}  // namespace rhap::test

// Skips the test unless `file` exists; `what` names the data set in the message.
#define SKIP_WITHOUT_EXTERNAL_DATA(what, file) \
  if (!std::filesystem::exists(file)) GTEST_SKIP() << ::rhap::test::external_data_absent(what, file)
