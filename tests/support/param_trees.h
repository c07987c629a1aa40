#pragma once
// Parameter-tree helpers shared by the YAML tests: a temporary config file, and the check that
// two trees hold the same keys and values (docs aside).
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "rhap/core/params.h"

namespace rhap::test {

inline std::string write_params_file(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + "/rhap_params_" + name + ".yaml";
  std::ofstream(path) << text;
  return path;
}

inline void expect_same(const ParamTree& a, const ParamTree& b, const std::string& where = "") {
  ASSERT_EQ(a.entries.size(), b.entries.size()) << where;
  for (size_t i = 0; i < a.entries.size(); ++i) {
    const auto& x = a.entries[i];
    const auto& y = b.entries[i];
    EXPECT_EQ(x.key, y.key) << where;
    EXPECT_EQ(x.value, y.value) << where << "." << x.key;
    ASSERT_EQ(x.group == nullptr, y.group == nullptr) << where << "." << x.key;
    if (x.group) expect_same(*x.group, *y.group, where + "." + x.key);
  }
}

}  // namespace rhap::test
